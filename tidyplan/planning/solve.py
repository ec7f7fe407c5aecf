"""Solve a tidy problem with a registered planner, under a time limit, and return the validated Plan."""

from __future__ import annotations

import math
import shutil
import tempfile
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Callable, Mapping

from tidyplan.errors import InputError
from tidyplan.planning.errors import (InvalidPlanError, PlannerCrashError, PlannerTimeoutError,
                                      PlannerNotInstalledError, UnsolvableError)
from tidyplan.planning.names import NameMap
from tidyplan.planning.planners import DEFAULT_PLANNER, Planner, Task, ensure_installed, get_planner
from tidyplan.planning.problem import TidyProblem, build_problem, read_problem
from tidyplan.planning.process import CRASH, run_command, run_function
from tidyplan.planning.scene import Scene
from tidyplan.planning.validate import parse_plan_text, plan_text, to_up_plan, validate_plan

DEFAULT_TIMEOUT = 60.0

Action = tuple[str, tuple[str, ...]]


@dataclass(frozen=True)
class Plan:
    """A validated plan. `actions` are (action, args) in PDDL names; `steps()` gives the same with the
    names people use ("olive oil", not "olive_oil"); `seconds` is the planner's wall time."""

    actions: tuple[Action, ...]
    names: NameMap
    planner: str
    seconds: float
    up_problem: object = field(default=None, compare=False, repr=False)  # the unified-planning Problem
    _up_item: Callable[[str], object] | None = field(default=None, compare=False, repr=False)

    def __len__(self) -> int:
        return len(self.actions)

    def steps(self) -> list[tuple[str, tuple[str, ...]]]:
        """The plan with object and location names mapped back from PDDL."""
        return [(name, tuple(self.names.original(a) for a in args)) for name, args in self.actions]

    def primitives(self) -> list[tuple[str, tuple[str, ...]]]:
        """The robot's primitives in object names: ("navigate", (from, to)), ("pick", (object, location)),
        ("place", (object, location)); the capacity domain's counted variants and slot counters dropped."""
        out = []
        for name, args in self.steps():
            base = name.removesuffix("-counted")
            out.append((base, args if base == "navigate" else args[:2]))
        return out

    def pddl(self) -> str:
        """The plan in the usual `(action arg ...)` form, one step a line."""
        return plan_text(self.actions)

    def to_up(self):
        """The plan as a unified-planning SequentialPlan over `up_problem`'s own actions and objects."""
        if self._up_item is None:
            return to_up_plan(self.up_problem, self.actions)
        from unified_planning.plans import ActionInstance, SequentialPlan

        return SequentialPlan([ActionInstance(self._up_item(name), tuple(self._up_item(a) for a in args))
                               for name, args in self.actions])


def _is_up_problem(obj) -> bool:
    try:
        from unified_planning.model import Problem
    except ImportError:
        return False
    return isinstance(obj, Problem)


def from_up_problem(problem, directory: Path) -> tuple[TidyProblem, Callable[[str], object]]:
    """A TidyProblem for any unified-planning Problem, written as PDDL into `directory`, and the map
    from the PDDL names written back to the Problem's own actions and objects."""
    from unified_planning.io import PDDLWriter

    writer = PDDLWriter(problem)
    dpath, ppath = directory / "up-domain.pddl", directory / "up-problem.pddl"
    writer.write_domain(str(dpath))
    writer.write_problem(str(ppath))
    return read_problem(dpath, ppath), writer.get_item_named


def _find_plan(plan: Path) -> Path | None:
    # Anytime planners following the IPC convention write plan.1, plan.2, ...; the last is the best.
    if plan.is_file():
        return plan
    numbered = sorted(plan.parent.glob(plan.name + ".*"),
                      key=lambda p: int(p.suffix[1:]) if p.suffix[1:].isdigit() else -1)
    numbered = [p for p in numbered if p.suffix[1:].isdigit()]
    return numbered[-1] if numbered else None


def solve(problem, problem_path: str | Path | None = None, *,
          planner: str = DEFAULT_PLANNER, timeout: float | None = DEFAULT_TIMEOUT,
          params: Mapping[str, str] | None = None) -> Plan:
    """Plan for a TidyProblem, a unified-planning Problem, or a domain file + problem file
    (`solve(domain, problem, ...)`); the validated Plan (`Plan.to_up()` gives unified-planning's plan).
    Raises UnknownPlannerError, PlannerNotInstalledError, MalformedPDDLError, UnsolvableError,
    PlannerTimeoutError, PlannerCrashError or InvalidPlanError (each with its exit code)."""
    if timeout is not None and not 0 < timeout < math.inf:  # NaN fails this too: NaN would mean no limit
        raise InputError(f"planner timeout must be a finite number of seconds > 0, not {timeout!r}")
    spec: Planner = get_planner(planner)
    params = dict(params or {})
    spec.check_params(params)
    ensure_installed(spec)
    workdir = Path(tempfile.mkdtemp(prefix="tidyplan-"))
    up_item = None
    original = problem
    try:
        if _is_up_problem(problem):
            problem, up_item = from_up_problem(problem, workdir)
        elif not isinstance(problem, TidyProblem):
            if problem_path is None:
                raise TypeError("solve(domain, problem_path): give the problem file too")
            problem = read_problem(problem, problem_path)
        ppath = problem.problem_path
        if ppath is None:
            ppath = workdir / "problem.pddl"
            ppath.write_text(problem.pddl(), encoding="utf-8")
        task = Task(domain=problem.domain_path.resolve(), problem=Path(ppath).resolve(),
                    plan=workdir / "plan.txt", workdir=workdir, params=params, timeout=timeout,
                    up_problem=problem.problem)
        label = f"planner {spec.name!r}"
        if spec.command is not None:
            argv = spec.command(task)
            # cmd: templates that name {plan} run where the caller is, so relative paths in them work;
            # the rest run in the temporary folder, where they leave sas_plan and their other files.
            cwd = None if getattr(spec.command, "in_caller_cwd", False) else str(workdir)
            finished = run_command(argv, timeout=timeout, cwd=cwd, label=label, env=dict(spec.env))
            if getattr(spec.command, "writes_sas_plan", False):
                task = replace(task, plan=workdir / "sas_plan")
        else:
            if spec.prepare is not None:
                spec.prepare()
            finished = run_function(lambda: spec.function(task), timeout=timeout, label=label)
        code = finished.returncode
        plan_file = _find_plan(task.plan)
        if code == PlannerTimeoutError.exit_code and spec.function is not None:
            raise PlannerTimeoutError(f"{label} gave up at the time limit of {timeout:g} s")
        if code in spec.unsolvable_codes or (code == 0 and plan_file is None):
            raise UnsolvableError(f"{label} found no plan: it reports the goal unreachable from the initial state"
                                  + (f" (exit code {code})" if code else " (it exited cleanly without one)"))
        if code not in spec.plan_codes or plan_file is None:
            how = f"was killed by signal {-code}" if code < 0 else f"exited with code {code}"
            if code == CRASH and spec.function is not None:
                how = "raised an exception"
            tail = finished.tail()
            raise PlannerCrashError(f"{label} {how} without a plan" + (f":\n{tail}" if tail else ""))
        actions = parse_plan_text(plan_file.read_text(encoding="utf-8", errors="replace"), source=str(plan_file.name))
    finally:
        shutil.rmtree(workdir, ignore_errors=True)
    validate_plan(problem.problem, actions)  # every plan, whichever planner it came from
    up_problem = original if up_item is not None else problem.problem
    return Plan(tuple(actions), problem.names, spec.name, finished.seconds, up_problem, up_item)


def plan_scene(scene: Scene, assignment: Mapping[str, str], *, domain: str | Path = "tidy",
               planner: str = DEFAULT_PLANNER, timeout: float | None = DEFAULT_TIMEOUT,
               params: Mapping[str, str] | None = None) -> Plan:
    """Build the problem for `scene` and `assignment` and solve it (the episode's re-planning entry)."""
    return solve(build_problem(scene, assignment, domain=domain), planner=planner, timeout=timeout, params=params)
