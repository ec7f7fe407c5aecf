"""Object names as every reader takes them: Unicode NFC, surrounding whitespace trimmed, case kept.

`Olive Oil` and `olive oil` stay two spellings, but no reader lets two names that differ only in case
(or only in Unicode composition, which NFC removes) become two objects where they would later merge
(PDDL names, catalog classes and hierarchy lookups compare names without case): that is an InputError.
"""

from __future__ import annotations

import re
import unicodedata
from typing import Iterable

from tidyplan.errors import InputError

# C0/C1 controls (terminal escapes, tabs, newlines), line/paragraph separators, bidirectional overrides
_CONTROL = re.compile(r"[\x00-\x1f\x7f-\x9f\u2028\u2029\u200e\u200f\u202a-\u202e\u2066-\u2069]")


def object_name(raw: object, *, what: str = "object name") -> str:
    """`raw` as NFC text with surrounding whitespace trimmed; InputError if empty, not text, or holding
    control characters (terminal escapes, newlines, tabs)."""
    if not isinstance(raw, str):
        raise InputError(f"{what} must be text, not {raw!r}")
    name = raw if raw.isascii() else unicodedata.normalize("NFC", raw)
    name = name.strip()
    if not name:
        raise InputError(f"empty {what} ({raw!r})")
    if _CONTROL.search(name):
        raise InputError(f"{what} {name!r} holds a control character")
    return name


def check_printable(name: str, *, what: str = "name") -> str:
    """`name` unchanged; InputError if it holds a control character (see `object_name`)."""
    if _CONTROL.search(name):
        raise InputError(f"{what} {name!r} holds a control character")
    return name


def case_key(name: str) -> str:
    """The form two names share when they differ only in case."""
    return name.casefold()


def case_clash(names: Iterable[str]) -> tuple[str, str] | None:
    """The first two distinct names (in the given order) that differ only in case, or None."""
    seen: dict[str, str] = {}
    for name in names:
        key = case_key(name)
        other = seen.setdefault(key, name)
        if other != name:
            return other, name
    return None


def check_case(names: Iterable[str], *, what: str = "object", path: str | None = None,
               line: int | None = None) -> None:
    """InputError naming two of `names` that differ only in case (they would merge downstream)."""
    clash = case_clash(names)
    if clash is not None:
        a, b = clash
        raise InputError(f"{what} names {a!r} and {b!r} differ only in case; spell them the same "
                         "(one object) or differently (two)", path=path, line=line)
