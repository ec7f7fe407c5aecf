# SYNTHETIC store-like grocery hierarchy written for tidyplan (modelled on how online supermarkets
# file their groceries; not copied from any store). Files by aisle; puts honey with sweeteners,
# tomato sauce with pasta, and keeps canned goods together.
name: grocer-b
tree:
  food:
    aisle canned and jarred:
      canned:
        vegetables: [corn, peas, green beans, canned corn]
        legumes: [beans, chickpeas, lentils, canned beans]
        seafood: [tuna, sardines, canned tuna]
    aisle pasta and grains:
      pasta and sauce: [pasta, noodles, tomato sauce, pasta sauce]
      rice and grains: [rice, quinoa, couscous]
    aisle baking:
      flours and mixes: [flour, cake mix, pancake mix, brownie mix, baking soda, yeast]
      sweeteners: [sugar, honey, maple syrup, brown sugar]
    aisle condiments:
      oils: [olive oil, vegetable oil]
      vinegar and dressings: [vinegar, salad dressing]
      spices and seasoning: [salt, pepper, spices, cinnamon]
    aisle breakfast:
      cereal: [cereal, granola, oatmeal]
      jams and spreads: [jam, peanut butter, nutella]
    aisle drinks:
      hot drinks: [coffee, tea, cocoa]
      cold drinks: [juice, soda, water]
    bakery and bread: [bread, bagels, muffins]
    candy and snacks: [candy, chocolate, chips, cookies]
