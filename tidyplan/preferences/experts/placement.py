"""Place objects nobody rated into an arrangement's containers with the mixture of experts."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from tidyplan.errors import InputError
from tidyplan.preferences.experts.expert import RECEPTACLE, Expert
from tidyplan.preferences.experts.mixture import MixtureOfExperts


@dataclass(frozen=True)
class Placement:
    """`assignment` {object: container or None}, per-object container `scores`, and `how` each was
    decided ("mixture", "similarity only", or why it could not be placed)."""

    assignment: dict[str, str | None]
    scores: dict[str, dict[str, float]]
    how: dict[str, str]
    weights: dict[str, float]


def arrangement_probes(arrangement: dict[str, list[str]], receptacles: bool = True) -> dict[tuple[str, str], float]:
    """The paper's probe ratings of an observed arrangement: 1 for two objects in one container, 0 for
    different containers. With `receptacles`, each container also appears as a pseudo-object
    (RECEPTACLE + name) rated 1 with its own objects and 0 with everything else."""
    where: dict[str, str] = {}
    for c, objs in arrangement.items():
        for o in objs:
            if o in where:
                raise InputError(f"object {o!r} is in two containers: {where[o]!r} and {c!r}")
            where[o] = c
        if receptacles:
            where[RECEPTACLE + c] = c
    items = sorted(where)
    probes = {}
    for i, a in enumerate(items):
        for b in items[i + 1:]:
            probes[(a, b)] = 1.0 if where[a] == where[b] else 0.0
    return probes


def place_new_objects(arrangement: dict[str, list[str]], new_objects, experts: list[Expert], *,
                      receptacles: bool = True, confidence_threshold: float = 0.6,
                      min_similarity: float = 0.4, extra_ratings=None) -> Placement:
    """Put each new object into the container whose objects (and name) it is predicted to go with.

    A container's score is the mean mixture rating of the new object with its objects and, with
    `receptacles`, its name. Where every expert abstains the experts' similarities alone decide
    ("similarity only"); an object no expert can ground gets None and the reason.
    `extra_ratings` {(a, b): r} (e.g. collaborative predictions for known pairs) join the probes.
    """
    if not arrangement:
        raise InputError("the arrangement has no containers")
    new_objects = list(dict.fromkeys(new_objects))
    known = {o for objs in arrangement.values() for o in objs}
    probes = arrangement_probes(arrangement, receptacles)
    if extra_ratings:
        probes.update(extra_ratings)
    members = {c: list(objs) + ([RECEPTACLE + c] if receptacles else []) for c, objs in arrangement.items()}
    mixture = MixtureOfExperts(experts, confidence_threshold, min_similarity).fit(probes, new_objects)
    assignment, scores, how = {}, {}, {}
    for o in new_objects:
        if o in known:
            c = next(c for c, objs in arrangement.items() if o in objs)
            assignment[o], scores[o], how[o] = c, {c: 1.0}, "already placed"
            continue
        pairs = [(o, m) for c in arrangement for m in members[c]]
        pred = mixture.predict(pairs)
        per = _container_means(arrangement, members, pred)
        method = "mixture"
        if all(np.isnan(v) for v in per.values()):
            sims = np.array([mixture.baseline(pairs, k) for k in range(len(experts))])
            with np.errstate(invalid="ignore"):
                best = np.nanmax(np.where(np.isnan(sims), -np.inf, sims), axis=0) if len(experts) else np.array([])
            best = np.where(np.isinf(best), np.nan, best) if best.size else best
            per = _container_means(arrangement, members, best)
            method = "similarity only"
        valid = {c: v for c, v in per.items() if not np.isnan(v)}
        scores[o] = valid
        if not valid:
            reasons = "; ".join(e.ground(o).reason for e in experts if not e.ground(o).found)
            assignment[o], how[o] = None, "no expert knows it: " + (reasons or "no experts")
            continue
        assignment[o] = max(valid, key=lambda c: (valid[c], c))
        how[o] = method
    weights = {e.name: float(w) for e, w in zip(experts, mixture.weights_)}
    return Placement(assignment, scores, how, weights)


def _container_means(arrangement, members, values) -> dict[str, float]:
    out, k = {}, 0
    for c in arrangement:
        n = len(members[c])
        vals = np.asarray(values[k:k + n], dtype=float)
        k += n
        out[c] = float(np.nanmean(vals)) if np.any(~np.isnan(vals)) else np.nan
    return out
