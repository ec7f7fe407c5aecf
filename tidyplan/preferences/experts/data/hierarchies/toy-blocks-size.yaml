# SYNTHETIC: the toy-store tree with its building blocks sorted by size (the paper's block experts).
name: toy-blocks-size
extends: toy-store.yaml
tree:
  toys:
    building sets and blocks:
      small blocks: [small red brick, small blue brick, red wheel block, yellow window block]
      large blocks: [large red brick, large blue brick, large yellow brick, blue car base block, red door block]
