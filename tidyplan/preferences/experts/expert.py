"""One expert: a hierarchy plus a grounding rule, giving similarities rho and the paper's prediction."""

from __future__ import annotations

import re
from dataclasses import dataclass, field, replace

import numpy as np

from tidyplan.preferences.experts.grounding import Grounding, ground, ground_attributes
from tidyplan.preferences.experts.hierarchy import Hierarchy
from tidyplan.preferences.experts.wup import wup_paths

GROUNDERS = {"object": ground, "attribute": ground_attributes}
# A receptacle enters the ratings as a pseudo-object named RECEPTACLE + its name ("receptacle: fridge").
RECEPTACLE = "receptacle: "
# Last words that name the receptacle itself rather than what it holds ("shoe rack" holds shoes).
RECEPTACLE_WORDS = frozenset(
    "box bin chest shelf shelves rack drawer basket cabinet tray caddy cup bowl hook stand station kit cart "
    "hamper bag crate container case holder organizer trolley jar tin cupboard table desk counter".split())


# Noun senses that can be household things (WordNet lexicographer files); others ("can" as buttocks,
# "salt" as arms-limitation talks) are dropped when a name has at least one of these.
THING_LEXNAMES = frozenset("noun.artifact noun.food noun.plant noun.animal noun.object noun.substance "
                           "noun.communication noun.possession".split())
_GLOSS_TRIGGERS = re.compile(r"\b(?:for|keep|keeps|keeping|hold|holds|holding|store|stores|storing|contains?|"
                             r"containing|displaying|washing|carrying)\s+([a-z][a-z -]*)")
_GLOSS_STORED = re.compile(r"\bin which ([a-z]+(?: [a-z]+)?) (?:can be|is|are) (?:stored|kept|frozen)")
_GLOSS_SKIP = frozenset("storage space use purpose display example the a an some other its their long short "
                         "period periods time times object objects thing things article articles item items stuff".split())


def gloss_contents(h: Hierarchy, nodes) -> tuple[int, ...]:
    """What a receptacle's definitions say it holds ("a shelf on which to keep books" -> book),
    from a hierarchy with a "gloss" attribute (WordNet); empty when they say nothing."""
    glosses = h.attributes.get("gloss")
    if glosses is None:
        return ()
    lexnames = h.attributes.get("lexname")
    found: list[int] = []
    artifacts = [n for n in nodes if lexnames is None or lexnames[n] == "noun.artifact"]
    # a receptacle's own definition first; if it names no contents, its parents' ("electric
    # refrigerator" -> "refrigerator ... in which food can be stored")
    for level in (artifacts, [p for n in artifacts for p in h.parents[n]]):
        for n in level:
            _gloss_things(h, glosses[n], found)
        if found:
            break
    return tuple(found)


def _gloss_things(h: Hierarchy, gloss: str, found: list[int]) -> None:
    """Append to `found` the things a definition says are kept, stored or held ("for holding X")."""
    for part in gloss.lower().split(";"):
        phrases = [m.group(1) for m in _GLOSS_STORED.finditer(part)]
        phrases += [m.group(1) for m in _GLOSS_TRIGGERS.finditer(part)]
        for phrase in phrases:
            phrase = re.split(r"\b(?:with|at|in|on|that|which|to|by|from|so|when|while)\b", phrase)[0]
            for item in re.split(r"\band\b|\bor\b|,", phrase):
                words = [w for w in item.split() if w not in _GLOSS_SKIP]
                if not words:
                    continue
                for x in _things(h, ground(h, " ".join(words)).nodes):
                    if x not in found:
                        found.append(x)


def _things(h: Hierarchy, nodes) -> tuple[int, ...]:
    lexnames = h.attributes.get("lexname")
    if lexnames is None:
        return tuple(nodes)
    kept = tuple(n for n in nodes if lexnames[n] in THING_LEXNAMES)
    return kept or tuple(nodes)


def backoff_ground(h: Hierarchy, big: Hierarchy, name: str, max_up: int = 4, whole: bool = True) -> Grounding | None:
    """Ground `name` in `h` through `big`: find the name in `big` (the whole name, exact or singular;
    with `whole` False also its head noun), then walk up its ancestors, nearest first, to the first
    whose names are nodes of `h`. None if none is within `max_up` steps."""
    g = ground(big, name)
    if not g.found or (whole and g.how not in ("exact", "lemma")):
        return None
    frontier = list(_things(big, g.nodes))
    seen = set(frontier)
    for step in range(1, max_up + 1):
        frontier = [p for n in frontier for p in big.parents[n] if p not in seen]
        seen.update(frontier)
        hits: list[int] = []
        for n in frontier:
            for key in _names_of(big, n):
                # our categories are often plural ("abrasives") where WordNet's lemma is singular
                for form in (key, key + "s", key + "es"):
                    hits.extend(x for x in h.lookup(form) if x not in hits)
        if hits:
            return Grounding(name, tuple(hits), g.matched, f"via {step} step(s) up {big.name}")
    return None


def _names_of(h: Hierarchy, node: int) -> list[str]:
    lemmas = h.attributes.get("lemmas")  # WordNet: every lemma of the synset, "|"-separated
    return lemmas[node].split("|") if lemmas is not None else [h.labels[node]]


def ground_receptacle(grounder, h: Hierarchy, name: str) -> Grounding:
    """Ground a receptacle name: what its definition says it holds (hierarchies with glosses), else
    the whole name if it is a node ("fridge", "shoe rack"), else what its leading words say it holds
    ("sports bin" -> "sports"); abstains on bare names ("shelf 2")."""
    words = [w for w in name.replace("_", " ").split() if not w.isdigit()]
    whole = " ".join(words)
    if all(w.lower() in RECEPTACLE_WORDS for w in words):
        return Grounding(name, (), reason=f"receptacle {name!r} says nothing about its contents")
    g = grounder(h, whole)
    if g.found and g.how in ("exact", "lemma", "attribute"):
        contents = gloss_contents(h, g.nodes) if g.how != "attribute" else ()
        if contents:
            return Grounding(name, contents, g.matched, "contents named in its definition")
        return g
    while words and words[-1].lower() in RECEPTACLE_WORDS:
        words = words[:-1]
    if not words or " ".join(words) == whole:
        return g if g.found and g.how == "attribute" else Grounding(name, (), reason=f"receptacle {name!r} says nothing about its contents")
    g = grounder(h, " ".join(words))
    # the leading words usually name the contents ("shoe rack"); only when they name a place to
    # keep things themselves ("pantry shelf") does their definition say what goes there
    storage = g.found and g.how != "attribute" and all(_is_storage(h, n) for n in g.nodes)
    contents = gloss_contents(h, g.nodes) if storage else ()
    return Grounding(name, contents, g.matched, "contents named in its definition") if contents else g


_STORAGE = frozenset({"container.n.01", "room.n.01", "furniture.n.01"})


def _is_storage(h: Hierarchy, node: int) -> bool:
    return any(h.labels[x] in _STORAGE for path in h.root_paths(node) for x in path)


@dataclass(eq=False)
class Expert:
    """A hierarchy queried by WUP. `grounding` is "object" (the thing a name denotes) or "attribute"
    (its colour/size/state words). `default` names a node for names that do not ground (an
    attribute tree's "unmarked"), or None to abstain on them.

    `modifiers` (beyond the paper) is an attribute hierarchy for the words a grounding left over:
    "dirty bowl" then becomes a node with two parents, "bowl" and "dirty", so it is close both to
    bowls and to other dirty things, and WUP takes the better path as for any multi-parent node.
    `backoff` (beyond the paper) is a larger hierarchy (WordNet) for names this one lacks: the name
    is found there and grounded to its nearest ancestor that this hierarchy knows ("bagel" -> bread).
    """

    name: str
    hierarchy: Hierarchy
    grounding: str = "object"
    default: str | None = None
    modifiers: Hierarchy | None = None
    things_only: bool = False
    backoff: Hierarchy | None = None
    _groundings: dict = field(default_factory=dict, repr=False)
    _sims: dict = field(default_factory=dict, repr=False)
    _matrices: dict = field(default_factory=dict, repr=False)
    _paths: dict = field(default_factory=dict, repr=False)

    def ground(self, obj: str) -> Grounding:
        """Where `obj` lands in this expert (memoised); `.found` is False when it abstains."""
        g = self._groundings.get(obj)
        if g is None and obj.startswith(RECEPTACLE):
            g = ground_receptacle(GROUNDERS[self.grounding], self.hierarchy, obj[len(RECEPTACLE):])
            self._groundings[obj] = g
        elif g is None:
            g = GROUNDERS[self.grounding](self.hierarchy, obj)
            if self.things_only and g.found:
                g = replace(g, nodes=_things(self.hierarchy, g.nodes))
            if self.backoff is not None and self.grounding == "object" and g.how not in ("exact", "lemma"):
                # the whole name in the backoff first, then our own partial match, then the
                # backoff's partial match ("potato masher" -> masher -> kitchen utensil)
                g = (backoff_ground(self.hierarchy, self.backoff, obj) or (g if g.found else None)
                     or backoff_ground(self.hierarchy, self.backoff, obj, whole=False) or g)
            if not g.found and self.default is not None:
                g = Grounding(obj, self.hierarchy.lookup(self.default), self.default, "default")
            self._groundings[obj] = g
        return g

    def similarity(self, a: str, b: str) -> float | None:
        """rho(a, b): best WUP over the senses of both names; None when either does not ground."""
        key = (a, b) if a <= b else (b, a)
        if key in self._sims:
            return self._sims[key]
        pa, pb = self.paths(a), self.paths(b)
        value = wup_paths(pa, pb) if pa and pb else None
        self._sims[key] = value
        return value

    def paths(self, obj: str) -> tuple[tuple, ...]:
        """Root paths of every sense `obj` grounds to (empty when it does not ground); with
        `modifiers`, a modified name gets its own node below its head and its modifier words."""
        cached = self._paths.get(obj)
        if cached is not None:
            return cached
        g = self.ground(obj)
        paths = tuple(p for n in g.nodes for p in self.hierarchy.root_paths(n))
        if paths and self.modifiers is not None and g.modifiers and not obj.startswith(RECEPTACLE):
            attrs = ground_attributes(self.modifiers, " ".join(g.modifiers))
            if attrs.found:
                own = ("modified", obj)
                paths = tuple(p + (own,) for p in paths) + tuple(
                    tuple(("modifier", x) for x in q) + (own,) for a in attrs.nodes for q in self.modifiers.root_paths(a))
        self._paths[obj] = paths
        return paths

    def similarity_matrix(self, objects: list[str], needed=None) -> np.ndarray:
        """rho for every pair of `objects` (n x n, NaN where an object does not ground; diagonal 1).

        `needed` (an n x n bool matrix) limits the work to those entries; the others stay NaN.
        """
        key = tuple(objects)
        if needed is None and key in self._matrices:
            return self._matrices[key].copy()
        n = len(objects)
        S = np.full((n, n), np.nan)
        for i in range(n):
            if not self.ground(objects[i]).found:
                continue
            S[i, i] = 1.0
            for j in range(i + 1, n):
                if needed is not None and not needed[i, j]:
                    continue
                v = self.similarity(objects[i], objects[j])
                if v is not None:
                    S[i, j] = S[j, i] = v
        if needed is None and len(self._matrices) < 64:  # the same object set recurs across users
            self._matrices[key] = S.copy()
        return S


# WUP depths are in edges, root 0 (hierarchy.py): a pair sharing only the root scores 0, and every WUP is
# lower than under the node-count convention (root 1, NLTK), so the paper's 0.4 floor is stricter here.
def expert_predictions(S: np.ndarray, R: np.ndarray, min_similarity: float = 0.4) -> np.ndarray:
    """The paper's expert rating for every pair at once (n x n; NaN where the expert abstains).

    r(a, b) = rho_ab + eta1 * sum_l rho_al (r(l, b) - rho_lb) over objects l whose rating with b is
    known, with eta1 = 1 / sum_l rho_al. When a is new (no ratings) this is exactly the paper's
    equation; when both a and b have ratings, but not together, the sum also runs over the known
    pairs (a, m) weighted by rho_bm (the paper's sugar/coffee case). The pair (a, b)'s own rating is
    never used, so on a known pair this is its leave-one-out prediction. Abstains when rho_ab is
    unknown, or every rho to the objects used is below `min_similarity`.
    S: similarities (NaN = not grounded); R: ratings (NaN = unknown), both symmetric.
    """
    valid = ~np.isnan(S)
    known = ~np.isnan(R) & valid
    np.fill_diagonal(known, False)
    W = np.where(valid, S, 0.0)
    np.fill_diagonal(W, 0.0)
    M = known.astype(float)
    res = np.where(known, np.nan_to_num(R) - W, 0.0)
    num1 = W @ res          # [a, b]: sum_l rho_al (r_lb - rho_lb)
    den1 = W @ M            # [a, b]: sum_l rho_al over known (l, b)
    num, den = num1 + num1.T, den1 + den1.T
    # largest rho used for each pair, from either side
    side = (W[:, :, None] * M[None, :, :]).max(axis=1)
    maxw = np.maximum(side, side.T)
    with np.errstate(invalid="ignore", divide="ignore"):
        pred = W + num / den
    abstain = ~valid | (den <= 0) | (maxw < min_similarity)
    pred[abstain] = np.nan
    np.fill_diagonal(pred, np.nan)
    return pred
