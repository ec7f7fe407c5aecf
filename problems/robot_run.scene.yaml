# Synthetic scene in the style of the paper's PR2 run (not the paper's data): 15 groceries on six
# shelves, two more (coffee, rice) on the table for the robot to put away.
robot: table
locations: [table, shelf_1, shelf_2, shelf_3, shelf_4, shelf_5, shelf_6]
objects:
  coffee: table
  rice: table
  tea: shelf_2
  sugar: shelf_2
  pasta: shelf_3
  corn: shelf_3
  tomato sauce: shelf_3
  flour: shelf_1
  cake mix: shelf_1
  olive oil: shelf_4
  vinegar: shelf_4
  salt: shelf_5
  pepper: shelf_5
  spices: shelf_5
  tuna: shelf_6
  beans: shelf_6
  cereal: shelf_2
