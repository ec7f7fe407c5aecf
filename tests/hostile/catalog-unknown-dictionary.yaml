dictionary: DICT_9X9_7
objects:
  tea: {marker: 3}
