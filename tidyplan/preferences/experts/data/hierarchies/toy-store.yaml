# SYNTHETIC store-like toy hierarchy written for tidyplan (modelled on an online toy store's
# departments; not copied from any store). The block experts extend it with one sorting of blocks.
name: toy-store
tree:
  toys:
    stuffed animals and plush:
      teddy bears: [teddy bear]
      plush animals: [plush rabbit, plush dog, plush elephant, stuffed animal, plush toy]
    action figures and playsets:
      superheroes: [superhero figure]
      robots: [robot figure]
      fantasy figures: [knight figure, pirate figure]
      dolls: [doll, dollhouse]
    vehicles and remote control:
      cars and trucks: [toy car, toy truck, race car]
      emergency vehicles: [fire truck, police car]
      trains: [toy train]
    sports and outdoor play:
      balls: [ball, soccer ball, beach ball]
      outdoor: [kite, jump rope]
    books and learning:
      kids books: [picture book, comic book]
      activity books: [puzzle book, coloring book]
    building sets and blocks:
      building blocks: [lego brick, building block]
  home and outdoor:
    camping gear: [flashlight, lantern]
synonyms:
  teddy bear: [teddy]
  building block: [block, brick]
