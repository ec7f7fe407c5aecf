tree:
  food: ["te\e[2Ja"]
