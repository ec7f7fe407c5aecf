# SYNTHETIC homes, dev half (tuned on): written on 22 Dec 2026 by a helper session (an LLM) asked for
# realistic homes of many organising systems, 1-3 placed objects a container; it saw none of our trees,
# code or data, and was told not to reproduce any published benchmark. Not real people's homes.
# 40 homes; see tidyplan/experiments/written_homes.py.
homes:
  a01_kitchen:
    arrangement:
      fridge: [milk, greek yogurt]
      freezer: [ice cream]
      pantry: [spaghetti, canned chickpeas, cereal]
      spice rack: [cumin, smoked paprika]
      fruit bowl: [bananas]
      bread box: [sourdough loaf]
    new:
      frozen peas: freezer
      butter: fridge
      dried oregano: spice rack
      brown rice: pantry
      eggs: fridge
      popsicles: freezer
      apples: fruit bowl
      bagels: bread box
      chili powder: spice rack
      peanut butter: pantry
      tortillas: [bread box, pantry]
      oranges: fruit bowl
  a02_bathroom:
    arrangement:
      medicine cabinet: [ibuprofen, band-aids]
      under the sink: [toilet paper, toilet bowl cleaner]
      shower caddy: [shampoo, body wash]
      top drawer: [toothpaste, floss]
    new:
      conditioner: shower caddy
      thermometer: medicine cabinet
      mouthwash: [top drawer, medicine cabinet]
      electric toothbrush heads: top drawer
      scrub brush: under the sink
      antibiotic ointment: medicine cabinet
  a03_dresser:
    arrangement:
      top drawer: [socks, boxer briefs]
      second drawer: [t-shirts, tank tops]
      third drawer: [jeans, chinos]
      bottom drawer: [pajamas]
      closet shelf: [wool sweater, hoodie]
    new:
      cardigan: closet shelf
      ankle socks: top drawer
      polo shirt: second drawer
      sweatpants: [third drawer, bottom drawer]
      undershirt: [top drawer, second drawer]
      fleece pullover: closet shelf
      graphic tee: second drawer
      cargo shorts: third drawer
      sleep shirt: bottom drawer
      turtleneck sweater: closet shelf
  a04_recycling:
    arrangement:
      blue bin: [soda can, tuna can]
      green bin: [wine bottle, pickle jar]
      yellow bin: [milk jug, yogurt tub]
      gray box: [newspaper, cereal box]
    new:
      beer bottle: green bin
      aluminum pie tin: blue bin
      shampoo bottle: yellow bin
      junk mail: gray box
      jam jar: green bin
      soup can: blue bin
      cardboard egg carton: gray box
      laundry detergent jug: yellow bin
      shoebox: gray box
      plastic water bottle: yellow bin
      baby food jar: green bin
  a05_laundry:
    arrangement:
      basket a: [white t-shirt, white socks]
      basket b: [black jeans]
      basket c: [red sweater, yellow sundress]
    new:
      white bath towel: basket a
      charcoal leggings: basket b
      green polo shirt: basket c
      pink blouse: basket c
      orange beach towel: basket c
      white undershirt: basket a
  a06_workshop:
    arrangement:
      toolbox: [claw hammer, screwdriver]
      shelf above the bench: [wood glue, duct tape]
      bottom cabinet: [cordless drill, jigsaw]
      coffee can: [nails]
    new:
      tape measure: toolbox
      pliers: toolbox
      spirit level: toolbox
      super glue: shelf above the bench
      electrical tape: shelf above the bench
      caulk: shelf above the bench
      circular saw: bottom cabinet
      orbital sander: bottom cabinet
      washers: coffee can
      drywall anchors: coffee can
      wood screws: coffee can
      utility knife: toolbox
  a07_nursery:
    arrangement:
      bath basket: [baby shampoo, washcloths]
      changing table drawer: [diapers, wipes]
      nursery shelf: [board books, rattle]
      kitchen cabinet: [baby bottles, formula]
    new:
      hooded towel: bath basket
      rubber duck: bath basket
      diaper cream: changing table drawer
      bib: kitchen cabinet
      sippy cup: kitchen cabinet
      bottle brush: kitchen cabinet
      stuffed bunny: nursery shelf
      cloth book: nursery shelf
      baby lotion: [bath basket, changing table drawer]
      changing pad liners: changing table drawer
      bath thermometer: bath basket
  a08_storage_boxes:
    arrangement:
      box 1: [christmas lights, tree ornaments]
      box 2: [tax returns, bank statements]
      box 3: [baby photos, high school yearbook]
    new:
      advent calendar: box 1
      insurance policy: box 2
      wedding album: box 3
      childhood drawings: box 3
      tree skirt: box 1
      home videos on dvd: box 3
  a09_home_office:
    arrangement:
      desk surface: [laptop, coffee mug, pen]
      desk drawer: [stapler, tape]
      closet bin: [spare printer paper, old cables, appliance manuals]
    new:
      wireless mouse: desk surface
      hole punch: desk drawer
      replacement ink cartridges: closet bin
      reading glasses: desk surface
      scissors: desk drawer
      spare keyboard: closet bin
      headphones: desk surface
      paper clips: desk drawer
      old phone: closet bin
      sticky notes: [desk surface, desk drawer]
  a10_craft_room:
    arrangement:
      knitting basket: [yarn, knitting needles]
      sewing box: [thread, pincushion]
      painting caddy: [acrylic paint, paintbrushes]
      scrapbook bin: [patterned paper, glue dots]
      bead organizer: [seed beads, jump rings]
      drawing drawer: [sketching pencils]
    new:
      crochet hook: knitting basket
      seam ripper: sewing box
      palette knife: painting caddy
      stickers: scrapbook bin
      stitch markers: knitting basket
      bobbins: sewing box
      measuring tape: [sewing box, knitting basket]
      fabric scissors: sewing box
      canvas panels: painting caddy
      lobster clasps: bead organizer
      kneaded eraser: drawing drawer
      charcoal sticks: drawing drawer
  a11_entryway:
    arrangement:
      shoe rack: [sneakers]
      wall hooks: [rain jacket, tote bag]
      bowl on the console: [car keys]
      bench basket: [winter hats, gloves]
    new:
      sandals: shoe rack
      rain boots: shoe rack
      backpack: wall hooks
      house keys: bowl on the console
      sunglasses: bowl on the console
      scarf: bench basket
      earmuffs: bench basket
      dog leash: wall hooks
      transit card: bowl on the console
      mittens: bench basket
      windbreaker: wall hooks
      loafers: shoe rack
  a12_fridge:
    arrangement:
      crisper drawer: [carrots, lettuce, apples]
      door shelf: [ketchup, soy sauce]
      meat drawer: [chicken breasts, bacon]
      top shelf: [leftover soup, yogurt]
    new:
      hot sauce: door shelf
      ground beef: meat drawer
      salami: meat drawer
      bell peppers: crisper drawer
      mayonnaise: door shelf
      leftover pizza: top shelf
      hummus: top shelf
  a13_kids_toys:
    arrangement:
      red bin: [toy cars, toy train]
      blue bin: [teddy bear, stuffed dog]
      yellow bin: [crayons, coloring book]
      bottom shelf: [board game]
    new:
      toy fire truck: red bin
      plush unicorn: blue bin
      markers: yellow bin
      card game: bottom shelf
      memory matching game: bottom shelf
  a14_garden_shed:
    arrangement:
      wall rack: [rake, shovel, hoe]
      potting bench drawer: [trowel, pruning shears, plant labels]
      high shelf: [weed killer, slug pellets]
      floor corner: [lawn mower]
    new:
      leaf blower: floor corner
      wheelbarrow: floor corner
      lawn fertilizer: high shelf
      pitchfork: wall rack
      hand weeder: potting bench drawer
      gardening gloves: potting bench drawer
      insecticide spray: high shelf
      push broom: wall rack
      garden twine: potting bench drawer
      rat poison: high shelf
  a15_dorm:
    arrangement:
      under-bed bin: [winter coat, extra sheets]
      desk drawer: [notebooks, pens]
      shower caddy: [shampoo, shower shoes]
      mini fridge: [yogurt, energy drinks]
      snack shelf: [ramen, granola bars]
    new:
      toothbrush: shower caddy
      highlighters: desk drawer
      string cheese: mini fridge
      microwave popcorn: snack shelf
      spare blanket: under-bed bin
      razor: shower caddy
      index cards: desk drawer
      iced coffee: mini fridge
      tortilla chips: snack shelf
      ski jacket: under-bed bin
      calculator: desk drawer
  a16_family_bathroom:
    arrangement:
      dad's drawer: [beard trimmer, aftershave]
      teen's drawer: [acne face wash, hair straightener]
      toddler's basket: [bath crayons, kids' toothpaste]
      shared cabinet: [band-aids, cotton balls]
    new:
      shaving cream: dad's drawer
      rubber bath toys: toddler's basket
      pimple patches: teen's drawer
      curling iron: teen's drawer
      beard comb: dad's drawer
      children's sunscreen: toddler's basket
      cologne: dad's drawer
      thermometer: shared cabinet
      cotton swabs: shared cabinet
      training toothbrush: toddler's basket
      makeup remover wipes: teen's drawer
  a17_pantry:
    arrangement:
      breakfast shelf: [oatmeal, pancake mix]
      baking bin: [flour]
      snack drawer: [pretzels, granola bars]
      dinner shelf: [pasta, jarred marinara]
    new:
      maple syrup: breakfast shelf
      chocolate chips: baking bin
      vanilla extract: baking bin
      baking soda: baking bin
      popcorn: snack drawer
      rice: dinner shelf
      taco shells: dinner shelf
      cornflakes: breakfast shelf
      powdered sugar: baking bin
      dried lentils: dinner shelf
      trail mix: snack drawer
      fruit snacks: snack drawer
  a18_living_room:
    arrangement:
      top of the bookcase: [scented candles, matches, glass figurine]
      low basket: [board books, stacking cups]
    new:
      lighter: top of the bookcase
      ceramic vase: top of the bookcase
      soft blocks: low basket
      wooden puzzle: low basket
      spare button batteries: top of the bookcase
      stuffed lamb: low basket
      shape sorter: low basket
  a19_office_cubicle:
    arrangement:
      left drawer: [granola bar, tea bags]
      right drawer: [stapler, paper clips]
      top shelf: [binders, software manuals]
      bottom drawer: [gym shoes, umbrella]
    new:
      instant oatmeal: left drawer
      almonds: left drawer
      tape dispenser: right drawer
      binder clips: right drawer
      company style guide: top shelf
      spare sweater: bottom drawer
      deodorant: bottom drawer
      hot sauce packets: left drawer
      rubber bands: right drawer
      project reports: top shelf
  a20_toys_by_size:
    arrangement:
      small tin: [marbles, dice, bouncy ball]
      shoebox: [action figure, yo-yo, deck of cards]
      big toy bin: [basketball, toy dump truck, large plush giraffe]
    new:
      lego minifigure: small tin
      finger puppet: [small tin, shoebox]
      slinky: shoebox
      fashion doll: shoebox
      harmonica: shoebox
      hula hoop: big toy bin
      toy guitar: big toy bin
  a21_utensils_material:
    arrangement:
      crock by the stove: [wooden spoon, bamboo spatula]
      drawer by the sink: [metal tongs, stainless whisk]
      utensil jar: [silicone spatula, rubber scraper]
    new:
      wooden salad servers: crock by the stove
      stainless steel ladle: drawer by the sink
      silicone basting brush: utensil jar
      metal potato masher: drawer by the sink
      bamboo tongs: crock by the stove
      silicone tongs: utensil jar
  a22_jewelry:
    arrangement:
      velvet tray: [silver ring, gold band]
      necklace hooks: [pendant necklace]
      small pouch: [stud earrings, hoop earrings]
      watch box: [wristwatch]
      bangle stand: [bangle]
    new:
      engagement ring: velvet tray
      choker: necklace hooks
      dangle earrings: small pouch
      smartwatch: watch box
      locket: necklace hooks
      charm bracelet: bangle stand
      pearl strand: necklace hooks
  a23_garage_activities:
    arrangement:
      car shelf: [motor oil, windshield washer fluid]
      bike hook: [bike pump, helmet]
      sports bin: [soccer ball, baseball glove]
      camping tote: [tent stakes, headlamp]
    new:
      ice scraper: car shelf
      jumper cables: car shelf
      bike lock: bike hook
      chain lube: bike hook
      spare inner tube: bike hook
      tennis racket: sports bin
      frisbee: sports bin
      shin guards: sports bin
      sleeping bag: camping tote
      camp stove: camping tote
      lantern: camping tote
  a24_cleaning_closet:
    arrangement:
      car wash bucket: [car shampoo, wash mitt]
      bathroom caddy: [toilet bowl cleaner, grout brush]
      kitchen caddy: [degreaser, dish brush]
      floor bin: [swiffer pads]
    new:
      tire shine: car wash bucket
      chamois: car wash bucket
      mildew spray: bathroom caddy
      oven cleaner: kitchen caddy
      stainless steel polish: kitchen caddy
      hardwood floor cleaner: floor bin
      mop head: floor bin
      dashboard wipes: car wash bucket
      scouring pads: kitchen caddy
      drain unclogger: [bathroom caddy, kitchen caddy]
      shower squeegee: bathroom caddy
  a25_bookshelf:
    arrangement:
      shelf 1: [pride and prejudice, jane eyre, wuthering heights]
      shelf 2: [the joy of cooking, salt fat acid heat]
      shelf 3: [a brief history of time, cosmos]
      shelf 4: [the very hungry caterpillar, goodnight moon]
    new:
      great expectations: shelf 1
      mastering the art of french cooking: shelf 2
      the selfish gene: shelf 3
      where the wild things are: shelf 4
      middlemarch: shelf 1
      on the origin of species: [shelf 3, shelf 1]
      green eggs and ham: shelf 4
      sense and sensibility: shelf 1
      the elegant universe: shelf 3
      the food lab: shelf 2
  a26_linen_closet:
    arrangement:
      top shelf: [beach towels, spare blankets]
      middle shelf: [bath towels, hand towels]
      bottom shelf: [queen sheets, pillowcases]
      floor basket: [toilet paper]
    new:
      washcloths: middle shelf
      fitted sheet: bottom shelf
      paper towels: floor basket
      picnic blanket: top shelf
      bars of soap: floor basket
  a27_spices_by_cuisine:
    arrangement:
      left rack: [cumin, garam masala, turmeric]
      middle rack: [oregano, basil]
      right rack: [five-spice powder, sichuan peppercorns]
      drawer: [cinnamon, nutmeg]
    new:
      fenugreek: left rack
      rosemary: middle rack
      star anise: right rack
      allspice: drawer
      cardamom: [left rack, drawer]
      thyme: middle rack
      red pepper flakes: middle rack
      mustard seeds: left rack
      pumpkin pie spice: drawer
      italian seasoning: middle rack
  a28_tech_drawers:
    arrangement:
      drawer 1: [aa batteries, aaa batteries]
      drawer 2: [hdmi cable, ethernet cable, usb-c cable]
      drawer 3: [old phone]
      drawer 4: [earbuds, headphones]
    new:
      9-volt battery: drawer 1
      coin cell batteries: drawer 1
      displayport cable: drawer 2
      lightning cable: drawer 2
      old tablet: drawer 3
      old e-reader: drawer 3
      bluetooth speaker: drawer 4
      gaming headset: drawer 4
      micro-usb cable: drawer 2
      rechargeable aa batteries: drawer 1
  a29_activity_bags:
    arrangement:
      purple backpack: [goggles, swim cap]
      mesh bag: [cleats]
      pink duffel: [ballet slippers, leotard]
      canvas tote: [sheet music]
    new:
      kickboard: purple backpack
      tights: pink duffel
      shin guards: mesh bag
      soccer socks: mesh bag
      nose clip: purple backpack
      piano lesson book: canvas tote
      metronome: canvas tote
      goalie gloves: mesh bag
      pointe shoes: pink duffel
      chlorine-removal shampoo: purple backpack
      hair bun net: pink duffel
  a30_craft_cart_colours:
    arrangement:
      top drawer: [red marker, cherry-red ribbon]
      second drawer: [blue pom-poms, navy felt]
      third drawer: [green pipe cleaners, lime washi tape]
      bottom drawer: [yellow buttons, gold glitter]
    new:
      blue glitter: second drawer
      red pipe cleaners: top drawer
      emerald sequins: third drawer
      lemon yellow paint: bottom drawer
      scarlet felt: top drawer
      sky blue ribbon: second drawer
      forest green yarn: third drawer
      mustard yarn: bottom drawer
      crimson beads: top drawer
      turquoise beads: [second drawer, third drawer]
  a31_dishes:
    arrangement:
      dishwasher: [dinner plates, drinking glasses, forks]
      sink: [cast iron skillet, chef's knife, wooden cutting board]
    new:
      ceramic mug: dishwasher
      carbon steel wok: sink
      bamboo salad bowl: sink
      pyrex baking dish: dishwasher
      bread knife: sink
      wooden rolling pin: sink
  a32_tool_chest:
    arrangement:
      drawer 1: [phillips screwdriver, flathead screwdriver]
      drawer 2: [adjustable wrench, socket set]
      drawer 3: [needle-nose pliers, wire cutters]
      drawer 4: [sandpaper, metal file]
    new:
      torx screwdriver: drawer 1
      precision screwdriver set: drawer 1
      ratchet: drawer 2
      box-end wrench: drawer 2
      allen keys: [drawer 2, drawer 1]
      locking pliers: drawer 3
      wire strippers: drawer 3
      tongue-and-groove pliers: drawer 3
      sanding block: drawer 4
      steel wool: drawer 4
      wood rasp: drawer 4
      nut driver: [drawer 1, drawer 2]
  a33_pets:
    arrangement:
      hall closet: [dog kibble, leash]
      laundry room shelf: [cat litter, catnip]
      cabinet under the tank: [fish flakes, aquarium net]
    new:
      dog treats: hall closet
      litter scoop: laundry room shelf
      water conditioner: cabinet under the tank
      laser pointer: laundry room shelf
  a34_closet_occasion:
    arrangement:
      work section: [blazer, pencil skirt]
      gym drawer: [sports bra, running shorts]
      going-out rack: [sequin top, cocktail dress]
      lounge drawer: [pajama pants, fuzzy socks]
    new:
      yoga leggings: gym drawer
      dress slacks: work section
      button-down blouse: work section
      satin slip dress: going-out rack
      moisture-wicking tee: gym drawer
      bathrobe: lounge drawer
      nightgown: lounge drawer
      sweatpants: [lounge drawer, gym drawer]
      sparkly clutch: going-out rack
      sheath dress: work section
      leather mini skirt: going-out rack
  a35_mail_trays:
    arrangement:
      tray 1: [water bill, phone bill]
      tray 2: [birthday card]
      tray 3: [furniture catalog, pizza flyer]
      tray 4: [bank statement, w-2 form]
    new:
      gas bill: tray 1
      thank-you note: tray 2
      coupon mailer: tray 3
      retirement account statement: tray 4
      postcard from a friend: tray 2
      internet bill: tray 1
      clothing catalog: tray 3
      wedding invitation: tray 2
      1099 form: tray 4
      grocery store circular: tray 3
      credit card bill: tray 1
  a36_vanity:
    arrangement:
      top drawer: [mascara, eyeliner, blush]
      middle drawer: [hair dryer, flat iron, hair ties]
      bottom drawer: [face serum, night cream]
    new:
      lipstick: top drawer
      bronzer: top drawer
      curling wand: middle drawer
      bobby pins: middle drawer
      eye cream: bottom drawer
      toner: bottom drawer
      dry shampoo: middle drawer
      makeup brushes: top drawer
      sheet masks: bottom drawer
      concealer: top drawer
      wide-tooth comb: middle drawer
      retinol cream: bottom drawer
  a37_garage_seasonal:
    arrangement:
      shelf a: [snow shovel, ice melt, sled]
      shelf b: [pool noodles, beach chairs, cooler]
      shelf c: [leaf bags, pumpkin carving kit]
    new:
      inflatable raft: shelf b
      kiddie pool: shelf b
      halloween decorations: shelf c
      snowshoes: shelf a
      leaf rake: shelf c
  a38_first_aid:
    arrangement:
      shelf 1: [ibuprofen, acetaminophen]
      shelf 2: [cough syrup, throat lozenges]
      shelf 3: [gauze, medical tape]
      shelf 4: [antacids, anti-diarrheal tablets]
      shelf 5: [allergy pills]
    new:
      aspirin: shelf 1
      decongestant: [shelf 2, shelf 5]
      band-aids: shelf 3
      laxative: shelf 4
      naproxen: shelf 1
      vapor rub: shelf 2
      butterfly closures: shelf 3
      pepto-bismol: shelf 4
      elastic bandage: shelf 3
      antihistamine eye drops: shelf 5
      migraine tablets: shelf 1
  a39_student_folders:
    arrangement:
      red folder: [algebra worksheet, graph paper]
      blue folder: [lab report, periodic table]
      green folder: [spanish vocab list, verb chart]
      yellow folder: [history essay, world war ii timeline]
    new:
      geometry quiz: red folder
      biology notes: blue folder
      spanish quiz: green folder
      map of ancient rome: yellow folder
      calculus homework: red folder
      chemistry lab instructions: blue folder
      conjugation practice sheet: green folder
      civil war reading notes: yellow folder
      physics problem set: [blue folder, red folder]
  a40_car:
    arrangement:
      glove box: [owner's manual, registration, insurance card]
      center console: [phone charger, gum, sunglasses]
      trunk organizer: [jumper cables, first aid kit, reusable grocery bags]
    new:
      emergency triangle: trunk organizer
      tow strap: trunk organizer
      lip balm: center console
      roadside assistance card: glove box
      maintenance records: glove box
      coins for parking meters: center console
      spare blanket: trunk organizer
      mints: center console
      aux cable: center console
      tire pressure gauge: [glove box, trunk organizer]
