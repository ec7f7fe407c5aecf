# A synthetic scene in the planning contract's SCENE.yaml form, plus the simulator's optional keys.
robot: table
locations: [shelf_1, shelf_2, shelf_3, shelf_4, shelf_5, shelf_6, table]
seed: 4
objects:
  beans: shelf_1
  corn: shelf_1
  tuna: shelf_1
  tomato sauce: shelf_1
  pasta: shelf_2
  rice: shelf_2
  olive oil: shelf_3
  vinegar: shelf_3
  salt: shelf_3
  cereal: shelf_4
  coffee: shelf_4
  tea: shelf_4
  flour: shelf_5
  sugar: shelf_5
  spices: shelf_6
  pepper: table
  cake mix: table
  garden gnome: table
