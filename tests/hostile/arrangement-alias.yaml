shelf_1: &a [tea, rice]
shelf_2: *a
