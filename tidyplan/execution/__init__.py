"""The robot's brain in the loop: perceive the world, run a plan with the body's skills, check every
effect, re-plan on failure. The body and world are `sim/` (which imports nothing of tidyplan).

Modules: `observe` (sim renders -> perception Views, the room's container volumes, `perceive_world`),
`executor` (`Executor`: the look / act / check / re-plan loop and its `ExecutionReport`).
"""
