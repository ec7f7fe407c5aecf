"""Where development data are found: a file named by an environment variable, else under `shared/data` beside the checkout."""

from __future__ import annotations

import os
from pathlib import Path


def dev_file(env: str, *parts: str) -> Path | None:
    """$`env` when set, else `shared/data/<parts...>` in a folder above the source checkout (where the
    team and CI keep development data, which the project does not ship); None when neither exists."""
    named = os.environ.get(env)
    if named:
        return Path(named)
    for up in Path(__file__).resolve().parents[:4]:
        p = up.parent.joinpath("shared", "data", *parts)
        if p.is_file():
            return p
    return None
