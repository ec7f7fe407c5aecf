"""Ground free-text object names ("Coke can", "dark purple shirt") to nodes of a hierarchy."""

from __future__ import annotations

from dataclasses import dataclass

from tidyplan.preferences.experts.hierarchy import Hierarchy, normalize

# WordNet's detachment rules for nouns (morphy): plural ending -> singular ending.
# Plus two for irregular plurals that WordNet lists as exceptions ("knives", "tomatoes"), so that
# hierarchies without WordNet's exception list still find them.
_NOUN_SUFFIXES = (("ses", "s"), ("xes", "x"), ("zes", "z"), ("ches", "ch"), ("shes", "sh"),
                  ("men", "man"), ("ies", "y"), ("ves", "fe"), ("ves", "f"), ("oes", "o"), ("s", ""))
# Words that never ground an object on their own when they are only part of a longer name.
_STOP = frozenset("a an the of and or with for in on to my your his her our their some".split())


@dataclass(frozen=True)
class Grounding:
    """Where a name landed: `nodes` (empty when it did not), the `matched` phrase, `how`, leftover
    `modifiers`, and a `reason` when nothing was found."""

    name: str
    nodes: tuple[int, ...]
    matched: str = ""
    how: str = ""
    modifiers: tuple[str, ...] = ()
    reason: str = ""

    @property
    def found(self) -> bool:
        return bool(self.nodes)


def singular_forms(word: str) -> list[str]:
    """Candidate singular forms of an English noun by WordNet's suffix rules (may include non-words)."""
    out = []
    for suffix, repl in _NOUN_SUFFIXES:
        if word.endswith(suffix) and len(word) > len(suffix) + 1:
            out.append(word[: len(word) - len(suffix)] + repl)
    return out


def _spellings(phrase: str) -> list[str]:
    forms = [phrase]
    if "-" in phrase:
        forms += [phrase.replace("-", " "), phrase.replace("-", "")]
    elif " " in phrase:
        forms += [phrase.replace(" ", "-"), phrase.replace(" ", "")]
    return forms


def _lookup(h: Hierarchy, phrase: str) -> tuple[tuple[int, ...], str, str]:
    for form in _spellings(phrase):
        nodes = h.lookup(form)
        if nodes:
            return nodes, form, "exact"
    words = phrase.split()
    for single in singular_forms(words[-1]):
        form = " ".join(words[:-1] + [single])
        for f in _spellings(form):
            nodes = h.lookup(f)
            if nodes:
                return nodes, f, "lemma"
    return (), "", ""


def ground(h: Hierarchy, name: str) -> Grounding:
    """Ground `name` in `h`: the whole name (exact, other spellings, singular), then "Y" of "X of Y",
    then ever shorter trailing word groups down to the head noun, and last the leading words as the
    kind of thing ("toy train" -> toy). Abstains (no nodes, a reason) when none of these is a node.
    """
    phrase = normalize(name)
    if not phrase:
        return Grounding(name, (), reason="empty name")
    nodes, form, how = _lookup(h, phrase)
    if nodes:
        return Grounding(name, nodes, form, how)
    candidates: list[tuple[str, tuple[str, ...], str]] = []
    if " of " in phrase:
        head, _, content = phrase.partition(" of ")
        candidates.append((content, tuple(head.split()), "content of container"))
        candidates.append((head, (), "container of content"))
        phrase = head
    words = phrase.split()
    for i in range(1, len(words)):
        sub = " ".join(words[i:])
        how = "head noun" if i == len(words) - 1 else "multi-word entry"
        candidates.append((sub, tuple(words[:i]), how))
    # last resort: a leading word group as the category ("toy train" -> toy, "garden gnome" ->
    # garden), as English compounds often name the kind of thing first
    for i in range(len(words) - 1, 0, -1):
        candidates.append((" ".join(words[:i]), tuple(words[i:]), "leading words as its kind"))
    for sub, mods, how in candidates:
        if sub in _STOP or len(sub) < 3:
            continue
        nodes, form, kind = _lookup(h, sub)
        if nodes:
            return Grounding(name, nodes, form, how + (" (singular)" if kind == "lemma" else ""), mods)
    return Grounding(name, (), reason=f"{h.name}: no node for {normalize(name)!r}, its singular, "
                                       f"or its head noun {words[-1]!r}")


def ground_attributes(h: Hierarchy, name: str) -> Grounding:
    """Ground the words of `name` that name an attribute node (a colour, a size, a state).

    Two-word attributes ("dark purple") are tried before single words; a name with no attribute word
    does not ground.
    """
    words = normalize(name).split()
    found: list[int] = []
    matched: list[str] = []
    i = 0
    while i < len(words):
        for span in (2, 1):
            sub = " ".join(words[i:i + span])
            if len(words[i:i + span]) == span and h.lookup(sub):
                found.extend(n for n in h.lookup(sub) if n not in found)
                matched.append(sub)
                i += span
                break
        else:
            i += 1
    if not found:
        return Grounding(name, (), reason=f"{h.name}: no attribute word in {normalize(name)!r}")
    return Grounding(name, tuple(found), " ".join(matched), "attribute")
