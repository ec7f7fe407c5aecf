# SYNTHETIC attribute hierarchy: size words ("small box", "large pot"), for people who sort by size.
# Grounds a name's size words, not the object; a name with none of them is not known to this expert.
name: size
tree:
  size:
    small: [small, tiny, mini, little, miniature, petite]
    medium: [medium, regular, mid-size]
    large: [large, big, huge, giant, jumbo, oversized, tall, long]
