objects: {tea: shelf_1}
seed: -1
