# SYNTHETIC: the toy-store tree with its building blocks sorted by colour (the paper's block experts).
name: toy-blocks-colour
extends: toy-store.yaml
tree:
  toys:
    building sets and blocks:
      red blocks: [small red brick, large red brick, red wheel block, red door block]
      blue blocks: [small blue brick, large blue brick, blue car base block]
      yellow blocks: [large yellow brick, yellow window block]
