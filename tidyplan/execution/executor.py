"""Carry out a grounded plan with the primitives, check every effect in the world, re-plan on failure."""

from __future__ import annotations

import math
import sys
import time
from dataclasses import dataclass, field, replace
from typing import Callable, Mapping

from tidyplan.sim.budget import BudgetExceeded, cpu_now
from tidyplan.sim.primitives import Grasp, Navigate, Place, Result, Scene, SeenObject, Surface
from tidyplan.sim.robot import BasePose
from tidyplan.execution.effects import judge_physics

Action = tuple[str, tuple[str, ...]]  # ("pick", ("tea", "table")), in the names people use
HOME = "home"  # the planning location of the robot's parking spot out of the cameras' views
TABLE = "table"  # where a fallen object is stood up again before it is taken to its goal
STEP_BUDGET_S = 60.0   # CPU s one navigate / pick / place may use (planning, settling included); ~1-3 s is usual
RUN_BUDGET_S = 900.0   # CPU s the whole run (steps, looks, re-plans) may use before it gives up


@dataclass(frozen=True)
class Observation:
    """What perception reported: where each seen object is (location name, or None when it lies in no
    location, e.g. on the floor), each seen object's box, and the objects no view could see."""

    located: Mapping[str, str | None]
    objects: Mapping[str, SeenObject]
    unseen: tuple[str, ...] = ()
    toppled: tuple[str, ...] = ()  # seen in a location but not upright there (tidyplan.execution.effects)


@dataclass(frozen=True)
class StepRecord:
    """One executed action: which try of the plan it was in, the primitive's verdict and the check's."""

    attempt: int
    action: str
    args: tuple[str, ...]
    ok: bool
    reason: str
    seconds: float

    def as_dict(self) -> dict:
        return {"attempt": self.attempt, "action": self.action, "args": list(self.args), "ok": self.ok,
                "reason": self.reason, "seconds": round(self.seconds, 3)}


@dataclass(frozen=True)
class ExecutionReport:
    """How execution went: `ok` if every goal holds in the world at the end; `replans` used; `reason`
    says why not; `plans` are the action lists executed, the first one and each re-plan; `set_aside`
    names each object whose goal was dropped (and why) so the rest of the tidy-up could go on."""

    ok: bool
    steps: tuple[StepRecord, ...]
    replans: int
    reason: str
    plans: tuple[tuple[Action, ...], ...]
    final: Observation | None = None
    unseen_kept: tuple[str, ...] = ()  # objects perception missed, kept where the robot last knew them
    set_aside: Mapping[str, str] = field(default_factory=dict)

    def as_dict(self) -> dict:
        return {"ok": self.ok, "replans": self.replans, "reason": self.reason,
                "unseen_kept": list(self.unseen_kept), "set_aside": dict(self.set_aside),
                "steps": [s.as_dict() for s in self.steps],
                "plans": [[[a, list(args)] for a, args in plan] for plan in self.plans]}


def lying_shape(seen: SeenObject, surface_z: float, tilt_deg: float | None) -> SeenObject:
    """The robot's model of an object lying over (`seen` as it stands in the catalog): fallen on its back
    or front (tilted past 60 deg), its height lies along the floor across its width and its depth stands
    up, its centre that high over the surface (a front marker seen facing up puts the seen centre too
    low). Leaning less, or unknown, it is kept as it is."""
    if tilt_deg is None or tilt_deg < 60.0:
        return seen
    hx, hy, hz = seen.half_extents
    x, y, _ = seen.position
    return replace(seen, position=(x, y, surface_z + hy), half_extents=(hx, hz, hy))


def surfaces_from_locations(locations: Mapping) -> dict[str, Surface]:
    """Primitive surfaces from `sim.layout.Location`s: the volume above each supporting surface."""
    out = {}
    for name, loc in locations.items():
        a = loc.approach
        lo = (loc.surface_lo[0], loc.surface_lo[1], loc.surface_lo[2])
        kind = getattr(loc, "kind", "")
        entry = "top" if kind == "box" else "front"
        out[name] = Surface(name, BasePose(a.x, a.y, a.yaw), lo, tuple(loc.volume_hi), entry,
                            open_top=kind in ("box", "table"), rim=getattr(loc, "rim", None))
    return out


def planning_locations(surfaces: Mapping[str, Surface]) -> tuple[str, ...]:
    """The planner's locations: every surface plus the robot's home."""
    return tuple(surfaces) + (HOME,)


def park_pose(robot, surface: Surface) -> BasePose:
    """Where the base waits in front of `surface`: its approach pose moved back to leave the arm room."""
    a = surface.approach
    back = robot.spec.park_back
    return BasePose(a.x - back * math.cos(a.yaw), a.y - back * math.sin(a.yaw), a.yaw)


@dataclass
class Executor:
    """Runs plans in `scene` (the physics world with the robot in it).

    `perceive()` looks at the world (the robot first drives to `home`, out of the cameras' way);
    `plan(state, goals)` returns a plan, as object-name actions, for a SCENE.yaml-style `state` dict
    `{robot, locations, objects, holding}` and the goals still pursued (the episode passes its planner,
    so re-plans use the same one);
    `container_of(name)` says where the physics has object `name` (the effect checks). `faults` injects
    failures: `{"tea": "slip"}` makes the first grasp of tea slip, `"slip-always"` every one, `"topple"`
    knocks over the first placement of it. `rest_state(name)` (a `sim.world.RestState`) is the robot's
    sense of a placement's outcome: a place whose object is not inside, upright and at rest failed.
    Budgets (CPU seconds of this process, so machine load does not trip them): each step may use
    `step_budget` (an overrun fails the step with a reason, like any other failure), the run
    `run_budget`, and the number of re-plans is capped; past a cap the run gives up and reports why.
    """

    scene: Scene
    surfaces: Mapping[str, Surface]
    perceive: Callable[[], Observation]
    plan: Callable[[dict, Mapping[str, str]], list[Action]]
    container_of: Callable[[str], str | None]
    home: BasePose
    max_replans: int = 3
    faults: Mapping[str, str] = field(default_factory=dict)
    progress: Callable[[str], None] = field(default=lambda msg: print(msg, file=sys.stderr))
    location: str = HOME  # where the robot is, as the planner knows it
    _model: dict[str, SeenObject] = field(default_factory=dict)
    _in_hand: SeenObject | None = None
    kept_unseen: set[str] = field(default_factory=set)  # objects believed where last known, unseen
    _located: dict[str, str | None] = field(default_factory=dict)
    _faults_left: dict[str, str] = field(default_factory=dict)
    _goals: dict[str, str] = field(default_factory=dict)
    rest_state: Callable[[str], object] | None = None
    step_budget: float | None = STEP_BUDGET_S
    run_budget: float | None = RUN_BUDGET_S
    _check_failed: set[str] = field(default_factory=set)  # placed, but the check said not upright/at rest

    def __post_init__(self):
        self._faults_left = dict(self.faults)

    # ----- the world model: last perception plus what the robot itself did since ------------------
    def look(self) -> Observation:
        """Drive home (out of the cameras' views), perceive, and reset the world model to what was seen."""
        if (self.scene.robot.pose.x, self.scene.robot.pose.y) != (self.home.x, self.home.y):
            res = Navigate(self.home, HOME).execute(self.scene)
            if not res.ok:
                self.progress(f"  warning: could not drive home before looking: {res.reason}")
            else:
                self.location = HOME
        obs = self.perceive()
        # An object no view shows keeps the place the robot last knew for it (where it saw it, or
        # where it put it and checked the effect): a missed marker is not evidence that it moved.
        kept = {n: self._located[n] for n in obs.unseen if self._located.get(n) is not None}
        model = {n: self._model[n] for n in kept if n in self._model}
        self._model = {**model, **obs.objects}
        self._located = {**kept, **obs.located}
        self.kept_unseen = set(kept)
        # Perception judges what it sees; an unseen object whose placement failed its check is still
        # believed lying over (a missed marker is no evidence that it stood up).
        toppled = set(obs.toppled) | {n for n in self._check_failed if n in kept}
        self._check_failed -= set(obs.objects)
        return Observation(dict(self._located), dict(self._model),
                           tuple(n for n in obs.unseen if n not in kept), tuple(sorted(toppled)))

    def state(self, locations: tuple[str, ...]) -> dict:
        """The planning state (SCENE.yaml form) from the world model and the robot's own state."""
        held = self._held_name()
        objects = {n: loc for n, loc in self._located.items() if loc is not None and n != held}
        state = {"robot": self.location, "locations": list(locations), "objects": objects}
        if held is not None:
            state["holding"] = held
        return state

    def _kept(self) -> tuple[str, ...]:
        return tuple(sorted(self.kept_unseen))

    def _held_name(self) -> str | None:
        held = self.scene.robot.held
        return next((n for n, b in self.scene.bodies.items() if b == held), None)

    # ----- the run -----------------------------------------------------------------------------
    def run(self, plan: list[Action], goals: Mapping[str, str]) -> ExecutionReport:
        """Execute `plan` towards `goals` ({object: location}), re-planning after failures; never raises
        for a failed action (the report says what happened).

        Each object may cause `max_replans` re-plans (a failed pick or place of it, or perception seeing
        it off its goal); one more failure, or the object lying in no location, sets it aside: its goal
        is dropped and the rest of the tidy-up is re-planned without it (a partial tidy-up). Failures
        that name no object (navigation) share one budget of `max_replans`; past it the run gives up.
        """
        steps: list[StepRecord] = []
        cpu0 = cpu_now()
        # Every re-plan is charged to an object (each has max_replans) or to the shared stall budget, so
        # this cap is never reached by a run that keeps its books; it stops one that does not.
        max_rounds = (self.max_replans + 1) * (len(goals) + 1)
        self._goals = dict(goals)
        plans = [tuple(plan)]
        locations = planning_locations(self.surfaces)
        live = dict(goals)
        set_aside: dict[str, str] = {}
        failures: dict[str, int] = {}
        stalls = 0
        replans = 0
        current = list(plan)

        def report(ok: bool, reason: str, obs) -> ExecutionReport:
            return ExecutionReport(ok, tuple(steps), replans, reason, tuple(plans), obs, self._kept(),
                                   dict(set_aside))

        while True:
            failed, culprit = None, None
            for action, args in current:
                t0 = time.perf_counter()
                res = self._do(action, args)
                steps.append(StepRecord(replans, action, tuple(args), res.ok, res.reason, time.perf_counter() - t0))
                mark = "ok" if res.ok else f"FAILED: {res.reason}"
                self.progress(f"  [{replans}] ({action} {' '.join(args)}) {mark}")
                if not res.ok:
                    failed = res
                    culprit = dict(res.details).get("culprit", args[0] if action in ("pick", "place") and args else None)
                    break
            obs = self.look()
            held = self._held_name()
            # Seen in its goal but lying over is not what the person meant: it is picked up and set down again.
            unmet = {o: c for o, c in live.items() if obs.located.get(o) != c or o in obs.toppled}
            why = failed.reason if failed else f"perception shows goals unmet: {_fmt(unmet, obs)}"
            # Who is to blame: the failed action's object, else every object perception sees off its goal.
            blamed = [culprit] if culprit in unmet else ([] if failed else list(unmet))
            for o in blamed:
                failures[o] = failures.get(o, 0) + 1
                if failures[o] > self.max_replans:  # in hand too: it is put down on the table below
                    set_aside[o] = f"goal {live[o]} not reached after {self.max_replans} re-plans: {why}"
            for o in unmet:
                if o not in set_aside and obs.located.get(o) is None and o != held:
                    where = "unseen" if o in obs.unseen else "in no location"
                    set_aside[o] = f"{where} (cannot plan for it); last failure: {why}"
            for o in set_aside:
                if live.pop(o, None) is not None:
                    self.progress(f"  setting {o} aside: {set_aside[o]}")
            unmet = {o: c for o, c in unmet.items() if o in live}
            if not unmet and held is None:
                if not set_aside:
                    return report(True, "", obs)
                return report(False, "partial tidy-up: set aside " + "; ".join(
                    f"{o} ({r})" for o, r in sorted(set_aside.items())), obs)
            if failed is not None and not blamed:
                stalls += 1
            if stalls > self.max_replans:
                return report(False, f"gave up after {replans} re-plans; last failure: {why}", obs)
            if replans >= max_rounds:
                return report(False, f"gave up: the re-plan budget ({max_rounds}) is used up; last failure: {why}",
                              obs)
            used = cpu_now() - cpu0
            if self.run_budget is not None and used > self.run_budget:
                return report(False, f"gave up: the run used {used:.0f} CPU s, past its budget of "
                                     f"{self.run_budget:g} s; last failure: {why}", obs)
            replans += 1
            self.progress(f"  re-planning ({replans}) after: {why}")
            try:
                state = self.state(locations)
                put_down, state = self._put_down(held if held in set_aside else None, state)
                recover, state = self._set_upright(unmet, obs, state)
                current = put_down + recover + (list(self.plan(state, dict(live))) if live else [])
            except Exception as exc:  # a planner error ends the run with its message, not a traceback
                return report(False, f"re-planning failed: {exc}", obs)
            plans.append(tuple(current))

    def _put_down(self, held: str | None, state: dict) -> tuple[list[Action], dict]:
        """The actions that put `held` (an object in hand that was set aside) down on the table, and the
        planning state after them; nothing when there is no such object or no table to put it on."""
        if held is None or TABLE not in self.surfaces:
            return [], state
        here = state["robot"]
        out = ([("navigate", (here, TABLE))] if here != TABLE else []) + [("place", (held, TABLE))]
        state = {k: v for k, v in state.items() if k != "holding"}
        return out, {**state, "robot": TABLE, "objects": {**state["objects"], held: TABLE}}

    def _set_upright(self, unmet: Mapping[str, str], obs: Observation, state: dict) -> tuple[list[Action], dict]:
        """The re-grasp for each object seen (or believed) lying over in its goal, and the planning state
        after it: pick it up where it lies, stand it up on the table (a box cannot take a lying object
        upright from above), and let the planner take it from there (it sees that goal as met otherwise).
        Without a table it is picked up and placed in its goal again."""
        out: list[Action] = []
        here = self.location
        objects = dict(state["objects"])
        for o in sorted(unmet):
            goal = unmet[o]
            if o not in obs.toppled or obs.located.get(o) != goal:
                continue
            out += [("navigate", (here, goal)), ("pick", (o, goal))]
            stage = TABLE if TABLE in self.surfaces and goal != TABLE else goal
            out += [("navigate", (goal, stage))] if stage != goal else []
            out += [("place", (o, stage))]
            here = stage
            objects[o] = stage
        if out:
            state = {**state, "robot": here, "objects": objects}
        return out, state

    # ----- one action: primitive, then the effect check in the world ------------------------------
    def _do(self, action: str, args: tuple[str, ...]) -> Result:
        handler = ACTIONS.get(action)
        if handler is None:
            return Result(False, action, f"no primitive for action {action!r} (known: {sorted(ACTIONS)})")
        if len(args) != 2:
            return Result(False, action, f"expected 2 arguments, got {list(args)}")
        try:
            with self.scene.robot.budget.running(self.step_budget, f"{action} step"):
                return handler(self, *args)
        except BudgetExceeded as exc:  # a failed step like any other: the run looks again and re-plans
            return Result(False, action, str(exc))

    def _navigate(self, _from: str, to: str) -> Result:
        surface = self.surfaces.get(to)
        if surface is None and to != HOME:
            return Result(False, "navigate", f"unknown location {to!r}")
        target = self.home if to == HOME else park_pose(self.scene.robot, surface)
        res = Navigate(target, to).execute(self.scene)
        if not res.ok:
            return res
        pose = self.scene.robot.pose
        if math.hypot(pose.x - target.x, pose.y - target.y) > 0.02:
            return Result(False, "navigate", f"base stopped {math.hypot(pose.x - target.x, pose.y - target.y):.2f} m from {to}")
        self.location = to
        return res

    def _pick(self, obj: str, loc: str) -> Result:
        if self.location != loc:
            return Result(False, "pick", f"robot is at {self.location}, not at {loc}")
        seen = self._model.get(obj)
        if seen is None:
            return Result(False, "pick", f"perception has not seen {obj}")
        fault = self._faults_left.get(obj)
        if fault not in (None, "slip", "slip-always", "topple"):
            return Result(False, "pick", f"unknown fault {fault!r} for {obj} (known: slip, slip-always, topple)")
        slip = fault in ("slip", "slip-always")
        if fault == "slip":
            del self._faults_left[obj]
        # The grasp suits where the object goes: from above for an open box, from the side for a shelf.
        goal = self.surfaces.get(self._goals.get(obj, ""))
        entry = goal.entry if goal is not None else "front"
        res = Grasp(obj, self.surfaces[loc], seen, slip=slip, target_entry=entry).execute(self.scene)
        if res.ok and self.scene.robot.held != self.scene.bodies.get(obj):
            return Result(False, "pick", f"the hand does not hold {obj} after grasping")
        if res.ok:
            self._located.pop(obj, None)
            self._in_hand = self._model.pop(obj, None)
            self._check_failed.discard(obj)
        return res

    def _place(self, obj: str, loc: str) -> Result:
        if self.location != loc:
            return Result(False, "place", f"robot is at {self.location}, not at {loc}")
        occupants = tuple(s for n, s in self._model.items() if self._located.get(n) == loc)
        topple = self._faults_left.get(obj) == "topple"
        if topple:
            del self._faults_left[obj]
        res = Place(obj, self.surfaces[loc], occupants, topple=topple).execute(self.scene)
        if not res.ok:
            return res
        actual = self.container_of(obj)
        if actual != loc:
            return Result(False, "place", f"{obj} came to rest on {actual or 'no location'}, not on {loc}")
        verdict = judge_physics(self.rest_state(obj), loc) if self.rest_state is not None else None
        # The robot records where it put the object (the spot it chose, the size perception saw), so
        # the next place on this board avoids it without looking again.
        spot = dict(res.details)["spot"]
        half = self._in_hand.half_extents if self._in_hand else (0.05, 0.05, 0.05)
        board = self.surfaces[loc].lo[2]
        # Carried square to the hand, it stands square to the board: front to the approach side.
        yaw = dict(res.details).get("yaw", self.surfaces[loc].approach.yaw - math.pi / 2)
        floor = dict(res.details).get("floor", board)
        self._model[obj] = SeenObject(obj, (spot[0], spot[1], floor + half[2]), tuple(half), yaw)
        self._located[obj] = loc
        self._in_hand = None
        if verdict is not None and not verdict.ok:
            self._believe_lying(obj, board)  # believed where it lies, lying over, until seen
            return Result(False, "place", f"placement failed its check: {verdict.reason()}",
                          (("check", verdict.as_dict()),))
        # The same look into the location: the toys put there before must still stand (the hand or the
        # new toy can knock one over); one that does not is the next thing to set right.
        for n in sorted(self._goals):
            if n == obj or self._goals[n] != loc or self._located.get(n) != loc or n in self._check_failed:
                continue
            if self.rest_state is not None and not (v := judge_physics(self.rest_state(n), loc)).ok:
                self._believe_lying(n, board)
                return Result(False, "place", f"placing {obj} knocked over {n}: {v.reason()}",
                              (("check", v.as_dict()), ("culprit", n)))
        return res

    def _believe_lying(self, name: str, floor: float) -> None:
        """Record that `name` lies over where the robot's sense of the outcome found it (its model takes
        its lying shape there, so a re-grasp goes down to it) until perception sees it."""
        self._check_failed.add(name)
        seen = self._model.get(name)
        if seen is not None and self.rest_state is not None:
            x, y, _ = self.rest_state(name).position
            self._model[name] = lying_shape(replace(seen, position=(x, y, seen.position[2])), floor, 90.0)


ACTIONS: dict[str, Callable[..., Result]] = {
    "navigate": Executor._navigate,
    "pick": Executor._pick,
    "place": Executor._place,
}


def _fmt(unmet: Mapping[str, str], obs: Observation) -> str:
    return ", ".join(f"{o} on {obs.located.get(o) or 'nothing'} (goal {c})" for o, c in sorted(unmet.items()))
