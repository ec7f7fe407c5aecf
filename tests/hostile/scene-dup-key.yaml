robot: table
locations: [table]
objects:
  tea: table
  tea: table
