# SYNTHETIC homes, dev half (tuned on): written on 22 Dec 2026 by two helper sessions (LLMs),
# 40 homes each, asked for realistic homes of many organising systems, 1-3 placed objects a container;
# neither saw our trees, code or data, and both were told not to reproduce any published benchmark.
# Not real people's homes. 80 homes; see tidyplan/experiments/written_homes.py.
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
  c01_flatmates_fridge:
    arrangement:
      maya's shelf: [oat milk, tofu]
      jonas's shelf: [salami, cheddar, beer]
      shared door: [ketchup, mustard]
    new:
      tempeh: maya's shelf
      soy yogurt: maya's shelf
      vegan butter: maya's shelf
      chorizo: jonas's shelf
      ham slices: jonas's shelf
      brie: jonas's shelf
      lager: jonas's shelf
      mayonnaise: shared door
      sriracha: shared door
      "pickled jalape\xF1os": shared door
  c02_grandma_sewing_room:
    arrangement:
      button tin: [shirt buttons, toggle]
      thread drawer: [spool of cotton thread, bobbin]
      needle case: [sewing needles]
      fabric basket: [felt squares, denim scraps, calico]
      pattern folder: [dress pattern]
    new:
      wooden buttons: button tin
      embroidery floss: thread drawer
      empty bobbin: thread drawer
      tapestry needle: needle case
      darning needle: needle case
      fleece offcut: fabric basket
      linen remnant: fabric basket
      skirt pattern: pattern folder
      knitting pattern leaflet: pattern folder
      coat buttons: button tin
  c03_teen_desk:
    arrangement:
      top drawer: [calculator, geometry set]
      middle drawer: [sketchbook, charcoal pencils]
      bottom drawer: [game controller, headset]
      pen cup: [ballpoint pen, highlighter]
    new:
      graph paper: top drawer
      formula sheet: top drawer
      protractor: top drawer
      kneaded eraser: middle drawer
      blending stump: middle drawer
      watercolour pans: middle drawer
      controller charging dock: bottom drawer
      gaming mouse: bottom drawer
      gel pen: pen cup
      mechanical pencil: pen cup
  c04_baker_kitchen:
    arrangement:
      bread shelf: [bread flour, instant yeast, banneton]
      cake shelf: [caster sugar, cocoa powder, springform tin]
      pastry drawer: [rolling pin, pie weights]
      decorating box: [piping bags, sprinkles, food colouring]
    new:
      rye flour: bread shelf
      bread lame: bread shelf
      baking powder: cake shelf
      muffin tray: cake shelf
      bundt pan: cake shelf
      tart tin: pastry drawer
      pastry brush: pastry drawer
      lattice cutter: pastry drawer
      fondant icing: decorating box
      edible glitter: decorating box
      icing nozzles: decorating box
      dough scraper: [bread shelf, pastry drawer]
  c05_cyclist_commuter:
    arrangement:
      saddle bag: [spare inner tube, tyre levers]
      hallway basket: [helmet, bike lights]
      garage shelf: [chain lube, degreaser]
      work backpack: [laptop, lunchbox]
    new:
      multitool: saddle bag
      puncture repair kit: saddle bag
      mini pump: saddle bag
      reflective vest: hallway basket
      cycling gloves: hallway basket
      ankle clips: hallway basket
      floor pump: garage shelf
      spare brake pads: garage shelf
      chain cleaning brush: garage shelf
      work badge: work backpack
      laptop charger: work backpack
  c06_tea_lover:
    arrangement:
      tin 1: [sencha, gunpowder green]
      tin 2: [assam, earl grey]
      tin 3: [chamomile, peppermint]
    new:
      genmaicha: tin 1
      matcha: tin 1
      jasmine green: tin 1
      darjeeling: tin 2
      lapsang souchong: tin 2
      rooibos: tin 3
      lemon verbena: tin 3
  c07_camper_van:
    arrangement:
      door pocket: [sunglasses, parking coins]
      galley drawer: [camping kettle, spork]
      rear locker: [levelling blocks, hookup cable]
      overhead cupboard: [sleeping bag]
    new:
      road atlas: door pocket
      toll card: door pocket
      gas lighter: galley drawer
      collapsible bowl: galley drawer
      tin opener: galley drawer
      jaffle iron: galley drawer
      water hose: rear locker
      wheel chocks: rear locker
      spare blanket: overhead cupboard
      pillow: overhead cupboard
  c08_home_gym:
    arrangement:
      weight rack: [dumbbells, kettlebell]
      wall hooks: [skipping rope, resistance bands]
      floor basket: [yoga mat, foam roller]
      shelf: [protein shaker, towel]
    new:
      weight plates: weight rack
      ankle weights: weight rack
      medicine ball: weight rack
      suspension trainer straps: wall hooks
      pull-up band: wall hooks
      yoga block: floor basket
      massage ball: floor basket
      water bottle: shelf
      headphones: shelf
      stretching strap: [floor basket, wall hooks]
  c09_college_lab_bench:
    arrangement:
      drawer a: [spatula, forceps, weighing boat]
      drawer b: [nitrile gloves, safety goggles]
      shelf above: [beakers, graduated cylinder]
      sharps bin: [used scalpel blade]
    new:
      tweezers: drawer a
      micro spatula: drawer a
      face shield: drawer b
      cryo gloves: drawer b
      erlenmeyer flask: shelf above
      volumetric flask: shelf above
      glass petri dish: shelf above
      used syringe needle: sharps bin
      broken glass slide: sharps bin
  c10_hotel_housekeeping_cart:
    arrangement:
      top tray: [mini shampoo, soap bar, shower cap]
      middle shelf: [bath towels, pillowcases]
      bottom shelf: [glass cleaner, disinfectant spray]
      laundry bag: [dirty sheets, used towels]
    new:
      body lotion: top tray
      sewing kit: top tray
      dental kit: top tray
      disposable slippers: top tray
      duvet cover: middle shelf
      hand towels: middle shelf
      fresh bathrobe: middle shelf
      bathroom descaler: bottom shelf
      furniture polish: bottom shelf
      stained bathrobe: laundry bag
      soiled pillowcase: laundry bag
  c11_school_art_cupboard:
    arrangement:
      top shelf: [poster paint, paintbrushes]
      middle shelf: [sugar paper, card]
      bottom shelf: [pva glue, glue sticks]
      tub by the sink: [clay, clay tools]
    new:
      watercolour palette: top shelf
      sponge rollers: top shelf
      paint pots: top shelf
      tissue paper: middle shelf
      tracing paper: middle shelf
      crepe paper: middle shelf
      glue gun: bottom shelf
      masking tape: bottom shelf
      air-dry clay: tub by the sink
      clay roller: tub by the sink
      pottery glaze: tub by the sink
  c12_community_garden_shed:
    arrangement:
      left hooks: [spade, garden fork]
      bench: [seed trays, plant labels]
      blue barrel: [watering can, hose nozzle]
      top shelf: [slug pellets, insecticidal soap]
    new:
      rake: left hooks
      hoe: left hooks
      dibber: bench
      seed packets: bench
      plastic plant pots: bench
      sprinkler head: blue barrel
      hose connector: blue barrel
      weed killer: top shelf
      fungicide spray: top shelf
      trowel: [left hooks, bench]
  c13_shared_bathroom:
    arrangement:
      sam's drawer: [beard oil, shaving foam]
      priya's drawer: [hair ties, contact lens case]
      shared cabinet: [toothpaste, plasters, paracetamol]
    new:
      beard trimmer: sam's drawer
      moustache comb: sam's drawer
      aftershave balm: sam's drawer
      contact lens solution: priya's drawer
      bobby pins: priya's drawer
      scrunchie: priya's drawer
      cotton buds: shared cabinet
      antiseptic cream: shared cabinet
      ibuprofen: shared cabinet
      spare toothpaste: shared cabinet
  c14_toddler_toy_shelf:
    arrangement:
      red bin: [toy cars, toy train]
      yellow bin: [duplo bricks, stacking cups]
      green bin: [teddy bear]
      basket: [board books, picture book]
    new:
      toy fire engine: red bin
      toy tractor: red bin
      toy aeroplane: red bin
      wooden blocks: yellow bin
      shape sorter: yellow bin
      ring stacker: yellow bin
      plush bunny: green bin
      rag doll: green bin
      hand puppet: green bin
      lift-the-flap book: basket
      bath book: basket
  c15_family_entryway:
    arrangement:
      key bowl: [car keys, bike lock key]
      console drawer: [sunscreen, dog poo bags, torch]
      shoe cabinet: [trainers, school shoes]
      coat hooks: [rain jacket, tote bag]
    new:
      mailbox key: key bowl
      garage remote: key bowl
      insect repellent: console drawer
      hand sanitiser: console drawer
      jandals: shoe cabinet
      wellies: shoe cabinet
      slippers: shoe cabinet
      scarf: coat hooks
      school backpack: coat hooks
      dog lead: [coat hooks, console drawer]
  c16_home_office_by_frequency:
    arrangement:
      desk tray: [pen, sticky notes]
      top drawer: [stapler, postage stamps]
      archive box: [old tax returns, warranty cards]
    new:
      highlighter: desk tray
      eraser: desk tray
      to-do notepad: desk tray
      envelopes: top drawer
      hole punch: top drawer
      letter opener: top drawer
      spare printer ink: top drawer
      mortgage documents: archive box
      last year's bank statements: archive box
      car purchase receipt: archive box
  c17_spice_drawer_by_cuisine:
    arrangement:
      drawer left: [cumin, garam masala, turmeric]
      drawer middle: [oregano, basil]
      drawer right: [five spice, sichuan pepper]
      box 4: [cinnamon, nutmeg]
    new:
      fenugreek: drawer left
      asafoetida: drawer left
      mustard seeds: drawer left
      nigella seeds: drawer left
      rosemary: drawer middle
      thyme: drawer middle
      italian seasoning: drawer middle
      star anise: drawer right
      white pepper: drawer right
      allspice: box 4
      ground ginger: box 4
      cardamom: [drawer left, box 4]
  c18_wardrobe_by_colour:
    arrangement:
      shelf 1: [black jeans, charcoal sweater]
      shelf 2: [white t-shirt, cream cardigan]
      shelf 3: [navy blazer]
      shelf 4: [red scarf, burgundy dress]
    new:
      ivory blouse: shelf 2
      off-white linen trousers: shelf 2
      dark grey joggers: shelf 1
      black leggings: shelf 1
      sky blue shirt: shelf 3
      cobalt dress: shelf 3
      denim shirt: shelf 3
      maroon jumper: shelf 4
      crimson skirt: shelf 4
  c19_garage_workbench_by_trade:
    arrangement:
      red toolbox: [wood chisel, hand saw, wood glue]
      blue toolbox: [wire strippers, electrical tape]
      grey toolbox: [pipe wrench, plumber's tape]
      pegboard: [hammer, tape measure]
    new:
      sandpaper: red toolbox
      spokeshave: red toolbox
      dowels: red toolbox
      voltage tester: blue toolbox
      multimeter: blue toolbox
      terminal connectors: blue toolbox
      compression fittings: grey toolbox
      basin wrench: grey toolbox
      pipe cutter: grey toolbox
      screwdriver set: pegboard
      spirit level: pegboard
      utility knife: pegboard
  c20_moving_boxes:
    arrangement:
      box 1: [wine glasses, ceramic vase]
      box 2: [cookbooks, hand weights]
      box 3: [duvet, cushions]
    new:
      framed photos: box 1
      porcelain teapot: box 1
      encyclopedias: box 2
      cast iron pan: box 2
      bath towels: box 3
      winter jumpers: box 3
  c21_medicine_cabinet_by_ailment:
    arrangement:
      top shelf: [ibuprofen, paracetamol]
      middle shelf: [plasters, gauze, antiseptic wipes]
      bottom shelf: [antacid tablets, rehydration sachets]
      small tin: [antihistamines]
    new:
      aspirin: top shelf
      migraine tablets: top shelf
      medical tape: middle shelf
      butterfly stitches: middle shelf
      burn gel: middle shelf
      loperamide: bottom shelf
      laxative: bottom shelf
      peppermint oil capsules: bottom shelf
      hay fever eye drops: small tin
      cetirizine: small tin
      antihistamine nasal spray: small tin
  c22_pantry_by_meal:
    arrangement:
      shelf a: [oats, muesli, honey]
      shelf b: [pasta, passata]
      shelf c: [crisps, biscuits]
      shelf d: [flour]
    new:
      cornflakes: shelf a
      vegemite: shelf a
      maple syrup: shelf a
      rice: shelf b
      red lentils: shelf b
      tinned tomatoes: shelf b
      popcorn: shelf c
      cereal bars: shelf c
      tim tams: shelf c
      icing sugar: shelf d
      baking soda: shelf d
      cocoa powder: shelf d
  c23_craft_cabinet_by_project:
    arrangement:
      blue tote: [chunky yarn, 10mm knitting needles]
      shoebox: [cardstock, rubber stamps, ink pad]
      jar: [seed beads]
    new:
      stitch markers: blue tote
      row counter: blue tote
      yarn needle: blue tote
      blank envelopes: shoebox
      embossing powder: shoebox
      washi tape: shoebox
      jewellery wire: jar
      clasps: jar
      jump rings: jar
      round-nose pliers: jar
  c24_utensils_by_material:
    arrangement:
      crock: [wooden spoon, bamboo tongs]
      left drawer: [metal whisk, stainless ladle, steel tongs]
      right drawer: [silicone spatula, nylon slotted spoon]
    new:
      olive wood spatula: crock
      wooden salad servers: crock
      spurtle: crock
      metal potato masher: left drawer
      steel skimmer: left drawer
      box grater: left drawer
      silicone pastry brush: right drawer
      plastic ladle: right drawer
      nylon turner: right drawer
      silicone whisk: right drawer
  c25_linen_closet_by_room:
    arrangement:
      shelf 1: [bath towels, bath mat]
      shelf 2: [fitted sheet, duvet cover, pillowcases]
      shelf 3: [tea towels, tablecloth]
      bottom basket: [beach towels, picnic blanket]
    new:
      hand towels: shelf 1
      face cloths: shelf 1
      spare shower curtain: shelf 1
      flat sheet: shelf 2
      pillow protector: shelf 2
      bolster case: shelf 2
      cloth napkins: shelf 3
      placemats: shelf 3
      table runner: shelf 3
      poncho towel: bottom basket
      camping towel: bottom basket
  c26_siblings_room_by_owner:
    arrangement:
      leo's drawer: [t-rex figure, football stickers]
      ava's drawer: [glow-in-the-dark stars, rocket model]
      shared box: [board games]
    new:
      stegosaurus figure: leo's drawer
      fossil dig kit: leo's drawer
      football shin pads: leo's drawer
      astronaut figure: ava's drawer
      planetarium projector: ava's drawer
      moon lamp: ava's drawer
      jigsaw puzzle: shared box
      uno cards: shared box
      dominoes: shared box
  c27_bar_cart:
    arrangement:
      top shelf: [gin, whisky, rum]
      middle shelf: [tonic water, ginger beer]
      bottom shelf: [cocktail shaker, jigger]
      small bowl: [cocktail cherries]
    new:
      vodka: top shelf
      mezcal: top shelf
      cognac: top shelf
      soda water: middle shelf
      cola: middle shelf
      muddler: bottom shelf
      bar spoon: bottom shelf
      hawthorne strainer: bottom shelf
      cocktail onions: small bowl
      candied orange peel: small bowl
      stuffed olives: small bowl
  c28_hall_cupboard_by_season:
    arrangement:
      top shelf: [wool hat, gloves, ski goggles]
      middle shelf: [umbrella, wellies]
      bottom shelf: [sun hat, beach bag]
    new:
      snow boots: top shelf
      hand warmers: top shelf
      balaclava: top shelf
      rain poncho: middle shelf
      waterproof trousers: middle shelf
      flip-flops: bottom shelf
      portable fan: bottom shelf
      swimming goggles: bottom shelf
      sunglasses: bottom shelf
  c29_car_boot_organiser:
    arrangement:
      left compartment: [jump leads, warning triangle]
      middle compartment: [baby wipes, spare nappies]
      right compartment: [reusable shopping bags]
    new:
      tyre inflator: left compartment
      high-vis vest: left compartment
      changing mat: middle compartment
      sippy cup: middle compartment
      cool bag: right compartment
      bag for life: right compartment
  c30_junk_drawer_trays:
    arrangement:
      tray a: [super glue, duct tape]
      tray b: [aa batteries, usb cable]
      tray c: [marker pen, pencil]
      tray d: [rubber bands, twist ties]
    new:
      epoxy putty: tray a
      gaffer tape: tray a
      wood filler: tray a
      button cell battery: tray b
      phone charger: tray b
      travel plug adapter: tray b
      crayon: tray c
      chalk: tray c
      highlighter: tray c
      bag clips: tray d
      zip ties: tray d
      velcro cable straps: tray d
  c31_freezer_drawers:
    arrangement:
      top drawer: [frozen peas, sweetcorn]
      middle drawer: [chicken thighs, minced beef]
      bottom drawer: [ice cream, ice lollies]
      small basket: [leftover curry, soup portions]
    new:
      frozen spinach: top drawer
      edamame: top drawer
      fish fillets: middle drawer
      pork sausages: middle drawer
      raw prawns: middle drawer
      sorbet: bottom drawer
      frozen yoghurt bars: bottom drawer
      leftover lasagne: small basket
      chilli con carne portions: small basket
      frozen berries: [top drawer, bottom drawer]
  c32_camera_bag:
    arrangement:
      main compartment: [camera body, zoom lens]
      front pocket: [spare batteries, memory cards]
      side pocket: [lens cloth, blower brush]
    new:
      prime lens: main compartment
      flashgun: main compartment
      battery charger: front pocket
      sd card reader: front pocket
      lens cleaning fluid: side pocket
      sensor swabs: side pocket
  c33_aquarium_cabinet:
    arrangement:
      shelf 1: [ph test kit, ammonia test strips]
      shelf 2: [flake food, bloodworms]
      shelf 3: [gravel vacuum, algae scraper]
      drawer: [water conditioner, anti-fungal treatment]
    new:
      nitrate test kit: shelf 1
      gh test kit: shelf 1
      sinking pellets: shelf 2
      spirulina wafers: shelf 2
      brine shrimp: shelf 2
      glass cleaning magnet: shelf 3
      replacement filter sponge: shelf 3
      ich treatment: drawer
      aquarium salt: drawer
      beneficial bacteria starter: drawer
  c34_multi_instrumentalist:
    arrangement:
      guitar case: [guitar picks, capo]
      violin case: [rosin, shoulder rest]
      stick bag: [drumsticks]
    new:
      bottleneck slide: guitar case
      practice mute: violin case
      spare chinrest: violin case
      drum key: stick bag
      wire brushes: stick bag
  c35_by_power_source:
    arrangement:
      bin 1: [hair dryer, desk fan, hand mixer]
      bin 2: [tv remote, kitchen scale, wall clock]
      bin 3: [hand whisk, manual pencil sharpener, stapler]
    new:
      curling iron: bin 1
      soldering iron: bin 1
      glue gun: bin 1
      digital thermometer: bin 2
      laser pointer: bin 2
      digital kitchen timer: bin 2
      wind-up egg timer: bin 3
      garlic press: bin 3
      hole punch: bin 3
  c36_garage_shelves_by_weight:
    arrangement:
      top shelf: [paper lanterns, pool noodles, lampshade]
      bottom shelf: [paint tins, bag of rock salt, car battery]
    new:
      inflatable lilo: top shelf
      christmas wreath: top shelf
      balloon pump: top shelf
      bowling ball: bottom shelf
      bag of cement: bottom shelf
      tub of tile adhesive: bottom shelf
  c37_office_kitchenette_clean_dirty:
    arrangement:
      cupboard: [clean mugs, dry plates]
      drying rack: ["rinsed cafeti\xE8re", washed lunchbox]
      sink basin: [dirty cereal bowl, used teaspoons]
    new:
      coffee-stained mug: sink basin
      greasy frying pan: sink basin
      dripping water bottle: drying rack
      just-washed chopping board: drying rack
      wet colander: drying rack
      dry wine glasses: cupboard
  c38_houseplants_by_light:
    arrangement:
      south windowsill: [aloe vera, jade plant]
      north windowsill: [snake plant]
      bathroom shelf: [boston fern, air plant]
      kitchen counter: [basil, mint]
    new:
      echeveria: south windowsill
      barrel cactus: south windowsill
      string of pearls: south windowsill
      zz plant: north windowsill
      cast iron plant: north windowsill
      maidenhair fern: bathroom shelf
      bird's nest fern: bathroom shelf
      parsley: kitchen counter
      chives: kitchen counter
      coriander: kitchen counter
  c39_beach_bag:
    arrangement:
      zip pocket: [phone, car keys]
      main bag: [beach towel, paperback]
      wet bag: [wet swimsuit, snorkel]
      cool box: [sandwiches, water bottles]
    new:
      wallet: zip pocket
      earbuds: zip pocket
      dry t-shirt: main bag
      sun hat: main bag
      sunscreen: main bag
      damp rash vest: wet bag
      sandy flip-flops: wet bag
      wet goggles: wet bag
      fruit salad: cool box
      fizzy drinks: cool box
  c40_pet_cupboard_by_pet:
    arrangement:
      rex's crate: [chew toy, dog biscuits]
      whiskers' shelf: [cat litter, catnip mouse]
      clover's box: [meadow hay, rabbit pellets]
    new:
      rawhide bone: rex's crate
      dog shampoo: rex's crate
      poo bags: rex's crate
      scratching pad: whiskers' shelf
      litter scoop: whiskers' shelf
      hairball paste: whiskers' shelf
      cat treats: whiskers' shelf
      wooden gnaw block: clover's box
      straw bedding: clover's box
      dried dandelion leaves: clover's box
