"""WordNet 3.0 nouns as a hierarchy, read offline from Debian's files through NLTK and cached as npz."""

from __future__ import annotations

import os
import shutil
import sys
from pathlib import Path

from tidyplan.errors import InputError, TidyplanError
from tidyplan.preferences.experts.hierarchy import Hierarchy, normalize

DEBIAN_DIR = Path("/usr/share/wordnet")
_NEEDED = ("data.noun", "index.noun", "noun.exc")
# The 45 lexicographer files of WordNet 3.0 (`man 5 lexnames`); Debian does not ship the `lexnames`
# file NLTK wants, so we write it. The syntactic category follows from the prefix.
LEXNAMES = (
    "adj.all adj.pert adv.all noun.Tops noun.act noun.animal noun.artifact noun.attribute noun.body "
    "noun.cognition noun.communication noun.event noun.feeling noun.food noun.group noun.location "
    "noun.motive noun.object noun.person noun.phenomenon noun.plant noun.possession noun.process "
    "noun.quantity noun.relation noun.shape noun.state noun.substance noun.time verb.body verb.change "
    "verb.cognition verb.communication verb.competition verb.consumption verb.contact verb.creation "
    "verb.emotion verb.motion verb.perception verb.possession verb.social verb.stative verb.weather adj.ppl"
).split()
_CATEGORY = {"noun": 1, "verb": 2, "adj": 3, "adv": 4}


class WordNetMissing(TidyplanError):
    """WordNet's database files are not installed (Debian: wordnet-base)."""

    exit_code = 41


def cache_dir() -> Path:
    """tidyplan's cache folder: $TIDYPLAN_CACHE, else $XDG_CACHE_HOME/tidyplan, else ~/.cache/tidyplan."""
    if os.environ.get("TIDYPLAN_CACHE"):
        return Path(os.environ["TIDYPLAN_CACHE"])
    base = os.environ.get("XDG_CACHE_HOME") or str(Path.home() / ".cache")
    return Path(base) / "tidyplan"


def wordnet_source() -> Path | None:
    """The folder holding WordNet's database ($TIDYPLAN_WORDNET_DIR or Debian's), or None if absent."""
    d = Path(os.environ.get("TIDYPLAN_WORDNET_DIR", DEBIAN_DIR))
    return d if all((d / f).is_file() for f in _NEEDED) else None


def wordnet_available() -> bool:
    """True when WordNet's files are installed."""
    return wordnet_source() is not None


def lexnames_text() -> str:
    """The `lexnames` file: number, name, syntactic category, tab separated."""
    return "".join(f"{i:02d}\t{n}\t{_CATEGORY[n.split('.')[0]]}\n" for i, n in enumerate(LEXNAMES))


def prepare_nltk_corpus(source: Path, cache: Path) -> Path:
    """Copy (not link: NLTK refuses paths outside its data dirs) the database into cache/nltk_data."""
    target = cache / "nltk_data" / "corpora" / "wordnet"
    stamp = target / ".source"
    fingerprint = _fingerprint(source)
    if stamp.is_file() and stamp.read_text() == fingerprint:
        return target.parent.parent
    target.mkdir(parents=True, exist_ok=True)
    for f in source.iterdir():
        if f.is_file():
            shutil.copyfile(f, target / f.name)
    (target / "lexnames").write_text(lexnames_text())
    stamp.write_text(fingerprint)
    return target.parent.parent


def _fingerprint(source: Path) -> str:
    st = (source / "data.noun").stat()
    return f"{source.resolve()}:{st.st_size}:{int(st.st_mtime)}"


def load_wordnet(cache: Path | None = None, progress=None) -> Hierarchy:
    """WordNet's noun hierarchy (every noun sense; hypernyms and instance hypernyms as parents).

    Built once through NLTK (~10 s) and cached as `wordnet-3.0.npz`; later loads read the cache.
    Raises WordNetMissing when WordNet is not installed.
    """
    source = wordnet_source()
    if source is None:
        raise WordNetMissing("WordNet is not installed (apt-get install wordnet-base wordnet-sense-index, "
                             f"or set TIDYPLAN_WORDNET_DIR); looked in {DEBIAN_DIR}")
    cache = cache or cache_dir()
    npz = cache / "wordnet-3.0.npz"
    fingerprint = _fingerprint(source)
    if npz.is_file():
        try:
            h = Hierarchy.load(npz)
        except InputError:  # an older or damaged cache: rebuild it
            h = None
        if h is not None and h.source == fingerprint:
            return h
    h = _build(source, cache, fingerprint, progress)
    h.save(npz)
    return h


def _build(source: Path, cache: Path, fingerprint: str, progress) -> Hierarchy:
    import nltk
    from nltk.corpus.reader.wordnet import WordNetCorpusReader

    class _Reader(WordNetCorpusReader):
        # No multilingual mapping needed; skipping it halves start-up.
        def map_wn(self, version="wordnet"):
            return None

    root = prepare_nltk_corpus(source, cache)
    if str(root) not in nltk.data.path:
        nltk.data.path.insert(0, str(root))
    import warnings
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        reader = _Reader(nltk.data.find("corpora/wordnet"), None)
    (progress or (lambda m: print(m, file=sys.stderr)))("building the WordNet noun hierarchy (once)...")
    synsets = list(reader.all_synsets("n"))
    ids = {s.name(): i for i, s in enumerate(synsets)}
    labels = [s.name() for s in synsets]
    parents = [[ids[p.name()] for p in s.hypernyms() + s.instance_hypernyms()] for s in synsets]
    synonyms = {i: [normalize(l) for l in s.lemma_names()] for i, s in enumerate(synsets)}
    h = Hierarchy.build("wordnet", labels, parents, synonyms, source=fingerprint)
    # Irregular plurals ("knives knife") become names of their base form's nodes.
    names = dict(h.names)
    for line in (source / "noun.exc").read_text(encoding="utf-8", errors="replace").splitlines():
        parts = line.split()
        if len(parts) >= 2:
            inflected, base = normalize(parts[0]), normalize(parts[1])
            if base in names and inflected not in names:
                names[inflected] = names[base]
    attributes = {"lexname": tuple(s.lexname() for s in synsets),
                  "gloss": tuple(" ".join(s.definition().split()) for s in synsets),
                  "lemmas": tuple("|".join(normalize(l) for l in s.lemma_names()) for s in synsets)}
    return Hierarchy(h.name, h.labels, h.parents, names, fingerprint, attributes)
