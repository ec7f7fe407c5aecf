# SYNTHETIC store-like grocery hierarchy written for tidyplan (modelled on how online supermarkets
# file their groceries; not copied from any store). Groups pantry goods by cooking use.
name: grocer-a
tree:
  grocery:
    pantry:
      baking:
        baking ingredients: [flour, sugar, baking soda, baking powder, yeast, cocoa]
        baking mixes: [cake mix, brownie mix, muffin mix]
      cooking oils and vinegars: [olive oil, vegetable oil, vinegar, balsamic vinegar]
      herbs and spices:
        seasonings: [salt, pepper, spices, cinnamon, paprika, oregano]
      canned goods:
        canned vegetables: [corn, canned corn, peas, green beans]
        canned beans: [beans, canned beans, chickpeas]
        canned fish: [tuna, canned tuna, sardines, salmon]
        canned soup: [soup, canned soup]
      sauces: [tomato sauce, pasta sauce, salsa]
    breakfast:
      cereal and granola: [cereal, granola, oatmeal]
      pancakes and syrup: [pancake mix, maple syrup, waffle mix]
      spreads: [jam, honey, peanut butter, jelly]
    beverages:
      coffee and tea: [coffee, tea, cocoa mix]
      soft drinks: [soda, juice, water]
    bakery: [bread, bagels, rolls, tortillas]
    snacks and sweets:
      candy: [candy, chocolate, gum]
      chips and crackers: [chips, crackers, pretzels]
    grains:
      dry goods: [pasta, rice, couscous, quinoa, noodles]
