"""Our synthetic household placement scenarios (dev and held-out test) and their accuracy."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from tidyplan.errors import InputError
from tidyplan.inputs import load_yaml
from tidyplan.preferences.experts.placement import place_objects

DATA = Path(__file__).parent / "data" / "household"
SPLITS = {"dev": DATA / "dev.yaml", "test": DATA / "test.yaml"}


@dataclass(frozen=True)
class HouseholdScenario:
    """One room: `receptacles`, the person's `examples` {object: receptacle}, and the `new` objects
    with the receptacle the person chose. Synthetic, written by hand."""

    name: str
    receptacles: tuple[str, ...]
    examples: dict[str, str]
    new: dict[str, str]

    def arrangement(self) -> dict[str, list[str]]:
        arr = {r: [] for r in self.receptacles}
        for o, r in self.examples.items():
            arr[r].append(o)
        return arr


def load_household(split: str) -> list[HouseholdScenario]:
    """The scenarios of `split` ("dev" or "test"); InputError names a receptacle that is not listed."""
    if split not in SPLITS:
        raise InputError(f"unknown split {split!r}; choose from {', '.join(SPLITS)}")
    path = SPLITS[split]
    out = []
    for item in load_yaml(path, what="household scenarios").data:
        recs = tuple(str(r) for r in item["receptacles"])
        examples = {str(k): str(v) for k, v in item["examples"].items()}
        new = {str(k): str(v) for k, v in item["new"].items()}
        for o, r in {**examples, **new}.items():
            if r not in recs:
                raise InputError(f"scenario {item['name']}: {o!r} goes to {r!r}, not a listed receptacle", path=str(path))
        out.append(HouseholdScenario(str(item["name"]), recs, examples, new))
    return out


def evaluate_household(scenarios, experts, method: str = "mixture", **kwargs) -> dict:
    """Fraction of new objects placed where the person put them, with per-object rows; `method` and
    `kwargs` as for `place_objects` (default: the tuned mixture, which `kwargs` configure)."""
    rows = []
    for sc in scenarios:
        placed = place_objects(sc.arrangement(), list(sc.new), experts, method=method, **kwargs)
        for o, truth in sc.new.items():
            rows.append({"scenario": sc.name, "object": o, "truth": truth,
                         "placed": placed.assignment[o], "how": placed.how[o],
                         "correct": placed.assignment[o] == truth})
    n = len(rows)
    return {"accuracy": sum(r["correct"] for r in rows) / n if n else float("nan"), "n": n, "rows": rows}
