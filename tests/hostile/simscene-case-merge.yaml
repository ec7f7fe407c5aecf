objects: {Tea: shelf_1, tea: shelf_2, ' TEA ': shelf_3}
