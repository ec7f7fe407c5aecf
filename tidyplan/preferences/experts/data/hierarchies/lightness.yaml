# SYNTHETIC attribute hierarchy: how light or dark a name's colour is ("white t-shirt", "navy jeans"), for
# people who sort laundry into lights and darks. The colour tree groups hues, so there white and black are
# siblings and light blue sits with navy. Grounds a name's colour words, not the object; a colour that is
# neither light nor dark (red, blue, green, grey) is not known to this expert.
name: lightness
tree:
  lightness:
    light colours: [white, off-white, cream, ivory, beige, ecru, khaki, tan, pastel, pink, light pink, pale pink,
                    yellow, pale yellow, lemon, lilac, lavender, light blue, sky blue, baby blue, light green,
                    mint, light grey, light gray, light purple, silver, peach, nude]
    dark colours: [black, navy, navy blue, midnight blue, charcoal, dark blue, dark green, forest green,
                   dark red, maroon, burgundy, wine, dark purple, dark grey, dark gray, brown, dark brown,
                   chocolate, olive, indigo]
