# SYNTHETIC: the toy-store tree with its building blocks sorted by function (the paper's block experts).
name: toy-blocks-function
extends: toy-store.yaml
tree:
  toys:
    building sets and blocks:
      bricks: [small red brick, large red brick, small blue brick, large blue brick, large yellow brick]
      vehicle parts: [red wheel block, blue car base block]
      windows and doors: [yellow window block, red door block]
