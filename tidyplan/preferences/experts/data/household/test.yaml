# SYNTHETIC household placement scenarios, written by hand for tidyplan (not from any public benchmark).
# HELD-OUT TEST PART: written before any tuning and never used to tune; report it separately.
# Each scenario: receptacles of one room, the person's example placements, and new objects (free text)
# with the receptacle this person would choose.
- name: test_kitchen_1
  receptacles: [fridge, pantry, cutlery drawer, recycling bin]
  examples: {milk: fridge, cheese: fridge, pasta: pantry, cereal: pantry, fork: cutlery drawer, spoon: cutlery drawer, empty soda can: recycling bin}
  new: {butter: fridge, yogurt: fridge, rice: pantry, crackers: pantry, butter knife: cutlery drawer, teaspoon: cutlery drawer, empty glass jar: recycling bin, newspaper: recycling bin}
- name: test_living_1
  receptacles: [bookshelf, toy chest, coffee table, magazine rack]
  examples: {novel: bookshelf, dictionary: bookshelf, teddy bear: toy chest, toy car: toy chest, remote control: coffee table, coaster: coffee table}
  new: {cookbook: bookshelf, atlas: bookshelf, rubber duck: toy chest, doll: toy chest, tv guide: magazine rack, fashion magazine: magazine rack, candle: coffee table}
- name: test_bedroom_1
  receptacles: [top drawer, bottom drawer, closet, nightstand]
  examples: {sock: top drawer, underwear: top drawer, jeans: bottom drawer, sweatpants: bottom drawer, dress shirt: closet, blazer: closet, alarm clock: nightstand}
  new: {stockings: top drawer, boxer shorts: top drawer, shorts: bottom drawer, leggings: bottom drawer, suit jacket: closet, evening gown: closet, reading glasses: nightstand, lamp: nightstand}
- name: test_bathroom_1
  receptacles: [medicine cabinet, shower caddy, laundry hamper, trash can]
  examples: {aspirin: medicine cabinet, bandage: medicine cabinet, shampoo: shower caddy, body wash: shower caddy, dirty towel: laundry hamper, tissue: trash can}
  new: {cough syrup: medicine cabinet, thermometer: medicine cabinet, conditioner: shower caddy, loofah: shower caddy, bathrobe: laundry hamper, used cotton swab: trash can, empty toothpaste tube: trash can}
- name: test_office_1
  receptacles: [desk drawer, filing cabinet, bookshelf, wastebasket]
  examples: {stapler: desk drawer, pen: desk drawer, tax return: filing cabinet, invoice: filing cabinet, textbook: bookshelf, crumpled paper: wastebasket}
  new: {paper clip: desk drawer, highlighter: desk drawer, receipt: filing cabinet, contract: filing cabinet, encyclopedia: bookshelf, banana peel: wastebasket}
- name: test_garage_1
  receptacles: [tool box, garden shelf, sports bin]
  examples: {hammer: tool box, screwdriver: tool box, trowel: garden shelf, flower pot: garden shelf, basketball: sports bin, tennis racket: sports bin}
  new: {wrench: tool box, pliers: tool box, tape measure: tool box, watering can: garden shelf, seed packet: garden shelf, baseball glove: sports bin, soccer ball: sports bin, hockey stick: sports bin}
- name: test_kids_colour
  receptacles: [red bin, blue bin, green bin]
  examples: {red ball: red bin, red crayon: red bin, blue car: blue bin, blue block: blue bin, green dinosaur: green bin, green frog: green bin}
  new: {red truck: red bin, red block: red bin, blue ball: blue bin, blue crayon: blue bin, green car: green bin, green ball: green bin}
- name: test_kitchen_2
  receptacles: [cupboard, fridge, counter, sink]
  examples: {plate: cupboard, bowl: cupboard, orange juice: fridge, eggs: fridge, toaster: counter, dirty pan: sink}
  new: {mug: cupboard, wine glass: cupboard, lettuce: fridge, ketchup: fridge, coffee maker: counter, blender: counter, dirty plate: sink}
- name: test_entry_1
  receptacles: [shoe rack, coat hook, key bowl, umbrella stand]
  examples: {sneakers: shoe rack, boots: shoe rack, raincoat: coat hook, scarf: coat hook, house key: key bowl}
  new: {sandals: shoe rack, slippers: shoe rack, winter jacket: coat hook, hat: coat hook, car key: key bowl, umbrella: umbrella stand}
- name: test_craft_1
  receptacles: [paint box, sewing kit, paper tray]
  examples: {paintbrush: paint box, watercolor: paint box, needle: sewing kit, thread: sewing kit, construction paper: paper tray}
  new: {acrylic paint: paint box, palette: paint box, thimble: sewing kit, button: sewing kit, cardstock: paper tray, tissue paper: paper tray}
- name: test_pantry_type
  receptacles: [baking shelf, snack shelf, canned goods shelf, spice rack]
  examples: {flour: baking shelf, baking soda: baking shelf, chips: snack shelf, pretzels: snack shelf, canned beans: canned goods shelf, canned tuna: canned goods shelf, cinnamon: spice rack}
  new: {sugar: baking shelf, yeast: baking shelf, cookies: snack shelf, popcorn: snack shelf, canned corn: canned goods shelf, canned soup: canned goods shelf, paprika: spice rack, oregano: spice rack}
- name: test_electronics
  receptacles: [charging station, cable box, battery drawer]
  examples: {phone: charging station, tablet: charging station, usb cable: cable box, hdmi cable: cable box, aa battery: battery drawer}
  new: {laptop: charging station, smartwatch: charging station, power cord: cable box, extension cord: cable box, aaa battery: battery drawer, button cell: battery drawer}
