robot: table
locations: [table]
objects: {tea: table}
capacity: {table: 100000}
