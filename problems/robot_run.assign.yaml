# The assignment of the two table objects, as `tidyplan place` writes it ({object: container}).
coffee: shelf_2
rice: shelf_3
