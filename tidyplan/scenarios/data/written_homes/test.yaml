# SYNTHETIC homes, test half (held out: never tuned on): written on 22 Dec 2026 by a helper session (an LLM) asked for
# realistic homes of many organising systems, 1-3 placed objects a container; it saw none of our trees,
# code or data, and was told not to reproduce any published benchmark. Not real people's homes.
# 40 homes; see tidyplan/experiments/written_homes.py.
homes:
  b01_dorm_desk:
    arrangement:
      top drawer: [highlighters, sticky notes, gel pens]
      bottom drawer: [instant ramen]
      shelf above desk: [calculus textbook, lab notebook]
      bedside caddy: [earbuds]
    new:
      index cards: top drawer
      microwave popcorn: bottom drawer
      organic chemistry textbook: shelf above desk
      phone charger: bedside caddy
      granola bars: bottom drawer
      graphing calculator: [top drawer, shelf above desk]
      sleep mask: bedside caddy
      course reader: shelf above desk
      cup noodles: bottom drawer
      mechanical pencils: top drawer
      chapstick: bedside caddy
  b02_toddler_living_room:
    arrangement:
      high shelf: [lego set, marbles]
      low bin: [board books, stacking cups, shape sorter]
      cabinet with child lock: [batteries, scissors]
      diaper caddy: [wipes]
    new:
      lighter: cabinet with child lock
      puzzle with tiny pieces: high shelf
      soft blocks: low bin
      rattle: low bin
      bead kit: high shelf
      burp cloths: diaper caddy
      diapers: diaper caddy
      box cutter: cabinet with child lock
      children's tylenol: cabinet with child lock
      plush bunny: low bin
      dollhouse accessories: high shelf
      diaper cream: diaper caddy
  b03_chef_kitchen:
    arrangement:
      drawer by the stove: [fish spatula, tongs]
      baking cabinet: [rolling pin, bench scraper, piping bags]
      spice drawer: [smoked paprika]
      knife block: [chef's knife, boning knife]
    new:
      offset spatula: baking cabinet
      ladle: drawer by the stove
      paring knife: knife block
      cardamom: spice drawer
      pastry brush: baking cabinet
      wooden spoon: drawer by the stove
      bread knife: knife block
      sumac: spice drawer
      tart pan: baking cabinet
      instant-read thermometer: drawer by the stove
  b04_kid_toys_by_colour:
    arrangement:
      bin 1: [red fire truck, strawberry eraser, ladybug puppet]
      bin 2: [green dinosaur]
      bin 3: [blue bouncy ball, whale bath toy]
      bin 4: [rubber duck, banana play food]
    new:
      tomato plush: bin 1
      lime marker: bin 2
      cookie monster puppet: bin 3
      kermit puppet: bin 2
      elmo doll: bin 1
      sky blue chalk: bin 3
      cucumber play food: bin 2
      school bus toy: bin 4
      pikachu plush: bin 4
      red lego brick: bin 1
      lemon squishy: bin 4
      bluey figure: bin 3
  b05_retiree_bathroom:
    arrangement:
      counter by the sink: [toothbrush, blood pressure pills, reading glasses]
      medicine cabinet: [antacids, band-aids]
      hall closet top shelf: [heating pad, spare toothpaste]
    new:
      denture cleaner tablets: counter by the sink
      cholesterol pills: counter by the sink
      cough syrup: medicine cabinet
      hydrocortisone cream: medicine cabinet
      hot water bottle: hall closet top shelf
      spare bars of soap: hall closet top shelf
      tweezers: medicine cabinet
      humidifier: hall closet top shelf
      daily multivitamin: counter by the sink
      thermometer: medicine cabinet
  b06_woodworker_garage:
    arrangement:
      saw rack: [dovetail saw]
      marking drawer: [combination square, marking knife, marking gauge]
      finishing shelf: [danish oil, sanding blocks]
      clamp wall: [bar clamps, spring clamps]
    new:
      flush cut saw: saw rack
      carpenter's pencil: marking drawer
      tape measure: marking drawer
      shellac: finishing shelf
      steel wool: finishing shelf
      f-clamps: clamp wall
      pipe clamps: clamp wall
      coping saw: saw rack
      tack cloth: finishing shelf
      sliding bevel: marking drawer
      paste wax: finishing shelf
  b07_hall_closet_outings:
    arrangement:
      beach bag: [sunscreen, beach towel]
      picnic basket: [checkered blanket, corkscrew]
      camping tote: [headlamp, tent stakes, mess kit]
      ski bin: [ski goggles, hand warmers]
    new:
      frisbee: [beach bag, picnic basket]
      sand bucket: beach bag
      plastic wine glasses: picnic basket
      cloth napkins: picnic basket
      sleeping bag liner: camping tote
      camp stove fuel: camping tote
      neck gaiter: ski bin
      snorkel: beach bag
      cheese knife: picnic basket
      flip flops: beach bag
      ski wax: ski bin
      tent repair kit: camping tote
  b08_nurse_locker:
    arrangement:
      clean tote: [folded scrubs, compression socks]
      laundry bag: [worn scrubs]
      locker shelf: [stethoscope, penlight]
      lunch bag: [yogurt, ice pack]
    new:
      trauma shears: locker shelf
      badge reel: locker shelf
      used compression socks: laundry bag
      fresh scrub cap: clean tote
      sweaty undershirt: laundry bag
      clean undershirt: clean tote
      apple: lunch bag
      leftovers container: lunch bag
      pulse oximeter: locker shelf
      dirty scrub cap: laundry bag
  b09_gamer_den:
    arrangement:
      tv stand left: [ps5 controller, god of war disc]
      tv stand right: [joy-cons, mario kart cartridge]
      desk: [mechanical keyboard]
    new:
      dualsense charging dock: tv stand left
      switch pro controller: tv stand right
      mousepad: desk
      gran turismo 7 disc: tv stand left
      switch carrying case: tv stand right
      webcam: desk
      animal crossing cartridge: tv stand right
  b10_gardener_shed:
    arrangement:
      potting bench: [trowel, seed trays, potting soil]
      hooks on wall: [rake, hoe]
      locked cabinet: [weed killer]
      seed tin: [tomato seeds, basil seeds]
    new:
      dibber: potting bench
      spade: hooks on wall
      long-handled loppers: hooks on wall
      rat poison: locked cabinet
      lettuce seeds: seed tin
      fungicide spray: locked cabinet
      plant labels: potting bench
      zucchini seeds: seed tin
      pitchfork: hooks on wall
      hand fork: potting bench
      sunflower seeds: seed tin
      wasp spray: locked cabinet
  b11_family_car:
    arrangement:
      glovebox: [owner's manual, registration]
      center console: [chapstick, sunglasses, spare change]
      trunk: [jumper cables, reusable grocery bags]
      back seat pocket: [coloring book]
    new:
      proof of insurance: glovebox
      tire pressure gauge: [glovebox, trunk]
      gum: center console
      aux cord: center console
      emergency triangle: trunk
      sticker book: back seat pocket
      tow strap: trunk
      hand sanitizer: center console
      kids' headphones: back seat pocket
      service records: glovebox
      tire inflator: trunk
  b12_laundry_sorting:
    arrangement:
      basket 1: [white t-shirt, white socks]
      basket 2: [black jeans, navy hoodie]
      basket 3: [silk blouse, lace bra]
      basket 4: [bath towels]
    new:
      charcoal leggings: basket 2
      white undershirt: basket 1
      wool sweater: basket 3
      hand towel: basket 4
      cashmere scarf: basket 3
      dark denim jacket: basket 2
      black socks: basket 2
      white dress shirt: basket 1
      beach towel: basket 4
      satin camisole: basket 3
      washcloths: basket 4
      white tank top: basket 1
  b13_home_office_by_use:
    arrangement:
      desk top: [laptop, coffee mug]
      desk drawer: [stapler, checkbook]
      storage box in closet: [old tax returns]
    new:
      wireless mouse: desk top
      hole punch: desk drawer
      warranty booklets: storage box in closet
      postage stamps: desk drawer
      old bank statements: storage box in closet
      daily planner: desk top
  b14_pantry:
    arrangement:
      top shelf: [basmati rice, quinoa, dried lentils]
      middle shelf: [canned tomatoes, canned tuna]
      bottom shelf: [flour, sugar, baking powder]
      door rack: [ketchup, soy sauce]
      bread box: [bagels]
      snack basket: [pretzels]
    new:
      canned chickpeas: middle shelf
      dried black beans: top shelf
      cornstarch: bottom shelf
      mustard: door rack
      couscous: top shelf
      canned coconut milk: middle shelf
      brown sugar: bottom shelf
      hot sauce: door rack
      vanilla extract: bottom shelf
      sourdough loaf: bread box
      tortilla chips: snack basket
      worcestershire sauce: door rack
  b15_family_bathroom:
    arrangement:
      emma's drawer: [hair ties, makeup remover]
      jake's drawer: [beard trimmer, aftershave]
      kids' basket: [bubble bath, rubber duck, kids' toothpaste]
      shared cabinet: [toilet paper, cotton balls]
    new:
      mascara: emma's drawer
      shaving cream: jake's drawer
      bath crayons: kids' basket
      spare hand soap: shared cabinet
      eyelash curler: emma's drawer
      beard oil: jake's drawer
      kids' detangler spray: kids' basket
      box of tissues: shared cabinet
      bobby pins: emma's drawer
      q-tips: shared cabinet
  b16_alphabetical_junk_closet:
    arrangement:
      box 1: [apron, candles, glue]
      box 2: [jar lids, markers, pliers]
      box 3: [rope, tape, zip ties]
    new:
      batteries: box 1
      scissors: box 3
      napkins: box 2
      flashlight: box 1
      twine: box 3
      envelopes: box 1
      light bulbs: box 2
      magnets: box 2
      sandpaper: box 3
      duct tape: box 1
      velcro: box 3
      keyring: box 2
  b17_basement_by_fragility:
    arrangement:
      crate with bubble wrap: [wine glasses, porcelain vase]
      heavy duty tub: [cast iron skillet, hardcover books]
      box b: [throw pillows]
    new:
      crystal bowl: crate with bubble wrap
      dumbbells: heavy duty tub
      duvet: box b
      stuffed animals: box b
      snow globe: crate with bubble wrap
      toolbox: heavy duty tub
  b18_entryway_baskets:
    arrangement:
      basket 1: [leash, poop bags]
      basket 2: [gym towel, lifting gloves]
      basket 3: [bike helmet]
    new:
      dog treats: basket 1
      training clicker: basket 1
      bike lights: basket 3
      resistance bands: basket 2
      gym membership card: basket 2
      mini bike pump: basket 3
      dog's reflective harness: basket 1
      padded cycling shorts: basket 3
      shaker bottle: basket 2
      tire levers: basket 3
      collapsible water bowl: basket 1
  b19_rv:
    arrangement:
      overhead cabinet: [melamine plates, cereal]
      under dinette bench: [board games, spare blankets]
      outside storage bay: [sewer hose, leveling blocks, camp chairs]
      bathroom cubby: [rv toilet paper]
    new:
      black tank treatment: [bathroom cubby, outside storage bay]
      water pressure regulator: outside storage bay
      wheel chocks: outside storage bay
      playing cards: under dinette bench
      coffee filters: overhead cabinet
      melamine bowls: overhead cabinet
      extra pillows: under dinette bench
      outdoor rug: outside storage bay
      travel shampoo: bathroom cubby
      jigsaw puzzle: under dinette bench
      pancake mix: overhead cabinet
  b20_kindergarten_classroom:
    arrangement:
      red tub: [glue sticks, watercolor paints]
      blue tub: [counting bears, dice]
      teacher's drawer: [attendance forms, whistle, hall passes]
      reading nook basket: [picture books]
    new:
      construction paper: red tub
      unifix cubes: blue tub
      pattern blocks: blue tub
      finger paint: red tub
      early reader books: reading nook basket
      classroom keys: teacher's drawer
      pipe cleaners: red tub
      ten frames: blue tub
      substitute teacher folder: teacher's drawer
      kids' magazines: reading nook basket
  b21_cleaning_caddies:
    arrangement:
      caddy a: [dish soap, oven cleaner]
      caddy b: [toilet bowl cleaner]
      bucket: [mop head]
    new:
      tub and tile spray: caddy b
      degreaser: caddy a
      mildew remover: caddy b
      swiffer pads: bucket
      dishwasher tablets: caddy a
  b22_fridge:
    arrangement:
      crisper drawer: [carrots, celery]
      door shelf: [mustard, pickles, orange juice]
      top shelf: [leftover lasagna, hummus]
      bottom shelf: [raw chicken thighs]
      freezer: [ice cream, frozen peas]
    new:
      frozen pizza: freezer
      broccoli: crisper drawer
      ketchup: door shelf
      leftover curry: top shelf
      salad dressing: door shelf
      popsicles: freezer
      bell peppers: crisper drawer
      ground beef: bottom shelf
      salmon fillets: bottom shelf
      frozen shrimp: freezer
      cucumbers: crisper drawer
  b23_teen_closet_summer:
    arrangement:
      under bed bin: [winter parka]
      dresser: [t-shirts, shorts]
      closet rod: [prom dress]
    new:
      wool mittens: under bed bin
      tank tops: dresser
      graduation gown: closet rod
      fleece beanie: under bed bin
      cocktail dress: closet rod
      athletic shorts: dresser
  b24_craft_room:
    arrangement:
      drawer 1: [knitting needles, yarn]
      drawer 2: [acrylic paints, brushes]
      drawer 3: [sewing pins, thread, seam ripper]
      drawer 4: [washi tape, photo corners]
    new:
      stitch markers: drawer 1
      row counter: drawer 1
      palette knife: drawer 2
      canvas panels: drawer 2
      bobbins: drawer 3
      thimble: drawer 3
      cardstock: drawer 4
      scrapbook stickers: drawer 4
      tapestry needle: [drawer 1, drawer 3]
      gesso: drawer 2
      fabric chalk: drawer 3
  b25_garage_recycling:
    arrangement:
      blue bin: [soda cans, tin can]
      green bin: [wine bottle, pickle jar]
      yellow bin: [milk jug, yogurt tub]
      paper bag: [newspaper, cereal box]
    new:
      aluminum foil tray: blue bin
      beer bottle: green bin
      shampoo bottle: yellow bin
      junk mail: paper bag
      cardboard egg carton: paper bag
      jam jar: green bin
      cat food can: blue bin
      detergent jug: yellow bin
      magazines: paper bag
      glass olive oil bottle: green bin
  b26_utensil_crocks_by_material:
    arrangement:
      crock a: [wooden spoon, olivewood spatula]
      crock b: [stainless whisk, metal ladle]
      crock c: [silicone spatula]
    new:
      bamboo rice paddle: crock a
      steel potato masher: crock b
      silicone tongs: crock c
      wooden salad servers: crock a
      box grater: crock b
      silicone whisk: crock c
      slotted metal spoon: crock b
      silicone basting brush: crock c
      metal tongs: crock b
      beechwood spurtle: crock a
  b27_holiday_bins:
    arrangement:
      bin a: [ornaments, tree skirt]
      bin b: [plastic pumpkins, fake cobwebs]
      bin c: [easter baskets]
      bin d: [american flag bunting, sparklers]
    new:
      stockings: bin a
      witch hat: bin b
      easter grass: bin c
      star tree topper: bin a
      skeleton decoration: bin b
      egg dyeing kit: bin c
      red white and blue tablecloth: bin d
      tinsel: bin a
      glow-in-the-dark bats: bin b
      uncle sam hat: bin d
      bunny ears headband: bin c
      plastic eggs: bin c
  b28_sailboat:
    arrangement:
      cockpit locker: [winch handle, fenders]
      v-berth cubby: [sleeping bags]
      galley locker: [canned soup, instant coffee]
      nav station: [paper charts, handheld vhf]
    new:
      dock lines: cockpit locker
      binoculars: nav station
      tide tables: nav station
      pillowcases: v-berth cubby
      pasta: galley locker
      boat hook: cockpit locker
      sail ties: cockpit locker
      paper towels: galley locker
      handheld gps: nav station
      extra blanket: v-berth cubby
      dish soap: galley locker
  b29_office_cubicle:
    arrangement:
      left drawer: [business cards, pens]
      right drawer: [hand lotion, ibuprofen]
    new:
      deodorant: right drawer
      travel toothbrush: right drawer
      sticky notes: left drawer
      usb drive: left drawer
      mints: right drawer
      stapler: left drawer
      tampons: right drawer
      binder clips: left drawer
  b30_nursery_dresser:
    arrangement:
      top drawer: [newborn onesies]
      middle drawer: [3-6 month sleepers]
      bottom drawer: [12 month jacket]
      changing table shelf: [size 1 diapers, wipes]
    new:
      newborn hats: top drawer
      12 month footed pajamas: bottom drawer
      diaper cream: changing table shelf
      3-6 month sun hat: middle drawer
      hand-me-down 12 month overalls: bottom drawer
  b31_music_room:
    arrangement:
      guitar case pocket: [picks, capo]
      drum cabinet: [drumsticks, drum key]
      piano bench: [sheet music]
      cable drawer: [xlr cable, instrument cable]
    new:
      spare guitar strings: guitar case pocket
      drum brushes: drum cabinet
      practice pad: drum cabinet
      patch cables: cable drawer
      string winder: guitar case pocket
      piano method book: piano bench
      usb midi cable: cable drawer
      moongel dampeners: drum cabinet
      guitar slide: guitar case pocket
      hymnal: piano bench
      clip-on tuner: guitar case pocket
  b32_kids_activity_bags:
    arrangement:
      duffel 1: [shin guards]
      tote 2: [leotard, ballet slippers]
      mesh bag: [swim goggles]
    new:
      soccer socks: duffel 1
      tights: tote 2
      kickboard: mesh bag
      goalie gloves: duffel 1
      nose clip: mesh bag
      tutu: tote 2
      pinnies: duffel 1
      chlorine removal shampoo: mesh bag
  b33_routine_trays:
    arrangement:
      tray a: [sunscreen, vitamins, hair gel]
      tray b: [melatonin, retainer case, eye mask]
      weekly box: [nail clippers, sheet masks]
    new:
      night cream: tray b
      spf moisturizer: tray a
      earplugs: tray b
      deodorant: tray a
      pumice stone: weekly box
      lavender pillow spray: tray b
      hair mask: weekly box
      dry shampoo: tray a
      sleep mouth tape: tray b
      exfoliating scrub: weekly box
      contact lenses: tray a
  b34_coffee_shop:
    arrangement:
      under the register: [receipt paper, gift cards]
      back storeroom: [coffee bean sacks, boxes of cup sleeves]
      espresso station: [tamper, milk pitcher]
      condiment bar: [sugar packets, stir sticks]
    new:
      knock box: espresso station
      honey dispenser: condiment bar
      cinnamon shaker: condiment bar
      case of cup lids: back storeroom
      loyalty punch cards: under the register
      group head brush: espresso station
      napkins: condiment bar
      bulk sugar bags: back storeroom
      pens for signing receipts: under the register
      espresso machine cleaning tablets: espresso station
      spare paper towel rolls: back storeroom
  b35_mudroom_cubbies:
    arrangement:
      ava's cubby: [field hockey stick, high school backpack]
      sam's cubby: [toddler rain boots, sippy cup]
      parents' shelf: [car keys, work laptop bag]
    new:
      learner's permit: ava's cubby
      diaper bag: [sam's cubby, parents' shelf]
      toddler mittens: sam's cubby
      field hockey mouthguard: ava's cubby
      commuter mug: parents' shelf
      sat prep book: ava's cubby
      snack cup: sam's cubby
      garage door opener: parents' shelf
      board book: sam's cubby
      work badge: parents' shelf
  b36_entry_console_table:
    arrangement:
      tray on top: [keys]
      top drawer: [spare batteries, flashlight]
      basket underneath: [scarves, gloves]
      bottom drawer: [shoe polish, lint roller]
    new:
      wallet: tray on top
      beanie: basket underneath
      emergency candles: top drawer
      clothes brush: bottom drawer
      transit card: tray on top
      stain remover pen: bottom drawer
      matches: top drawer
  b37_salon_station:
    arrangement:
      top drawer: [shears, thinning scissors, razor]
      rolling cart: [foils, color bowl, tint brush]
      counter: [blow dryer, round brush]
      sink cabinet: [shampoo, conditioner]
    new:
      developer: rolling cart
      flat iron: counter
      clarifying shampoo: sink cabinet
      razor blades: top drawer
      nitrile gloves: rolling cart
      curling iron: counter
      deep conditioning mask: sink cabinet
      texturizing shears: top drawer
      color swatch book: rolling cart
      diffuser attachment: counter
  b38_kitchen_appliances_by_use:
    arrangement:
      counter: [coffee maker, toaster]
      lower cabinet: [blender, slow cooker]
      basement shelf: [turkey roaster, fondue set, punch bowl]
    new:
      electric kettle: counter
      food processor: lower cabinet
      ice cream maker: [lower cabinet, basement shelf]
      christmas cookie press: basement shelf
      waffle iron: lower cabinet
      electric carving knife: basement shelf
      hand mixer: lower cabinet
      coffee grinder: counter
      chafing dishes: basement shelf
      immersion blender: lower cabinet
  b39_declutter_boxes:
    arrangement:
      box a: [lamp with frayed cord, jeans with broken zipper]
      box b: [outgrown toddler shoes, duplicate blender]
      box c: [grandma's quilt, wedding album]
      trash bag: [dried-up markers, cracked phone case]
    new:
      chair with a loose leg: box a
      coat missing a button: box a
      expired coupons: trash bag
      spare toaster still in box: box b
      baby's first shoes: box c
      kids' hand-drawn birthday cards: box c
      unused gift candles: box b
      used-up pens: trash bag
      outgrown kids' winter coat: box b
      watch with a dead battery: box a
      moldy bath mat: trash bag
  b40_pet_supply_shelves:
    arrangement:
      shelf 1: [cat litter, feather wand]
      shelf 2: [fish flakes, aquarium net]
      shelf 3: [hamster bedding]
    new:
      water conditioner: shelf 2
      cardboard scratching pad: shelf 1
      catnip: shelf 1
      exercise wheel: shelf 3
      gravel vacuum: shelf 2
      hairball remedy: shelf 1
      hamster ball: shelf 3
      algae scraper: shelf 2
      wooden hideout: shelf 3
      laser pointer: shelf 1
      chew sticks: shelf 3
      aquarium heater: shelf 2
