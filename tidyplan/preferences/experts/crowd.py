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
FORMAT = "tidyplan crowd receptacles 2"
DIM = 384  # all-MiniLM-L6-v2
# How much the crowd's logits count beside the learned mixture's: chosen by cross-validation over
# Housekeep's train objects (tidyplan.experiments.crowd_model), never on val. 0.7 / 1 / 1.5 / 2 / 3
# averaged 0.789 / 0.793 / 0.796 / 0.796 / 0.795 over its four regimes: flat from 1, and the least of
# the flat ones, because where the crowd speaks in a home whose containers mean something personal it
# costs (docs/placement.md, "what real crowds call a tidy place").
WEIGHT = 1.0


def receptacle_key(name: str) -> str:
    """The lookup form of a container name ("Bottom_Cabinet" -> "bottom cabinet")."""
    return normalize(name)


@dataclass(eq=False)  # one voter is one object (its weights are arrays)
class CrowdVoter:
    """Per receptacle name r, logit P(r is a tidy place for o in this home) = w_r . [e(o), x] + b_r:
    e(o) the object name's unit embedding ("a <object>", all-MiniLM-L6-v2), x the home's containers
    as context (`context_scale` at each receptacle name of `context` the home has, else 0: a room
    with a bed is not a kitchen), fitted on crowd annotations (tidyplan.experiments.crowd_model).
    A container voter: it scores an object against container names (`logits`), not pairs of objects;
    only the learned placement method hears it, and only in homes whose every container it knows by
    name and, when it has `rooms` {room: receptacle names}, all of whose containers one of its rooms
    holds (a home of a sink, a sofa and a fridge is no room it learned from). `weight` scales its
    logits beside the learned mixture's."""

    receptacles: dict[str, tuple[np.ndarray, float]]
    context: tuple[str, ...] = ()
    context_scale: float = 0.0
    weight: float = WEIGHT
    note: str = ""
    name: str = "crowd"
    rooms: dict[str, frozenset] = field(default_factory=dict)
    embeddings: object = field(default=None, repr=False)

    def knows_container(self, container: str) -> bool:
        return receptacle_key(container) in self.receptacles

    def knows_home(self, containers) -> bool:
        """True when it knows every container's name and (with `rooms`) one of its rooms holds them all."""
        keys = {receptacle_key(c) for c in containers}
        return (bool(keys) and all(map(self.knows_container, keys))
                and (not self.rooms or any(keys <= r for r in self.rooms.values())))

    def context_vector(self, containers) -> np.ndarray:
        x = np.zeros(len(self.context))
        keys = {receptacle_key(c) for c in containers}
        x[[k for k, r in enumerate(self.context) if r in keys]] = self.context_scale
        return x

    def logits(self, objects, containers) -> np.ndarray:
        """(objects x containers) logits; all NaN unless it knows the home (`knows_home`), and NaN
        for an object name with no word in it (nothing to embed)."""
        from tidyplan.preferences.experts.embedding import embedding_text, has_word

        objects, containers = list(objects), list(containers)
        out = np.full((len(objects), len(containers)), np.nan)
        rows = [i for i, o in enumerate(objects) if has_word(o)]
        if not containers or not rows or not self.knows_home(containers):
            return out
        V = self._embeddings().vectors([embedding_text(objects[i]) for i in rows]).astype(np.float64)
        W = np.stack([self.receptacles[receptacle_key(c)][0] for c in containers], axis=1)
        b = np.array([self.receptacles[receptacle_key(c)][1] for c in containers])
        out[rows] = V @ W[:DIM] + (self.context_vector(containers) @ W[DIM:] + b)
        return out

    def votes(self, objects, containers) -> np.ndarray:
        """(objects x containers) its logits centred over the containers and scaled by `weight`; 0 where
        it says nothing. It speaks only in a home of two or more containers that it knows (`knows_home`;
        with one container the centred vote is 0): a home that names some of its containers otherwise
        is not a room of the crowd it learned from (on our synthetic household rooms, with names mapped
        to the nearest crowd receptacle, a crowd that spoke wherever it knew two names cost 6 points),
        nor is a home whose containers no one room holds together."""
        Z = self.logits(objects, containers)
        return self.weight * np.where(np.isnan(Z), 0.0, Z - Z.mean(axis=1, keepdims=True))  # rows: all NaN or none

    def _embeddings(self):
        if self.embeddings is None:
            from tidyplan.preferences.experts.embedding import NameEmbeddings, default_cache

            self.embeddings = NameEmbeddings(default_cache())
        return self.embeddings

    def save(self, path) -> None:
        from tidyplan.atomic import atomic_write_text

        body = {"format": FORMAT, "embedding": "all-MiniLM-L6-v2, 'a <object>', unit length", "weight": self.weight,
                "note": self.note, "context": list(self.context), "context_scale": self.context_scale,
                "rooms": {room: sorted(r) for room, r in sorted(self.rooms.items())},
                "receptacles": {r: {"bias": round(float(b), 6), "weights": [round(float(x), 6) for x in w]}
                                for r, (w, b) in sorted(self.receptacles.items())}}
        atomic_write_text(path, json.dumps(body, indent=0, sort_keys=True) + "\n")

    @classmethod
    def load(cls, path=CROWD_FILE, embeddings=None) -> "CrowdVoter":
        """The voter in `path` (JSON, as `save` writes it; "rooms" may be left out: then no room
        check), embedding names with `embeddings` (a NameEmbeddings; default: its own, on tidyplan's
        disk cache). InputError names the file when it is unreadable, of another format, or holds
        weights that are not finite or not 384 + the context's length long, or rooms that are not
        lists of names."""
        data = load_json(path, what="crowd receptacle model")
        try:
            if data.get("format") != FORMAT:
                raise ValueError(f"format {data.get('format')!r}, expected {FORMAT!r}")
            context = tuple(receptacle_key(str(r)) for r in data["context"])
            scale = float(data["context_scale"])
            receptacles = {}
            for r, v in data["receptacles"].items():
                w, b = np.array(v["weights"], dtype=np.float64), float(v["bias"])
                if w.shape != (DIM + len(context),) or not np.isfinite(w).all() or not np.isfinite(b):
                    raise ValueError(f"receptacle {r!r}: weights must be {DIM + len(context)} finite numbers "
                                     "and its bias finite")
                receptacles[receptacle_key(r)] = (w, b)
            if len(set(context)) != len(context) or not set(context) <= set(receptacles):
                raise ValueError("context must name each receptacle at most once, and only receptacles it has")
            rooms = data.get("rooms", {})
            if not isinstance(rooms, dict) or not all(isinstance(v, list) for v in rooms.values()):
                raise ValueError("rooms must map each room to a list of receptacle names")
            rooms = {str(k): frozenset(receptacle_key(str(r)) for r in v) for k, v in rooms.items()}
            weight = float(data.get("weight", WEIGHT))
            if not (np.isfinite(weight) and weight >= 0 and np.isfinite(scale)):
                raise ValueError(f"weight {weight!r} must be finite and >= 0, context_scale finite")
        except (AttributeError, KeyError, TypeError, ValueError) as e:
            raise InputError(f"not a crowd receptacle model: {e}", path=str(path)) from None
        return cls(receptacles, context, scale, weight, str(data.get("note", "")), rooms=rooms, embeddings=embeddings)
