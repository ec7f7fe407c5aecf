# Synthetic: shelf_1 has room for two objects and holds two; coffee is assigned there and jam elsewhere,
# so a plan in tidy-capacity must take jam off before coffee goes on.
robot: table
locations: [table, shelf_1, shelf_2]
objects:
  coffee: table
  jam: shelf_1
  honey: shelf_1
capacity:
  shelf_1: 2
  shelf_2: 2
