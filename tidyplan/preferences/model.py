"""Biased matrix factorisation of the ratings (the paper's Sec. III-B) and new users from probes (III-C)."""

from __future__ import annotations

import json
import math
import os
from dataclasses import dataclass
from typing import Callable, Iterable, Mapping

import numpy as np

from tidyplan.atomic import atomic_write_text
from tidyplan.errors import InputError, UnknownObjectError
from tidyplan.preferences.ratings import Pair, Ratings, pair_key, parse_rating

MODEL_FORMAT = "tidyplan.preference_model"
MODEL_VERSION = 1  # the paper's model; what `PreferenceModel.save` writes (older tidyplan reads it)
TUNED_MODEL_VERSION = 2  # version 1 plus a "tuned" section (tidyplan.preferences.tuned); loads as TunedPreferenceModel
MAX_K = 50  # latent dimensions: the paper uses 3, our experiments at most 15; more only burns time
_MODEL_KEYS = {"format", "version", "k", "reg", "seed", "engine", "mu", "pairs", "users", "pair_bias",
               "user_bias", "pair_factors", "user_factors"}


@dataclass(frozen=True)
class ModelArrays:
    """The learned parameters, aligned with `pairs` and `users`: what every fit engine returns.

    `mu` is the global mean, `pair_bias` (M,), `user_bias` (N,), `pair_factors` S^T (M, K),
    `user_factors` T^T (N, K); `reg` is the lambda they were fitted with.
    """

    pairs: tuple[Pair, ...]
    users: tuple[str, ...]
    mu: float
    pair_bias: np.ndarray
    user_bias: np.ndarray
    pair_factors: np.ndarray
    user_factors: np.ndarray
    reg: float = 0.01

    def __post_init__(self):
        m, n = len(self.pairs), len(self.users)
        if self.pair_factors.ndim != 2 or self.user_factors.ndim != 2:
            raise ValueError("factors must be 2-d (rows x K)")
        k = self.pair_factors.shape[1]
        if (self.pair_bias.shape != (m,) or self.user_bias.shape != (n,)
                or self.pair_factors.shape != (m, k) or self.user_factors.shape != (n, k)):
            raise ValueError(f"array shapes do not match {m} pairs, {n} users and K={k}")


def _aligned(arrays: ModelArrays, ratings: Ratings) -> tuple[np.ndarray, np.ndarray]:
    """Row/column indices into `arrays` of each known rating in `ratings`."""
    if tuple(ratings.pairs) == tuple(arrays.pairs):
        rows = ratings.rows
    else:
        index = {p: i for i, p in enumerate(arrays.pairs)}
        missing = [p for p in ratings.pairs if p not in index]
        if missing:
            raise UnknownObjectError(f"pair {missing[0]} is not in the model ({len(missing)} unknown pairs)")
        rows = np.array([index[p] for p in ratings.pairs], dtype=np.int64)[ratings.rows]
    if tuple(ratings.users) == tuple(arrays.users):
        cols = ratings.cols
    else:
        index = {u: j for j, u in enumerate(arrays.users)}
        missing = [u for u in ratings.users if u not in index]
        if missing:
            raise UnknownObjectError(f"user {missing[0]!r} is not in the model ({len(missing)} unknown users)")
        cols = np.array([index[u] for u in ratings.users], dtype=np.int64)[ratings.cols]
    return rows, cols


def objective(model_arrays, ratings: Ratings, reg: float | None = None) -> float:
    """The paper's batch loss (its eq. 7) of the parameters on the known ratings; lower is better.

    Read literally, the lambda/2 term sits inside the double sum over known ratings r_ij:

        L = sum_{(i,j) known} [ e_ij^2 + reg/2 * (b_i^2 + b_j^2 + |s_i|^2 + |t_j|^2) ]
          = sum e_ij^2 + reg/2 * ( sum_i n_i (b_i^2 + |s_i|^2) + sum_j n_j (b_j^2 + |t_j|^2) )

    with e_ij = r_ij - (mu + b_i + b_j + s_i . t_j), n_i the number of ratings of pair i and n_j of
    user j. So each parameter is regularised once per rating it takes part in (a frequency-weighted
    ridge). mu is the mean rating (the paper computes it, it is not optimised) and is not regularised.
    `model_arrays` is a ModelArrays or a fitted PreferenceModel; `reg` defaults to the one it carries.
    Pairs or users of `ratings` the parameters do not know raise UnknownObjectError.
    """
    arrays = model_arrays.to_arrays() if hasattr(model_arrays, "to_arrays") else model_arrays
    lam = arrays.reg if reg is None else float(reg)
    rows, cols = _aligned(arrays, ratings)
    S, T = arrays.pair_factors, arrays.user_factors
    err = ratings.values - (arrays.mu + arrays.pair_bias[rows] + arrays.user_bias[cols]
                            + np.einsum("rk,rk->r", S[rows], T[cols]))
    n_pair = np.bincount(rows, minlength=len(arrays.pairs))
    n_user = np.bincount(cols, minlength=len(arrays.users))
    penalty = (n_pair @ (arrays.pair_bias ** 2 + np.einsum("ik,ik->i", S, S))
               + n_user @ (arrays.user_bias ** 2 + np.einsum("jk,jk->j", T, T)))
    return float(err @ err + 0.5 * lam * penalty)


def rmse(model_arrays, ratings: Ratings) -> float:
    """Root mean square error of the (unclipped) predictions on the known `ratings` (the paper's RMSE)."""
    arrays = model_arrays.to_arrays() if hasattr(model_arrays, "to_arrays") else model_arrays
    rows, cols = _aligned(arrays, ratings)
    pred = (arrays.mu + arrays.pair_bias[rows] + arrays.user_bias[cols]
            + np.einsum("rk,rk->r", arrays.pair_factors[rows], arrays.user_factors[cols]))
    return float(np.sqrt(np.mean((ratings.values - pred) ** 2)))


def solve_new_user(pair_bias: np.ndarray, pair_factors: np.ndarray, mu: float, values: np.ndarray,
                   reg: float) -> tuple[float, np.ndarray]:
    """Exact minimiser of the paper's new-user problem (its eq. 9) for probes on rows of the pair arrays.

    The equation regularises once, not per probe:
        min_{b_j, t_j} sum_i (r_ij - mu - b_i - b_j - s_i . t_j)^2 + reg/2 (b_j^2 + |t_j|^2),
    a ridge regression on the design [1, s_i], solved by its normal equations.
    """
    x = np.empty((pair_factors.shape[0], pair_factors.shape[1] + 1))
    x[:, 0] = 1.0
    x[:, 1:] = pair_factors
    a = x.T @ x
    a.flat[:: a.shape[0] + 1] += 0.5 * reg
    b = x.T @ (values - mu - pair_bias)
    try:
        w = np.linalg.solve(a, b)
    except np.linalg.LinAlgError:  # reg = 0 and fewer independent probes than K + 1: the least-norm minimiser
        w = np.linalg.lstsq(x, values - mu - pair_bias, rcond=None)[0]
    return float(w[0]), w[1:]


def _probe_value(v) -> float:
    if type(v) is float and math.isfinite(v):
        return v
    if isinstance(v, str):
        return parse_rating(v)
    try:
        value = float(v)
    except (TypeError, ValueError):
        raise InputError(f"unknown rating {v!r}") from None
    if not math.isfinite(value):
        raise InputError(f"unknown rating {v!r} (not a finite number)")
    return value


class PreferenceModel:
    """Biased matrix factorisation r_ij ~ mu + b_i + b_j + s_i . t_j of pair x user ratings.

    `k` latent dimensions, `reg` the paper's lambda, `seed` for the random initialisation, `engine`
    a name in `tidyplan.preferences.engines.ENGINES` ("local": exact alternating ridge solves).
    """

    def __init__(self, k: int = 3, reg: float = 0.01, seed: int = 0, engine: str = "local",
                 tol: float = 1e-10, max_iter: int = 2000):
        self.k = k
        self.reg = reg
        self.seed = seed
        self.engine = engine
        self.tol = tol
        self.max_iter = max_iter

    # -- fitting ------------------------------------------------------------------------------
    def fit(self, ratings: Ratings) -> "PreferenceModel":
        """Learn all biases and factors from `ratings`; returns self. Sets `loss_` and `n_iter_`."""
        from tidyplan.preferences.engines import get_engine

        if not 1 <= int(self.k) <= MAX_K:
            raise InputError(f"k must be between 1 and {MAX_K}, got {self.k!r}")
        if not 0 <= float(self.reg) < math.inf:
            raise InputError(f"reg must be a finite number >= 0, got {self.reg!r}")
        if isinstance(self.seed, (int, np.integer)) and self.seed < 0:
            raise InputError(f"seed must be >= 0, got {self.seed!r}")
        result = get_engine(self.engine)(ratings, k=int(self.k), reg=float(self.reg), seed=self.seed,
                                         tol=float(self.tol), max_iter=int(self.max_iter))
        self._set_arrays(result.arrays)
        self.n_iter_ = result.n_iter
        self.converged_ = result.converged
        self.loss_ = result.loss if result.loss is not None else objective(result.arrays, ratings)
        return self

    def _set_arrays(self, arrays: ModelArrays) -> None:
        self.mu_ = float(arrays.mu)
        self.pair_bias_ = np.asarray(arrays.pair_bias, dtype=np.float64)
        self.user_bias_ = np.asarray(arrays.user_bias, dtype=np.float64)
        self.pair_factors_ = np.asarray(arrays.pair_factors, dtype=np.float64)
        self.user_factors_ = np.asarray(arrays.user_factors, dtype=np.float64)
        self.pairs_ = [tuple(p) for p in arrays.pairs]
        self.users_ = list(arrays.users)
        self.pair_index_ = {p: i for i, p in enumerate(self.pairs_)}
        self.user_index_ = {u: j for j, u in enumerate(self.users_)}
        self.k = self.pair_factors_.shape[1]
        self.reg = float(arrays.reg)

    @classmethod
    def from_arrays(cls, *, pairs, users, mu, pair_bias, user_bias, pair_factors, user_factors,
                    reg: float = 0.01, seed: int = 0, engine: str = "local") -> "PreferenceModel":
        """A fitted model from given parameters (e.g. computed by another engine); ValueError on bad shapes."""
        arrays = ModelArrays(
            pairs=tuple(pair_key(*p) for p in pairs), users=tuple(str(u) for u in users), mu=float(mu),
            pair_bias=np.asarray(pair_bias, dtype=np.float64), user_bias=np.asarray(user_bias, dtype=np.float64),
            pair_factors=np.asarray(pair_factors, dtype=np.float64),
            user_factors=np.asarray(user_factors, dtype=np.float64), reg=float(reg))
        model = cls(k=arrays.pair_factors.shape[1], reg=reg, seed=seed, engine=engine)
        model._set_arrays(arrays)
        model.n_iter_, model.converged_, model.loss_ = 0, True, float("nan")
        return model

    def to_arrays(self) -> ModelArrays:
        """The fitted parameters as a ModelArrays (shares the arrays, does not copy them)."""
        self._check_fitted()
        return ModelArrays(tuple(self.pairs_), tuple(self.users_), self.mu_, self.pair_bias_, self.user_bias_,
                           self.pair_factors_, self.user_factors_, self.reg)

    def _check_fitted(self) -> None:
        if not hasattr(self, "pair_factors_"):
            raise RuntimeError("PreferenceModel is not fitted yet; call fit(ratings) first")

    # -- lookups ------------------------------------------------------------------------------
    def pair_rows(self, pairs: Iterable[tuple[str, str]]) -> np.ndarray:
        """Row indices of `pairs` (any order inside a pair); UnknownObjectError names an unknown one."""
        self._check_fitted()
        index = self.pair_index_
        out = []
        for p in pairs:
            key = p if p in index else pair_key(*p)
            try:
                out.append(index[key])
            except KeyError:
                raise UnknownObjectError(f"no user rated the pair {key}; the model cannot predict it") from None
        return np.asarray(out, dtype=np.int64)

    def knows(self, pair: tuple[str, str]) -> bool:
        """True when `pair` has a row in the model (someone rated it)."""
        self._check_fitted()
        return pair in self.pair_index_ or pair_key(*pair) in self.pair_index_

    @property
    def objects_(self) -> list[str]:
        """Sorted names of the objects that occur in some known pair."""
        self._check_fitted()
        return sorted({o for p in self.pairs_ for o in p})

    def split_known(self, probes: Mapping[tuple[str, str], float]) -> tuple[dict[Pair, float], dict[Pair, float]]:
        """Probes split into (on pairs the model knows, on pairs it does not)."""
        known, unknown = {}, {}
        for p, v in probes.items():
            key = pair_key(*p)
            (known if key in self.pair_index_ else unknown)[key] = v
        return known, unknown

    # -- prediction ---------------------------------------------------------------------------
    def _predict_rows(self, rows: np.ndarray, bias: float, factors: np.ndarray, clip: bool) -> np.ndarray:
        # a row-wise sum, not a matrix product: BLAS blocks a product by the batch's size, so a pair's
        # prediction would change in its last bits with how many pairs are asked at once
        pred = self.mu_ + self.pair_bias_[rows] + bias + (self.pair_factors_[rows] * factors).sum(axis=1)
        return np.clip(pred, 0.0, 1.0) if clip else pred

    def predict(self, user: str, pairs: Iterable[tuple[str, str]], *, clip: bool = True) -> np.ndarray:
        """Predicted ratings of a known `user` for `pairs`, clipped to [0, 1]; UnknownObjectError if unknown."""
        self._check_fitted()
        try:
            j = self.user_index_[user]
        except KeyError:
            raise UnknownObjectError(f"unknown user {user!r}; use predict_new_user for a new one") from None
        return self._predict_rows(self.pair_rows(pairs), self.user_bias_[j], self.user_factors_[j], clip)

    def fit_new_user(self, probes: Mapping[tuple[str, str], float]) -> tuple[float, np.ndarray]:
        """(bias, factors) of a new user from probe ratings, pair biases and factors fixed (exact solve).

        Ratings are numbers (normally 0..1; continuous values such as expert predictions are fine) or
        the words no/maybe/yes. Raises InputError for no probes or a bad rating, UnknownObjectError for
        a pair nobody rated (use `split_known` first to set such probes aside).
        """
        self._check_fitted()
        if not probes:
            raise InputError("no probe ratings for the new user")
        rows = self.pair_rows(probes.keys())
        values = np.fromiter((_probe_value(v) for v in probes.values()), dtype=np.float64, count=len(rows))
        return solve_new_user(self.pair_bias_[rows], self.pair_factors_[rows], self.mu_, values, self.reg)

    def predict_new_user(self, probes: Mapping[tuple[str, str], float], pairs: Iterable[tuple[str, str]],
                         *, clip: bool = True) -> np.ndarray:
        """Predicted ratings in [0, 1] for `pairs` of a new user known only by `probes` {pair: rating}."""
        bias, factors = self.fit_new_user(probes)
        return self._predict_rows(self.pair_rows(pairs), bias, factors, clip)

    def rating_function(self, probes: Mapping[tuple[str, str], float],
                        fallback: Callable[[str, str], float] | None = None, *,
                        prior_for_unrated: bool = False) -> Callable[[str, str], float]:
        """rating(a, b) for a new user known by `probes`: the probe where known, else the prediction.

        The user's bias and factors come from the probes on pairs the model knows (with none, the
        user is average: bias and factors zero). A pair nobody rated goes to `fallback(a, b)` (e.g.
        the experts); else, with `prior_for_unrated` and both objects known to the model, to the
        model's prior mu + b_j (zero pair bias and factors: what the regulariser gives a row without
        ratings); else it raises UnknownObjectError. `rating.unrated` lists the pairs given the prior.
        """
        self._check_fitted()
        given = {pair_key(*p): _probe_value(v) for p, v in probes.items()}
        known = {p: v for p, v in given.items() if p in self.pair_index_}
        if known:
            bias, factors = self.fit_new_user(known)
        else:
            bias, factors = 0.0, np.zeros(self.k)
        predicted = np.clip(self.mu_ + self.pair_bias_ + bias + self.pair_factors_ @ factors, 0.0, 1.0)
        index = self.pair_index_
        objects = set(self.objects_) if prior_for_unrated else set()
        prior = float(np.clip(self.mu_ + bias, 0.0, 1.0))
        unrated: set[Pair] = set()

        def rating(a: str, b: str) -> float:
            key = pair_key(a, b)
            if key in given:
                return given[key]
            i = index.get(key)
            if i is not None:
                return float(predicted[i])
            if fallback is not None:
                return float(fallback(a, b))
            if prior_for_unrated and key[0] in objects and key[1] in objects:
                unrated.add(key)
                return prior
            raise UnknownObjectError(f"no user rated the pair {key}; the model cannot predict it")

        rating.unrated = unrated
        return rating

    # -- persistence (JSON, never pickle) -----------------------------------------------------
    def save(self, path: str | os.PathLike) -> None:
        """Write the fitted model as JSON, atomically; floats round-trip exactly."""
        atomic_write_text(path, json.dumps(self._to_doc(), separators=(",", ":")) + "\n")

    def _to_doc(self) -> dict:
        """The JSON document `save` writes (format version 1: the paper's parameters)."""
        self._check_fitted()
        return {
            "format": MODEL_FORMAT, "version": MODEL_VERSION,
            "k": int(self.k), "reg": float(self.reg), "seed": self.seed, "engine": self.engine,
            "mu": self.mu_, "pairs": [list(p) for p in self.pairs_], "users": self.users_,
            "pair_bias": self.pair_bias_.tolist(), "user_bias": self.user_bias_.tolist(),
            "pair_factors": self.pair_factors_.tolist(), "user_factors": self.user_factors_.tolist(),
        }

    @classmethod
    def load(cls, path: str | os.PathLike) -> "PreferenceModel":
        """Read a model written by `save`; InputError names the file and what is wrong.

        A file of version 1 is the paper's model and loads as `PreferenceModel`; a file of version 2
        (written by `TunedPreferenceModel.save`, `tidyplan fit --tuned`) carries a "tuned" section and
        loads as `TunedPreferenceModel`, also through `PreferenceModel.load`. Asked of
        `TunedPreferenceModel.load`, a version-1 file is an InputError (it has no cut-offs).
        """
        from tidyplan.inputs import load_json
        from tidyplan.preferences.tuned import TunedPreferenceModel

        path = os.fspath(path)
        doc = load_json(path, what="model file")
        if not isinstance(doc, dict) or doc.get("format") != MODEL_FORMAT:
            raise InputError(f"not a tidyplan model (format is not {MODEL_FORMAT!r})", path=path)
        version = doc.get("version")
        if type(version) is not int or version not in (MODEL_VERSION, TUNED_MODEL_VERSION):
            raise InputError(f"unsupported model version {version!r}", path=path)
        target = cls
        if version == TUNED_MODEL_VERSION:
            if not issubclass(TunedPreferenceModel, cls):
                raise InputError(f"a tuned model (version {version}) cannot load as {cls.__name__}", path=path)
            target = TunedPreferenceModel
        elif issubclass(cls, TunedPreferenceModel):
            raise InputError("the paper's model (version 1, no cut-offs), not a tuned one; "
                             "fit one with `tidyplan fit --tuned` or load it with PreferenceModel.load", path=path)
        try:
            return target._from_doc(doc)
        except (KeyError, TypeError, ValueError) as exc:  # InputError is a ValueError too
            raise InputError(f"corrupt model: {exc}", path=path) from None

    @property
    def engine_kind(self) -> str:
        """"paper" for the paper's model (rounding to the nearest class), "tuned" for ours."""
        return "paper"

    @classmethod
    def _from_doc(cls, doc: dict) -> "PreferenceModel":
        """The model a `save` document describes, every field checked; ValueError says what is wrong."""
        unknown = sorted(set(doc) - _MODEL_KEYS)
        if unknown:
            raise ValueError(f"unknown key {unknown[0]!r}")
        missing = sorted(_MODEL_KEYS - {"seed", "engine"} - set(doc))
        if missing:
            raise ValueError(f"missing key {missing[0]!r}")
        k, reg, mu = doc["k"], doc["reg"], doc["mu"]
        if type(k) is not int or not 1 <= k <= MAX_K:
            raise ValueError(f"k must be a whole number 1..{MAX_K}, not {k!r}")
        if type(reg) not in (int, float) or not 0 <= reg < math.inf:
            raise ValueError(f"reg must be a finite number >= 0, not {reg!r}")
        if type(mu) not in (int, float):
            raise ValueError(f"mu must be a number, not {mu!r}")
        seed = doc.get("seed", 0)
        if seed is not None and (type(seed) is not int or seed < 0):
            raise ValueError(f"seed must be a whole number >= 0, not {seed!r}")
        engine = doc.get("engine", "local")
        if not isinstance(engine, str):
            raise ValueError(f"engine must be a name, not {engine!r}")
        pairs, users = doc["pairs"], doc["users"]
        if not isinstance(pairs, list) or not all(isinstance(p, list) and len(p) == 2 for p in pairs):
            raise ValueError("pairs must be a list of [object_a, object_b]")
        if not isinstance(users, list) or not all(isinstance(u, str) for u in users):
            raise ValueError("users must be a list of names")
        keys = [pair_key(*p) for p in pairs]
        if len(set(keys)) != len(keys):
            raise ValueError("a pair is listed twice")
        if len(set(users)) != len(users):
            raise ValueError("a user is listed twice")
        m, n = len(keys), len(users)
        shapes = {"pair_bias": (m,), "user_bias": (n,), "pair_factors": (m, k), "user_factors": (n, k)}
        arrays = {}
        for key, shape in shapes.items():
            value = doc[key]
            if not isinstance(value, list) or (len(shape) == 2 and not all(isinstance(r, list) for r in value)):
                raise ValueError(f"{key} must be a list{' of lists' if len(shape) == 2 else ''} of numbers")
            try:
                arr = np.asarray(value, dtype=np.float64)
            except (TypeError, ValueError):
                raise ValueError(f"{key} must hold numbers only") from None
            if len(shape) == 2 and m * n == 0 and arr.size == 0:
                arr = arr.reshape(0, k) if arr.shape[0] == 0 else arr
            if arr.shape != shape:
                raise ValueError(f"{key} has shape {arr.shape}, expected {shape} for {m} pairs, {n} users, K={k}")
            if not np.isfinite(arr).all():
                raise ValueError(f"{key} holds NaN or infinite values")
            arrays[key] = arr
        if not math.isfinite(mu):
            raise ValueError("mu is not finite")
        return cls.from_arrays(pairs=keys, users=users, mu=mu, reg=reg, seed=seed, engine=engine, **arrays)
