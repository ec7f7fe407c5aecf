"""The shipped PDDL domains, by name: plain tidy-up, and tidy-up with shelf capacity."""

from __future__ import annotations

from pathlib import Path

import tidyplan.domains as _shipped  # the folder domains/, installed as package data
from tidyplan.errors import InputError

DOMAIN_DIR = Path(_shipped.__file__).resolve().parent

# name -> file in domains/. "tidy" lets any location hold any number of objects (fast, and exact
# for the lower bound); "tidy-capacity" counts free slots so a full shelf is respected.
DOMAINS: dict[str, Path] = {
    "tidy": DOMAIN_DIR / "tidy.pddl",
    "tidy-capacity": DOMAIN_DIR / "tidy-capacity.pddl",
}


def domain_path(domain: str | Path) -> Path:
    """The file of a shipped domain by name, or `domain` itself if it is a path to an existing file."""
    if str(domain) in DOMAINS:
        return DOMAINS[str(domain)]
    p = Path(domain)
    if p.is_file():
        return p
    raise InputError(f"unknown domain {str(domain)!r}: not a file and not one of {sorted(DOMAINS)}")
