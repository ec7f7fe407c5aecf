"""Choosing K and lambda by cross-validation over users, judged on held-out users' hidden ratings."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Iterable, Sequence, TextIO

import numpy as np

from tidyplan.errors import InputError
from tidyplan.preferences.model import PreferenceModel
from tidyplan.preferences.ratings import Ratings

DEFAULT = (3, 0.01)  # the paper's K and lambda
KS = (1, 2, 3, 4, 6, 9)
REGS = (0.001, 0.01, 0.1, 0.3, 1.0, 3.0)
RATING_CLASSES = (0.0, 0.5, 1.0)


@dataclass(frozen=True)
class Score:
    """How well (k, reg) predicts held-out users' hidden ratings from `n_probes` random probes each.

    rmse of the predictions in [0, 1]; error the mean absolute error after rounding to the rating
    classes (the paper's prediction error); macro_f the F-score averaged over classes; n ratings.
    """

    k: int
    reg: float
    rmse: float
    error: float
    macro_f: float
    n: int


@dataclass(frozen=True)
class SelectionReport:
    """The cross-validation table, its best (k, reg), and best vs the paper's defaults on test users."""

    scores: tuple[Score, ...]
    best: Score
    test_best: Score
    test_default: Score
    folds: int
    n_probes: int
    n_train_users: int
    n_test_users: int

    @property
    def beats_default(self) -> bool:
        """True when the selected (k, reg) has a lower held-out RMSE than K=3, lambda=0.01."""
        return self.test_best.rmse < self.test_default.rmse


def macro_f(truth: np.ndarray, predicted: np.ndarray, classes: Sequence[float] = RATING_CLASSES) -> float:
    """F-score averaged over the classes that occur in truth or prediction (rounded predictions)."""
    fs = []
    for c in classes:
        tp = np.sum((predicted == c) & (truth == c))
        n_pred, n_true = np.sum(predicted == c), np.sum(truth == c)
        if n_pred == 0 and n_true == 0:
            continue
        p = tp / n_pred if n_pred else 0.0
        r = tp / n_true if n_true else 0.0
        fs.append(2 * p * r / (p + r) if p + r else 0.0)
    return float(np.mean(fs)) if fs else float("nan")


def round_to_classes(values: np.ndarray, classes: Sequence[float] = RATING_CLASSES) -> np.ndarray:
    """Each value rounded to the nearest rating class."""
    c = np.asarray(classes, dtype=float)
    return c[np.abs(np.asarray(values)[:, None] - c[None, :]).argmin(axis=1)]


def held_out_score(ratings: Ratings, train_users: Sequence[str], test_users: Sequence[str], k: int, reg: float,
                   n_probes: int = 12, seed: int = 0) -> Score:
    """Fit on `train_users`; each test user shows `n_probes` random ratings, the rest are predicted."""
    model = PreferenceModel(k=k, reg=reg, seed=seed).fit(ratings.subset_users(train_users))
    rng = np.random.default_rng(seed)
    truth, pred = [], []
    for user in test_users:
        known = [(p, v) for p, v in sorted(ratings.user_ratings(user).items()) if model.knows(p)]
        if len(known) <= n_probes:
            continue
        chosen = set(rng.choice(len(known), n_probes, replace=False).tolist())
        probes = {known[i][0]: known[i][1] for i in chosen}
        hidden = [known[i] for i in range(len(known)) if i not in chosen]
        pred.append(model.predict_new_user(probes, [p for p, _ in hidden]))
        truth.append([v for _, v in hidden])
    if not truth:
        raise InputError(f"no test user has more than {n_probes} ratings on pairs the training users rated")
    t, p = np.concatenate([np.asarray(x, dtype=float) for x in truth]), np.concatenate(pred)
    rounded = round_to_classes(p)
    return Score(int(k), float(reg), float(np.sqrt(np.mean((p - t) ** 2))), float(np.mean(np.abs(rounded - t))),
                 macro_f(t, rounded), int(t.size))


def _mean(scores: list[Score]) -> Score:
    n = sum(s.n for s in scores)
    w = [s.n / n for s in scores]
    return Score(scores[0].k, scores[0].reg, float(np.sqrt(sum(wi * s.rmse ** 2 for wi, s in zip(w, scores)))),
                 float(sum(wi * s.error for wi, s in zip(w, scores))),
                 float(sum(wi * s.macro_f for wi, s in zip(w, scores))), n)


def cross_validate(ratings: Ratings, users: Sequence[str] | None = None, ks: Iterable[int] = KS,
                   regs: Iterable[float] = REGS, folds: int = 4, n_probes: int = 12, seed: int = 0,
                   progress: TextIO | None = None) -> list[Score]:
    """Scores of every (k, reg) pooled over `folds` folds of `users` (default: all), seeded."""
    users = list(ratings.users if users is None else users)
    if folds < 2 or len(users) < folds:
        raise InputError(f"cross-validation needs at least 2 folds and a user per fold ({len(users)} users, "
                         f"{folds} folds)")
    order = np.random.default_rng(seed).permutation(len(users))
    parts = [[users[i] for i in order[f::folds]] for f in range(folds)]
    grid = [(int(k), float(r)) for k in ks for r in regs]
    out = []
    for n, (k, reg) in enumerate(grid, 1):
        per_fold = []
        for f in range(folds):
            train = [u for g, part in enumerate(parts) if g != f for u in part]
            per_fold.append(held_out_score(ratings, train, parts[f], k, reg, n_probes, seed + f))
        out.append(_mean(per_fold))
        if progress is not None:
            s = out[-1]
            print(f"[select {n}/{len(grid)}] K={k} lambda={reg:g}: held-out RMSE {s.rmse:.4f}, "
                  f"error {s.error:.4f}, macro-F {s.macro_f:.3f}", file=progress, flush=True)
    return out


def compare_with_defaults(ratings: Ratings, ks: Iterable[int] = KS, regs: Iterable[float] = REGS, folds: int = 4,
                          n_probes: int = 12, test_fraction: float = 0.2, seed: int = 0,
                          progress: TextIO | None = None) -> SelectionReport:
    """Select (k, reg) by cross-validation on most users, then compare it with K=3, lambda=0.01 on the rest.

    The test users never take part in the selection, so the comparison is fair; both models are fitted
    on all selection users and judged by the same random probes of the test users.
    """
    users = list(ratings.users)
    order = np.random.default_rng([seed, 1]).permutation(len(users))
    n_test = max(1, int(round(test_fraction * len(users))))
    test = [users[i] for i in order[:n_test]]
    train = [users[i] for i in order[n_test:]]
    scores = cross_validate(ratings, train, ks, regs, folds, n_probes, seed, progress)
    best = min(scores, key=lambda s: (s.rmse, s.k, s.reg))
    test_best = held_out_score(ratings, train, test, best.k, best.reg, n_probes, seed + 99)
    test_default = held_out_score(ratings, train, test, *DEFAULT, n_probes, seed + 99)
    return SelectionReport(tuple(scores), best, test_best, test_default, folds, n_probes, len(train), len(test))


def format_report(report: SelectionReport) -> str:
    """The selection table and the verdict on the test users, as text."""
    lines = [f"cross-validation over {report.n_train_users} users ({report.folds} folds, {report.n_probes} random "
             f"probes per held-out user, the rest of her ratings predicted)",
             f"{'K':>3} {'lambda':>8} {'RMSE':>8} {'error':>8} {'macro-F':>8}"]
    for s in report.scores:
        mark = "  <- best" if (s.k, s.reg) == (report.best.k, report.best.reg) else (
            "  (paper)" if (s.k, s.reg) == DEFAULT else "")
        lines.append(f"{s.k:>3} {s.reg:>8g} {s.rmse:>8.4f} {s.error:>8.4f} {s.macro_f:>8.3f}{mark}")
    b, d = report.test_best, report.test_default
    lines.append(f"on {report.n_test_users} test users never used for selection ({b.n} hidden ratings):")
    lines.append(f"  selected K={b.k} lambda={b.reg:g}: RMSE {b.rmse:.4f}, error {b.error:.4f}, macro-F {b.macro_f:.3f}")
    lines.append(f"  paper    K={d.k} lambda={d.reg:g}: RMSE {d.rmse:.4f}, error {d.error:.4f}, macro-F {d.macro_f:.3f}")
    verdict = "beats" if report.beats_default else "does not beat"
    lines.append(f"  the selected setting {verdict} the paper's defaults on held-out users "
                 f"(RMSE {b.rmse - d.rmse:+.4f})")
    return "\n".join(lines)


