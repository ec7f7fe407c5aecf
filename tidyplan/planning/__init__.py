"""PDDL planning: problem generation, the planner registry, plan validation."""
