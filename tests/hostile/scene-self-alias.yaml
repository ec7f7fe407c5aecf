robot: table
locations: [table]
objects: &r {x: *r}
