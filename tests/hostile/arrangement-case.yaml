shelf_1: [Tea]
shelf_2: [' tea ']
