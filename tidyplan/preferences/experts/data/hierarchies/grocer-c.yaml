# SYNTHETIC store-like grocery hierarchy written for tidyplan (modelled on how online supermarkets
# file their groceries; not copied from any store). Shallow in places, deep in others; puts coffee
# under both drinks and breakfast (two parents) and has no grains aisle (rice sits under "world foods").
name: grocer-c
tree:
  shop:
    cupboard:
      home baking:
        flour and sugar: [flour, sugar, icing sugar]
        cake decorating and mixes: [cake mix, sprinkles]
      condiments and cooking:
        table sauces: [tomato sauce, ketchup, mustard]
        oil and vinegar: [olive oil, vinegar]
        salt pepper and spices: [salt, pepper, spices]
      tins and cans:
        tinned vegetables: [corn, beans, peas]
        tinned fish: [tuna, salmon]
      world foods:
        italian: [pasta, pasta sauce]
        asian: [rice, noodles, soy sauce]
      sweet spreads: [jam, honey, maple syrup, marmalade]
    breakfast:
      breakfast cereals: [cereal, porridge oats]
      pancakes: [pancake mix]
      hot breakfast drinks: [coffee, tea]
    drinks:
      hot drinks: [coffee, tea, hot chocolate]
      soft drinks: [squash, lemonade]
    confectionery: [candy, sweets, chocolate bars]
    fresh bakery: [bread, rolls, croissants]
