"""The paper's evaluation measures: rounded-rating F-scores, prediction error, arrangement distance."""

from __future__ import annotations

import numpy as np

CLASS_NAMES = {0.0: "no", 0.5: "maybe", 1.0: "yes"}


def round_to_classes(predicted, classes) -> np.ndarray:
    """Each prediction rounded to the nearest rating class (the paper rounds before scoring)."""
    classes = np.asarray(sorted(classes), dtype=float)
    predicted = np.asarray(predicted, dtype=float)
    return classes[np.abs(predicted[:, None] - classes[None, :]).argmin(axis=1)]


def class_scores(truth, predicted, classes) -> dict[str, dict[str, float]]:
    """Per-class precision, recall and F-score of rounded predictions, and their means under "mean".

    A class never predicted has precision 0 (and F 0) when it occurs, so that a method which never
    says "yes" is not rewarded; a class that neither occurs nor is predicted is left out of the mean.
    """
    truth = np.asarray(truth, dtype=float)
    predicted = np.asarray(predicted, dtype=float)
    out: dict[str, dict[str, float]] = {}
    for c in sorted(classes):
        tp = float(np.sum((predicted == c) & (truth == c)))
        n_pred = float(np.sum(predicted == c))
        n_true = float(np.sum(truth == c))
        if n_pred == 0 and n_true == 0:
            continue
        precision = tp / n_pred if n_pred else 0.0
        recall = tp / n_true if n_true else 0.0
        f = 2 * precision * recall / (precision + recall) if precision + recall else 0.0
        out[CLASS_NAMES.get(float(c), str(c))] = {"precision": precision, "recall": recall, "f": f}
    if out:
        out["mean"] = {m: float(np.mean([v[m] for v in out.values()])) for m in ("precision", "recall", "f")}
    return out


def error_distribution(truth, predicted) -> dict[str, float]:
    """Shares of absolute errors 0, 0.5 and 1 of rounded predictions (the paper's P=12 histogram)."""
    err = np.abs(np.asarray(truth, dtype=float) - np.asarray(predicted, dtype=float))
    n = max(len(err), 1)
    return {f"{e:g}": float(np.sum(np.isclose(err, e))) / n for e in (0.0, 0.5, 1.0)}


def min_moves(computed: dict[str, str], truth: dict[str, str]) -> int:
    """Fewest objects to move between containers to turn `computed` into `truth` (object -> container).

    Container names need not agree: computed containers are matched one-to-one to true ones so that
    the most objects stay put (an optimal assignment), and every object off its match must move.
    """
    from scipy.optimize import linear_sum_assignment

    objects = sorted(truth)
    if sorted(computed) != objects:
        raise ValueError("computed and true arrangements hold different objects")
    rows = sorted({computed[o] for o in objects})
    cols = sorted({truth[o] for o in objects})
    overlap = np.zeros((len(rows), len(cols)))
    for o in objects:
        overlap[rows.index(computed[o]), cols.index(truth[o])] += 1
    r, c = linear_sum_assignment(-overlap)
    return len(objects) - int(overlap[r, c].sum())


def same_partition(a: list[list[str]], b: list[list[str]]) -> bool:
    """True when two groupings have the same number and content of containers (labels ignored)."""
    return {frozenset(g) for g in a if g} == {frozenset(g) for g in b if g}
