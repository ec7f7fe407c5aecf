"""Organising tastes: nested groupings of objects that synthetic crowd members follow."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from tidyplan.errors import InputError


@dataclass(frozen=True)
class Taste:
    """One way of organising: coarse groups (each with a family tag) made of fine groups.

    Two objects in one fine group belong together ("yes"); in one coarse group but different fine
    groups they could go together ("maybe"); otherwise they belong apart ("no"). The family tag says
    which coarse groups a person merges first when short of containers (e.g. block groups merge with
    block groups before they merge with books).
    """

    name: str
    groups: tuple[tuple[str, tuple[tuple[str, ...], ...]], ...]

    @property
    def objects(self) -> list[str]:
        """Every object this taste places, in definition order."""
        return [o for _, fines in self.groups for fine in fines for o in fine]

    def restricted(self, objects) -> "Taste":
        """The same taste over `objects` only (empty groups dropped); InputError if one is unplaced."""
        keep = set(objects)
        missing = keep - set(self.objects)
        if missing:
            raise InputError(f"taste {self.name!r} does not place {sorted(missing)}")
        groups = []
        for family, fines in self.groups:
            kept = tuple(tuple(o for o in fine if o in keep) for fine in fines)
            kept = tuple(f for f in kept if f)
            if kept:
                groups.append((family, kept))
        return Taste(self.name, tuple(groups))

    def labels(self, objects: list[str]) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(fine, coarse, family) integer labels of `objects` under this taste."""
        fine_of, coarse_of, family_of = {}, {}, {}
        families = list(dict.fromkeys(family for family, _ in self.groups))
        f = 0
        for c, (family, fines) in enumerate(self.groups):
            for fine in fines:
                for o in fine:
                    fine_of[o], coarse_of[o], family_of[o] = f, c, families.index(family)
                f += 1
        try:
            return tuple(np.array([m[o] for o in objects]) for m in (fine_of, coarse_of, family_of))
        except KeyError as exc:
            raise InputError(f"taste {self.name!r} does not place {exc.args[0]!r}") from None


def check_tastes(tastes: dict[str, Taste], objects: list[str]) -> None:
    """Raise InputError unless every taste places each of `objects` exactly once."""
    for taste in tastes.values():
        placed = taste.objects
        if sorted(placed) != sorted(objects):
            extra = sorted(set(placed) - set(objects))
            missing = sorted(set(objects) - set(placed))
            dup = sorted({o for o in placed if placed.count(o) > 1})
            raise InputError(f"taste {taste.name!r}: missing {missing}, unknown {extra}, twice {dup}")


def deviate(labels: tuple[np.ndarray, ...], moves: int, rng: np.random.Generator):
    """Copies of (fine, coarse, ...) labels with `moves` random objects moved into another fine group."""
    fine = labels[0]
    upper = {f: tuple(lab[i] for lab in labels) for i, f in enumerate(fine.tolist())}
    labels = tuple(lab.copy() for lab in labels)
    groups = np.unique(fine)
    if len(groups) < 2:
        return labels
    for o in rng.choice(len(fine), size=min(moves, len(fine)), replace=False):
        target = int(rng.choice(groups[groups != labels[0][o]]))
        for lab, value in zip(labels, upper[target]):
            lab[o] = value
    return labels


def partition_to(taste: Taste, k: int, rng: np.random.Generator) -> list[list[str]]:
    """The taste's grouping of its objects into exactly `k` non-empty containers.

    Starts from the coarse groups; splits off fine groups (then halves the largest group) while there
    are too few containers, and merges the smallest group into its smallest relative of the same
    family (else the smallest other group) while there are too many. InputError if k is impossible.
    """
    n = len(taste.objects)
    if not 1 <= k <= n:
        raise InputError(f"cannot put {n} objects into {k} containers")
    # Each unit: [family, list of fine groups (lists of objects)].
    units = [[family, [list(f) for f in fines]] for family, fines in taste.groups]
    while len(units) < k:
        splittable = [u for u in units if len(u[1]) > 1]
        if splittable:
            unit = splittable[rng.integers(len(splittable))]
            fine = unit[1].pop(int(rng.integers(len(unit[1]))))
            units.append([unit[0], [fine]])
            continue
        unit = max(units, key=lambda u: len(u[1][0]))
        members = [unit[1][0][i] for i in rng.permutation(len(unit[1][0]))]
        half = len(members) // 2
        unit[1] = [members[:half]]
        units.append([unit[0], [members[half:]]])
    while len(units) > k:
        size = [sum(len(f) for f in u[1]) for u in units]
        small = int(np.argmin(size))
        family = units[small][0]
        others = [i for i in range(len(units)) if i != small]
        kin = [i for i in others if units[i][0] == family] or others
        into = min(kin, key=lambda i: size[i])
        units[into][1].extend(units[small][1])
        del units[small]
    return [[o for f in u[1] for o in f] for u in units]


def move_objects(groups: list[list[str]], moves: int, rng: np.random.Generator) -> list[list[str]]:
    """`groups` with `moves` random objects moved to another group, never emptying a group."""
    groups = [list(g) for g in groups]
    for _ in range(moves):
        sources = [i for i, g in enumerate(groups) if len(g) > 1]
        if not sources or len(groups) < 2:
            break
        src = sources[rng.integers(len(sources))]
        obj = groups[src].pop(int(rng.integers(len(groups[src]))))
        dst = rng.choice([i for i in range(len(groups)) if i != src])
        groups[dst].append(obj)
    return groups
