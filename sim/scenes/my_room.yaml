# A user's own room (ROOM.yaml), a synthetic example: `tidyplan episode --scene sim/scenes/my_room.yaml`.
# Furniture: each piece's kind and name, `at` = the centre of its footprint (m), `facing` = the side it
# is reached from (+x, -x, +y, -y), its sizes. The objects on a table are the ones to tidy away; what
# stands on the shelves shows the robot how this person organises things. Names keep their case.
seed: 7
home: [1.8, -0.4, 180]            # where the robot parks (x, y, yaw in degrees) while the cameras look
furniture:
  - shelf: pantry                 # its shelves are pantry_1 (bottom) .. pantry_4
    shelves: 4
    at: [-0.4, 2.42]
    facing: -y
    width: 1.2
    depth: 0.35
    pitch: 0.28
  - shelf: rack                   # shelves named bottom up
    shelves: [rack low, rack high]
    at: [2.5, 0.8]
    facing: -x
    width: 0.9
  - table: kitchen table
    at: [0.0, -1.6]
    facing: +y
    size: [1.0, 0.6]
    height: 0.72
objects:
  beans: pantry_1                 # catalog entries: their size, colour and marker
  corn: pantry_1
  tomato sauce: pantry_1
  pasta: pantry_2
  rice: pantry_2
  flour: pantry_2
  olive oil: pantry_3
  vinegar: pantry_3
  salt: pantry_3
  coffee: pantry_4
  tea: pantry_4
  WD-40: {on: rack low, size: [0.065, 0.065, 0.2], colour: [0.15, 0.3, 0.75]}
  Duct Tape: rack low             # not in the catalog: the default size and a free marker
  sugar: kitchen table
  Earl Grey: {on: kitchen table, like: tea}     # printed like the catalog's tea (own marker)
  Mystery Jar: kitchen table      # not in the catalog either
