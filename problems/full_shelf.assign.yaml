coffee: shelf_1
jam: shelf_2
