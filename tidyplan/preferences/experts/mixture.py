"""The mixture of experts: confidence w = exp(-e) from leave-one-out on the user's own ratings."""

from __future__ import annotations

import numpy as np

from tidyplan.preferences.experts.expert import Expert, expert_predictions


def ratings_matrix(known: dict[tuple[str, str], float], objects: list[str]) -> np.ndarray:
    """A symmetric n x n matrix of `known` ratings over `objects` (NaN where unknown)."""
    index = {o: i for i, o in enumerate(objects)}
    R = np.full((len(objects), len(objects)), np.nan)
    for (a, b), r in known.items():
        i, j = index[a], index[b]
        R[i, j] = R[j, i] = float(r)
    return R


class MixtureOfExperts:
    """Predict a user's ratings of pairs nobody rated from the user's known ratings and `experts`.

    `fit(known, objects)` sets `objects_`, `similarities_` (one n x n per expert), `errors_` (mean
    absolute leave-one-out error per expert, NaN if it predicted nothing), `weights_` (exp(-e),
    zeroed below `confidence_threshold`) and returns self.

    `temperature` 1 mixes with the paper's w = exp(-e); below 1 (beyond the paper) the experts that pass
    the threshold are mixed with w ** (1 / temperature) = exp(-e / temperature), so the most accurate
    one dominates. `weights_` are always the paper's w, thresholded. With `keep_best` (beyond the
    paper) the expert with the smallest error keeps its w when all fall below the threshold, so
    that the mixture still says something.
    """

    # 0.4: floor on WUP (depths in edges, root 0: stricter than with root 1); 0.6: floor on an expert's
    # confidence w = exp(-error), whose error comes from those WUP values, so it moves with the convention too.
    def __init__(self, experts: list[Expert], confidence_threshold: float = 0.6, min_similarity: float = 0.4,
                 temperature: float = 1.0, keep_best: bool = False):
        self.experts = list(experts)
        self.confidence_threshold = confidence_threshold
        self.min_similarity = min_similarity
        self.temperature = temperature
        self.keep_best = keep_best

    def fit(self, known: dict[tuple[str, str], float], objects=(), extra_pairs=None) -> "MixtureOfExperts":
        """Learn the confidences from `known`; `objects` are the ones to predict for. With
        `extra_pairs`, similarities are computed only where the equations can use them (a pair with
        an object that has ratings) and for these pairs; otherwise for every pair."""
        objs = sorted({o for p in known for o in p} | set(objects))
        self.objects_ = objs
        self.index_ = {o: i for i, o in enumerate(objs)}
        self.ratings_ = ratings_matrix(known, objs)
        needed = None
        if extra_pairs is not None:
            rated = ~np.all(np.isnan(self.ratings_), axis=1)
            needed = rated[:, None] | rated[None, :]
            for a, b in extra_pairs:
                i, j = self.index_[a], self.index_[b]
                needed[i, j] = needed[j, i] = True
        self.similarities_ = [e.similarity_matrix(objs, needed) for e in self.experts]
        self.predictions_ = [expert_predictions(S, self.ratings_, self.min_similarity)
                             for S in self.similarities_]
        known_mask = ~np.isnan(self.ratings_)
        errors, weights = [], []
        for P in self.predictions_:
            usable = known_mask & ~np.isnan(P)
            if not usable.any():
                errors.append(np.nan)
                weights.append(0.0)
                continue
            e = float(np.mean(np.abs(np.clip(P[usable], 0.0, 1.0) - self.ratings_[usable])))
            w = float(np.exp(-e))
            errors.append(e)
            weights.append(w if w >= self.confidence_threshold else 0.0)
        self.errors_ = np.array(errors)
        self.weights_ = np.array(weights)
        if self.keep_best and not self.weights_.any() and not np.all(np.isnan(self.errors_)):
            best = int(np.nanargmin(self.errors_))
            self.weights_[best] = float(np.exp(-self.errors_[best]))
        self.mixing_weights_ = self.weights_ ** (1.0 / self.temperature)
        return self

    def _ij(self, pairs):
        return (np.array([self.index_[a] for a, _ in pairs], dtype=int),
                np.array([self.index_[b] for _, b in pairs], dtype=int))

    def predict_experts(self, pairs) -> np.ndarray:
        """(n_experts, n_pairs) expert ratings, NaN where an expert abstains (not clipped)."""
        i, j = self._ij(pairs)
        return np.array([P[i, j] for P in self.predictions_]).reshape(len(self.experts), len(pairs))

    def predict(self, pairs) -> np.ndarray:
        """Mixture ratings in [0, 1] for `pairs` (objects given to `fit`); NaN where all abstain."""
        P = self.predict_experts(pairs)
        w = np.where(np.isnan(P), 0.0, self.mixing_weights_[:, None])
        total = w.sum(axis=0)
        with np.errstate(invalid="ignore", divide="ignore"):
            out = (w * np.nan_to_num(P)).sum(axis=0) / total
        out[total <= 0] = np.nan
        return np.clip(out, 0.0, 1.0)

    def similarity(self, pairs, weights=None) -> np.ndarray:
        """The confidence-weighted mean of the experts' similarities (NaN where none grounds both);
        `weights` (one per expert) replaces the confidences."""
        i, j = self._ij(pairs)
        S = np.array([Sx[i, j] for Sx in self.similarities_]).reshape(len(self.experts), len(pairs))
        weights = self.mixing_weights_ if weights is None else np.asarray(weights, dtype=float)
        w = np.where(np.isnan(S), 0.0, weights[:, None])
        total = w.sum(axis=0)
        with np.errstate(invalid="ignore", divide="ignore"):
            out = (w * np.nan_to_num(S)).sum(axis=0) / total
        out[total <= 0] = np.nan
        return out

    def baseline(self, pairs, expert: int) -> np.ndarray:
        """E': the expert's similarity alone as the rating (NaN where a name does not ground)."""
        i, j = self._ij(pairs)
        return self.similarities_[expert][i, j]
