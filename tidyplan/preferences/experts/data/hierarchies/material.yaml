# SYNTHETIC attribute hierarchy: what a thing is made of ("plastic cup", "wooden spoon"), for people who
# sort by material (recycling, toys by material). Grounds a name's material words, not the object; a
# name with none of them is not known to this expert.
name: material
tree:
  material:
    synthetic materials:
      plastic: [plastic, acrylic, vinyl, polyester, nylon, styrofoam, polystyrene]
      rubber: [rubber, silicone, latex, foam]
    natural materials:
      wood: [wood, wooden, bamboo, cork, wicker, rattan]
      paper: [paper, cardboard, carton]
      fabric: [fabric, cloth, cotton, wool, woolen, woollen, linen, silk, denim, felt, fleece, velvet]
      leather: [leather, suede]
    mineral materials:
      metal: [metal, metallic, steel, stainless, aluminum, aluminium, iron, tin, copper, brass, chrome]
      glass: [glass, crystal]
      ceramic: [ceramic, porcelain, clay, stoneware, terracotta, stone, marble]
