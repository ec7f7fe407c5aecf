objects: {tea: shelf_1}
placements: {tea: {u: .nan, v: 0.1}}
