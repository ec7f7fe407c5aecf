objects:
  tea: {marker: 3, colur: [1, 0, 0, 1]}
