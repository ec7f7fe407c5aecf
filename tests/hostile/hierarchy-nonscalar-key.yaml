? [a, b]
: 1
tree: {food: [tea]}
