"""The fewest actions any tidy-up plan needs: picks, places, and the drives between them."""

from __future__ import annotations

from typing import Mapping

from tidyplan.planning.scene import Scene


def lower_bound(scene: Scene, assignment: Mapping[str, str]) -> int:
    """Actions any plan for `assignment` needs in the tidy domain (every location reachable from every
    other in one drive, one hand). Each misplaced object costs a pick, a place and a drive from its
    location to its target; the drives form a walk from the robot's location that covers every such
    move, so empty drives are needed only between the trails the moves decompose into (Euler: a
    connected group needs max(1, sum of out-degree surpluses) trails). For the plain domain with an
    empty hand this is the optimum (tests check it against an optimal planner); with capacities or an
    object in hand it is a lower bound."""
    where = scene.object_locations
    moves = [(where[o], t) for o, t in assignment.items() if o in where and where[o] != t]
    picks = len(moves)
    places = len(moves)
    held = scene.holding
    if held is not None:
        target = assignment.get(held)
        if target is not None:
            places += 1
            if target != scene.robot:
                moves.append((scene.robot, target))
        elif moves:
            places += 1  # the hand must be emptied somewhere before the next pick
    if not moves:
        return picks + places
    # A virtual start vertex with one edge to the robot's location makes "the walk starts there" part of
    # the trail count; that edge is not a drive.
    start = ("start",)
    edges = [(start, scene.robot)] + moves
    surplus: dict = {}
    parent: dict = {}

    def find(v):
        while parent.setdefault(v, v) != v:
            parent[v] = parent[parent[v]]
            v = parent[v]
        return v

    for a, b in edges:
        surplus[a] = surplus.get(a, 0) + 1
        surplus[b] = surplus.get(b, 0) - 1
        parent[find(a)] = find(b)
    groups: dict = {}
    for v, s in surplus.items():
        groups.setdefault(find(v), 0)
        groups[find(v)] += max(0, s)
    trails = sum(max(1, s) for s in groups.values())
    drives = len(moves) + trails - 1
    return picks + places + drives
