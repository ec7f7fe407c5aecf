objects: {tea: shelf_15}
