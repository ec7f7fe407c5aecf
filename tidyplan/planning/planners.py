"""The planner registry: every planner tidyplan can call, by name, and how to run each one."""

from __future__ import annotations

import importlib.util
import os
import shlex
import sys
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable, Mapping

from tidyplan.errors import InputError
from tidyplan.planning.errors import PlannerNotInstalledError, UnknownPlannerError, UnsolvableError, PlannerTimeoutError

DEFAULT_PLANNER = "fd"


@dataclass(frozen=True)
class Task:
    """One planner call: the PDDL files, where the plan goes, engine parameters, and the parsed problem
    (unified-planning's, for planners that take it directly)."""

    domain: Path
    problem: Path
    plan: Path
    workdir: Path
    params: Mapping[str, str]
    timeout: float | None
    up_problem: object = None


@dataclass(frozen=True)
class Planner:
    """A registered planner. Exactly one of `command` (Task -> argv, run without a shell) or `function`
    (Task -> exit code, run in a forked child) says how to run it; both write the plan to `task.plan`
    in the IPC format. `missing()` says why it cannot run here (None if it can)."""

    name: str
    description: str
    command: Callable[[Task], list[str]] | None = None
    function: Callable[[Task], int | None] | None = None
    missing: Callable[[], str | None] = field(default=lambda: None)
    params: tuple[tuple[str, str], ...] = ()  # (parameter, what it does and its default)
    any_params: bool = False  # True: take any parameter (unified-planning engines check their own)
    unsolvable_codes: frozenset[int] = frozenset()
    plan_codes: frozenset[int] = frozenset({0})  # exit codes with which a written plan is taken
    optimal: bool = False
    check: Callable[[Mapping[str, str]], None] | None = None  # raises InputError for a bad value
    env: Mapping[str, str] = field(default_factory=dict)  # extra environment for command planners
    prepare: Callable[[], None] | None = None  # run in the caller before forking (e.g. imports)

    def __post_init__(self):
        if (self.command is None) == (self.function is None):
            raise ValueError(f"planner {self.name!r}: give exactly one of command= or function=")

    def check_params(self, params: Mapping[str, str]) -> None:
        """Raise InputError for a parameter this planner does not take."""
        known = {p for p, _ in self.params}
        for key in params:
            if not self.any_params and key not in known:
                raise InputError(f"planner {self.name!r} takes no parameter {key!r}; it takes {sorted(known)}")
        if self.check is not None:
            self.check(params)


PLANNERS: dict[str, Planner] = {}


def register_planner(name: str, *, command: str | Callable[[Task], list[str]] | None = None,
                     function: Callable[[Task], int | None] | None = None, description: str = "",
                     missing: Callable[[], str | None] | None = None, params: tuple = (), any_params: bool = False,
                     unsolvable_codes=(), plan_codes=(0,), optimal: bool = False,
                     check: Callable[[Mapping[str, str]], None] | None = None, env: Mapping[str, str] | None = None,
                     prepare: Callable[[], None] | None = None, replace: bool = False) -> Planner:
    """Add a planner to PLANNERS and return it. `command` may be a template such as
    "myplanner {domain} {problem} {plan}" (split with shlex, placeholders substituted per argument).
    Raises ValueError if the name is taken (unless replace=True)."""
    if name in PLANNERS and not replace:
        raise ValueError(f"a planner named {name!r} is already registered")
    if isinstance(command, str):
        command = template_command(command)
    planner = Planner(name, description, command=command, function=function,
                      missing=missing or (lambda: None), params=tuple(params), any_params=any_params,
                      unsolvable_codes=frozenset(unsolvable_codes), plan_codes=frozenset(plan_codes),
                      optimal=optimal, check=check, env=dict(env or {}), prepare=prepare)
    PLANNERS[name] = planner
    return planner


def template_command(template: str) -> Callable[[Task], list[str]]:
    """An argv builder from a command template with {domain}, {problem} and optionally {plan} (without
    {plan}, the planner must write `sas_plan` in its working directory, as Fast Downward does)."""
    try:
        tokens = shlex.split(template)
    except ValueError as exc:
        raise InputError(f"cannot split planner command {template!r}: {exc}") from None
    if not tokens:
        raise InputError("empty planner command")
    joined = " ".join(tokens)
    for needed in ("{domain}", "{problem}"):
        if needed not in joined:
            raise InputError(f"planner command {template!r} has no {needed} placeholder")

    in_caller_cwd = "{plan}" in joined
    caller = Path.cwd()

    def build(task: Task) -> list[str]:
        plan = str(task.plan) if in_caller_cwd else str(task.workdir / "sas_plan")
        out = []
        for i, tok in enumerate(tokens):
            tok = tok.replace("{domain}", str(task.domain)).replace("{problem}", str(task.problem))
            tok = tok.replace("{plan}", plan)
            # Run in the temporary folder (no {plan}): a relative program path still means the caller's.
            if not in_caller_cwd and i == 0 and "/" in tok and not os.path.isabs(tok):
                tok = str(caller / tok)
            out.append(tok)
        return out

    build.writes_sas_plan = not in_caller_cwd  # type: ignore[attr-defined]
    build.in_caller_cwd = in_caller_cwd  # type: ignore[attr-defined]
    return build


def get_planner(name: str) -> Planner:
    """The planner called `name`: a registered one, `cmd:TEMPLATE`, or `up:ENGINE` for any
    unified-planning engine. Raises UnknownPlannerError (listing what exists) otherwise."""
    if name not in PLANNERS and not name.startswith(("cmd:", "up:")):
        from tidyplan.plugins import load_entry_points

        load_entry_points()  # a planner an installed package declares (entry point group tidyplan.planners)
    if name in PLANNERS:
        return PLANNERS[name]
    if name.startswith("cmd:"):
        template = name[4:].strip()
        return Planner(name, f"external command {template!r}", command=template_command(template),
                       missing=lambda: None)
    if name.startswith("up:"):
        return _up_planner(name, name[3:])
    raise UnknownPlannerError(f"unknown planner {name!r}; registered: {', '.join(PLANNERS)}; "
                              f"or 'cmd:PROGRAM {{domain}} {{problem}} {{plan}}', or 'up:ENGINE', or one a "
                              f"plugin registers (--plugin MODULE, entry point group tidyplan.planners)")


def ensure_installed(planner: Planner) -> None:
    """Raise PlannerNotInstalledError if the planner cannot run on this machine."""
    reason = planner.missing()
    if reason:
        raise PlannerNotInstalledError(f"planner {planner.name!r} is not installed here: {reason}")


def installed_planners() -> list[str]:
    """Names of the registered planners that can run here."""
    return [n for n, p in PLANNERS.items() if not p.missing()]


# ---- Fast Downward called directly (the default) --------------------------------------------------

# Greedy best-first search on hFF with its preferred operators: on tidy problems (5-80 objects, 3-12
# shelves) its plans are within 10% of the optimum where lama-first's are up to 15% longer, at the same
# speed (bench/bench_planning.py measures both).
FD_SEARCH = "let(h,ff(),eager_greedy([h],preferred=[h]))"


def _fd_driver() -> Path | None:
    spec = importlib.util.find_spec("up_fast_downward")
    if spec is None or spec.origin is None:
        return None
    return Path(spec.origin).parent / "downward" / "fast-downward.py"


def _fd_missing() -> str | None:
    driver = _fd_driver()
    if driver is None:
        return "the up-fast-downward package (which ships the Fast Downward binary) is not installed"
    for needed in (driver, _fd_search_binary()):
        if not needed.is_file():
            return f"{needed} does not exist"
    if importlib.util.find_spec("fast_downward") is None:
        return "Fast Downward's translator (package fast-downward.translate) is not installed"
    return None


def _fd_search_binary() -> Path | None:
    driver = _fd_driver()
    return None if driver is None else driver.parent / "builds" / "release" / "bin" / "downward"


def _fd_command(task: Task) -> list[str]:
    # Aliases (lama-first, anytime portfolios ...) need Fast Downward's own driver.
    return [sys.executable, str(_fd_driver()), "--plan-file", str(task.plan), "--alias", task.params["alias"],
            str(task.domain), str(task.problem)]


def _fd_run(task: Task) -> int:
    """Translate in this (forked) process, then become the search binary: this skips two Python
    start-ups of the driver route (driver, then translator), about 0.3 s a call on a busy machine."""
    os.chdir(task.workdir)  # Fast Downward writes output.sas (and the driver more) into the current directory
    if "alias" in task.params:
        os.execv(sys.executable, _fd_command(task))
    from fast_downward.translate import main as translate_main
    from fast_downward.translate import options as translate_options

    sas = task.workdir / "output.sas"
    translate_options.set_options([str(task.domain), str(task.problem), "--sas-file", str(sas)])
    try:
        translate_main.main()
    except SystemExit as exc:  # the translator exits with Fast Downward's codes (e.g. 31 input error)
        return exc.code if isinstance(exc.code, int) else 1
    sys.stdout.flush()
    fd = os.open(sas, os.O_RDONLY)
    os.dup2(fd, 0)
    binary = str(_fd_search_binary())
    os.execv(binary, [binary, "--search", task.params.get("search", FD_SEARCH), "--internal-plan-file", str(task.plan)])
    return 1  # not reached


def _fd_check(params: Mapping[str, str]) -> None:
    if "alias" in params and "search" in params:
        raise InputError("give the fd planner alias= or search=, not both")


def _fd_prepare() -> None:
    # Import the translator once in the parent, so every forked call finds it loaded.
    import fast_downward.translate.main  # noqa: F401


register_planner(
    "fd", function=_fd_run, missing=_fd_missing, prepare=_fd_prepare, check=_fd_check,
    description="Fast Downward's own driver on our PDDL files (the binary shipped in up-fast-downward); "
                "greedy best-first search with hFF and preferred operators by default. The default planner.",
    params=(("search", f"a Fast Downward search string (default {FD_SEARCH!r}; e.g. 'astar(lmcut())')"),
            ("alias", "a Fast Downward alias instead, e.g. lama-first, or seq-opt-lmcut for optimal plans")),
    # 10/11/12: the translator or search proved the task unsolvable or exhausted its search space.
    unsolvable_codes=(10, 11, 12),
    # 1-3: a plan was found, then memory or time ran out while improving it.
    plan_codes=(0, 1, 2, 3),
)


# ---- the pyperplan library, called directly ------------------------------------------------------

def _pyperplan_missing() -> str | None:
    return None if importlib.util.find_spec("pyperplan") else "the pyperplan package is not installed"


def _pyperplan_check(params: Mapping[str, str]) -> None:
    from pyperplan import planner as pp

    if params.get("search", "gbf") not in pp.SEARCHES:
        raise InputError(f"unknown pyperplan search {params['search']!r}; one of {sorted(pp.SEARCHES)}")
    if params.get("heuristic", "hff") not in pp.HEURISTICS:
        raise InputError(f"unknown pyperplan heuristic {params['heuristic']!r}; one of {sorted(pp.HEURISTICS)}")
    if params.get("preferred", "false").lower() in ("1", "true", "yes") and (
            params.get("heuristic", "hff") != "hff" or params.get("search", "gbf") not in ("gbf", "wastar", "astar", "ehs")):
        raise InputError("pyperplan's preferred operators need heuristic hff and search gbf, wastar, astar or ehs")


def _pyperplan_command(task: Task) -> list[str]:
    argv = [sys.executable, "-m", "tidyplan.planning.pyperplan_run", str(task.domain), str(task.problem), str(task.plan)]
    for key in ("search", "heuristic", "preferred"):
        if key in task.params:
            argv += [f"--{key}", task.params[key]]
    return argv


register_planner(
    "pyperplan-lib", command=_pyperplan_command, missing=_pyperplan_missing, check=_pyperplan_check,
    # pyperplan breaks ties by iterating over sets of strings: a fixed hash seed makes its plans repeatable.
    env={"PYTHONHASHSEED": "0"},
    description="the pyperplan library called directly (greedy best-first with hFF by default; its own "
                "default, breadth-first search, is hopeless past about 5 objects).",
    params=(("search", "astar, wastar, gbf (default), bfs, ehs, ids, sat"),
            ("heuristic", "hff (default), hadd, hmax, hsa, lmcut, landmark, blind"),
            ("preferred", "true to use hFF's preferred operators (default false)")),
    unsolvable_codes=(UnsolvableError.exit_code,),
)


# ---- unified-planning engines -------------------------------------------------------------------

def _up_engines() -> list[str]:
    from unified_planning.environment import get_environment

    return list(get_environment().factory.engines)


def _up_missing(engine: str) -> Callable[[], str | None]:
    def missing() -> str | None:
        if importlib.util.find_spec("unified_planning") is None:
            return "unified-planning is not installed"
        if engine not in _up_engines():
            return f"unified-planning has no engine {engine!r} installed (pip install up-{engine.split('-')[0]})"
        return None

    return missing


def _up_run(engine: str) -> Callable[[Task], int]:
    def run(task: Task) -> int:
        from unified_planning.engines import PlanGenerationResultStatus as Status
        from unified_planning.environment import get_environment
        from unified_planning.shortcuts import OneshotPlanner

        get_environment().credits_stream = None
        with OneshotPlanner(name=engine, params=dict(task.params)) as planner:
            result = planner.solve(task.up_problem, timeout=task.timeout)
        if result.status in (Status.SOLVED_SATISFICING, Status.SOLVED_OPTIMALLY):
            lines = []
            for ai in result.plan.actions:
                args = " ".join(str(p) for p in ai.actual_parameters)
                lines.append(f"({ai.action.name}{' ' + args if args else ''})\n")
            task.plan.write_text("".join(lines), encoding="utf-8")
            return 0
        if result.status in (Status.UNSOLVABLE_PROVEN, Status.UNSOLVABLE_INCOMPLETELY):
            return UnsolvableError.exit_code
        if result.status == Status.TIMEOUT:
            return PlannerTimeoutError.exit_code
        for log in result.log_messages or []:
            print(log.message, file=sys.stderr)
        print(f"unified-planning engine {engine} ended with status {result.status.name}", file=sys.stderr)
        return 1

    return run


def _up_planner(name: str, engine: str, description: str = "", optimal: bool = False) -> Planner:
    return Planner(name, description or f"unified-planning engine {engine!r}", function=_up_run(engine),
                   missing=_up_missing(engine), any_params=True, optimal=optimal,
                   unsolvable_codes=frozenset({UnsolvableError.exit_code}))


# The one-shot planners unified-planning knows by name; those not installed here are listed by
# `tidyplan planners` as such. Any other engine: --planner up:NAME.
_UP_ENGINES = {
    "fast-downward": ("Fast Downward through unified-planning (lama-first)", False),
    "fast-downward-opt": ("Fast Downward through unified-planning, optimal (A* with LM-cut)", True),
    "pyperplan": ("pyperplan through unified-planning (its defaults: weighted A* with hadd)", False),
    "pyperplan-opt": ("pyperplan through unified-planning, optimal (A* with LM-cut)", True),
    "symk": ("SymK through unified-planning", False),
    "symk-opt": ("SymK through unified-planning, optimal", True),
    "enhsp": ("ENHSP through unified-planning (needs Java)", False),
    "tamer": ("TAMER through unified-planning", False),
    "lpg": ("LPG through unified-planning", False),
    "aries": ("Aries through unified-planning", False),
}
for _engine, (_desc, _opt) in _UP_ENGINES.items():
    PLANNERS[_engine] = _up_planner(_engine, _engine, _desc + "; engine parameters pass through", _opt)
