"""The hand-written PDDL domains (tidy.pddl, tidy-capacity.pddl), installed as package data."""
