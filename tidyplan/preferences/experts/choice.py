"""Choosing a container per home: each expert's votes, combined by a conditional logit fitted on the
user's own arrangement (leave-one-out over its placed objects), shrunk towards a prior learned on
development data."""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from tidyplan.errors import InputError
from tidyplan.inputs import load_json
from tidyplan.preferences.experts.expert import RECEPTACLE

# What each expert says about an object o and a container c, over c's objects (o itself left out):
# the mean similarity (the paper's kind of evidence), the nearest object's similarity, and how well
# c's name fits o. One more vote needs no expert: how full c is.
PER_EXPERT = ("mean", "max", "name", "knn", "centroid")
# "knn": log sum_m exp(KNN_SHARPNESS * rho(o, m)) over c's objects m, a soft nearest-neighbour count
# that grows with both how many objects c holds and how close they are to o.
# "centroid": the cosine of o to the centroid of c's objects in the similarity's own space (for the
# embedding, rho = (1 + cos) / 2, so cos = 2 rho - 1): sum_m cos(o, m) / |sum_m v_m|. The mean
# similarity, not marked down for a container of varied things.
# 5 since the votes are divided by their spread (21 Dec): on the dev halves of taxonomy-homes (3 seeds) and
# our household rooms without our tree, 2 / 3 / 5 / 7 / 10 / 20 placed 0.794 / 0.791 / 0.789 / 0.785 /
# 0.777 / 0.766 and 0.775 / 0.775 / 0.787 / 0.787 / 0.775 / 0.750; Housekeep's cross-validation 0.795-0.796
# from 2 to 10 (0.789 at 20).
KNN_SHARPNESS = 5.0
SIZE = "size"
# Votes that only the starts of `candidate_weights` use: the prior and the per-home fit keep their weight
# at the prior's (0 in the shipped prior). Fitted into the prior, the centroid took the mean's weight and
# cost the dev sets (taxonomy-homes' dev half 0.818 -> 0.802; Housekeep's cross-validation, small homes
# 0.806 -> 0.803, rooms with val's objects also placed 0.786 -> 0.782).
START_ONLY = ("centroid",)
PRIOR_FILE = Path(__file__).parent / "data" / "choice_prior.json"


def feature_names(expert_names) -> list[str]:
    """Feature names in column order: "<expert>.<vote>" per expert, then "size"."""
    return [f"{e}.{v}" for e in expert_names for v in PER_EXPERT] + [SIZE]


def start_only(names) -> np.ndarray:
    """True for the columns of `names` that are START_ONLY votes."""
    return np.array([n.rpartition(".")[2] in START_ONLY for n in names], dtype=bool)


# The penalty that keeps a START_ONLY vote's weight where the prior has it.
PINNED = 1e9


@dataclass(frozen=True)
class Prior:
    """Weights {feature: w} the per-home fit is shrunk towards, and the ridge penalty pulling a home's
    weights to them, `strength + per_example * n` for a home with n leave-one-out examples (large:
    trust the prior; small: trust the home). With `per_example` > 0 a big home moves the weights no
    further than a small one: its examples are not independent draws of the objects still to come."""

    weights: dict[str, float]
    strength: float = 1.0
    note: str = ""
    per_example: float = 0.0
    # With a value, a home may also scale each voter's prior votes as a whole (one weight per voter,
    # pulled to 1 by this penalty): "this home sorts by colour" needs one number, not five.
    scale_strength: float | None = None
    # {voter: spread}: each voter's votes are divided by its spread (`vote_spreads`) before any weight
    # meets them, so that a ridge penalty costs every voter alike; voters not named: 1.
    spreads: dict[str, float] = field(default_factory=dict)

    def ridge(self, n_examples: int) -> float:
        return self.strength + self.per_example * n_examples

    def vector(self, names) -> np.ndarray:
        return np.array([self.weights.get(n, 0.0) for n in names])

    def save(self, path) -> None:
        from tidyplan.atomic import atomic_write_text

        atomic_write_text(path, json.dumps({"weights": self.weights, "strength": self.strength,
                                            "per_example": self.per_example,
                                            "scale_strength": self.scale_strength, "spreads": self.spreads,
                                            "note": self.note}, indent=1, sort_keys=True) + "\n")

    @classmethod
    def load(cls, path=PRIOR_FILE) -> "Prior":
        """The prior in `path` (JSON); InputError names the file when it is unreadable or malformed."""
        try:
            data = load_json(path, what="placement prior")  # the input boundary (InputError passes through)
            weights = {str(k): float(v) for k, v in data["weights"].items()}
            strength = float(data.get("strength", 1.0))
            per_example = float(data.get("per_example", 0.0))
            scale = data.get("scale_strength")
            scale = None if scale is None else float(scale)
            spreads = {str(k): float(v) for k, v in data.get("spreads", {}).items()}
        except InputError:
            raise
        except (OSError, UnicodeDecodeError, ValueError, KeyError, TypeError, AttributeError) as e:
            raise InputError(f"not a placement prior: {e}", path=str(path)) from None
        if (not all(np.isfinite(list(weights.values()))) or not np.isfinite([strength, per_example]).all()
                or strength < 0 or per_example < 0):
            raise InputError("placement prior weights must be finite and its strength and per_example >= 0",
                             path=str(path))
        if scale is not None and not (np.isfinite(scale) and scale >= 0):
            raise InputError("placement prior scale_strength must be finite and >= 0", path=str(path))
        bad = [f"{k}: {v}" for k, v in spreads.items() if not (np.isfinite(v) and v > 0)]
        if bad:
            raise InputError(f"placement prior spreads must be finite and > 0, got {', '.join(bad)}", path=str(path))
        return cls(weights, strength, str(data.get("note", "")), per_example, scale, spreads)


# With no prior file: the nearest objects and the container's name count, and fuller containers a little.
FALLBACK_PRIOR = Prior({SIZE: 0.5}, 1.0, "no prior file: every expert starts at zero weight")


def default_prior() -> Prior:
    return Prior.load(PRIOR_FILE) if PRIOR_FILE.is_file() else FALLBACK_PRIOR


class Votes:
    """Every voter's similarities over one home's objects, container names and new objects, turned
    into votes: `features(objects)` is (objects x containers x features), each voter's divided by its
    `spreads` entry (1 where it has none). An empty container's similarity votes are to its name."""

    def __init__(self, arrangement: dict[str, list[str]], new_objects, experts, spreads=None):
        self.containers = list(arrangement)
        self.experts = list(experts)
        self.spreads = [float((spreads or {}).get(e.name, 1.0)) for e in self.experts]
        self.names = feature_names(e.name for e in self.experts)
        seen = [o for objs in arrangement.values() for o in objs]
        objs = list(dict.fromkeys(seen + list(new_objects) + [RECEPTACLE + c for c in self.containers]))
        self.index = {o: i for i, o in enumerate(objs)}
        member = np.zeros((len(objs), len(self.containers)))
        for k, c in enumerate(self.containers):
            member[[self.index[o] for o in arrangement[c]], k] = 1.0
        self.member = member
        name_index = np.array([self.index[RECEPTACLE + c] for c in self.containers], dtype=int)
        # What the similarity votes compare an object with: a container's objects, or, for a container
        # that holds none, its name (a new, empty box called "batteries" is where batteries go; with the
        # mean of the other containers' votes in their place, new objects rarely reached it). The size
        # vote still counts its objects (`member`).
        self.voting = member.copy()
        for k, c in enumerate(self.containers):
            if not arrangement[c]:
                self.voting[name_index[k], k] = 1.0
        self.grounded = [np.array([knows(e, o) for o in objs]) for e in self.experts]
        # raw votes of every object against every container, one (objects x containers x 5) block per
        # voter; an object's own row never counts itself (the diagonal is left out), which is what
        # leaving it out of its container needs
        self.raw = [self._raw(e.similarity_matrix(objs), name_index) for e in self.experts]

    def _raw(self, S: np.ndarray, name_index: np.ndarray) -> np.ndarray:
        known = ~np.isnan(S)
        np.fill_diagonal(known, False)
        S0 = np.where(known, S, 0.0)
        count = known.astype(float) @ self.voting
        sums = S0 @ self.voting
        out = np.full((len(S), len(self.containers), len(PER_EXPERT)), np.nan)
        with np.errstate(invalid="ignore", divide="ignore"):
            out[:, :, 0] = sums / count
            soft = np.where(known, np.exp(KNN_SHARPNESS * (S0 - 1.0)), 0.0) @ self.voting
            out[:, :, 3] = np.log(soft) + KNN_SHARPNESS
        masked = np.where(known, S, -np.inf)
        for k in range(len(self.containers)):
            cols = self.voting[:, k] > 0
            if cols.any():
                out[:, k, 1] = masked[:, cols].max(axis=1)
        # "centroid", o left out of its own container, from the mean's sums (cos = 2 rho - 1 over the same
        # known pairs): |sum_m v_m|^2 is the sum of the container's cosines, its members' own included,
        # less o's row and column where o is a member
        num = 2.0 * sums - count
        self_cos = np.where(np.isnan(np.diag(S)), 0.0, 2.0 * np.diag(S) - 1.0)[:, None]
        block = np.sum(self.voting * (num + self_cos * self.voting), axis=0)
        den = block[None, :] - self.voting * (2.0 * num + self_cos)
        with np.errstate(invalid="ignore", divide="ignore"):
            out[:, :, 4] = np.where(den > 1e-9, num / np.sqrt(np.maximum(den, 1e-9)), np.nan)
        out[count == 0] = np.nan
        out[:, :, 2] = S[:, name_index]
        return out

    def features(self, objects, leave_out: bool = False) -> np.ndarray:
        """(objects x containers x features) for `objects`; with `leave_out`, each (a placed object)
        is taken out of its container first. A vote a voter cannot give (it does not know the object,
        or no object of the container) is the mean of its votes for the other containers: it favours
        none. Every vote is centred over the containers (a logit is blind to a shared shift)."""
        rows = np.array([self.index[o] for o in objects], dtype=int)
        X = np.zeros((len(rows), len(self.containers), len(self.names)))
        P = len(PER_EXPERT)
        for e, raw in enumerate(self.raw):
            block = raw[rows].copy()
            block[~self.grounded[e][rows]] = 0.0
            ok = ~np.isnan(block)
            count = ok.sum(axis=1, keepdims=True)
            fill = np.where(ok, block, 0.0).sum(axis=1, keepdims=True) / np.maximum(count, 1)
            block = np.where(ok, block, fill)
            X[:, :, e * P:(e + 1) * P] = (block - block.mean(axis=1, keepdims=True)) / self.spreads[e]
        sizes = self.member.sum(axis=0)[None, :] - (self.member[rows] if leave_out else 0.0)
        size = np.log1p(sizes)
        X[:, :, -1] = size - size.mean(axis=1, keepdims=True)
        return X


def knows(expert, obj: str) -> bool:
    """True when `expert` grounds `obj` in earnest (an attribute tree's default node is no knowledge)."""
    g = expert.ground(obj)
    return bool(g.found and g.how != "default")


def softmax(z: np.ndarray) -> np.ndarray:
    z = z - z.max(axis=-1, keepdims=True)
    p = np.exp(z)
    return p / p.sum(axis=-1, keepdims=True)


def fit_weights(X: np.ndarray, Y: np.ndarray, w0: np.ndarray, strength: float, mask=None,
                example_weights=None, iterations: int = 50) -> np.ndarray:
    """The conditional-logit weights maximising sum log P(a right container) - strength/2 |w - w0|^2.

    X: (examples, containers, features); Y: (examples, containers) bool, True for every right
    container of the example (at least one); `mask` (like Y) marks the containers that exist (all
    by default); `example_weights` weigh the examples' log-likelihoods (1 each by default);
    `strength` is one penalty for all weights or one per weight (a huge one keeps that weight at w0). With no
    examples, w0 comes back. Damped Newton steps (exact for one right container per example; with
    several, the Hessian's positive part), so a fit takes a few small solves.
    """
    if len(X) == 0:
        return w0.copy()
    Yf = Y.astype(float)
    M = np.ones(Y.shape) if mask is None else mask.astype(float)
    a = np.ones(len(X)) if example_weights is None else np.asarray(example_weights, dtype=float)
    ridge = np.maximum(np.broadcast_to(np.asarray(strength, dtype=float), w0.shape), 1e-6)

    def evaluate(w, hessian=False):
        z = X @ w
        ez = np.exp(z - z.max(axis=1, keepdims=True)) * M
        total, right = ez.sum(axis=1), (ez * Yf).sum(axis=1)
        p_all, p_right = ez / total[:, None], ez * Yf / right[:, None]
        d = w - w0
        loss = -np.sum(a * (np.log(right) - np.log(total))) + 0.5 * d @ (ridge * d)
        if not hessian:
            return loss
        # sums over examples and containers as matrix products (a four-operand einsum runs a plain
        # loop: 3 ms against 0.04 ms for a home of 60 examples)
        Xf = X.reshape(-1, X.shape[2])
        grad = ((a[:, None] * (p_all - p_right)).reshape(-1) @ Xf) + ridge * d
        mean = np.einsum("nc,ncf->nf", p_all, X)
        H = ((a[:, None] * p_all).reshape(-1, 1) * Xf).T @ Xf - (a[:, None] * mean).T @ mean
        return loss, grad, H + np.diag(ridge)

    w = w0.astype(float).copy()
    for _ in range(iterations):
        loss, grad, H = evaluate(w, hessian=True)
        step = np.linalg.solve(H, grad)
        t, slope = 1.0, grad @ step
        while t > 1e-6 and evaluate(w - t * step) > loss - 1e-4 * t * slope:
            t *= 0.5
        w -= t * step
        if np.max(np.abs(t * step)) < 1e-7:
            break
    return w


def fit_home_weights(X: np.ndarray, Y: np.ndarray, w0: np.ndarray, prior: Prior) -> np.ndarray:
    """One home's weights (see `fit_weights`; columns as `feature_names`): w0 moved feature by feature
    (penalty `prior.ridge(n)`) and, with `prior.scale_strength`, each voter's block of w0 scaled as a
    whole (penalty `scale_strength` on the scale's distance from 1)."""
    P, F = len(PER_EXPERT), X.shape[2]
    voters = (F - 1) // P  # the last column is the size vote
    pinned = start_only(feature_names(range(voters)))  # the columns' layout, whatever the voters' names
    ridge = np.where(pinned, PINNED, prior.ridge(len(X)))
    if prior.scale_strength is None or len(X) == 0:
        return fit_weights(X, Y, w0, ridge)
    blocks = [np.arange(v * P, (v + 1) * P) for v in range(voters)]
    Z = np.stack([X[:, :, b] @ w0[b] for b in blocks] + [X @ w0], axis=2)
    design = np.concatenate([X, Z], axis=2)
    start = np.zeros(design.shape[2])
    start[-1] = 1.0  # the prior's own logit, kept at weight 1
    penalty = np.concatenate([ridge, np.full(voters, prior.scale_strength), [PINNED]])
    beta = fit_weights(design, Y, start, penalty)
    w = w0 + beta[:F]
    for v, b in enumerate(blocks):
        w[b] += beta[F + v] * w0[b]
    return w


# A home's confidence: its logits divided by a temperature fitted on its own leave-one-out examples
# (`fit_temperature`). It moves no placement (every container's logit is divided alike), and it makes
# the confidence mean what it says. Measured on the dev sets (taxonomy-homes' dev half, seeds 0-2;
# household dev; Housekeep cross-validation rooms, 2 folds of new kinds), pull 1 against none / 5 / 20:
# ECE 0.133 -> 0.030, 0.079 -> 0.050, 0.110 -> 0.104, and the log-likelihood of a right container
# improved on all three (0.631 -> 0.585, 0.228 -> 0.195, 0.592 -> 0.575). One temperature for all homes
# cannot do that: strangers' homes want their logits sharpened (t ~ 0.5), Housekeep's rooms do not.
TEMPERATURES = np.exp(np.linspace(np.log(0.25), np.log(2.0), 25))
TEMPERATURE_PULL = 1.0
MIN_TEMPERATURE_EXAMPLES = 3


def log_p_right(Z: np.ndarray, Y: np.ndarray) -> np.ndarray:
    """Per example, log P(a right container) under softmax(Z) (Z: examples x containers logits, Y:
    their right containers)."""
    z = Z - Z.max(axis=1, keepdims=True)
    e = np.exp(z)
    return np.log((e * Y).sum(axis=1)) - np.log(e.sum(axis=1))


def fit_temperature(Z: np.ndarray, Y: np.ndarray, pull: float = TEMPERATURE_PULL) -> float:
    """The t of TEMPERATURES maximising the mean log P(a right container) of softmax(Z / t) over the
    examples (Z: examples x containers logits, Y: their right containers), less pull/2 (ln t)^2 / n;
    1.0 with fewer than MIN_TEMPERATURE_EXAMPLES examples."""
    if len(Z) < MIN_TEMPERATURE_EXAMPLES:
        return 1.0
    best_t, best = 1.0, -np.inf
    for t in TEMPERATURES:
        ll = np.mean(log_p_right(Z / t, Y)) - 0.5 * pull * np.log(t) ** 2 / len(Z)
        if ll > best:
            best_t, best = float(t), ll
    return best_t


# Which weights a home uses, weighed by its own leave-one-out examples (`mix_starts`).
# The prior is learned mostly on Housekeep's rooms, where a big generic receptacle takes most new
# objects. A home whose containers each hold one kind of thing, and whose names may say nothing ("box a",
# "left drawer"), needs the objects' similarities far more than the sizes. A ridge towards the prior
# cannot get there from a dozen examples: the prior sent every new object of four unnamed boxes
# (kitchenware, tools, clothes, books) to the biggest. So three more starts compete with the prior
# fitted to the home: the prior without the size vote, and the name embedding alone (the one voter that
# knows every name), once with its centroid vote and its name fit (weight 1 each) and once with its
# centroid vote only, for homes whose container names say nothing.
# - Each start is divided by its own best temperature, so that a sharper start gets no edge in a home
#   whose examples every start separates.
# - The shares are proportional to each start's likelihood of the examples, times its prior odds
#   (Bayesian model averaging): ALONE_ODDS nats for each of the embedding's starts against the others.
#   The prior is judged by its own weights, not by those fitted on the same examples.
# Chosen on the dev sets (taxonomy-homes' dev half, with the store's names and with neutral ones;
# household dev; Housekeep's cross-validation); figures, held-out results and what was tried:
# docs/placement.md, "four starts, averaged by the home's own examples".
ALONE = "embedding"
FROM_PRIOR = "the prior, fitted to this home"
# The embedding's starts' prior odds, log e. A placed object's leave-one-out example flatters the
# voters that know its neighbours (our trees, WordNet): the placed objects are often the ones those know,
# and the new objects the ones they miss. At 0 / 1 / 2 / 3 (dev, with the centroid starts): taxonomy-homes'
# dev half 0.812 / 0.828 / 0.828 / 0.825, the same renamed 0.771 / 0.776 / 0.781 / 0.780, household dev
# without our tree 0.750 / 0.800 / 0.850 / 0.838, Housekeep's cross-validation rooms 0.787 / 0.788 / 0.788 /
# 0.787.
ALONE_ODDS = 2.0
# A home needs MIN_SHARE_EXAMPLES leave-one-out examples to weigh the starts by. One of one or two
# objects a container often has fewer (a container of one object gives none, one of two gives two).
# Until 22 Dec such a home kept the prior, learned mostly on Housekeep's big rooms, where the bigger
# container wins: with the embedding alone, three unnamed boxes of one or two things each sent every
# new object to the box of two (tests/test_experts_choice.py). Now it takes its starts in equal shares.
# Measured on homes below 3 examples (docs/placement.md, "homes of one or two objects a container").
MIN_SHARE_EXAMPLES = MIN_TEMPERATURE_EXAMPLES
# The temperature of such a home where no container voter (the crowd) speaks: no home that small can fit
# its own, and the starts averaged in equal shares are flatter than any one of them. At 1, the thinned
# taxonomy dev homes below 3 examples were placed with a mean confidence of 0.50 against 0.73 right. Of
# 0.3-1 (ECE, 5 bins, on dev: those homes, household dev rooms thinned, Housekeep-like small homes without
# the crowd), 0.5 is the compromise: 0.232 -> 0.082, 0.286 -> 0.101, 0.14 -> 0.10 (the synthetic homes
# alone would take 0.3-0.4). Where the crowd speaks its logits come calibrated (ECE 0.10-0.12 at 1) and
# stay at 1; sharpened there they cost accuracy. A temperature moves no placement, only its confidence.
FEW_TEMPERATURE = 0.5
# A home of 3+ examples where no container voter speaks fits its temperature on leave-one-out examples,
# each predicted from a container one object short of what a new object meets (a container of two placed
# objects is judged by one). So the fitted temperature is too high, the more so the smaller the
# containers: in the written homes' first dev writer's homes (two or three objects a container) the
# temperature that best fits the new objects themselves was 0.57 of the fitted one (median). Such a home's
# temperature is multiplied by `loo_shrink`, (mean (n - 1) / n) ** LOO_SHRINK_POWER over its examples, n
# the size of each one's own container (0.71 for pairs, near 1 for big rooms). Of the powers 0 / 0.25 /
# 0.5 / 0.75 / 1, 0.5 had the lowest negative log-likelihood of a right container on the written homes'
# two dev writers' homes, and within 0.001 of the lowest on taxonomy-homes' dev half, plain and thinned.
# Household dev would take 1 (its NLL still falls there); Housekeep-like rooms without the crowd are flat,
# and the small homes made of them would take 0 (0.652 -> 0.660 at 0.5). ECE / NLL at 0 -> 0.5: those
# homes 0.155 / 0.778 -> 0.104 / 0.761 and 0.149 / 0.870 -> 0.114 / 0.854; household dev 0.126 / 0.269 ->
# 0.083 / 0.212; taxonomy-homes' dev half 0.071 / 0.516 -> 0.060 / 0.513, the same thinned 0.119 / 0.683 ->
# 0.100 / 0.674; Housekeep-like rooms without the crowd 0.141 / 0.539 -> 0.134 / 0.539. The product may
# fall below TEMPERATURES' 0.25. Held out: docs/placement.md, "written homes". Where the crowd speaks the fitted
# temperature fits (Housekeep's cross-validation, NLL 0.666 -> 0.680 with the factor) and is kept. A
# temperature moves no placement.
LOO_SHRINK_POWER = 0.5


def loo_shrink(arrangement: dict[str, list[str]]) -> float:
    """(mean (n - 1) / n) ** LOO_SHRINK_POWER over the home's leave-one-out examples (`_loo_objects`), n
    the size of each one's own container; 1.0 with no example."""
    sizes = [len(arrangement[c]) for c, _ in _loo_objects(arrangement)]
    if not sizes:
        return 1.0
    return float(np.mean([(n - 1) / n for n in sizes]) ** LOO_SHRINK_POWER)


def candidate_weights(names: list[str], w0: np.ndarray) -> list[tuple[str, np.ndarray]]:
    """[(label, weights)] a home's weights are averaged over: the prior's `w0` first, then w0 without
    the size vote, then the ALONE voter's centroid and name votes alone, then its centroid vote alone
    (these two left out when the home has no such voter)."""
    names = np.array(names)
    out = [(FROM_PRIOR, w0), ("the prior without container sizes", np.where(names == SIZE, 0.0, w0))]
    if f"{ALONE}.centroid" in names:
        out.append((f"{ALONE} alone (centroid and name)",
                    np.isin(names, (f"{ALONE}.centroid", f"{ALONE}.name")).astype(float)))
        out.append((f"{ALONE} alone (centroid only)", (names == f"{ALONE}.centroid").astype(float)))
    return out


def mix_starts(X: np.ndarray, Y: np.ndarray, names: list[str], w0: np.ndarray,
               fitted: np.ndarray) -> tuple[dict[str, float], np.ndarray]:
    """({label: share}, weights): the `candidate_weights` (the prior's replaced by the home-`fitted`
    weights), each divided by its own fitted temperature, averaged with shares proportional to the
    likelihood of the leave-one-out examples (X, Y) under the start (the prior's judged by `w0`, not
    by weights fitted on those very examples) times its prior odds (ALONE_ODDS), at the fitted weights'
    temperature. A home with fewer than MIN_SHARE_EXAMPLES examples has no evidence to weigh them by
    (nor the leave-one-out bias the odds make up for): it takes them in equal shares."""
    if len(X) < MIN_SHARE_EXAMPLES:
        starts = candidate_weights(names, w0)
        mean = np.mean([fitted] + [w for _, w in starts[1:]], axis=0)
        return {label: 1.0 / len(starts) for label, _ in starts}, mean
    t_fitted = fit_temperature(X @ fitted, Y)
    labels, scaled, scores = [], [], []
    for k, (label, w) in enumerate(candidate_weights(names, w0)):
        t = fit_temperature(X @ w, Y)
        labels.append(label)
        scaled.append(fitted / t_fitted if k == 0 else w / t)
        odds = ALONE_ODDS if label.startswith(ALONE) else 0.0
        scores.append(float(np.sum(log_p_right(X @ w / t, Y))) + odds)
    share = np.exp(np.array(scores) - max(scores))
    share /= share.sum()
    # back at the fitted weights' sharpness: where the prior takes every share they come back as they
    # are, and the container voters' logits, added to these, keep their weight
    mixed = t_fitted * np.sum([a * w for a, w in zip(share, scaled)], axis=0)
    return dict(zip(labels, map(float, share))), mixed


# How much a container voter (the crowd) counts in a home: its logits, added to the mixture's, are scaled
# by P(it helps) = sigmoid(l1 - l0 + VOTER_ODDS), l1 and l0 the log-likelihoods of the home's
# leave-one-out examples with and without its logits (each at its best temperature). A person who
# names the containers "shelf", "table" and "basket" but sorts by their own system is not one of
# Housekeep's crowd: on the dev halves of taxonomy-homes and our household rooms with their containers
# given crowd receptacle names, the crowd that always spoke placed 0.44 and 0.55 (0.79 and 0.93 without
# it). The odds lean to the crowd because a placed object's example marks only its own container, and
# the crowd is right to name the object's other right receptacles too. At 0 / 2 / 3 / 4 (with the room
# check, crowd.CrowdVoter.knows_home; dev sets): those homes given generic furniture names ("shelf",
# "table", "chest", ...) 0.765 / 0.758 / 0.743 / 0.720 and 0.938 / 0.913 / 0.900 / 0.825; Housekeep-like
# small homes whose objects the crowd never saw (crowd and prior fitted on half of the train objects,
# homes of the other half) 0.736 / 0.768 / 0.777 / 0.781 (0.671 without the crowd); whole rooms 0.783 /
# 0.795 / 0.795 / 0.795.
VOTER_ODDS = 3.0


def voter_shares(Z: np.ndarray, O: np.ndarray, Y: np.ndarray, odds: float = VOTER_ODDS) -> np.ndarray:
    """Per container voter, its share in a home (see VOTER_ODDS): Z (examples x containers) the
    mixture's logits of the leave-one-out examples, O (examples x voters x containers) each voter's
    votes for them, Y their right containers. 1 for a voter that says nothing there, and for all with
    fewer than MIN_TEMPERATURE_EXAMPLES examples."""
    shares = np.ones(O.shape[1])
    speaking = [k for k in range(O.shape[1]) if np.any(O[:, k])]
    if len(Z) < MIN_TEMPERATURE_EXAMPLES or not speaking:
        return shares
    without = float(np.sum(log_p_right(Z / fit_temperature(Z, Y), Y)))
    for k in speaking:
        W = Z + O[:, k]
        with_it = float(np.sum(log_p_right(W / fit_temperature(W, Y), Y)))
        shares[k] = 1.0 / (1.0 + np.exp(-np.clip(with_it - without + odds, -500, 500)))
    return shares


@dataclass
class ContainerChooser:
    """Learns, for one home, how much each expert's votes count, then picks containers.

    `fit(arrangement, experts, new_objects, container_voters)` computes the votes, fits the prior's
    weights to the leave-one-out examples of the arrangement (`fitted_weights_`; `n_examples_`
    examples), averages them with the other starts by how well each predicts those examples
    (`mix_starts`: `starts_` {label: share}, `weights_` one per feature, `feature_names_`), then fits
    the confidence's `temperature_` on the same examples (`fit_temperature`; times `loo_shrink` where
    no container voter speaks), and returns self; `probabilities(obj)` gives {container: P}. A home
    with fewer than 3 usable examples (a container of one object gives none) averages the starts in
    equal shares, at temperature FEW_TEMPERATURE where no container voter speaks (else 1). An object no
    voter knows keeps the fitted temperature (`fitted_temperature_`; 1 at FEW_TEMPERATURE:
    `temperature(obj)`).
    Container voters (crowd.CrowdVoter) score objects against container names with weights of their
    own: their logits are added to the fitted mixture's (crowd.CrowdVoter.votes), each scaled by its
    share in the home (`voter_shares_` {voter: share}, `voter_shares`), not fitted per home.
    """

    prior: Prior = field(default_factory=default_prior)

    def fit(self, arrangement: dict[str, list[str]], experts, new_objects=(),
            container_voters=()) -> "ContainerChooser":
        if not arrangement:
            raise InputError("the arrangement has no containers")
        self.container_voters_ = list(container_voters)
        self.votes_ = Votes(arrangement, new_objects, experts, self.prior.spreads)
        self.feature_names_ = self.votes_.names
        w0 = self.prior.vector(self.feature_names_)
        self.examples_ = _loo(self.votes_, arrangement)
        self.n_examples_ = len(self.examples_[0])
        X, Y = self.examples_
        self.fitted_weights_ = fit_home_weights(X, Y, w0, self.prior)
        self.starts_, self.weights_ = mix_starts(X, Y, self.feature_names_, w0, self.fitted_weights_)
        # the temperature the examples give (1 below MIN_TEMPERATURE_EXAMPLES = MIN_SHARE_EXAMPLES); what
        # a guess from the container sizes alone is divided by (`temperature`)
        self.fitted_temperature_ = fit_temperature(X @ self.weights_, Y)
        # each container voter's votes on the placed objects, once: its share is judged on the
        # leave-one-out examples' rows, and any vote at all means it speaks in this home
        placed = [o for objs in arrangement.values() for o in objs]
        heard = self._container_votes(placed, scaled=False)
        row = {o: i for i, o in enumerate(placed)}
        self._shares = voter_shares(X @ self.weights_, heard[[row[o] for _, o in _loo_objects(arrangement)]], Y)
        self.voter_shares_ = {v.name: float(a) for v, a in zip(self.container_voters_, self._shares)}
        new = [o for o in dict.fromkeys(new_objects)]
        self._new = dict(zip(new, self.votes_.features(new))) if new else {}
        self._offsets = dict(zip(new, self._container_votes(new))) if new else {}
        # no container voter speaks (the new objects' offsets speak where their votes do)
        silent = not np.any(heard) and not any(np.any(z) for z in self._offsets.values())
        if not silent:
            self.temperature_ = self.fitted_temperature_
        elif self.n_examples_ < MIN_SHARE_EXAMPLES:
            self.temperature_ = FEW_TEMPERATURE
        else:
            self.temperature_ = self.fitted_temperature_ * loo_shrink(arrangement)
        return self

    def temperature(self, obj: str) -> float:
        """What `obj`'s logits are divided by: the home's `temperature_`, but for an object no voter
        knows the temperature fitted to the examples as it is (`fitted_temperature_`; 1 in a home at
        FEW_TEMPERATURE): FEW_TEMPERATURE and `loo_shrink` were measured on what voters know, and a guess
        from the container sizes alone, sharpened, would pass --min-confidence thresholds it should not."""
        if not self.knows(obj):
            return self.fitted_temperature_
        return self.temperature_

    def knows(self, obj: str) -> bool:
        """True when some voter or container voter knows `obj` (one of the fit's new objects)."""
        i = self.votes_.index[obj]
        return any(g[i] for g in self.votes_.grounded) or bool(np.any(self._offset(obj)))

    def _container_votes(self, objects, scaled: bool = True) -> np.ndarray:
        """(objects x voters x containers) each container voter's votes (crowd.CrowdVoter.votes), times
        its share in the home (`scaled`)."""
        out = np.zeros((len(objects), len(self.container_voters_), len(self.votes_.containers)))
        for k, v in enumerate(self.container_voters_):
            if len(objects):
                out[:, k] = v.votes(objects, self.votes_.containers) * (self._shares[k] if scaled else 1.0)
        return out

    def _features(self, obj: str) -> np.ndarray:
        X = self._new.get(obj)
        return self.votes_.features([obj])[0] if X is None else X

    def _offset(self, obj: str) -> np.ndarray:
        Z = self._offsets.get(obj)
        return self._container_votes([obj])[0] if Z is None else Z

    def probabilities(self, obj: str) -> dict[str, float]:
        """{container: probability} for `obj` (one of the fit's new objects)."""
        p = softmax((self._features(obj) @ self.weights_ + self._offset(obj).sum(axis=0)) / self.temperature(obj))
        return dict(zip(self.votes_.containers, map(float, p)))

    def explain(self, obj: str) -> dict[str, dict]:
        """{expert or "size": {"weight": sum of its weights, "votes": {container: its score}}}."""
        X = self._features(obj)
        out = {}
        for e, ex in enumerate(self.votes_.experts):
            cols = slice(e * len(PER_EXPERT), (e + 1) * len(PER_EXPERT))
            score = X[:, cols] @ self.weights_[cols]
            out[ex.name] = {"weights": dict(zip(PER_EXPERT, map(float, self.weights_[cols]))),
                            "knows": bool(self.votes_.grounded[e][self.votes_.index[obj]]),
                            "votes": dict(zip(self.votes_.containers, map(float, score)))}
        out[SIZE] = {"weights": {SIZE: float(self.weights_[-1])},
                     "votes": dict(zip(self.votes_.containers, map(float, X[:, -1] * self.weights_[-1])))}
        for v, Z in zip(self.container_voters_, self._offset(obj)):
            out[v.name] = {"weights": {"logit": float(v.weight), "share": self.voter_shares_[v.name]},
                           "knows": bool(np.any(Z != 0)),
                           "votes": dict(zip(self.votes_.containers, map(float, Z)))}
        return out


def _loo_objects(arrangement: dict[str, list[str]]) -> list[tuple[str, str]]:
    """[(container, object)] of a home's leave-one-out examples, in their order: each object of a
    container holding others (none in a home of one container)."""
    if len(arrangement) < 2:
        return []
    return [(c, o) for c, members in arrangement.items() if len(members) >= 2 for o in members]


def _loo(votes: Votes, arrangement: dict[str, list[str]], right=None) -> tuple[np.ndarray, np.ndarray]:
    """(X, Y) of a home's leave-one-out examples (`_loo_objects`): each object of a container holding
    others, taken out, against every container; Y marks its own (or, with `right` {object:
    containers}, every container known to be right for it)."""
    containers = list(arrangement)
    objs, Y = [], []
    for c, o in _loo_objects(arrangement):
        ok = set(right.get(o, ())) | {c} if right else {c}
        objs.append(o)
        Y.append([x in ok for x in containers])
    X = votes.features(objs, leave_out=True) if objs else np.zeros((0, len(containers), len(votes.names)))
    return X, np.array(Y, dtype=bool).reshape(len(objs), len(containers))


def loo_examples(arrangement: dict[str, list[str]], experts, right=None,
                 spreads=None) -> tuple[list[str], np.ndarray, np.ndarray]:
    """(feature names, X, Y) of one home's leave-one-out examples (see `ContainerChooser.fit`), each
    voter's votes divided by its `spreads` entry."""
    votes = Votes(arrangement, (), experts, spreads)
    return (votes.names, *_loo(votes, arrangement, right))


# The votes whose spread is a voter's (`vote_spreads`): its similarities. The soft nearest-neighbour
# count ("knn") is a log-sum that spreads with the containers' sizes as much as with the voter.
SIMILARITY_VOTES = ("mean", "max", "name")


def vote_spreads(sources, reference: str) -> dict[str, float]:
    """{voter: spread} over `sources`, lists of homes as `fit_prior` takes them: a voter's spread is the
    standard deviation of its (centred) similarity votes, the three pooled, over a source's
    leave-one-out examples, averaged over the sources where they vary, divided by `reference`'s. So the
    reference voter's votes stay as they are, and a voter whose similarities vary a third as much
    (MiniLM's cosines halved into [0, 1], beside WordNet's Wu-Palmer) is scaled up three times. Voters
    whose votes never vary there are left out (1 for them), and so is everything when `reference`'s
    do not vary."""
    per_voter: dict[str, list[float]] = {}
    for homes in sources:
        pooled: dict[str, list[np.ndarray]] = {}
        for arrangement, right, voters, *_ in homes:
            names, X, _ = loo_examples(arrangement, voters, right)
            for j, n in enumerate(names):
                voter, _, vote = n.rpartition(".")
                if vote in SIMILARITY_VOTES and len(X):
                    pooled.setdefault(voter, []).append(X[:, :, j].ravel())
        for voter, parts in pooled.items():
            sd = float(np.std(np.concatenate(parts)))
            if sd > 1e-9:
                per_voter.setdefault(voter, []).append(sd)
    spread = {v: float(np.mean(s)) for v, s in per_voter.items()}
    if reference not in spread:
        return {}
    return {v: s / spread[reference] for v, s in sorted(spread.items())}


def fit_prior(homes, ridge: float = 1.0, strength: float = 1.0, note: str = "", alone: float = 1.0,
              per_example: float = 0.0, scale_strength: float | None = None, spreads=None) -> Prior:
    """A prior from many homes' pooled leave-one-out examples: the conditional logit over all of them,
    with a ridge penalty `ridge` towards zero; `strength` is stored for the per-home fits. `homes`
    are (arrangement, {object: every right container} or None, voters[, weight]); homes with other
    voters add their features to the prior's. Every home weighs the same (or its `weight`, 1 by
    default), however many objects it holds; `strength`, `per_example` and `scale_strength` are stored
    for the per-home fits (see Prior).

    With `alone` > 0 each home also counts once per voter with only that voter's votes (and the sizes),
    weighed `alone` in all: an object one expert alone knows (a word missing from our trees) then
    still gets that expert's votes with their own sign, not a weight learned only beside experts it
    overlaps with. `spreads` {voter: spread} divide each voter's votes (`vote_spreads`) and are stored
    in the prior, so that the homes it is used in see their votes divided alike."""
    spreads = dict(spreads or {})
    per_home, names = [], []
    for arrangement, right, voters, *weight in homes:
        home_names, X, Y = loo_examples(arrangement, voters, right, spreads)
        names += [n for n in home_names if n not in names]
        if len(X):
            per_home.append((home_names, X, Y, float(weight[0]) if weight else 1.0))
    if not per_home:
        return Prior({}, strength, note, per_example, scale_strength, spreads)
    col = {n: i for i, n in enumerate(names)}
    width = max(X.shape[1] for _, X, _, _ in per_home)
    Xs, Ys, Ms, A = [], [], [], []
    total = sum(len(X) for _, X, _, _ in per_home)
    mean_weight = sum(h for *_, h in per_home) / len(per_home)
    P = len(PER_EXPERT)
    for home_names, X, Y, home_weight in per_home:
        # homes differ in containers (padded with ones no example can pick) and in voters (columns)
        full = np.zeros((len(X), width, len(names)))
        full[:, :X.shape[1], [col[n] for n in home_names]] = X
        # each home's examples share one unit of weight, scaled so that the total stays the example count
        unit = total / (len(X) * len(per_home)) * home_weight / mean_weight
        copies = [(full, unit)]
        voters = (len(home_names) - 1) // P
        if alone > 0 and voters > 1:
            for v in range(voters):
                keep = [col[n] for n in home_names[v * P:(v + 1) * P]] + [col[SIZE]]
                single = np.zeros_like(full)
                single[:, :, keep] = full[:, :, keep]
                copies.append((single, unit * alone / voters))
        for Xc, a in copies:
            Xs.append(Xc)
            Ys.append(np.pad(Y, ((0, 0), (0, width - Y.shape[1]))))
            Ms.append(np.pad(np.ones(Y.shape, bool), ((0, 0), (0, width - Y.shape[1]))))
            A.append(np.full(len(X), a))
    pinned = start_only(names)
    w = fit_weights(np.concatenate(Xs), np.concatenate(Ys), np.zeros(len(names)), np.where(pinned, PINNED, ridge),
                    mask=np.concatenate(Ms), example_weights=np.concatenate(A))
    weights = {n: float(x) for n, x, p in zip(names, w, pinned) if not p}  # START_ONLY votes: 0, not stored
    return Prior(weights, strength, note, per_example, scale_strength, spreads)
