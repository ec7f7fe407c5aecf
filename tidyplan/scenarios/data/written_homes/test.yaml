# SYNTHETIC homes, test half (held out: never tuned on): written on 22 Dec 2026 by two helper sessions (LLMs),
# 40 homes each, asked for realistic homes of many organising systems, 1-3 placed objects a container;
# neither saw our trees, code or data, and both were told not to reproduce any published benchmark.
# Not real people's homes. 80 homes; see tidyplan/experiments/written_homes.py.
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
  d01_single_dad:
    arrangement:
      low drawer: [plastic plates, sippy cups, kids' spoons]
      cabinet above the fridge: [children's tylenol, lighter, box cutter]
      middle shelf: [coffee mugs, cereal bowls]
    new:
      silicone bib: low drawer
      dishwasher pods: cabinet above the fridge
      snack cups: low drawer
      dinner plates: middle shelf
      matches: cabinet above the fridge
      melamine bowls: low drawer
      drinking glasses: middle shelf
      cough syrup: cabinet above the fridge
      toddler forks: low drawer
      pint glasses: middle shelf
      superglue: cabinet above the fridge
  d02_photographer:
    arrangement:
      camera bag: [spare battery, lens cap, memory cards]
      desk drawer: [card reader, usb hub]
      dry cabinet: [prime lens, telephoto lens]
    new:
      lens cloth: camera bag
      wide-angle lens: dry cabinet
      pen tablet stylus: desk drawer
      rain cover: camera bag
      external hard drive: desk drawer
      remote shutter release: camera bag
      color calibrator: desk drawer
      backup camera body: dry cabinet
      macro lens: dry cabinet
  d03_night_nurse:
    arrangement:
      shelf by the kettle: [instant coffee]
      work bag: [stethoscope, penlight, hospital badge]
      bedside drawer: [sleep mask, earplugs]
    new:
      trauma shears: work bag
      espresso pods: shelf by the kettle
      lavender pillow spray: bedside drawer
      black pens: work bag
      caffeine gum: [shelf by the kettle, work bag]
      alarm clock: bedside drawer
      badge reel: work bag
      melatonin: bedside drawer
      energy drink powder: shelf by the kettle
      pulse oximeter: work bag
  d04_college_athlete:
    arrangement:
      bin a: [sweaty jersey, used towel]
      bin b: [clean socks, folded warmup shirt]
    new:
      worn compression shorts: bin a
      fresh towel: bin b
      clean sports bra: bin b
      muddy practice pants: bin a
      washed headband: bin b
      sweaty wristbands: bin a
      grass-stained shorts: bin a
      laundered hoodie: bin b
      damp swim trunks: bin a
  d05_elderly_couple:
    arrangement:
      harold's shelf: [electric razor, hearing aid batteries]
      margaret's shelf: [hair rollers]
      shared basket: [toothpaste, cotton balls]
    new:
      beard trimmer: harold's shelf
      spare hearing aid domes: harold's shelf
      setting lotion: margaret's shelf
      bobby pins: margaret's shelf
      mouthwash: shared basket
      hand soap refill: shared basket
      aftershave: harold's shelf
      dental floss: shared basket
      hair net: margaret's shelf
  d06_diy_renovator:
    arrangement:
      backsplash tote: [tile spacers, grout float, thinset trowel]
      toilet swap tote: [wax ring, closet bolts]
      deck bucket: [deck screws, stain brush]
    new:
      tile nippers: backsplash tote
      water supply line: toilet swap tote
      joist hangers: deck bucket
      deck stain: deck bucket
      tile leveling clips: backsplash tote
      bolt caps: toilet swap tote
      unsanded grout: backsplash tote
      composite deck plugs: deck bucket
      toilet seat hinges: toilet swap tote
      flange repair ring: toilet swap tote
      post base brackets: deck bucket
  d07_cat_and_dog:
    arrangement:
      top shelf of the mudroom: [catnip, hairball paste]
      bottom shelf of the mudroom: [dog leash, poop bags, tennis balls]
      cabinet by the washer: [enzyme cleaner, lint roller]
    new:
      feather wand: top shelf of the mudroom
      dog harness: bottom shelf of the mudroom
      laser pointer: top shelf of the mudroom
      chew bone: bottom shelf of the mudroom
      litter scoop: top shelf of the mudroom
      rubber pet hair broom: cabinet by the washer
      carpet stain spray: cabinet by the washer
      squeaky toy: bottom shelf of the mudroom
      cardboard scratcher: top shelf of the mudroom
      dog whistle: bottom shelf of the mudroom
      odor neutralizer: cabinet by the washer
  d08_coffee_enthusiast:
    arrangement:
      drawer 1: [tamper, milk frothing pitcher]
      drawer 2: [pour-over dripper, paper cone filters]
      drawer 3: [cold brew bags]
    new:
      distribution tool: drawer 1
      latte art pen: drawer 1
      gooseneck kettle: drawer 2
      backflush disc: drawer 1
      chemex filters: drawer 2
      coffee scale: [drawer 1, drawer 2]
      toddy filter pads: drawer 3
      cold brew pitcher: drawer 3
      espresso shot glass: drawer 1
      kalita wave filters: drawer 2
  d09_beekeeper:
    arrangement:
      inspection tote: [hive tool, smoker fuel, bee brush]
      extraction bucket: [uncapping knife, honey strainer]
      shed shelf: [spare frames, foundation sheets]
    new:
      smoker: inspection tote
      honey jars: extraction bucket
      queen marking pen: inspection tote
      frame grip: inspection tote
      uncapping fork: extraction bucket
      queen excluder: shed shelf
      entrance reducer: shed shelf
      honey gate valve: extraction bucket
      frame nails: shed shelf
  d10_fisherman:
    arrangement:
      fly box: [dry flies, nymphs]
      green tackle tray: [plastic worms, crankbaits]
      saltwater bag: [circle hooks, pyramid sinkers, wire leader]
    new:
      streamers: fly box
      fly floatant: fly box
      spinnerbait: green tackle tray
      squid rigs: saltwater bag
      soft plastic frogs: green tackle tray
      strike indicators: fly box
      shark hooks: saltwater bag
      drop shot weights: green tackle tray
      surf rigs: saltwater bag
      emerger flies: fly box
  d11_minimalist:
    arrangement:
      entry tray: [keys, wallet]
      hall closet shelf: [umbrella, picnic blanket]
      under-bed box: [passport, tax documents]
    new:
      sunglasses: entry tray
      transit card: entry tray
      birth certificate: under-bed box
      warranty cards: under-bed box
      travel adapter: under-bed box
      earbuds: entry tray
      first aid kit: hall closet shelf
      reusable shopping bags: hall closet shelf
      christmas lights: under-bed box
  d12_toy_collector:
    arrangement:
      glass cabinet: [sealed robot figure, boxed space shuttle toy]
      bin 2: [loose knight figure, loose toy truck]
      parts drawer: [broken arm piece, tiny plastic sword]
    new:
      mint-in-box doll: glass cabinet
      unopened trading card pack: glass cabinet
      loose dinosaur figure: bin 2
      figure missing a leg: parts drawer
      tiny plastic helmet: parts drawer
      carded figure still sealed: glass cabinet
      played-with robot: bin 2
      snapped-off antenna: parts drawer
      loose race car: bin 2
  d13_home_brewer:
    arrangement:
      kettle shelf: [mash paddle, grain bag]
      fermenter closet: [airlock, hydrometer]
      bottling crate: [bottle capper, crown caps]
    new:
      wort chiller: kettle shelf
      blow-off tube: fermenter closet
      bottling wand: bottling crate
      priming sugar: bottling crate
      mash thermometer: kettle shelf
      carboy bung: fermenter closet
      yeast packets: fermenter closet
      hop spider: kettle shelf
      bottle brush: bottling crate
      stick-on fermometer: fermenter closet
  d14_yoga_teacher:
    arrangement:
      restorative basket: [bolster, eye pillow, sandbags]
      kids class bin: [animal pose cards, beanbags]
      power class tote: [grippy mat towel, resistance band]
    new:
      weighted blanket: restorative basket
      yoga storybook: kids class bin
      light hand weights: power class tote
      parachute toy: kids class bin
      jump rope: power class tote
      pose dice: kids class bin
      lavender oil roller: restorative basket
      soft wool blanket: restorative basket
      gliding discs: power class tote
  d15_mechanic:
    arrangement:
      drawer 1: [10mm socket, 14mm combination wrench]
      drawer 2: [1/2 inch socket, 3/8 inch wrench]
      drawer 3: [tire gauge, feeler gauges]
    new:
      17mm deep socket: drawer 1
      9/16 inch wrench: drawer 2
      8mm allen key: drawer 1
      5/32 inch allen key: drawer 2
      dial indicator: drawer 3
      torque angle gauge: drawer 3
      13mm ratcheting wrench: drawer 1
      3/4 inch deep socket: drawer 2
      vernier caliper: drawer 3
      7/16 inch box wrench: drawer 2
  d16_classroom:
    arrangement:
      reading corner basket: [picture books]
      art cart: [glue sticks, crayons, safety scissors]
      math tub: [counting bears, number line]
      science shelf: [magnifying glasses, bug viewer]
      writing station: [pencils, lined paper]
      calm corner: [stress ball, sand timer]
    new:
      watercolor paints: art cart
      dice: math tub
      tangram pieces: math tub
      googly eyes: art cart
      seed packets: science shelf
      bar magnets: science shelf
      phonics readers: reading corner basket
      pencil grips: writing station
      noise-cancelling headphones: calm corner
      thermometer: science shelf
      erasers: writing station
      feelings chart: calm corner
  d17_dental_supply:
    arrangement:
      drawer a: [prophy paste, prophy angles, fluoride varnish]
      drawer b: [composite syringes, bonding agent]
      drawer c: [impression trays, alginate]
      drawer d: [sterilization pouches]
    new:
      disclosing tablets: drawer a
      etching gel: drawer b
      bite registration material: drawer c
      matrix bands: drawer b
      ultrasonic scaler inserts: drawer a
      autoclave indicator strips: drawer d
      interproximal wedges: drawer b
      polyvinyl siloxane cartridges: drawer c
      alginate mixing bowl: drawer c
      curing light tips: drawer b
      instrument cassette wrap: drawer d
  d18_bakery_back_room:
    arrangement:
      walk-in cooler: [butter, heavy cream, eggs]
      dry storage rack: [bread flour, granulated sugar]
      supply shelf: [pastry boxes, parchment sheets]
    new:
      cream cheese: walk-in cooler
      fresh yeast: walk-in cooler
      baking soda: dry storage rack
      cake boards: supply shelf
      buttermilk: walk-in cooler
      cocoa powder: dry storage rack
      bakery twine: supply shelf
      piping bags: supply shelf
      rolled oats: dry storage rack
      mascarpone: walk-in cooler
      deli tissue: supply shelf
      powdered sugar: dry storage rack
  d19_student_flat:
    arrangement:
      priya's shelf: [oat milk, hummus, tofu]
      tom's shelf: [energy drinks, sliced ham]
      door shelf: [ketchup]
    new:
      tempeh: priya's shelf
      almond yogurt: priya's shelf
      salami: tom's shelf
      chicken drumsticks: tom's shelf
      mustard: door shelf
      plant-based sausages: priya's shelf
      jam: door shelf
      pork pie: tom's shelf
      hot sauce: door shelf
  d20_holiday_cabin:
    arrangement:
      porch bench chest: [life jackets, beach towels]
      mudroom closet: [snowshoes, ice scraper]
      hall cabinet: [flashlights, first aid kit]
    new:
      sunscreen: porch bench chest
      sled: mudroom closet
      snorkel mask: porch bench chest
      hand warmers: mudroom closet
      inflatable tube: porch bench chest
      spare fuses: hall cabinet
      ski wax: mudroom closet
      battery lantern: hall cabinet
      water shoes: porch bench chest
      bug spray: porch bench chest
      boot crampons: mudroom closet
  d21_gardener_seeds:
    arrangement:
      march envelope: [tomato seeds, pepper seeds]
      may envelope: [bean seeds, zucchini seeds]
      october envelope: [garlic cloves, tulip bulbs]
    new:
      eggplant seeds: march envelope
      cucumber seeds: may envelope
      daffodil bulbs: october envelope
      pumpkin seeds: may envelope
      celery seeds: march envelope
      crocus bulbs: october envelope
      basil seeds: [march envelope, may envelope]
      okra seeds: may envelope
      leek seeds: march envelope
      hyacinth bulbs: october envelope
  d22_sewing_drawers:
    arrangement:
      drawer a: [navy thread, royal blue zipper]
      drawer b: [scarlet thread, burgundy ribbon]
      drawer c: [ivory buttons, white zipper]
    new:
      sky blue buttons: drawer a
      maroon thread: drawer b
      cream lace trim: drawer c
      cherry red snaps: drawer b
      denim patch: drawer a
      eggshell thread: drawer c
      crimson elastic: drawer b
      cobalt piping: drawer a
      white bias tape: drawer c
      off-white interfacing: drawer c
  d23_frequent_traveler:
    arrangement:
      toiletry bag: [travel toothbrush, mini shampoo]
      tech pouch: [power bank, usb-c cable]
      document folder: [passport]
    new:
      solid deodorant: toiletry bag
      universal adapter: tech pouch
      travel insurance printout: document folder
      contact lens case: toiletry bag
      wireless earbuds: tech pouch
      visa letter: document folder
      disposable razor: toiletry bag
      hotel confirmation: document folder
      sim ejector tool: tech pouch
      vaccination card: document folder
  d24_nursery:
    arrangement:
      bin 1: [newborn onesies, newborn socks]
      bin 2: [0-3 month sleepers]
      bin 3: [6-12 month pajamas, 9 month overalls]
    new:
      newborn mittens: bin 1
      0-3 month romper: bin 2
      12 month snowsuit: bin 3
      preemie hat: bin 1
      newborn swaddle: bin 1
      6-12 month shoes: bin 3
      3 month bodysuits: bin 2
      3-6 month leggings: [bin 2, bin 3]
      0-3 month hat: bin 2
  d25_musician:
    arrangement:
      guitar case pocket: [picks, capo, spare strings]
      violin case: [rosin, shoulder rest]
      drum stick bag: [drumsticks]
      desk drawer: [metronome]
    new:
      slide: guitar case pocket
      practice mute: violin case
      drum key: drum stick bag
      string winder: guitar case pocket
      wire brushes: drum stick bag
      violin e string: violin case
      clip-on tuner: [desk drawer, guitar case pocket]
      music stand light: desk drawer
      fine tuners: violin case
      chinrest key: violin case
      guitar strap: guitar case pocket
  d26_painter:
    arrangement:
      box 1: [acrylic paint tubes, gel medium]
      box 2: [linseed oil, odorless mineral spirits]
      box 3: [watercolor pans, masking fluid]
    new:
      gum arabic: box 3
      stand oil: box 2
      pouring medium: box 1
      liquin: box 2
      acrylic retarder: box 1
      granulation medium: box 3
      turpentine: box 2
      heavy body acrylics: box 1
      ox gall: box 3
      cold wax medium: box 2
  d27_recycling:
    arrangement:
      blue bin: [soda cans, tin can]
      green bin: [glass jar]
      paper bag: [newspaper, cereal box]
      compost bucket: [banana peel, coffee grounds]
      trash can: [chip bag]
    new:
      clean aluminum foil: blue bin
      eggshells: compost bucket
      pickle jar: green bin
      junk mail: paper bag
      tea bags: compost bucket
      beer bottle: green bin
      cardboard tube: paper bag
      sardine tin: blue bin
      apple core: compost bucket
      candy wrapper: trash can
      magazine: paper bag
      plastic cling wrap: trash can
  d28_pantry:
    arrangement:
      eye-level shelf: [open jar of peanut butter, oatmeal, coffee]
      bottom shelf: [backup olive oil, case of canned tomatoes]
      top shelf: [birthday candles, food coloring, cranberry sauce]
    new:
      tea bags: eye-level shelf
      pumpkin pie filling: top shelf
      stuffing mix: top shelf
      honey: eye-level shelf
      unopened bulk pack of pasta: bottom shelf
      spare box of cereal: bottom shelf
      marzipan: top shelf
      granola: eye-level shelf
      spare bottle of vinegar: bottom shelf
      cake sprinkles: top shelf
  d29_home_gym:
    arrangement:
      rack: [kettlebell, weight plates]
      basket: [foam roller, lacrosse ball, stretching strap]
    new:
      massage gun: basket
      ankle weights: rack
      barbell collars: rack
      lifting belt: rack
      peanut massage ball: basket
      yoga wheel: basket
      lifting chalk: rack
      trigger point cane: basket
  d30_home_office:
    arrangement:
      inbox tray: [unpaid electric bill, unsigned permission slip]
      file box: [paid receipts, old tax returns]
    new:
      parking ticket to pay: inbox tray
      last year's bank statements: file box
      birthday card to mail: inbox tray
      paid invoice: file box
      rsvp card to send back: inbox tray
      expired car insurance policy: file box
      jury summons: inbox tray
      signed mortgage closing papers: file box
  d31_linen_closet:
    arrangement:
      top shelf: [queen flannel sheets, queen duvet cover]
      middle shelf: [twin dinosaur sheets]
      bottom shelf: [beach towels]
    new:
      queen fitted sheet: top shelf
      twin mattress protector: middle shelf
      twin comforter: middle shelf
      swim poncho towel: bottom shelf
      queen bed skirt: top shelf
      sand-free beach blanket: bottom shelf
      pool towels: bottom shelf
      kids' rocket pillowcase: middle shelf
  d32_moving_boxes:
    arrangement:
      box 1: [spatula, colander]
      box 2: [bath mat, toothbrush holder]
      box 3: [throw pillows, picture frames]
      box 4: [hangers, bedside lamp]
      box 5: [garden hose nozzle, hedge shears]
    new:
      soap dish: box 2
      whisk: box 1
      coasters: box 3
      shower curtain rings: box 2
      measuring cups: box 1
      jewelry box: box 4
      oven mitts: box 1
      toilet brush: box 2
      trowel: box 5
      remote control: box 3
      garden gloves: box 5
  d33_wardrobe:
    arrangement:
      left side of the closet: [blazer, pencil skirt]
      right side of the closet: [hoodie, jeans]
      bottom drawer: [leggings, sports bra]
    new:
      dress slacks: left side of the closet
      graphic tee: right side of the closet
      running shorts: bottom drawer
      silk blouse: left side of the closet
      flannel shirt: right side of the closet
      moisture-wicking tank top: bottom drawer
      cargo shorts: right side of the closet
      button-down dress shirt: left side of the closet
      cycling jersey: bottom drawer
  d34_reader_books:
    arrangement:
      nightstand: [half-read thriller]
      bag by the door: [overdue library book, cookbook borrowed from sam]
      living room bookshelf: [finished fantasy series, favorite childhood novel]
    new:
      library dvd: bag by the door
      biography started last night: nightstand
      poetry collection read three times: living room bookshelf
      signed first edition: living room bookshelf
      interlibrary loan: bag by the door
      book club pick on chapter four: nightstand
      neighbor's borrowed board game: bag by the door
      memoir with a bookmark in the middle: nightstand
  d35_laundry:
    arrangement:
      mesh bag: [lace bra, silk scarf]
      basket a: [black jeans, navy hoodie]
      basket b: [white undershirts]
      basket c: [red towel, orange polo]
    new:
      charcoal sweatpants: basket a
      lingerie slip: mesh bag
      black socks: basket a
      white dish towels: basket b
      sequined top: mesh bag
      dark brown corduroys: basket a
      white tennis socks: basket b
      pink pajamas: basket c
      white pillowcases: basket b
      chiffon blouse: mesh bag
      yellow sundress: basket c
  d36_car:
    arrangement:
      glove box: [registration, tire gauge]
      center console: [sunglasses, phone charger]
      trunk organizer: [jumper cables, emergency blanket]
    new:
      insurance card: glove box
      owner's manual: glove box
      tow strap: trunk organizer
      parking coins: center console
      road flares: trunk organizer
      lip balm: center console
      spare fuses: glove box
      aux cable: center console
      folding shovel: trunk organizer
      gum: center console
  d37_craft_room:
    arrangement:
      project bag 1: [circular needles, stitch markers]
      project bag 2: [jump rings, crimp beads]
      project bag 3: [photo corners, cardstock]
    new:
      yarn needle: project bag 1
      crimping pliers: project bag 2
      sticker letters: project bag 3
      row counter: project bag 1
      ear wire hooks: project bag 2
      cable needle: project bag 1
      corner rounder punch: project bag 3
      lobster clasps: project bag 2
      photo album refill pages: project bag 3
      bead mat: project bag 2
  d38_spice_drawers:
    arrangement:
      left drawer: [cumin, garam masala, turmeric]
      middle drawer: [oregano, basil]
      right drawer: [five spice, sichuan peppercorns]
      bottom drawer: [ancho chili powder, mexican oregano]
    new:
      fenugreek: left drawer
      star anise: right drawer
      cardamom pods: left drawer
      rosemary: middle drawer
      epazote: bottom drawer
      asafoetida: left drawer
      italian seasoning: middle drawer
      chipotle powder: bottom drawer
      curry leaves: left drawer
      fermented black beans: right drawer
      fennel pollen: middle drawer
      taco seasoning: bottom drawer
  d39_garage_hazards:
    arrangement:
      metal cabinet: [gas can, paint thinner]
      top shelf: [pool chlorine, drain cleaner]
      plastic tub: [grass seed, potting soil]
    new:
      lighter fluid: metal cabinet
      muriatic acid: top shelf
      propane canister: metal cabinet
      bleach: top shelf
      flower bulbs: plastic tub
      kerosene: metal cabinet
      lye: top shelf
      seed starting mix: plastic tub
      acetone: metal cabinet
      oven cleaner: top shelf
      bag of mulch: plastic tub
  d40_alphabetical_junk:
    arrangement:
      drawer 1: [batteries, candles, duct tape]
      drawer 2: [glue, keys, matches]
      drawer 3: [notepad, rubber bands, scissors]
    new:
      allen keys: drawer 1
      chopsticks: drawer 1
      zip ties: drawer 3
      lighter: drawer 2
      hair ties: drawer 2
      pens: drawer 3
      coupons: drawer 1
      instruction manuals: drawer 2
      twist ties: drawer 3
      string: drawer 3
