"""Synthetic tidy-up tasks (scene + assignment) of any size, from a seed, for tests, examples and benchmarks."""

from __future__ import annotations

import numpy as np

from tidyplan.planning.scene import Scene


def random_task(n_objects: int, n_shelves: int, seed: int = 0, *, on_table: float = 0.5,
                capacity: int | None = None) -> tuple[Scene, dict[str, str]]:
    """A scene with a table and `n_shelves` shelves, objects "item 1" .. on the table (probability
    `on_table`) or on random shelves, the robot at the table, and an assignment of every object to a
    random shelf. With `capacity`, every shelf holds at most that many objects (initial and target
    placements respect it, so the task stays solvable). Synthetic: not data from the paper."""
    rng = np.random.default_rng(seed)
    shelves = [f"shelf_{k}" for k in range(1, n_shelves + 1)]
    objects = [f"item {k}" for k in range(1, n_objects + 1)]
    if capacity is not None and capacity * n_shelves < n_objects:
        raise ValueError(f"{n_objects} objects do not fit on {n_shelves} shelves of capacity {capacity}")

    def fill(limit):
        used = {s: 0 for s in shelves}
        out = {}
        for o in objects:
            open_ = [s for s in shelves if limit is None or used[s] < limit]
            s = open_[int(rng.integers(len(open_)))]
            used[s] += 1
            out[o] = s
        return out

    target = fill(capacity)
    start_shelf = fill(capacity)
    where = {o: ("table" if rng.random() < on_table else start_shelf[o]) for o in objects}
    caps = {s: capacity for s in shelves} if capacity is not None else {}
    return Scene("table", ["table"] + shelves, where, caps), target
