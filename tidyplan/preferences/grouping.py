"""Objects into containers from pairwise ratings: spectral clustering with the eigengap choice (Sec. V)."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Callable, Iterable, Mapping, Sequence

import numpy as np

from tidyplan.errors import InputError

Rating = Callable[[str, str], float]


@dataclass(frozen=True)
class SpectralResult:
    """Labels per object, the eigenvalues of the normalised Laplacian, and the container counts.

    `estimated` is the self-tuning eigengap estimate C'; `used` is what was used: min(C', C).
    """

    labels: np.ndarray
    eigenvalues: np.ndarray
    estimated: int
    used: int


def _unique(objects: Iterable[str]) -> list[str]:
    out, seen = [], set()
    for o in objects:
        o = str(o).strip()
        if not o:
            raise InputError("empty object name")
        if o not in seen:
            seen.add(o)
            out.append(o)
    return out


def rating_graph(objects: Sequence[str], rating: Rating) -> np.ndarray:
    """The weighted object graph: W[a, b] = rating(a, b) clipped to [0, 1], zero diagonal."""
    n = len(objects)
    w = np.zeros((n, n))
    for a in range(n):
        for b in range(a + 1, n):
            value = float(rating(objects[a], objects[b]))
            if not np.isfinite(value):
                raise InputError(f"rating of ({objects[a]!r}, {objects[b]!r}) is not a number: {value!r}")
            w[a, b] = w[b, a] = min(max(value, 0.0), 1.0)
    return w


def normalized_laplacian(weights: np.ndarray) -> np.ndarray:
    """L = I - D^-1/2 W D^-1/2, with L[v, v] = 0 for an object of degree 0 (a component of its own)."""
    degree = weights.sum(axis=1)
    inv_sqrt = np.zeros_like(degree)
    nz = degree > 0
    inv_sqrt[nz] = 1.0 / np.sqrt(degree[nz])
    lap = -weights * inv_sqrt[:, None] * inv_sqrt[None, :]
    lap[np.diag_indices_from(lap)] += nz.astype(float)
    return lap


def eigengap_estimate(eigenvalues: np.ndarray) -> int:
    """The number of clusters c maximising the gap between the c-th and (c+1)-th smallest eigenvalues."""
    if len(eigenvalues) < 2:
        return 1
    gaps = np.diff(np.sort(eigenvalues))
    return int(np.argmax(gaps)) + 1


def spectral_partition(weights: np.ndarray, max_containers: int | None = None, seed: int = 0) -> SpectralResult:
    """Partition a weighted graph into C' <= max_containers groups (Ng-Jordan-Weiss on the eigengap C').

    C' is the eigengap estimate; when fewer containers exist than it suggests, all of them are used.
    The rows of the first C' eigenvectors, normalised to unit length, are clustered by k-means.
    """
    from sklearn.cluster import KMeans

    n = weights.shape[0]
    if max_containers is not None and max_containers < 1:
        raise InputError(f"at least one container is needed, got {max_containers}")
    if n <= 1:
        return SpectralResult(np.zeros(n, dtype=int), np.zeros(n), 1, 1)
    values, vectors = np.linalg.eigh(normalized_laplacian(weights))
    estimated = eigengap_estimate(values)
    used = estimated if max_containers is None else min(estimated, int(max_containers))
    used = min(used, n)
    if used == 1:
        return SpectralResult(np.zeros(n, dtype=int), values, estimated, 1)
    embedding = vectors[:, :used].copy()
    norms = np.linalg.norm(embedding, axis=1, keepdims=True)
    embedding = np.divide(embedding, norms, out=np.zeros_like(embedding), where=norms > 1e-12)
    labels = KMeans(n_clusters=used, n_init=10, random_state=int(seed) % (2 ** 32)).fit(embedding).labels_
    return SpectralResult(labels, values, estimated, used)


def arrange(objects: Iterable[str], rating: Rating, max_containers: int | None = None,
            seed: int = 0) -> list[list[str]]:
    """Group `objects` into at most `max_containers` containers so that high-rated pairs share one.

    `rating(a, b)` gives the (known or predicted) preference 0..1 for keeping a and b together.
    Returns the groups, each in the order the objects were given, groups ordered by first member.
    """
    objects = _unique(objects)
    if not objects:
        return []
    result = spectral_partition(rating_graph(objects, rating), max_containers, seed)
    groups: dict[int, list[str]] = {}
    for obj, label in zip(objects, result.labels.tolist()):
        groups.setdefault(label, []).append(obj)
    return list(groups.values())


def place(new_objects: Iterable[str], fixed: Mapping[str, Iterable[str]], rating: Rating, *,
          open_threshold: float = 0.5) -> dict[str, str]:
    """Put `new_objects` into the containers of `fixed`, which keep the objects they hold.

    Greedy average linkage: repeatedly the (object, container) pair of highest mean rating between the
    object and the container's current objects is committed (placed objects count for the next ones).
    An empty container scores `open_threshold`, so an object that no occupied container wants at
    least that much starts a new one while empty containers remain. Returns {object: container};
    InputError if there is no container or an object to place already sits in one.
    """
    members = {str(c): [str(o) for o in objs] for c, objs in fixed.items()}
    if not members:
        raise InputError("no containers to place objects in")
    todo = _unique(new_objects)
    seated = {o: c for c, objs in members.items() for o in objs}
    already = [o for o in todo if o in seated]
    if already:
        raise InputError(f"object {already[0]!r} is already in container {seated[already[0]]!r}")
    cache: dict[tuple[str, str], float] = {}

    def r(a: str, b: str) -> float:
        key = (a, b) if a < b else (b, a)
        if key not in cache:
            value = float(rating(a, b))
            if not np.isfinite(value):
                raise InputError(f"rating of ({a!r}, {b!r}) is not a number: {value!r}")
            cache[key] = value
        return cache[key]

    containers = list(members)
    placed: dict[str, str] = {}
    while todo:
        best = None
        for o in todo:
            for c in containers:
                objs = members[c]
                score = float(np.mean([r(o, x) for x in objs])) if objs else open_threshold
                if best is None or score > best[0]:
                    best = (score, o, c)
        _, o, c = best
        placed[o] = c
        members[c].append(o)
        todo.remove(o)
    return placed


def assignment_from_groups(groups: Sequence[Sequence[str]], names: Sequence[str] | None = None,
                           previous: Mapping[str, Iterable[str]] | None = None) -> dict[str, str]:
    """{object: container} for `groups`, naming each group after a container.

    With `previous` (an arrangement), groups take the names of the previous containers they overlap
    most (an optimal one-to-one matching), so that objects which stay put keep their container's name.
    Other groups take unused names from `names`, then `container_1`, `container_2`, ...
    """
    from scipy.optimize import linear_sum_assignment

    groups = [list(g) for g in groups if g]
    prev = {str(c): set(objs) for c, objs in (previous or {}).items()}
    prev_names = list(prev)
    label: dict[int, str] = {}
    if prev_names:
        overlap = np.array([[len(set(g) & prev[c]) for c in prev_names] for g in groups], dtype=float)
        rows, cols = linear_sum_assignment(-overlap)
        for gi, ci in zip(rows, cols):
            if overlap[gi, ci] > 0:
                label[int(gi)] = prev_names[int(ci)]
    taken = set(label.values())
    spare = [n for n in list(names or []) + prev_names if n not in taken]
    counter = 0
    for gi in range(len(groups)):
        if gi in label:
            continue
        if spare:
            label[gi] = spare.pop(0)
        else:
            counter += 1
            while f"container_{counter}" in taken:
                counter += 1
            label[gi] = f"container_{counter}"
        taken.add(label[gi])
    return {o: label[gi] for gi, g in enumerate(groups) for o in g}
