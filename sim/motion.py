"""Collision-free arm motion: OMPL's RRT-Connect in the Panda's joint space, each state checked in pybullet."""

from __future__ import annotations

import time
from dataclasses import dataclass, field
from typing import Callable, Iterable

import numpy as np
import pybullet as p

from .robot import ARM_LIMITS, HAND_LINK, MobileManipulator

# Links of the arm checked against the robot's own mast (the shoulder, links 0-3, sits at it) and base
# (the mount rides down into the base box for low shelves, so only the hand and fingers count there).
MAST_CHECK_LINKS = (4, 5, 6, 7, 8, 9, 10)
BASE_CHECK_LINKS = (7, 8, 9, 10)
CLEARANCE = 0.01           # a state is valid when the arm and the held object keep this far from everything
RESOLUTION = 0.03          # rad of the longest joint move between two checked states along an edge
WAYPOINT_STEP = 0.08       # rad: the executed path is cut into moves no longer than this on any joint


@dataclass(frozen=True)
class PlanRecord:
    """One planning call: what it was for, whether a path was found, planning time (s), path length (rad)."""

    purpose: str
    solved: bool
    seconds: float
    checks: int
    waypoints: int = 0
    length: float = 0.0
    reason: str = ""


@dataclass
class ArmMotionPlanner:
    """Plans joint-space paths for `robot`'s arm (OMPL RRT-Connect, then shortcut) that keep the arm and
    the object in its hand clear of `obstacles()` (body ids, re-read at each plan: objects move).

    `plan(goal)` returns waypoints from the current joints or None (see `records` for why and how long);
    `execute(path)` drives the arm along them in physics. Planning runs on the joint state and restores it.
    """

    client: int
    robot: MobileManipulator
    obstacles: Callable[[], Iterable[int]]
    timeout: float = 1.0
    seed: int = 0
    records: list[PlanRecord] = field(default_factory=list)
    _calls: int = 0

    # ----- state checks ------------------------------------------------------------------------
    def _set(self, q) -> None:
        self.robot.pose_arm(q)

    def _carry_held(self, offset) -> None:
        if offset is None:
            return
        hand_pos, hand_orn = self.robot.link_pose(HAND_LINK)
        pos, orn = p.multiplyTransforms(hand_pos, hand_orn, *offset)
        p.resetBasePositionAndOrientation(self.robot.held, pos, orn, physicsClientId=self.client)

    def _free(self, bodies: frozenset[int], offset, skip: frozenset[int]) -> bool:
        """True if the arm (and the held object at `offset` in the hand) touch none of `bodies`."""
        cid, arm = self.client, self.robot.arm_id
        self._carry_held(offset)
        held = self.robot.held
        parts = (arm,) if held is None else (arm, held)
        # Broad phase: only bodies whose boxes overlap the arm's (and its load's) are checked closely.
        lo, hi = _union_aabb(cid, arm, self._links, held)
        near = {b for b, _ in (p.getOverlappingObjects(lo - CLEARANCE, hi + CLEARANCE, physicsClientId=cid) or ())}
        for body in near & bodies:
            for part in parts:
                if p.getClosestPoints(part, body, CLEARANCE, physicsClientId=cid):
                    return False
        for own, links in ((self.robot.base_id, BASE_CHECK_LINKS), (self.robot.mast_id, MAST_CHECK_LINKS)):
            if own not in near:
                continue
            if any(c[3] in links for c in p.getClosestPoints(arm, own, 0.0, physicsClientId=cid)):
                return False
            if held is not None and p.getClosestPoints(held, own, 0.0, physicsClientId=cid):
                return False
        return True

    def _touching(self, q, bodies, offset) -> frozenset[int]:
        cid, arm, held = self.client, self.robot.arm_id, self.robot.held
        self._set(q)
        self._carry_held(offset)
        return frozenset(b for b in bodies if p.getClosestPoints(arm, b, CLEARANCE, physicsClientId=cid)
                         or (held is not None and p.getClosestPoints(held, b, CLEARANCE, physicsClientId=cid)))

    def _hits(self, q, bodies, offset) -> list[str]:
        """What the arm (a: link) or its load (held) touches at `q`, for failure reasons."""
        cid, arm, held = self.client, self.robot.arm_id, self.robot.held
        self._set(q)
        self._carry_held(offset)
        out = []
        for body in sorted(bodies | {self.robot.base_id, self.robot.mast_id}):
            for c in p.getClosestPoints(arm, body, CLEARANCE, physicsClientId=cid):
                out.append(f"arm link {c[3]} - body {body}")
            if held is not None and p.getClosestPoints(held, body, CLEARANCE, physicsClientId=cid):
                out.append(f"held object - body {body}")
        return sorted(set(out))

    def is_free(self, q, skip: Iterable[int] = ()) -> bool:
        """Whether joint state `q` keeps the arm and its load clear of the world (joint state restored)."""
        saved, offset = self.robot.arm_joints(), self.robot._held_offset
        bodies = self._bodies(frozenset(skip))
        try:
            self._set(q)
            return self._free(bodies, offset, frozenset(skip))
        finally:
            self._set(saved)
            self._carry_held(offset)

    def _bodies(self, skip: frozenset[int]) -> frozenset[int]:
        mine = {*self.robot.bodies()} | ({self.robot.held} if self.robot.held is not None else set())
        return frozenset(b for b in self.obstacles() if b not in mine and b not in skip)

    @property
    def _links(self) -> range:
        return range(-1, p.getNumJoints(self.robot.arm_id, physicsClientId=self.client))

    # ----- planning ----------------------------------------------------------------------------
    def plan(self, goal, *, purpose: str = "", skip: Iterable[int] = (), timeout: float | None = None):
        """Waypoints (list of 7-vectors, start first) from the arm's joints now to `goal`, or None when no
        collision-free path is found in `timeout` s or the start or goal is itself in collision.
        Bodies in `skip` are not obstacles (the object about to be grasped, say)."""
        from ompl import base as ob
        from ompl import geometric as og
        from ompl import util as ou

        ou.setLogLevel(ou.LOG_NONE)
        skip = frozenset(skip)
        start = self.robot.arm_joints()
        goal = np.asarray(goal, dtype=float)
        offset = self.robot._held_offset
        bodies = self._bodies(skip)
        checks = [0]

        budget = self.robot.budget

        def valid(state) -> bool:
            if budget.expired():  # the step's budget is used up: nothing is valid, the search stops
                return False
            checks[0] += 1
            self._set([state[i] for i in range(7)])
            return self._free(bodies, offset, skip)

        t0 = time.perf_counter()
        path = None
        reason = ""
        try:
            if not valid(_Vec(start)):
                # Touching something at the start (fingers beside the object just let go, say) is where
                # the motion begins: those bodies are not obstacles for moving away from them.
                touching = self._touching(start, bodies, offset)
                skip, bodies = skip | touching, bodies - touching
            if not valid(_Vec(start)):
                reason = f"the arm's start state is in collision with {self._hits(start, bodies, offset)}"
            elif not valid(_Vec(goal)):
                reason = "the goal state is in collision"
            elif self._segment_free(start, goal, valid):
                path = [start, goal]
            else:
                limit = min(timeout or self.timeout, max(budget.remaining(), 0.01))
                path, reason = self._rrt(ob, og, start, goal, valid, limit)
        finally:
            self._set(start)
            self._carry_held(offset)
        seconds = time.perf_counter() - t0
        length = 0.0 if path is None else float(sum(np.linalg.norm(b - a) for a, b in zip(path[:-1], path[1:])))
        if path is None and budget.expired():
            reason = "the step's budget ran out while planning"
        self.records.append(PlanRecord(purpose, path is not None, seconds, checks[0],
                                       0 if path is None else len(path), length, reason))
        budget.check()
        return path

    @staticmethod
    def _segment_free(a, b, valid) -> bool:
        n = max(1, int(np.ceil(np.max(np.abs(b - a)) / RESOLUTION)))
        return all(valid(_Vec(a + (b - a) * k / n)) for k in range(1, n))

    def _rrt(self, ob, og, start, goal, valid, timeout):
        space = ob.RealVectorStateSpace(7)
        bounds = ob.RealVectorBounds(7)
        for i, (lo, hi) in enumerate(ARM_LIMITS):
            bounds.setLow(i, lo)
            bounds.setHigh(i, hi)
        space.setBounds(bounds)
        setup = og.SimpleSetup(space)
        setup.setStateValidityChecker(valid)
        extent = float(np.linalg.norm([hi - lo for lo, hi in ARM_LIMITS]))
        setup.getSpaceInformation().setStateValidityCheckingResolution(RESOLUTION / extent)
        s, g = space.allocState(), space.allocState()
        for i in range(7):
            s[i], g[i] = float(start[i]), float(goal[i])
        setup.setStartAndGoalStates(s, g)
        setup.setPlanner(og.RRTConnect(setup.getSpaceInformation()))
        self._calls += 1
        from ompl import util as ou

        ou.RNG.setSeed(self.seed + self._calls)
        status = setup.solve(timeout)
        if not setup.haveExactSolutionPath():
            setup.clear()
            return None, f"no collision-free path found in {timeout:.1f} s ({status})"
        setup.simplifySolution(min(0.2, timeout / 4))
        sol = setup.getSolutionPath()
        path = [np.array([sol.getState(k)[i] for i in range(7)]) for k in range(sol.getStateCount())]
        setup.clear()
        return path, ""

    # ----- execution ---------------------------------------------------------------------------
    def execute(self, path, *, tol: float = 0.03) -> bool:
        """Drive the arm along `path` (physics stepped, the held object carried by its grasp constraint);
        True if it reached the last waypoint within `tol` rad on every joint.

        The path is cut into moves of at most WAYPOINT_STEP on any joint and the arm comes within 0.04 rad
        of each before the next: position control then keeps it close to the checked segments. (Passing
        waypoints on at 0.08 rad, twice the pace, cut the physics steps by 40% but let the arm swing wide
        enough to knock a bottle over beside the one it took: groceries participant 3, seed 303.)"""
        robot = self.robot
        dense = _densify(path, WAYPOINT_STEP)
        for q in dense[1:-1]:
            robot.drive_arm(q, max_steps=80, tol=0.04)
        return robot.drive_arm(dense[-1], max_steps=360, tol=tol)

    def summary(self) -> dict:
        """Counts and timings of the plans made so far (for reports and the bench)."""
        planned = [r for r in self.records]
        secs = [r.seconds for r in planned]
        return {"plans": len(planned), "solved": sum(r.solved for r in planned),
                "direct": sum(r.solved and r.waypoints == 2 for r in planned),
                "seconds_total": round(float(sum(secs)), 3),
                "seconds_median": round(float(np.median(secs)), 4) if secs else 0.0,
                "seconds_max": round(float(max(secs)), 4) if secs else 0.0,
                "failures": [f"{r.purpose}: {r.reason}" for r in planned if not r.solved]}


def _union_aabb(client: int, arm: int, links, held: int | None) -> tuple[np.ndarray, np.ndarray]:
    boxes = [p.getAABB(arm, link, physicsClientId=client) for link in links]
    if held is not None:
        boxes.append(p.getAABB(held, physicsClientId=client))
    lo = np.min([b[0] for b in boxes], axis=0)
    hi = np.max([b[1] for b in boxes], axis=0)
    return lo, hi


class _Vec:
    """A joint vector that reads like an OMPL state (state[i]), for checking our own start and goal."""

    def __init__(self, q):
        self.q = q

    def __getitem__(self, i):
        return float(self.q[i])


def _densify(path, step: float) -> list[np.ndarray]:
    out = [np.asarray(path[0], dtype=float)]
    for a, b in zip(path[:-1], path[1:]):
        a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
        n = max(1, int(np.ceil(np.max(np.abs(b - a)) / step)))
        out.extend(a + (b - a) * k / n for k in range(1, n + 1))
    return out
