# Synthetic (tidyplan.planning.synthetic.random_task(40, 6, seed=0)), not data from the paper.
robot: table
locations:
- table
- shelf_1
- shelf_2
- shelf_3
- shelf_4
- shelf_5
- shelf_6
objects:
  item 1: shelf_3
  item 2: table
  item 3: shelf_1
  item 4: table
  item 5: table
  item 6: shelf_5
  item 7: table
  item 8: shelf_4
  item 9: table
  item 10: shelf_4
  item 11: shelf_5
  item 12: table
  item 13: shelf_3
  item 14: table
  item 15: table
  item 16: table
  item 17: table
  item 18: shelf_5
  item 19: table
  item 20: table
  item 21: table
  item 22: table
  item 23: table
  item 24: shelf_3
  item 25: table
  item 26: shelf_1
  item 27: table
  item 28: shelf_5
  item 29: table
  item 30: table
  item 31: shelf_3
  item 32: shelf_2
  item 33: table
  item 34: shelf_3
  item 35: table
  item 36: table
  item 37: shelf_1
  item 38: shelf_6
  item 39: shelf_4
  item 40: table
