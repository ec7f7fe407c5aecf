# SYNTHETIC store-like toy hierarchy written for tidyplan (modelled on an online toy store's
# departments; not copied from any store). The block experts extend it with one sorting of blocks.
name: toy-store
tree:
  toys:
    stuffed animals and plush:
      plush animals: [teddy bear, plush rabbit, plush dog, plush elephant, stuffed animal, plush toy]
    action figures and playsets:
      action figures: [superhero figure, robot figure, knight figure, pirate figure, action figure]
      dolls: [doll, dollhouse]
    vehicles and remote control:
      cars and trucks: [toy car, toy truck, race car, fire truck, police car]
      trains: [toy train]
    sports and outdoor play:
      balls: [ball, soccer ball, beach ball]
      outdoor: [kite, jump rope]
    books and learning:
      kids books: [picture book, comic book, puzzle book, coloring book]
    building sets and blocks:
      building blocks: [lego brick, building block]
  home and outdoor:
    camping gear: [flashlight, lantern]
synonyms:
  teddy bear: [teddy]
  building block: [block, brick]
