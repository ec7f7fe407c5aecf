tea: shelf_ÿ
