name: x
extends: ../../../etc/shadow
tree: {food: [tea]}
