"""An "is-a" graph whose nodes may have several parents, with name lookup and JSON/npz round trips."""

from __future__ import annotations

import bisect
import json
import zipfile
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from tidyplan.atomic import atomic_open
from tidyplan.errors import InputError

CACHE_FORMAT = 4


def normalize(name: str) -> str:
    """The lookup form of a name: lower case, single spaces, underscores as spaces."""
    return " ".join(name.replace("_", " ").lower().split())


@dataclass(frozen=True, eq=False)
class Hierarchy:
    """Nodes 0..n-1 with `labels`, `parents` (tuples of node ids) and `names` (lookup form -> nodes).

    Depth is counted in edges from a root (a node without parents), so a root has depth 0 and two
    objects that share only the root are unrelated (WUP 0). Build with `Hierarchy.build`.
    """

    name: str
    labels: tuple[str, ...]
    parents: tuple[tuple[int, ...], ...]
    names: dict[str, tuple[int, ...]]
    source: str = ""
    attributes: dict[str, tuple[str, ...]] = field(default_factory=dict)  # per-node text (WordNet: lexname, gloss)
    _paths: dict = field(default_factory=dict, repr=False)

    @classmethod
    def build(cls, name: str, labels, parents, synonyms=None, source: str = "") -> "Hierarchy":
        """A hierarchy from node labels and parent lists; `synonyms` maps node id -> extra names.

        Raises InputError on a parent id out of range or a cycle.
        """
        labels = tuple(labels)
        parents = tuple(tuple(int(p) for p in ps) for ps in parents)
        if len(parents) != len(labels):
            raise InputError(f"hierarchy {name!r}: {len(labels)} labels but {len(parents)} parent lists")
        n = len(labels)
        for i, ps in enumerate(parents):
            for p in ps:
                if not 0 <= p < n or p == i:
                    raise InputError(f"hierarchy {name!r}: node {labels[i]!r} has a bad parent id {p}")
        _check_acyclic(name, labels, parents)
        index: dict[str, list[int]] = {}
        for i, label in enumerate(labels):
            index.setdefault(normalize(label), []).append(i)
        for i, extra in (synonyms or {}).items():
            for s in extra:
                key = normalize(s)
                if i not in index.setdefault(key, []):
                    index[key].append(i)
        return cls(name, labels, parents, {k: tuple(v) for k, v in index.items()}, source)

    def __len__(self) -> int:
        return len(self.labels)

    def lookup(self, name: str) -> tuple[int, ...]:
        """Nodes whose label or synonym is `name` (lookup form); empty if none."""
        return self.names.get(normalize(name), ())

    def root_paths(self, node: int) -> tuple[tuple[int, ...], ...]:
        """Every path from a root down to `node` (root first), memoised."""
        cached = self._paths.get(node)
        if cached is not None:
            return cached
        ps = self.parents[node]
        if not ps:
            result = ((node,),)
        else:
            result = tuple(path + (node,) for p in ps for path in self.root_paths(p))
        self._paths[node] = result
        return result

    def depth(self, node: int) -> int:
        """Shortest depth of `node` in edges (0 for a root)."""
        return min(len(p) for p in self.root_paths(node)) - 1

    def children(self) -> list[list[int]]:
        """Children lists, one per node."""
        kids: list[list[int]] = [[] for _ in self.labels]
        for i, ps in enumerate(self.parents):
            for p in ps:
                kids[p].append(i)
        return kids

    # -- cache: one .npz of plain arrays (labels and names as newline-joined UTF-8); no pickle -------
    def save(self, path: str | Path) -> None:
        """Write the hierarchy to one .npz file atomically."""
        keys = sorted(self.names)  # sorted, so that a loaded index can bisect without building a dict
        meta = {"format": CACHE_FORMAT, "name": self.name, "source": self.source,
                "attributes": sorted(self.attributes)}
        arrays = {
            "meta": _text_array(json.dumps(meta)),
            "labels": _text_array("\n".join(self.labels)),
            "name_keys": _text_array("\n".join(keys)),
        }
        arrays["parents"], arrays["parent_offsets"] = _csr(self.parents)
        arrays["name_nodes"], arrays["name_offsets"] = _csr([self.names[k] for k in keys])
        for key, values in self.attributes.items():
            if len(values) != len(self.labels) or any("\n" in v for v in values):
                raise ValueError(f"attribute {key!r} needs one line of text per node")
            arrays[f"attr_{key}"] = _text_array("\n".join(values))
        with atomic_open(path, "wb") as fh:
            np.savez(fh, **arrays)

    @classmethod
    def load(cls, path: str | Path) -> "Hierarchy":
        """Read a hierarchy written by `save`; raises InputError if the file is not one."""
        try:
            with np.load(path, allow_pickle=False) as data:
                meta = json.loads(data["meta"].tobytes().decode("utf-8"))
                if meta.get("format") != CACHE_FORMAT:
                    raise ValueError(f"cache format {meta.get('format')} != {CACHE_FORMAT}")
                labels = tuple(data["labels"].tobytes().decode("utf-8").split("\n"))
                keys = data["name_keys"].tobytes().decode("utf-8").split("\n")
                parents = _CSRTuples(data["parents"], data["parent_offsets"])
                names = _NameIndex(keys, _CSRTuples(data["name_nodes"], data["name_offsets"]))
                attributes = {k: _Lines(data[f"attr_{k}"].tobytes()) for k in meta.get("attributes", [])}
        except (OSError, KeyError, ValueError, EOFError, zipfile.BadZipFile) as exc:  # a damaged cache file
            raise InputError(f"not a hierarchy cache: {exc}", path=str(path)) from None
        return cls(meta["name"], labels, parents, names, meta.get("source", ""), attributes)


class _CSRTuples:
    """A read-only sequence of int tuples kept as flat arrays; a tuple is built only when asked for."""

    def __init__(self, flat: np.ndarray, offsets: np.ndarray):
        self._flat, self._off = flat, offsets

    def __len__(self) -> int:
        return len(self._off) - 1

    def __getitem__(self, i: int) -> tuple[int, ...]:
        if not -len(self) <= i < len(self):
            raise IndexError(i)
        i %= len(self)
        return tuple(self._flat[self._off[i]:self._off[i + 1]].tolist())

    def __iter__(self):
        return (self[i] for i in range(len(self)))

    def __eq__(self, other) -> bool:
        return len(self) == len(other) and all(a == b for a, b in zip(self, other))


class _NameIndex(Mapping):
    """Lookup form -> nodes over sorted keys (bisect), without building a dict at load time."""

    def __init__(self, keys: list[str], nodes: _CSRTuples):
        self._keys, self._nodes = keys, nodes

    def __getitem__(self, key: str) -> tuple[int, ...]:
        i = bisect.bisect_left(self._keys, key)
        if i < len(self._keys) and self._keys[i] == key:
            return self._nodes[i]
        raise KeyError(key)

    def __iter__(self):
        return iter(self._keys)

    def __len__(self) -> int:
        return len(self._keys)


class _Lines:
    """Per-node text read from a cache, split into lines only when first used (saves start-up)."""

    def __init__(self, raw: bytes):
        self._raw, self._lines = raw, None

    def _get(self) -> list[str]:
        if self._lines is None:
            self._lines = self._raw.decode("utf-8").split("\n")
        return self._lines

    def __getitem__(self, i):
        return self._get()[i]

    def __len__(self) -> int:
        return len(self._get())

    def __iter__(self):
        return iter(self._get())


def _text_array(text: str) -> np.ndarray:
    return np.frombuffer(text.encode("utf-8"), dtype=np.uint8)


def _csr(lists) -> tuple[np.ndarray, np.ndarray]:
    flat = np.fromiter((x for xs in lists for x in xs), dtype=np.int32)
    offsets = np.cumsum([0] + [len(xs) for xs in lists]).astype(np.int64)
    return flat, offsets


def _uncsr(flat: np.ndarray, offsets: np.ndarray) -> tuple[tuple[int, ...], ...]:
    fl, ol = flat.tolist(), offsets.tolist()
    return tuple(tuple(fl[ol[i]:ol[i + 1]]) for i in range(len(ol) - 1))


def _check_acyclic(name: str, labels, parents) -> None:
    state = [0] * len(labels)  # 0 new, 1 on stack, 2 done
    for start in range(len(labels)):
        if state[start]:
            continue
        stack = [(start, iter(parents[start]))]
        state[start] = 1
        while stack:
            node, it = stack[-1]
            nxt = next(it, None)
            if nxt is None:
                state[node] = 2
                stack.pop()
            elif state[nxt] == 1:
                raise InputError(f"hierarchy {name!r}: cycle through {labels[nxt]!r} and {labels[node]!r}")
            elif state[nxt] == 0:
                state[nxt] = 1
                stack.append((nxt, iter(parents[nxt])))
