"""A replay of tidy plans that shares no code with tidyplan.planning: the check every planner's plan must pass."""

from __future__ import annotations


def replay(scene, steps, capacity=None):
    """Execute `steps` ((action, object-name args)) from `scene` under the tidy domain's rules; returns
    {object: location} at the end. Raises AssertionError at the first step whose preconditions fail."""
    where = dict(scene.objects)
    robot = scene.robot
    hand = scene.holding
    capacity = dict(capacity or {})
    for i, (action, args) in enumerate(steps, 1):
        if action == "navigate":
            src, dst = args
            assert robot == src and src != dst, f"step {i}: navigate {args} with the robot at {robot}"
            robot = dst
        elif action in ("pick", "pick-counted"):
            obj, loc = args[0], args[1]
            assert hand is None and robot == loc and where.get(obj) == loc, f"step {i}: pick {args}"
            del where[obj]
            hand = obj
        elif action in ("place", "place-counted"):
            obj, loc = args[0], args[1]
            assert hand == obj and robot == loc, f"step {i}: place {args}"
            if loc in capacity:
                assert sum(1 for l in where.values() if l == loc) < capacity[loc], f"step {i}: {loc} is full"
            where[obj] = loc
            hand = None
        else:
            raise AssertionError(f"step {i}: unknown action {action}")
    return where


def reaches_goal(scene, assignment, steps, capacity=None) -> bool:
    where = replay(scene, steps, capacity)
    return all(where.get(o) == c for o, c in assignment.items())
