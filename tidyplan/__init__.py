"""tidyplan: predict how a person organises things, plan the tidy-up in PDDL, and execute it."""

__version__ = "0.1.0"
