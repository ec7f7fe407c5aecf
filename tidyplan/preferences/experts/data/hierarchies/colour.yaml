# SYNTHETIC attribute hierarchy: colour words, for people who sort by colour (grounds a name's
# colour words, not the object).
name: colour
tree:
  colour:
    warm colours:
      red: [crimson, scarlet, maroon]
      orange: [amber]
      yellow: [gold, golden]
      pink: [magenta]
      brown: [tan, beige]
    cool colours:
      blue: [navy, turquoise, teal, cyan]
      green: [lime, olive green]
      purple: [violet, lilac, lavender, dark purple, light purple]
    neutral colours: [black, white, grey, gray, silver]
synonyms:
  blue: [light blue, dark blue]
  green: [dark green, light green]
  red: [dark red, bright red]
