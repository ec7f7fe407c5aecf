objects: {tea: shelf_1}
views: {v: {eye: [0, 0, 1], target: [0, 1, 1], width: 0}}
