objects:
  tea: {marker: 300}
