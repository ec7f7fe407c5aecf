"""Planners and experts from outside tidyplan: Python entry points and `--plugin module.path` imports.

Entry point groups (in a plugin package's pyproject.toml, `[project.entry-points."GROUP"]`):

- `tidyplan.planners`: `NAME = "module:obj"`, where obj is a planner function `f(task) -> int | None`
  (the contract of `tidyplan.planning.Planner`: read `task.domain` / `task.problem`, or `task.up_problem`,
  write the plan to `task.plan`, return 0), a string holding a command template
  ("prog {domain} {problem} {plan}"), or a ready `tidyplan.planning.Planner`; registered as planner NAME.
- `tidyplan.experts`: `NAME = "module:factory"`, a function of no arguments returning a
  `tidyplan.preferences.experts.Expert`; registered as expert NAME.

A `--plugin module.path` module is imported and registers what it defines itself (with
`tidyplan.planning.register_planner` / `tidyplan.preferences.experts.register_expert`).
"""

from __future__ import annotations

import importlib
import sys
from importlib import metadata

from tidyplan.errors import InputError

PLANNER_GROUP = "tidyplan.planners"
EXPERT_GROUP = "tidyplan.experts"

_loaded: set[str] = set()


def _entry_points(group: str):
    return sorted(metadata.entry_points(group=group), key=lambda ep: ep.name)


def _register_planner(name: str, obj, origin: str) -> None:
    from tidyplan.planning.planners import PLANNERS, Planner, register_planner

    if name in PLANNERS:
        return  # already registered (by tidyplan itself, or a --plugin module): the first one stands
    if isinstance(obj, Planner):
        PLANNERS[name] = obj
    elif isinstance(obj, str):
        register_planner(name, command=obj, description=f"command from {origin}")
    elif callable(obj):
        doc = (getattr(obj, "__doc__", None) or "").strip().splitlines()
        register_planner(name, function=obj, description=(doc[0] if doc else f"function from {origin}"))
    else:
        raise InputError(f"{origin}: a planner entry point must be a function, a command template or a Planner, "
                         f"not {type(obj).__name__}")


def _register_expert(name: str, factory, origin: str) -> None:
    from tidyplan.preferences.experts.registry import PLUGIN_EXPERTS, register_expert

    if name in PLUGIN_EXPERTS:
        return
    if not callable(factory):
        raise InputError(f"{origin}: an expert entry point must be a function returning an Expert")
    register_expert(name, factory)


def load_entry_points(groups: tuple[str, ...] = (PLANNER_GROUP, EXPERT_GROUP)) -> list[str]:
    """Register every planner and expert the installed distributions declare (once per group); returns
    'group:name' of those registered now. A broken entry point is reported on stderr and skipped."""
    done = []
    for group in groups:
        if group in _loaded:
            continue
        _loaded.add(group)
        for ep in _entry_points(group):
            origin = f"entry point {ep.name} = {ep.value} ({group})"
            try:
                obj = ep.load()
                (_register_planner if group == PLANNER_GROUP else _register_expert)(ep.name, obj, origin)
            except Exception as exc:  # noqa: BLE001 - a broken plugin must not break tidyplan itself
                print(f"tidyplan: warning: skipping {origin}: {exc}", file=sys.stderr)
                continue
            done.append(f"{group}:{ep.name}")
    return done


def load_plugin(module: str) -> None:
    """Import `module` (a dotted path, found on sys.path or the current directory), which registers its
    planners and experts. Raises InputError naming the module if it cannot be imported."""
    if "" not in sys.path and "." not in sys.path:
        sys.path.insert(0, "")  # like `python -m`: a module beside the caller is found
    try:
        importlib.import_module(module)
    except Exception as exc:  # noqa: BLE001 - any failure of the plugin's import is the plugin's
        raise InputError(f"--plugin {module}: cannot import it ({type(exc).__name__}: {exc})") from None
