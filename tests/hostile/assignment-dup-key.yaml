tea: shelf_1
tea: shelf_2
