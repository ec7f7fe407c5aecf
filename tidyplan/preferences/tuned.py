"""Our engine: the paper's factorisation plus a tuned user ridge and rating-class thresholds.

What it adds to `PreferenceModel` (the paper's model, which stays the default everywhere the paper is
reproduced) was kept because it won on crowds it was not tuned on (README, bench/bench_engines.py):

- a user ridge: a person's bias and factors are solved with `user_reg` on the diagonal instead of the
  paper's lambda/2 (12 noisy probes do not pin four parameters down);
- ordinal thresholds: the predicted value becomes a rating class by cut-offs chosen to maximise the
  macro F-score, one set per number of probes, instead of rounding to the nearest class.

Both are learned in `fit` from simulated new users: training users whose ratings are split into P
random probes and the rest, predicted with the pair model fixed. The user ridge is chosen from
`USER_REGS`; the cut-offs from a fine grid, by cumulative class counts (a few milliseconds).

`save` writes the model JSON of `PreferenceModel.save` as format version 2: the paper's fields plus a
"tuned" section {"user_reg": 0.5, "classes": [0.0, 0.5, 1.0], "cutoffs": {"4": [lo, hi], ...}} (cut-offs
keyed by probe count); `PreferenceModel.load` reads it back as a `TunedPreferenceModel`, every field
checked. A cut-off lies on the search grid 0, 0.01, ..., 1.01: 0 or 1.01 (above every clipped
prediction) means the class beside it is never predicted.
"""

from __future__ import annotations

import math
from typing import Mapping, Sequence

import numpy as np

from tidyplan.errors import InputError
from tidyplan.preferences.model import PreferenceModel, _probe_value
from tidyplan.preferences.ratings import Ratings

USER_REGS = (0.05, 0.2, 0.5, 1.0, 2.0)
PROBE_COUNTS = (4, 8, 12, 16, 20)
GRID = 101  # cut-offs are searched on values 0, 0.01, ..., 1
CUTOFF_MAX = GRID / (GRID - 1)  # the grid's last value (1.01): the class above it is never predicted
TUNED_KEYS = ("user_reg", "classes", "cutoffs")  # the "tuned" section of a saved model
SIM_USERS = 400  # simulated new users per probe count (enough for two cut-offs; keeps fit fast)
USER_REG = 0.5  # chosen on the groceries crowd (the development crowd) from USER_REGS


def best_cutoffs(truth: np.ndarray, predicted: np.ndarray, classes: Sequence[float]) -> tuple[tuple[float, ...], float]:
    """Cut-offs c_1 < ... < c_{m-1} on [0, 1] maximising the macro F-score of the classes when a
    prediction below c_1 is the first class, between c_1 and c_2 the second, and so on; with the
    score. Exhaustive over a grid of GRID values for two or three classes; ValueError otherwise."""
    classes = np.asarray(sorted(classes), dtype=float)
    m = len(classes)
    if m not in (2, 3):
        raise ValueError(f"cut-offs are searched for 2 or 3 classes, not {m}")
    label = np.searchsorted(classes, truth)
    cell = np.clip(np.floor(np.clip(predicted, 0, 1) * (GRID - 1)).astype(int), 0, GRID - 1)
    # counts[c, g]: ratings of class c whose prediction falls in grid cell g (cell g: [g, g+1) / (GRID-1)),
    # so "cells < g" is exactly "value < g / (GRID-1)", the rule `classify` applies to a cut-off.
    counts = np.zeros((m, GRID))
    np.add.at(counts, (label, cell), 1.0)
    below = np.concatenate([np.zeros((m, 1)), np.cumsum(counts, axis=1)], axis=1)  # below[:, g]: cells < g
    n_true = counts.sum(axis=1)

    def f(tp, n_pred, n):
        return np.where(tp > 0, 2 * tp / np.maximum(n_pred + n, 1e-12), 0.0)

    grid = np.arange(GRID + 1)
    if m == 2:
        tp0, tp1 = below[0], n_true[1] - below[1]
        pred0 = below.sum(axis=0)
        score = 0.5 * (f(tp0, pred0, n_true[0]) + f(tp1, len(truth) - pred0, n_true[1]))
        g = int(np.argmax(score))
        return (grid[g] / (GRID - 1),), float(score[g])
    lo, hi = np.meshgrid(grid, grid, indexing="ij")  # class 0 in cells < lo, class 2 in cells >= hi
    valid = hi > lo
    tp0 = below[0][lo]
    tp2 = n_true[2] - below[2][hi]
    tp1 = below[1][hi] - below[1][lo]
    total = below.sum(axis=0)
    pred0, pred2 = total[lo], len(truth) - total[hi]
    pred1 = len(truth) - pred0 - pred2
    score = (f(tp0, pred0, n_true[0]) + f(tp1, pred1, n_true[1]) + f(tp2, pred2, n_true[2])) / 3
    score = np.where(valid, score, -1.0)
    i, j = np.unravel_index(int(np.argmax(score)), score.shape)
    return (grid[i] / (GRID - 1), grid[j] / (GRID - 1)), float(score[i, j])


class TunedPreferenceModel(PreferenceModel):
    """`PreferenceModel` whose users are ridge-solved with a tuned `user_reg_` and whose predictions
    become rating classes by learned `cutoffs_` {probe count: cut-offs}; see the module docstring.

    `user_reg` fixes the user ridge (default USER_REG; None: chosen from `user_regs` by the simulated
    users' macro-F, five times the tuning cost); `probe_counts` the numbers of
    probes the cut-offs are learned for. Users of the fitted matrix keep the batch solution (the
    paper's objective); the user ridge applies to new users (`fit_new_user`, `predict_new_user`).
    """

    def __init__(self, k: int = 3, reg: float = 0.01, seed: int = 0, engine: str = "local",
                 tol: float = 1e-10, max_iter: int = 2000, user_reg: float | None = USER_REG,
                 user_regs: Sequence[float] = USER_REGS, probe_counts: Sequence[int] = PROBE_COUNTS):
        super().__init__(k=k, reg=reg, seed=seed, engine=engine, tol=tol, max_iter=max_iter)
        self.user_reg = user_reg
        self.user_regs = tuple(user_regs)
        self.probe_counts = tuple(probe_counts)

    def fit(self, ratings: Ratings) -> "TunedPreferenceModel":
        """Fit the paper's model, then learn the cut-offs (and, with user_reg=None, the user ridge) from
        simulated new users; returns self."""
        super().fit(ratings)
        self.classes_ = tuple(float(c) for c in np.unique(ratings.values))
        regs = (float(self.user_reg),) if self.user_reg is not None else self.user_regs
        if any(not r > 0 for r in regs):
            raise InputError(f"user_reg must be positive, got {regs}")
        sims = self._simulations(ratings)
        scores = {reg: [] for reg in regs}
        cutoffs = {reg: {} for reg in regs}
        if len(self.classes_) in (2, 3):
            for p, sim in sims.items():
                for reg in regs:
                    truth, pred = self._simulate(ratings, sim, reg)
                    cutoffs[reg][p], score = best_cutoffs(truth, pred, self.classes_)
                    scores[reg].append(score)
        self.user_reg_ = max(regs, key=lambda r: np.mean(scores[r]) if scores[r] else 0.0)
        self.cutoffs_ = cutoffs[self.user_reg_]
        return self

    def _simulations(self, ratings: Ratings) -> dict[int, tuple[np.ndarray, np.ndarray, np.ndarray]]:
        """{P: (probe indices (n, P), hidden indices, hidden owners)} into the ratings: up to
        `SIM_USERS` random users with more than P + 2 ratings show P random ratings as probes, the
        rest are hidden (seeded; the same users for every P where they have enough ratings)."""
        rng = np.random.default_rng([int(self.seed), 13])
        counts = np.bincount(ratings.cols, minlength=len(ratings.users))
        if not self.probe_counts:
            return {}
        users = rng.permutation(np.flatnonzero(counts > min(self.probe_counts) + 2))[:SIM_USERS]
        by_user = np.argsort(ratings.cols, kind="stable")
        starts = np.concatenate([[0], np.cumsum(counts)[:-1]])
        n = counts[users]
        owner = np.repeat(np.arange(len(users)), n)
        offset = np.arange(int(n.sum())) - np.repeat(np.cumsum(n) - n, n)
        flat = by_user[starts[users][owner] + offset]
        shuffled = flat[np.lexsort((rng.random(len(flat)), owner))]  # each user's ratings in random order
        first = np.cumsum(n) - n
        out = {}
        for p in self.probe_counts:
            keep = np.flatnonzero(n > p + 2)
            if len(keep) < 30:
                continue
            probe = shuffled[first[keep][:, None] + np.arange(p)[None, :]]
            extra = n[keep] - p
            who = np.repeat(np.arange(len(keep)), extra)
            at = np.arange(int(extra.sum())) - np.repeat(np.cumsum(extra) - extra, extra)
            out[p] = (probe, shuffled[first[keep][who] + p + at], who)
        return out

    def _simulate(self, ratings, sim, reg) -> tuple[np.ndarray, np.ndarray]:
        probe, hidden, owner = sim
        rows = ratings.rows[probe]
        x = np.empty(rows.shape + (self.k + 1,))
        x[..., 0] = 1.0
        x[..., 1:] = self.pair_factors_[rows]
        y = ratings.values[probe] - self.mu_ - self.pair_bias_[rows]
        a = np.einsum("npi,npj->nij", x, x)
        a[:, np.arange(self.k + 1), np.arange(self.k + 1)] += reg
        w = np.linalg.solve(a, np.einsum("npi,np->ni", x, y)[:, :, None])[:, :, 0]
        h = ratings.rows[hidden]
        pred = (self.mu_ + self.pair_bias_[h] + w[owner, 0]
                + np.einsum("rk,rk->r", self.pair_factors_[h], w[owner, 1:]))
        return ratings.values[hidden], np.clip(pred, 0.0, 1.0)

    def fit_new_user(self, probes: Mapping[tuple[str, str], float]) -> tuple[float, np.ndarray]:
        """(bias, factors) of a new user from probes with the tuned user ridge (pair parameters fixed)."""
        self._check_fitted()
        if not probes:
            raise InputError("no probe ratings for the new user")
        rows = self.pair_rows(probes.keys())
        values = np.fromiter((_probe_value(v) for v in probes.values()), dtype=np.float64, count=len(rows))
        x = np.empty((len(rows), self.k + 1))
        x[:, 0] = 1.0
        x[:, 1:] = self.pair_factors_[rows]
        a = x.T @ x
        a.flat[:: self.k + 2] += self.user_reg_
        w = np.linalg.solve(a, x.T @ (values - self.mu_ - self.pair_bias_[rows]))
        return float(w[0]), w[1:]

    def classify(self, values, classes=None, n_probes: int | None = None) -> np.ndarray:
        """Rating classes of predicted `values` by the cut-offs learned for the nearest probe count
        (`n_probes`, default 12; the smaller on a tie, see `cutoffs_for`); rounded to the nearest class when `classes` are not the ones the
        model was fitted on or no cut-offs could be learned."""
        self._check_fitted()
        values = np.asarray(values, dtype=float)
        classes = self.classes_ if classes is None else tuple(float(c) for c in sorted(classes))
        if classes != self.classes_ or not self.cutoffs_:
            c = np.asarray(classes)
            return c[np.abs(values[:, None] - c[None, :]).argmin(axis=1)]
        _, cuts = self.cutoffs_for(n_probes)
        return np.asarray(classes)[np.searchsorted(np.asarray(cuts), values, side="right")]

    @property
    def engine_kind(self) -> str:
        """"tuned": this is our engine (user ridge and learned cut-offs); "paper" for `PreferenceModel`."""
        return "tuned"

    def cutoffs_for(self, n_probes: int | None = None) -> tuple[int, tuple[float, ...]] | None:
        """(probe count, cut-offs) that `classify` uses for `n_probes` probes (default 12): those learned
        for the nearest probe count, the smaller on a tie; None when no cut-offs were learned."""
        self._check_fitted()
        if not self.cutoffs_:
            return None
        n = 12 if n_probes is None else int(n_probes)
        p = min(self.cutoffs_, key=lambda q: (abs(q - n), q))
        return p, tuple(self.cutoffs_[p])

    # -- persistence: the model JSON, version 2 (the paper's fields plus a "tuned" section) ----
    def _to_doc(self) -> dict:
        from tidyplan.preferences.model import TUNED_MODEL_VERSION

        doc = super()._to_doc()
        doc["version"] = TUNED_MODEL_VERSION
        doc["tuned"] = {
            "user_reg": float(self.user_reg_),
            "classes": [float(c) for c in self.classes_],
            "cutoffs": {str(int(p)): [float(c) for c in cuts] for p, cuts in sorted(self.cutoffs_.items())},
        }
        return doc

    @classmethod
    def _from_doc(cls, doc: dict) -> "TunedPreferenceModel":
        """The tuned model a version-2 document describes; ValueError names the bad field (tuned.*)."""
        if "tuned" not in doc:
            raise ValueError("missing key 'tuned' (a version 2 model carries the tuned engine's section)")
        user_reg, classes, cutoffs = _check_tuned(doc["tuned"])
        model = super()._from_doc({key: value for key, value in doc.items() if key != "tuned"})
        model.user_reg = model.user_reg_ = user_reg
        model.classes_ = classes
        model.cutoffs_ = cutoffs
        return model


def _number(value) -> bool:
    return type(value) in (int, float) and math.isfinite(value)


def _check_tuned(section) -> tuple[float, tuple[float, ...], dict[int, tuple[float, ...]]]:
    """(user_reg, classes, cutoffs) of a saved model's "tuned" section; ValueError names the bad field."""
    if not isinstance(section, dict):
        raise ValueError(f"tuned must be an object {{{', '.join(TUNED_KEYS)}}}, not {type(section).__name__}")
    unknown = sorted(set(section) - set(TUNED_KEYS))
    if unknown:
        raise ValueError(f"unknown key 'tuned.{unknown[0]}'")
    missing = [key for key in TUNED_KEYS if key not in section]
    if missing:
        raise ValueError(f"missing key 'tuned.{missing[0]}'")
    user_reg = section["user_reg"]
    if not _number(user_reg) or not user_reg > 0:
        raise ValueError(f"tuned.user_reg must be a finite number > 0, not {user_reg!r}")
    classes = section["classes"]
    if (not isinstance(classes, list) or not classes or not all(_number(c) for c in classes)
            or any(b <= a for a, b in zip(classes, classes[1:]))):
        raise ValueError(f"tuned.classes must be a non-empty list of increasing finite numbers, not {classes!r}")
    cutoffs = section["cutoffs"]
    if not isinstance(cutoffs, dict):
        raise ValueError(f"tuned.cutoffs must be an object {{probe count: [cut-offs]}}, not {cutoffs!r}")
    if cutoffs and len(classes) not in (2, 3):
        raise ValueError(f"tuned.cutoffs must be empty for {len(classes)} classes (cut-offs are learned for 2 or 3)")
    out = {}
    for key, cuts in cutoffs.items():
        if not (key.isascii() and key.isdigit() and key == str(int(key)) and int(key) >= 1):
            raise ValueError(f"tuned.cutoffs key {key!r} is not a probe count (a whole number >= 1)")
        field = f"tuned.cutoffs[{key!r}]"
        if not isinstance(cuts, list) or len(cuts) != len(classes) - 1 or not all(_number(c) for c in cuts):
            raise ValueError(f"{field} must be a list of {len(classes) - 1} finite numbers, not {cuts!r}")
        if any(not 0 <= c <= CUTOFF_MAX for c in cuts):
            raise ValueError(f"{field} = {cuts!r} lies outside [0, {CUTOFF_MAX:g}]")
        if any(b <= a for a, b in zip(cuts, cuts[1:])):
            raise ValueError(f"{field} = {cuts!r} does not increase")
        out[int(key)] = tuple(float(c) for c in cuts)
    return float(user_reg), tuple(float(c) for c in classes), out


def rating_classes(model: PreferenceModel, values, n_probes: int | None = None) -> np.ndarray:
    """A new user's predicted `values` as rating classes 0 / 0.5 / 1: by a tuned model's cut-offs for
    the nearest learned probe count to `n_probes` (`TunedPreferenceModel.classify`), by the paper's
    rounding to the nearest of 0, 0.5, 1 for the paper's model."""
    values = np.asarray(values, dtype=float)
    if isinstance(model, TunedPreferenceModel):
        return model.classify(values, None, n_probes)
    return np.round(values * 2) / 2
