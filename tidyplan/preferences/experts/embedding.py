"""The sentence-embedding expert: all-MiniLM-L6-v2 cosine of two names, mapped to [0, 1], cached on disk."""

from __future__ import annotations

import hashlib
import io
from collections import OrderedDict
from pathlib import Path

import numpy as np

from tidyplan.atomic import atomic_write_bytes
from tidyplan.preferences.experts.expert import RECEPTACLE
from tidyplan.preferences.experts.grounding import Grounding
from tidyplan.preferences.experts.minilm import EmptyNameError, MiniLMEncoder, model_dir, model_identity

# "a toothbrush" embeds household objects closer to where people keep them than the bare word.
PROMPT = "a {}"


def _half(cos: np.ndarray) -> np.ndarray:
    return (1.0 + cos) / 2.0


def _clipped(cos: np.ndarray) -> np.ndarray:
    return np.clip(cos, 0.0, 1.0)


# How cosine in [-1, 1] becomes the expert's rho in [0, 1]. "half" is affine, so it keeps all the
# cosine says, and never falls under the paper's abstention threshold (0.4); on housekeep-dev train
# (leave-one-out, paper's equation) it placed 0.778 against clipped's 0.723 (README "Embedding expert").
MAPPINGS = {"clipped": _clipped, "half": _half}
DEFAULT_MAPPING = "half"


def has_word(name: str) -> bool:
    """True when `name` holds a letter or digit: anything else ("", "  ", "?!", control characters,
    emoji) tokenises to nothing but [UNK] and punctuation, so there is nothing to embed."""
    return any(ch.isalnum() for ch in name)


def embedding_text(name: str, template: str = PROMPT) -> str:
    """The text embedded for an object name, or for a receptacle pseudo-object (RECEPTACLE + name,
    numbers dropped: "receptacle: shelf 2" -> "a shelf"). EmptyNameError when it names no word."""
    if name.startswith(RECEPTACLE):
        words = [w for w in name[len(RECEPTACLE):].replace("_", " ").split() if not w.isdigit()]
        name = " ".join(words) or name[len(RECEPTACLE):]
    text = " ".join(name.replace("_", " ").split())
    if not has_word(text):
        raise EmptyNameError(f"object name {name!r} has no word in it: nothing to embed")
    return template.format(text)


class NameEmbeddings:
    """Unit vectors of texts through all-MiniLM-L6-v2, memoised in process (an LRU of `memory`
    entries) and on disk in one .npz per model and prompt (`cache` folder; None: no disk cache),
    which keeps the `disk` most recently added texts (50,000 are ~75 MB).
    `folder` is a model folder other than the installed package's; `encoder` an already loaded one.

    The model loads on the first text that neither cache holds. A cache file that cannot be read,
    or that belongs to other weights or another prompt, is ignored and rewritten.
    """

    def __init__(self, cache: str | Path | None = None, template: str = PROMPT, memory: int = 65536,
                 folder: str | Path | None = None, encoder: MiniLMEncoder | None = None, disk: int = 50000):
        self.cache = None if cache is None else Path(cache)
        self.template = template
        self.memory = memory
        self.disk = disk
        self.folder = None if folder is None else Path(folder)
        self._encoder = encoder
        self._identity: str | None = None
        self._lru: OrderedDict[str, np.ndarray] = OrderedDict()
        self._disk: dict[str, np.ndarray] | None = None

    @property
    def identity(self) -> str:
        """The model's identity and the prompt, the key of every cached vector."""
        if self._identity is None:
            identity = self._encoder.identity if self._encoder is not None else model_identity(self.folder or model_dir())
            self._identity = f"{identity}|{self.template}"
        return self._identity

    @property
    def encoder(self) -> MiniLMEncoder:
        """The loaded model (loaded on first use; ModelMissing when it is not installed)."""
        if self._encoder is None:
            self._encoder = MiniLMEncoder.load(self.folder)
        return self._encoder

    @property
    def cache_file(self) -> Path | None:
        """Where the disk cache of this model and prompt lives (None without a cache folder)."""
        if self.cache is None:
            return None
        digest = hashlib.sha256(self.identity.encode()).hexdigest()[:16]
        return self.cache / "embeddings" / f"minilm-{digest}.npz"

    def vectors(self, texts: list[str]) -> np.ndarray:
        """(len(texts), 384) float32 unit vectors, from the caches where they hold them."""
        out: dict[str, np.ndarray] = {}
        missing: list[str] = []
        disk = self._disk_entries()
        for t in dict.fromkeys(texts):
            v = self._lru.get(t)
            if v is None:
                v = disk.get(t)
            if v is None:
                missing.append(t)
            else:
                out[t] = v
        if missing:
            for t, v in zip(missing, self.encoder.encode(missing)):
                out[t] = disk[t] = v
            self._save(disk)
        for t in out:
            self._remember(t, out[t])
        if not texts:
            return np.zeros((0, 384), dtype=np.float32)
        return np.stack([out[t] for t in texts])

    def _remember(self, text: str, v: np.ndarray) -> None:
        self._lru[text] = v
        self._lru.move_to_end(text)
        while len(self._lru) > self.memory:
            self._lru.popitem(last=False)

    def _disk_entries(self) -> dict[str, np.ndarray]:
        if self._disk is None:
            self._disk = self._load()
        return self._disk

    def _load(self) -> dict[str, np.ndarray]:
        path = self.cache_file
        if path is None or not path.is_file():
            return {}
        try:
            with np.load(path, allow_pickle=False) as data:
                identity, texts, vectors = str(data["identity"]), data["texts"], data["vectors"]
            ok = (identity == self.identity and texts.ndim == 1 and texts.dtype.kind == "U"
                  and vectors.dtype == np.float32 and vectors.shape == (len(texts), 384)
                  and bool(np.isfinite(vectors).all()))
        except Exception:  # any unreadable file (truncated, not a zip, pickled, wrong keys) is rebuilt
            return {}
        return dict(zip(texts.tolist(), vectors)) if ok else {}

    def _save(self, entries: dict[str, np.ndarray]) -> None:
        path = self.cache_file
        if path is None:
            return
        while len(entries) > self.disk:  # oldest first: dicts keep insertion order
            del entries[next(iter(entries))]
        buf = io.BytesIO()
        texts = list(entries)
        np.savez(buf, identity=np.array(self.identity), texts=np.array(texts, dtype=str),
                 vectors=np.stack([entries[t] for t in texts]).astype(np.float32))
        try:
            atomic_write_bytes(path, buf.getvalue())
        except OSError:
            pass  # a read-only or full cache folder costs the next process a re-embedding, nothing more


class EmbeddingExpert:
    """An expert whose rho(a, b) is the cosine of the two names' MiniLM embeddings mapped to [0, 1]
    (`mapping`: "half" (1 + cos) / 2, the default, or "clipped" max(cos, 0)). It knows every name
    with a word in it; a name with none raises EmptyNameError (an InputError); a receptacle whose
    name has none abstains. The model loads on first use (embeddings: a NameEmbeddings; default:
    cached under tidyplan's cache folder). Same interface as Expert where the mixture and placement
    use it: name, ground, similarity, similarity_matrix.
    """

    def __init__(self, name: str = "embedding", embeddings: NameEmbeddings | None = None,
                 mapping: str = DEFAULT_MAPPING):
        if mapping not in MAPPINGS:
            raise ValueError(f"unknown mapping {mapping!r}; known: {', '.join(MAPPINGS)}")
        self.name = name
        self.embeddings = embeddings if embeddings is not None else NameEmbeddings(default_cache())
        self.mapping = mapping
        self._groundings: dict[str, Grounding] = {}

    def ground(self, obj: str) -> Grounding:
        """The text embedded for `obj` ("a toothbrush"); receptacles whose name is only numbers abstain."""
        g = self._groundings.get(obj)
        if g is None:
            try:
                text = embedding_text(obj, self.embeddings.template)
            except EmptyNameError:
                if not obj.startswith(RECEPTACLE):
                    raise
                g = Grounding(obj, (), reason=f"receptacle {obj[len(RECEPTACLE):]!r} has no word to embed")
            else:
                # no hierarchy nodes here: the one "node" stands for the name's own embedding
                g = Grounding(obj, (0,), text, "embedding")
            self._groundings[obj] = g
        return g

    def similarity(self, a: str, b: str) -> float | None:
        """rho(a, b) in [0, 1]; None when either name abstains."""
        S = self.similarity_matrix([a, b])
        return None if np.isnan(S[0, 1]) else float(S[0, 1])

    def similarity_matrix(self, objects: list[str], needed=None) -> np.ndarray:
        """rho for every pair of `objects` (n x n, diagonal 1, NaN for names that abstain). `needed`
        is accepted for the Expert interface; every entry is computed (one matrix product)."""
        n = len(objects)
        S = np.full((n, n), np.nan)
        known = [i for i, o in enumerate(objects) if self.ground(o).found]
        if not known:
            return S
        V = self.embeddings.vectors([self._groundings[objects[i]].matched for i in known]).astype(np.float64)
        rho = MAPPINGS[self.mapping](np.clip(V @ V.T, -1.0, 1.0))
        np.fill_diagonal(rho, 1.0)
        S[np.ix_(known, known)] = rho
        return S


def default_cache() -> Path:
    """The disk cache folder the registry's expert uses: tidyplan's cache folder ($TIDYPLAN_CACHE,
    else $XDG_CACHE_HOME/tidyplan, else ~/.cache/tidyplan)."""
    from tidyplan.preferences.experts.wordnet import cache_dir

    return cache_dir()
