# SYNTHETIC household placement scenarios, written by hand for tidyplan (not from any public benchmark).
# DEV PART: the only part used to tune the experts and the placement rule.
# Each scenario: receptacles of one room, the person's example placements, and new objects (free text)
# with the receptacle this person would choose.
- name: dev_kitchen_1
  receptacles: [fridge, pantry shelf, utensil drawer, recycling bin]
  examples: {yogurt: fridge, butter: fridge, rice: pantry shelf, crackers: pantry shelf, knife: utensil drawer, whisk: utensil drawer, empty bottle: recycling bin}
  new: {milk: fridge, ham: fridge, oatmeal: pantry shelf, canned soup: pantry shelf, spatula: utensil drawer, ladle: utensil drawer, cardboard box: recycling bin, empty soda can: recycling bin}
- name: dev_living_1
  receptacles: [bookshelf, toy box, tv stand]
  examples: {novel: bookshelf, biography: bookshelf, doll: toy box, stuffed animal: toy box, dvd: tv stand}
  new: {paperback: bookshelf, poetry book: bookshelf, action figure: toy box, toy train: toy box, game console: tv stand, remote control: tv stand}
- name: dev_bedroom_1
  receptacles: [dresser, closet, nightstand, laundry basket]
  examples: {t-shirt: dresser, sock: dresser, coat: closet, dress: closet, book: nightstand, dirty sock: laundry basket}
  new: {pajamas: dresser, underwear: dresser, jacket: closet, suit: closet, phone charger: nightstand, glasses: nightstand, dirty shirt: laundry basket, sweaty gym shorts: laundry basket}
- name: dev_bathroom_1
  receptacles: [medicine cabinet, vanity drawer, bathtub shelf]
  examples: {ibuprofen: medicine cabinet, vitamins: medicine cabinet, hairbrush: vanity drawer, comb: vanity drawer, shampoo: bathtub shelf}
  new: {antacid: medicine cabinet, band-aid: medicine cabinet, hair dryer: vanity drawer, makeup: vanity drawer, soap: bathtub shelf, bath bomb: bathtub shelf}
- name: dev_office_1
  receptacles: [pen cup, desk drawer, bookcase, shredder bin]
  examples: {pen: pen cup, pencil: pen cup, stapler: desk drawer, tape: desk drawer, manual: bookcase, old bank statement: shredder bin}
  new: {marker: pen cup, highlighter: pen cup, scissors: desk drawer, rubber band: desk drawer, textbook: bookcase, old credit card: shredder bin}
- name: dev_garage_1
  receptacles: [workbench, garden cart, car shelf]
  examples: {drill: workbench, saw: workbench, rake: garden cart, shovel: garden cart, motor oil: car shelf}
  new: {hammer: workbench, sandpaper: workbench, hoe: garden cart, hose: garden cart, windshield washer fluid: car shelf, tire gauge: car shelf}
- name: dev_kids_colour
  receptacles: [yellow box, purple box, orange box]
  examples: {yellow duck: yellow box, yellow pencil: yellow box, purple dinosaur: purple box, purple ball: purple box, orange car: orange box, orange block: orange box}
  new: {yellow ball: yellow box, yellow car: yellow box, purple crayon: purple box, purple block: purple box, orange crayon: orange box, orange ball: orange box}
- name: dev_kitchen_2
  receptacles: [cabinet, freezer, countertop, dishwasher]
  examples: {glass: cabinet, plate: cabinet, ice cream: freezer, frozen peas: freezer, microwave: countertop, dirty mug: dishwasher}
  new: {cup: cabinet, bowl: cabinet, frozen pizza: freezer, ice cubes: freezer, kettle: countertop, toaster: countertop, dirty fork: dishwasher, dirty bowl: dishwasher}
- name: dev_entry_1
  receptacles: [shoe cabinet, coat closet, mail tray]
  examples: {loafers: shoe cabinet, high heels: shoe cabinet, parka: coat closet, gloves: coat closet, letter: mail tray}
  new: {sneakers: shoe cabinet, flip flops: shoe cabinet, raincoat: coat closet, beanie: coat closet, postcard: mail tray, package: mail tray}
- name: dev_craft_1
  receptacles: [art bin, yarn basket, bead box]
  examples: {crayon: art bin, colored pencil: art bin, yarn: yarn basket, knitting needle: yarn basket, bead: bead box}
  new: {marker: art bin, glue stick: art bin, crochet hook: yarn basket, wool: yarn basket, sequin: bead box, charm: bead box}
- name: dev_pantry_type
  receptacles: [breakfast shelf, pasta shelf, condiment shelf, drinks shelf]
  examples: {cereal: breakfast shelf, pancake mix: breakfast shelf, spaghetti: pasta shelf, macaroni: pasta shelf, mustard: condiment shelf, mayonnaise: condiment shelf, soda: drinks shelf}
  new: {granola: breakfast shelf, maple syrup: breakfast shelf, penne: pasta shelf, lasagna noodles: pasta shelf, ketchup: condiment shelf, hot sauce: condiment shelf, juice: drinks shelf, bottled water: drinks shelf}
- name: dev_laundry
  receptacles: [detergent shelf, cleaning caddy, lint bin]
  examples: {laundry detergent: detergent shelf, fabric softener: detergent shelf, sponge: cleaning caddy, glass cleaner: cleaning caddy, dryer lint: lint bin}
  new: {bleach: detergent shelf, stain remover: detergent shelf, scrub brush: cleaning caddy, rubber gloves: cleaning caddy, dryer sheet: detergent shelf, old lint: lint bin}
