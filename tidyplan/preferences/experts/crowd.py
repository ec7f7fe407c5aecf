"""Where real crowds put things: per receptacle name, a logistic model of "a tidy place for this object"."""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from tidyplan.errors import InputError
from tidyplan.inputs import load_json
from tidyplan.preferences.experts.hierarchy import normalize

CROWD_FILE = Path(__file__).parent / "data" / "crowd_receptacles.json"
FORMAT = "tidyplan crowd receptacles 1"
# How much the crowd's logits count beside the learned mixture's: chosen by cross-validation over
# Housekeep's train objects (tidyplan.experiments.crowd_model), never on val.
WEIGHT = 1.0


def receptacle_key(name: str) -> str:
    """The lookup form of a container name ("Bottom_Cabinet" -> "bottom cabinet")."""
    return normalize(name)


@dataclass(eq=False)  # one voter is one object (its weights are arrays)
class CrowdVoter:
    """Per receptacle name r, logit P(r is a tidy place for o) = w_r . e(o) + b_r, e(o) the object
    name's unit embedding ("a <object>", all-MiniLM-L6-v2), fitted on crowd annotations
    (tidyplan.experiments.crowd_model). A container voter: it scores an object against container
    names (`logits`), not pairs of objects; only the learned placement method hears it, and only about
    homes whose every container it knows by name (`container_votes`). `weight` scales its logits
    beside the learned mixture's."""

    receptacles: dict[str, tuple[np.ndarray, float]]
    weight: float = WEIGHT
    note: str = ""
    name: str = "crowd"
    embeddings: object = field(default=None, repr=False)

    def knows_container(self, container: str) -> bool:
        return receptacle_key(container) in self.receptacles

    def logits(self, objects, containers) -> np.ndarray:
        """(objects x containers) logits; NaN for a container whose name it does not know and for a
        name with no word in it (nothing to embed)."""
        from tidyplan.preferences.experts.embedding import embedding_text, has_word

        objects, containers = list(objects), list(containers)
        out = np.full((len(objects), len(containers)), np.nan)
        cols = [k for k, c in enumerate(containers) if self.knows_container(c)]
        rows = [i for i, o in enumerate(objects) if has_word(o)]
        if not cols or not rows:
            return out
        V = self._embeddings().vectors([embedding_text(objects[i]) for i in rows]).astype(np.float64)
        W = np.stack([self.receptacles[receptacle_key(containers[k])][0] for k in cols], axis=1)
        b = np.array([self.receptacles[receptacle_key(containers[k])][1] for k in cols])
        out[np.ix_(rows, cols)] = V @ W + b
        return out

    def _embeddings(self):
        if self.embeddings is None:
            from tidyplan.preferences.experts.embedding import NameEmbeddings, default_cache

            self.embeddings = NameEmbeddings(default_cache())
        return self.embeddings

    def save(self, path) -> None:
        from tidyplan.atomic import atomic_write_text

        body = {"format": FORMAT, "embedding": "all-MiniLM-L6-v2, 'a <object>', unit length", "weight": self.weight,
                "note": self.note,
                "receptacles": {r: {"bias": round(float(b), 6), "weights": [round(float(x), 6) for x in w]}
                                for r, (w, b) in sorted(self.receptacles.items())}}
        atomic_write_text(path, json.dumps(body, indent=0, sort_keys=True) + "\n")

    @classmethod
    def load(cls, path=CROWD_FILE, embeddings=None) -> "CrowdVoter":
        """The voter in `path` (JSON, as `save` writes it), embedding names with `embeddings` (a
        NameEmbeddings; default: its own, on tidyplan's disk cache). InputError names the file when it
        is unreadable, of another format, or holds weights that are not finite or not 384 long."""
        data = load_json(path, what="crowd receptacle model")
        try:
            if data.get("format") != FORMAT:
                raise ValueError(f"format {data.get('format')!r}, expected {FORMAT!r}")
            receptacles = {}
            for r, v in data["receptacles"].items():
                w, b = np.array(v["weights"], dtype=np.float64), float(v["bias"])
                if w.shape != (384,) or not np.isfinite(w).all() or not np.isfinite(b):
                    raise ValueError(f"receptacle {r!r}: weights must be 384 finite numbers and bias finite")
                receptacles[receptacle_key(r)] = (w, b)
            weight = float(data.get("weight", WEIGHT))
            if not (np.isfinite(weight) and weight >= 0):
                raise ValueError(f"weight {weight!r} must be finite and >= 0")
        except (AttributeError, KeyError, TypeError, ValueError) as e:
            raise InputError(f"not a crowd receptacle model: {e}", path=str(path)) from None
        return cls(receptacles, weight, str(data.get("note", "")), embeddings=embeddings)


def container_votes(voters, objects, containers) -> np.ndarray:
    """(objects x containers) sum of the voters' weighted logits, each centred over the containers.
    A voter speaks only in a home of two or more containers whose every name it knows, about the
    objects it can embed: a home that names some of its containers otherwise is not a room of the
    crowd it learned from (on our synthetic household rooms, with names mapped to the nearest crowd
    receptacle, a crowd that spoke wherever it knew two names cost 6 points)."""
    total = np.zeros((len(objects), len(containers)))
    for v in voters:
        if len(containers) < 2 or not all(map(v.knows_container, containers)):
            continue
        Z = v.logits(objects, containers)
        Z = np.where(np.isnan(Z), 0.0, Z - Z.mean(axis=1, keepdims=True))  # a row is all NaN or none
        total += v.weight * Z
    return total
