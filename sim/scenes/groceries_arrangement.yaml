# A synthetic arrangement of the 17 grocery items (container -> objects), for `tidyplan perceive --arrangement`.
shelf_1: [beans, corn, tuna, tomato sauce]
shelf_2: [pasta, rice]
shelf_3: [olive oil, vinegar, salt, pepper, spices]
shelf_4: [cereal, coffee, tea]
shelf_5: [flour, sugar]
table: [cake mix]
