objects: {tea: shelf_1}
wrold: {shelves: 3}
