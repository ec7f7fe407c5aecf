"""Object and location names ↔ valid PDDL names, in both directions, stable for a given set of names."""

from __future__ import annotations

import json
import re
import unicodedata
from dataclasses import dataclass
from typing import Iterable

# PDDL's own words and the tidy domains' types, predicates and actions: an object called "on" or
# "object" would make the written file ambiguous or rejected by some parsers.
RESERVED = frozenset(
    """define domain problem requirements types constants predicates functions action parameters
    precondition effect objects init goal and or not imply exists forall when either object
    number increase decrease assign scale-up scale-down minimize maximize total-cost
    item location count robot-at on holding hand-empty path unlimited free succ
    navigate pick place pick-counted place-counted""".split()
)

_VALID = re.compile(r"^[a-z][a-z0-9_]*$")
_HEADER = "; tidyplan name "
_HEADER_LINE = re.compile(r"^; tidyplan name (\S+) = (\".*\")\s*$")


def pddl_name(name: str) -> str:
    """The PDDL spelling of `name` before de-duplication: lower case ASCII, `_` for anything else."""
    ascii_name = unicodedata.normalize("NFKD", name).encode("ascii", "ignore").decode("ascii")
    stem = re.sub(r"[^a-z0-9]+", "_", ascii_name.lower()).strip("_")
    if not stem:
        stem = "x"
    if not stem[0].isalpha():
        stem = "x_" + stem
    return stem


@dataclass(frozen=True)
class NameMap:
    """A bijection between names as people write them and PDDL names; unknown names map to themselves."""

    pairs: tuple[tuple[str, str], ...] = ()  # (original, pddl), sorted by original

    @classmethod
    def build(cls, names: Iterable[str], reserved: Iterable[str] = ()) -> "NameMap":
        """Map every name to a distinct valid PDDL name, avoiding `reserved` and PDDL's own words."""
        taken = set(RESERVED) | set(reserved)
        pairs = []
        originals = sorted(set(names))
        # Names that are already valid PDDL keep their spelling, so "shelf_2" stays "shelf_2" even when
        # "Shelf 2" is also present (that one becomes "shelf_2_2").
        exact = [n for n in originals if _VALID.match(n) and n not in taken]
        for n in exact:
            taken.add(n)
            pairs.append((n, n))
        for n in originals:
            if n in exact:
                continue
            stem = pddl_name(n)
            candidate, k = stem, 2
            while candidate in taken:
                candidate, k = f"{stem}_{k}", k + 1
            taken.add(candidate)
            pairs.append((n, candidate))
        return cls(tuple(sorted(pairs)))

    @property
    def to_pddl(self) -> dict[str, str]:
        return dict(self.pairs)

    @property
    def from_pddl(self) -> dict[str, str]:
        return {p: o for o, p in self.pairs}

    def pddl(self, name: str) -> str:
        """The PDDL name for `name` (KeyError if the map does not know it)."""
        return self.to_pddl[name]

    def original(self, pddl: str) -> str:
        """The name people use for PDDL name `pddl`; names outside the map (slot counters) are returned as is."""
        return self.from_pddl.get(pddl, pddl)

    def header(self) -> str:
        """PDDL comment lines recording every renamed name, so a problem file carries its own map."""
        return "".join(f"{_HEADER}{p} = {json.dumps(o)}\n" for o, p in self.pairs if o != p)

    @classmethod
    def from_header(cls, text: str, *, path: str | None = None) -> "NameMap":
        """The map recorded in a problem file's comment lines (an empty map if there are none).

        MalformedPDDLError (naming the line) for a header line that is not `; tidyplan name PDDL = "json"`
        with a valid PDDL name and a non-empty name free of control characters, or for a name recorded twice.
        """
        from tidyplan.errors import InputError
        from tidyplan.naming import check_printable
        from tidyplan.planning.errors import MalformedPDDLError

        pairs: dict[str, str] = {}
        originals: set[str] = set()
        for lineno, line in enumerate(text.splitlines(), start=1):
            if not line.startswith(_HEADER):
                continue
            m = _HEADER_LINE.match(line)
            try:
                if not m or not _VALID.match(m.group(1)):
                    raise ValueError("expected `; tidyplan name PDDL_NAME = \"original name\"`")
                original = json.loads(m.group(2))
                if not isinstance(original, str) or not original.strip():
                    raise ValueError(f"the recorded name must be non-empty text, not {original!r}")
                check_printable(original, what="recorded name")
            except (ValueError, InputError) as exc:  # JSONDecodeError is a ValueError
                raise MalformedPDDLError(f"bad name header: {exc}", path=path, line=lineno) from None
            if m.group(1) in pairs or original in originals:
                raise MalformedPDDLError(f"name header records {m.group(1)!r} / {original!r} twice", path=path,
                                         line=lineno)
            pairs[m.group(1)] = original
            originals.add(original)
        return cls(tuple(sorted((o, p) for p, o in pairs.items())))
