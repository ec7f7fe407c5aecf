"""Navigate, grasp and place: small value objects whose `execute()` acts in physics and says how it went."""

from __future__ import annotations

import heapq
import math
from dataclasses import dataclass

import numpy as np
import pybullet as p

from .motion import ArmMotionPlanner
from .robot import (DRIVE_SPEED, FINGER_JOINTS, FINGER_LINKS, GRASP_LINK, HAND_LINK, LOW, PHYSICS_DT, READY, TUCK, BasePose,
                    MobileManipulator, _quat_from_matrix, finger_yaw, side_grasp_orientation, top_grasp_orientation)
from .world import wake


@dataclass(frozen=True)
class Result:
    """What a primitive did: `ok`, and if not, `reason` says why in words a person can act on."""

    ok: bool
    primitive: str
    reason: str = ""
    details: tuple[tuple[str, object], ...] = ()

    def as_dict(self) -> dict:
        return {"ok": self.ok, "primitive": self.primitive, "reason": self.reason, **dict(self.details)}


@dataclass(frozen=True)
class Surface:
    """A place objects rest on (a shelf level, the table, a box): the free volume above its board, and
    the base pose from which the robot faces it. `lo`/`hi` are world AABB corners of that volume;
    `entry` is how things go in: "front" (slid in level, under the board above) or "top" (lowered in
    over the walls of an open box, which this side-grasping robot cannot do)."""

    name: str
    approach: BasePose
    lo: tuple[float, float, float]
    hi: tuple[float, float, float]
    entry: str = "front"
    open_top: bool = False  # nothing above it (a table, a box): an object held from above is lowered onto it
    rim: float | None = None  # z of the top of its walls (an open box): a load comes in over them

    def contains(self, point, margin: float = 0.0) -> bool:
        pt = np.asarray(point, dtype=float)
        return bool(np.all(pt >= np.asarray(self.lo) - margin) and np.all(pt <= np.asarray(self.hi) + margin))


@dataclass(frozen=True)
class SeenObject:
    """An object as perception reports it: its centre, its half extents in its own frame (x across
    its front face, y its depth, z up) and its yaw (rad; its front face looks along its -y axis)."""

    name: str
    position: tuple[float, float, float]
    half_extents: tuple[float, float, float]
    yaw: float = 0.0

    @property
    def footprint(self) -> tuple[float, float]:
        """Half sizes of its axis-aligned floor-plan box (x, y)."""
        c, s = abs(math.cos(self.yaw)), abs(math.sin(self.yaw))
        hx, hy = self.half_extents[0], self.half_extents[1]
        return hx * c + hy * s, hx * s + hy * c


@dataclass
class Scene:
    """What primitives may touch: the physics client, the robot, named bodies, static obstacles."""

    client: int
    robot: MobileManipulator
    bodies: dict[str, int]                      # object name -> body id
    obstacles: tuple[int, ...]                  # static furniture the base must not hit
    floor: int | None = None
    bounds: tuple[float, float, float, float] = (-4.0, -4.0, 4.0, 4.0)  # navigable xmin, ymin, xmax, ymax
    settle_steps: int = 120
    motion: ArmMotionPlanner | None = None      # collision-free arm motion; None = direct joint moves

    def movable(self) -> tuple[int, ...]:
        return tuple(self.bodies.values())

    def plan_arm_motion(self, timeout: float = 1.0, seed: int = 0) -> "Scene":
        """Give this scene an OMPL arm motion planner checking against its obstacles and objects; self."""
        self.motion = ArmMotionPlanner(self.client, self.robot, lambda: tuple(self.obstacles) + self.movable(),
                                       timeout=timeout, seed=seed)
        return self


# ----- navigation -------------------------------------------------------------------------------

def _footprints(scene: Scene, skip: set[int]) -> list[tuple[float, float, float, float]]:
    """Floor rectangles (xmin, ymin, xmax, ymax) of every box part of every obstacle and object.

    Part by part, so that a room's four walls (one body) block only the walls, not the whole room."""
    cid = scene.client
    out = []
    for body in tuple(scene.obstacles) + scene.movable():
        if body in skip or body == scene.floor:
            continue
        pos, orn = p.getBasePositionAndOrientation(body, physicsClientId=cid)
        shapes = p.getCollisionShapeData(body, -1, physicsClientId=cid)
        boxes = [s for s in shapes if s[2] == p.GEOM_BOX]
        if len(boxes) != len(shapes) or not boxes:
            lo, hi = p.getAABB(body, physicsClientId=cid)
            parts = [(np.asarray(lo), np.asarray(hi))]
        else:
            parts = []
            for s in boxes:
                centre, rot = p.multiplyTransforms(pos, orn, s[5], s[6])
                m = np.abs(np.asarray(p.getMatrixFromQuaternion(rot)).reshape(3, 3))
                half = m @ (np.asarray(s[3]) / 2)
                parts.append((np.asarray(centre) - half, np.asarray(centre) + half))
        for lo, hi in parts:
            if hi[2] < 0.03 or lo[2] > 1.9:  # flat on the floor, or above the robot
                continue
            out.append((lo[0], lo[1], hi[0], hi[1]))
    return out


def _grid_path(start, goal, boxes, radius, bounds, cell=0.05) -> list[tuple[float, float]] | None:
    """A* over an occupancy grid of `boxes` inflated by `radius`; None when the goal is unreachable."""
    xmin, ymin, xmax, ymax = bounds
    nx, ny = int(math.ceil((xmax - xmin) / cell)) + 1, int(math.ceil((ymax - ymin) / cell)) + 1
    xs = xmin + cell * np.arange(nx)
    ys = ymin + cell * np.arange(ny)
    gx, gy = np.meshgrid(xs, ys, indexing="ij")
    clear = np.full((nx, ny), np.inf)  # squared distance to the nearest box
    for bx0, by0, bx1, by1 in boxes:
        dx = np.maximum(np.maximum(bx0 - gx, 0.0), gx - bx1)
        dy = np.maximum(np.maximum(by0 - gy, 0.0), gy - by1)
        clear = np.minimum(clear, dx * dx + dy * dy)
    blocked = clear < radius * radius

    def idx(pt):
        return (int(round((pt[0] - xmin) / cell)), int(round((pt[1] - ymin) / cell)))

    s, g = idx(start), idx(goal)
    for cell_ in (s, g):
        if not (0 <= cell_[0] < nx and 0 <= cell_[1] < ny):
            return None
    # The robot stands there already (a box's standoff is closer than its radius): it may leave through
    # cells near it that are no closer to anything than where it stands, so it is never trapped there.
    near = (gx - start[0]) ** 2 + (gy - start[1]) ** 2 <= radius * radius
    blocked &= ~(near & (clear >= clear[s] - 1e-9))
    blocked[s] = False
    if blocked[g]:
        return None
    steps = [(1, 0), (-1, 0), (0, 1), (0, -1), (1, 1), (1, -1), (-1, 1), (-1, -1)]
    best = {s: 0.0}
    parent = {s: None}
    heap = [(0.0, s)]
    while heap:
        _, cur = heapq.heappop(heap)
        if cur == g:
            break
        for dx, dy in steps:
            nb = (cur[0] + dx, cur[1] + dy)
            if not (0 <= nb[0] < nx and 0 <= nb[1] < ny) or blocked[nb]:
                continue
            cost = best[cur] + math.hypot(dx, dy)
            if cost < best.get(nb, math.inf):
                best[nb] = cost
                parent[nb] = cur
                heapq.heappush(heap, (cost + math.hypot(g[0] - nb[0], g[1] - nb[1]), nb))
    if g not in parent:
        return None
    path = []
    cur = g
    while cur is not None:
        path.append((xmin + cell * cur[0], ymin + cell * cur[1]))
        cur = parent[cur]
    path.reverse()
    path[0], path[-1] = (float(start[0]), float(start[1])), (float(goal[0]), float(goal[1]))
    return path


def _collides(scene: Scene, skip: set[int], margin: float = 0.0) -> int | None:
    """Id of a body the base, arm or held object overlaps (static furniture and objects), else None."""
    cid = scene.client
    robot = scene.robot
    mine = [*robot.bodies()] + ([robot.held] if robot.held is not None else [])
    # Broad phase first: only bodies whose boxes come within `margin` of a part's box can be that close.
    near: dict[int, set[int]] = {}
    for part in mine:
        links = range(-1, p.getNumJoints(part, physicsClientId=cid))
        boxes = [p.getAABB(part, link, physicsClientId=cid) for link in links]
        lo = np.min([b[0] for b in boxes], axis=0) - margin - 0.001
        hi = np.max([b[1] for b in boxes], axis=0) + margin + 0.001
        for body, _ in p.getOverlappingObjects(lo.tolist(), hi.tolist(), physicsClientId=cid) or ():
            near.setdefault(body, set()).add(part)
    for body in tuple(scene.obstacles) + scene.movable():
        if body in skip or body in mine or body == scene.floor or body not in near:
            continue
        for part in mine:
            if part in near[body] and p.getClosestPoints(part, body, margin, physicsClientId=cid):
                return body
    return None


TRAVEL_RAISE = 0.05  # m: the mast's step up when the load would touch something on the way


@dataclass(frozen=True)
class Navigate:
    """Drive the base to `target` around furniture (A* on the floor plan), checking every waypoint."""

    target: BasePose
    label: str = ""

    def execute(self, scene: Scene) -> Result:
        robot = scene.robot
        skip = {robot.held} if robot.held is not None else set()
        start = (robot.pose.x, robot.pose.y)
        boxes = _footprints(scene, skip | set(robot.bodies()))
        path = _grid_path(start, (self.target.x, self.target.y), boxes, robot.spec.radius, scene.bounds)
        if path is None:
            return Result(False, "navigate", f"no collision-free path to {self.label or self.target}")
        # Travel with the arm tucked above furniture height, so that it clears tables on the way.
        robot.place_base(robot.pose, max(robot.lift, robot.spec.travel_lift))
        _carry(scene)
        dense = _densify(path, 0.10)
        yaw0 = robot.pose.yaw
        dyaw = math.atan2(math.sin(self.target.yaw - yaw0), math.cos(self.target.yaw - yaw0))
        for i, (x, y) in enumerate(dense):
            frac = (i + 1) / len(dense)
            last = robot.pose
            robot.place_base(BasePose(x, y, yaw0 + dyaw * frac))
            robot.advance(_drive_seconds(last, robot.pose))
            hit = _collides(scene, skip)
            # A load that would brush something (a ball held over the teddy bear beside it on the table,
            # 1 cm too low: toys participant 1, seed 316) rides higher on the mast instead, as far as it goes.
            while hit is not None and robot.lift + TRAVEL_RAISE <= robot.spec.lift_range[1] + 1e-9:
                robot.place_base(robot.pose, robot.lift + TRAVEL_RAISE)
                hit = _collides(scene, skip)
            if hit is not None:
                return Result(False, "navigate", f"base would hit body {hit} on the way to {self.label}",
                              (("at", (round(x, 3), round(y, 3))),))
        robot.place_base(self.target)
        return Result(True, "navigate", details=(("waypoints", len(dense)),))


def _drive_seconds(a: BasePose, b: BasePose) -> float:
    """Simulated time the base takes from `a` to `b` at DRIVE_SPEED (the slower of driving and turning)."""
    turn = abs(math.atan2(math.sin(b.yaw - a.yaw), math.cos(b.yaw - a.yaw)))
    return max(math.hypot(b.x - a.x, b.y - a.y), turn) / DRIVE_SPEED


def _densify(path, spacing):
    out = []
    for (x0, y0), (x1, y1) in zip(path[:-1], path[1:]):
        n = max(1, int(math.ceil(math.hypot(x1 - x0, y1 - y0) / spacing)))
        out.extend((x0 + (x1 - x0) * k / n, y0 + (y1 - y0) * k / n) for k in range(1, n + 1))
    return out or list(path)


def _slide(scene: Scene, pose: BasePose, skip: set[int]) -> Result:
    """Move the base in a short straight line (lining up in front of a location), checked for hits."""
    robot = scene.robot
    start = robot.pose
    dist = math.hypot(pose.x - start.x, pose.y - start.y)
    n = max(1, int(math.ceil(dist / 0.05)))
    for k in range(1, n + 1):
        f = k / n
        last = robot.pose
        robot.place_base(BasePose(start.x + (pose.x - start.x) * f, start.y + (pose.y - start.y) * f,
                                  start.yaw + (pose.yaw - start.yaw) * f))
        robot.advance(_drive_seconds(last, robot.pose))
        hit = _collides(scene, skip)
        if hit is not None:
            robot.place_base(start)
            return Result(False, "align", f"base would hit body {hit} lining up")
    return Result(True, "align")


# ----- arm motion ---------------------------------------------------------------------------------

CARRY_TOP_FORWARD = 0.35  # m ahead of the mount: where the hand first tries to hang in the top-grasp carry pose


def _carry_q(scene: Scene, kinematic: bool = False, near: bool = False,
             down: bool | None = None) -> np.ndarray | None:
    """Joints holding the hand close in front of the mount: pointing ahead after a side grasp, pointing
    down (fingers across the heading) after a top grasp or with `down`; collision-free when the scene
    plans motion. With `near`, an answer on the arm's present IK branch (searched from its joints) comes
    first."""
    robot = scene.robot
    now = robot.arm_joints()
    m, h = robot.mount_position(), robot.pose.heading
    if robot.held_grasp == "top" if down is None else down:
        orn = top_grasp_orientation(robot.pose.yaw + math.pi / 2)
        spots = ((CARRY_TOP_FORWARD, 0.05), (0.3, 0.0), (0.42, 0.1), (0.45, 0.0), (0.35, 0.15), (0.3, 0.25))
    else:
        orn = side_grasp_orientation(h)
        # the last ones lift the load clear of the floor when the mount rides low (the lowest shelf)
        spots = ((0.25, -0.1), (0.3, 0.0), (0.35, -0.1), (0.42, 0.0), (0.3, 0.1), (0.3, 0.2), (0.35, 0.3))
    # Plain IK only where the null-space search finds no spot at all: with the mount above 1 m (a tall
    # toy taken from a table) it found no hand-down carry pose, and the arm stayed reaching over the table
    # while the base drove off, sweeping the load through a figure standing there (toys participant 7,
    # seed 307).
    for plain in (False, True):
        for fwd, up in spots:
            for seed in ((now, None) if near else (None,)):
                q = robot.ik(m + h * fwd + np.array([0, 0, up]), orn, link=HAND_LINK, tol=0.02, seed=seed,
                             plain=plain)
                if q is not None and (kinematic or scene.motion is None or scene.motion.is_free(q)):
                    return q
    return None


def _carry(scene: Scene, kinematic: bool = False, near: bool = False, down: bool | None = None) -> bool:
    """Bring the arm to its carry pose (see `_carry_q`); planned around the world when the scene has a
    motion planner, falling back to a direct move only if no path is found (counted in its records)."""
    robot = scene.robot
    q = _carry_q(scene, kinematic, near, down)
    if q is None:
        return False
    if kinematic:
        robot.set_arm(q)
        return True
    ok, _ = _move_to(scene, q, "carry")
    return ok or robot.drive_arm(q, max_steps=360, tol=0.05)


def _work_at(scene: Scene, pose: BasePose, lift: float) -> None:
    """Stand at `pose` with the mount at `lift` and the arm in its carry pose. The base and lift move
    kinematically; the arm keeps tucked while the mast rides (so it is set, not driven, to the carry pose
    at the new height when where it was would put it into something) and then moves in physics."""
    robot = scene.robot
    robot.place_base(pose, lift)
    if scene.motion is not None and not scene.motion.is_free(robot.arm_joints()):
        q = _carry_q(scene)
        if q is not None:
            robot.set_arm(q)
    _carry(scene)


def _joint_goal(scene: Scene, position, orns, *, link: int, skip=()) -> np.ndarray | None:
    """Joints putting `link` at `position` with one of the hand orientations `orns` (a quaternion or a
    list of equivalent ones), collision-free when the scene plans motion: of the IK answers from several
    rest poses and seeds, the one nearest the arm's joints now; None when none is found."""
    robot = scene.robot
    orns = [orns] if len(orns) == 4 and np.isscalar(orns[0]) else list(orns)
    now = robot.arm_joints()
    best = None
    # Plain IK only where the null-space search finds nothing at all (its answers, pulled to no rest
    # pose, can be awkward to plan to): toys participant 0, seed 310 had no hand-down pose over a box.
    for plain in (False, True):
        for orn in orns:
            for rest in (LOW, READY, TUCK):
                for seed in (now, None):
                    q = robot.ik(position, orn, link=link, rest=rest, seed=seed, tol=0.015, plain=plain)
                    if q is None or (best is not None and np.abs(q - now).sum() >= np.abs(best - now).sum()):
                        continue
                    if scene.motion is None or scene.motion.is_free(q, skip):
                        best = q
                if best is not None and np.max(np.abs(best - now)) < 1.0:
                    return best  # near enough: no need to try the other rest poses
        if best is not None:
            return best
    return best


def _link_orientation(robot: MobileManipulator, q, link: int) -> tuple:
    """The orientation `link` has with the arm at joints `q` (the joint state is restored)."""
    saved = robot.arm_joints()
    robot.pose_arm(q)
    orn = robot.link_pose(link)[1]
    robot.pose_arm(saved)
    return orn


def _move_to(scene: Scene, q, purpose: str, skip=(), timeout: float | None = None) -> tuple[bool, str]:
    """Bring the arm to joints `q`: along a collision-free path from the scene's motion planner (failing
    when it finds none), or in one direct joint move when the scene has no planner."""
    robot = scene.robot
    if scene.motion is None:
        ok = robot.drive_arm(q, max_steps=360, tol=0.05)
        return ok, "" if ok else "the arm did not arrive"
    path = scene.motion.plan(q, purpose=purpose, skip=skip, timeout=timeout)
    if path is None:
        return False, f"no collision-free arm path for the {purpose} ({scene.motion.records[-1].reason})"
    ok = scene.motion.execute(path)
    return ok, "" if ok else f"the arm did not follow its planned path for the {purpose}"


def _reach(scene: Scene, position, orn, *, link: int, purpose: str, skip=(),
           timeout: float | None = None) -> tuple[bool, str]:
    """Move `link` to `position`/`orn` by joint-space motion (planned when the scene plans motion)."""
    q = _joint_goal(scene, position, orn, link=link, skip=skip)
    if q is None:
        return False, f"no collision-free arm solution at {np.round(position, 3).tolist()} for the {purpose}"
    return _move_to(scene, q, purpose, skip, timeout)


LINE_JUMP = 0.6  # rad: the most any joint may move between two waypoints of a straight-line move


def _move_line(robot: MobileManipulator, start, end, orn, *, link: int, step: float = 0.03,
               stop=None, max_steps: int = 60) -> tuple[bool, str]:
    """Move `link` along the segment start→end by IK waypoints; `stop()` true ends it early (ok)."""
    start, end = np.asarray(start, float), np.asarray(end, float)
    n = max(1, int(math.ceil(np.linalg.norm(end - start) / step)))
    for k in range(1, n + 1):
        target = start + (end - start) * (k / n)
        now = robot.arm_joints()
        q = robot.ik(target, orn, link=link, seed=now, tol=0.015)
        for rest in (LOW, READY, TUCK):
            if q is not None and np.max(np.abs(q - now)) <= LINE_JUMP:
                break
            q = robot.ik(target, orn, link=link, rest=rest, tol=0.015)
        # Only a nearby solution keeps the motion a short straight line: one on another branch would
        # swing the arm through whatever stands beside it (a neighbour dragged off a table).
        if q is None or np.max(np.abs(q - now)) > LINE_JUMP:
            return False, f"no arm solution reaching {np.round(target, 3).tolist()} near the arm's pose"
        robot.drive_arm(q, max_steps=max_steps, tol=0.03)
        if stop is not None and stop():
            return True, "stopped"
    reached = np.linalg.norm(np.array(robot.link_pose(link)[0]) - end)
    if reached > 0.04:
        return False, f"arm blocked {reached:.2f} m short of its target"
    return True, ""


def _lift_for(robot: MobileManipulator, z: float) -> float:
    # The wrist-down branch of the Panda reaches best slightly below the mount (see sim.robot.LOW).
    return float(np.clip(z + 0.05, *robot.spec.lift_range))


def _top_lift(robot: MobileManipulator, z: float) -> float:
    # Hand pointing down: the mount a little above the object's top leaves the elbow room to bend.
    return float(np.clip(z + TOP_LIFT_ABOVE, *robot.spec.lift_range))


TOP_LIFT_ABOVE = 0.25
RIM_CLEAR = 0.03  # m: lowered into a box, the object comes over its walls this much above their top
HELD_SHIFT = 0.05  # m: a held object this far from where it hung in the hand was caught on something (the soft
# grasp constraint lets a load swing 1-3 cm with the arm's motion)
RELEASE_ABOVE = 0.025  # m: lowering into a box may stop this far above its spot and still let go
FINGER_PAD = 0.015  # m: a finger's thickness outside its gripping face
HAND_HALF_ALONG, HAND_HALF_ACROSS = 0.11, 0.04  # m: the Panda hand's half sizes, along and across its fingers


def _hand_bottom(robot: MobileManipulator) -> float:
    """Height of the lowest point of the hand and its fingers now (m)."""
    return min(p.getAABB(robot.arm_id, link, physicsClientId=robot.client)[0][2] for link in (HAND_LINK, *FINGER_LINKS))


def _rim_lift(scene: Scene, surface: Surface) -> float:
    """The mount height at which the hand and its load, hanging as they do now (the carry pose), clear
    `surface`'s rim by RIM_CLEAR when the base lines up in front of it (at most the mast's top); -inf for a
    surface without one."""
    if surface.rim is None:
        return -math.inf
    robot, cid = scene.robot, scene.client
    low = _hand_bottom(robot)
    if robot.held is not None:
        low = min(low, p.getAABB(robot.held, physicsClientId=cid)[0][2])
    return min(surface.rim + RIM_CLEAR + (robot.lift - low), robot.spec.lift_range[1])


def _standoff_pose(scene: Scene, surface: Surface, point, skip: set[int], yaw: float | None = None, *,
                   reach: float | None = None, top: bool = False,
                   lift: float | None = None) -> tuple[BasePose | None, str]:
    """A base pose facing like `surface.approach` (or `yaw`) with `point` straight ahead at reach (the
    robot's comfortable reach, or `reach`), checked with the arm in its carry pose at working height (the
    height for `point`, or `lift`)."""
    robot = scene.robot
    yaw = surface.approach.yaw if yaw is None else yaw
    heading = np.array([math.cos(yaw), math.sin(yaw)])
    here = robot.pose
    here_lift, here_q = robot.lift, robot.arm_joints()
    base_reach = robot.spec.reach if reach is None else reach
    if lift is None:
        lift = _top_lift(robot, point[2]) if top else _lift_for(robot, point[2])
    for extra in (0.0, 0.05, 0.1, 0.15):
        back = robot.spec.mount_forward + base_reach + extra
        pose = BasePose(float(point[0] - heading[0] * back), float(point[1] - heading[1] * back), yaw)
        # Check the pose with the lift at working height and the arm tucked, as it will stand there.
        robot.place_base(pose, lift)
        _carry(scene, kinematic=True)
        hit = _collides(scene, skip, margin=0.01)
        robot.set_arm(here_q)
        robot.place_base(here, here_lift)
        if hit is None:
            return pose, ""
    return None, f"no base pose in reach of {np.round(point, 3).tolist()} in front of {surface.name}"


# ----- grasp -----------------------------------------------------------------------------------------

def _facing(seen: SeenObject, approach_yaw: float, max_turn: float = math.radians(35)):
    """(base yaw, half depth along it, half width across it) for squaring up to `seen`'s side face
    nearest to facing the robot; the approach yaw itself (with axis-aligned sizes) if none is near."""
    hx, hy = seen.half_extents[0], seen.half_extents[1]
    best = None
    for k in range(4):
        # outward normal of face k: -y (front), +x, +y, -x of the object; the hand moves against it
        normal_yaw = seen.yaw - math.pi / 2 + k * math.pi / 2
        move = normal_yaw + math.pi
        turn = abs(math.atan2(math.sin(move - approach_yaw), math.cos(move - approach_yaw)))
        depth, width = (hy, hx) if k % 2 == 0 else (hx, hy)
        if best is None or turn < best[0]:
            best = (turn, approach_yaw + math.atan2(math.sin(move - approach_yaw), math.cos(move - approach_yaw)),
                    depth, width)
    if best[0] <= max_turn:
        return best[1], best[2], best[3]
    fx, fy = seen.footprint
    d = np.array([math.cos(approach_yaw), math.sin(approach_yaw)])
    return approach_yaw, abs(fx * d[0]) + abs(fy * d[1]), abs(fx * d[1]) + abs(fy * d[0])


def grasp_kind(source: Surface, target_entry: str) -> str:
    """How to take an object: "top" (hand down, from above) when it goes into an open box or lies in
    one, "side" (hand level, between shelf boards) otherwise."""
    return "top" if "top" in (target_entry, source.entry) else "side"


def _top_finger_yaws(seen: SeenObject, heading_yaw: float) -> list[tuple[float, float]]:
    """The ways to take `seen` from above, best first, as (finger yaw, half width between the fingers):
    across its narrower side; then, for a small toy that fits between the fingers either way, across its
    other side. The hand is 0.22 m long along its fingers: turned a quarter it clears a tall neighbour
    beside a small toy. (A wide toy, pressed on its top with the fingers shut, is not turned: held with
    its long side ahead, a book found no collision-free carry pose over the table and swept into the
    plush dog beside it: toys participant 6, seed 306.) Each yaw is the one of its two equivalent finger
    directions nearest to across the robot's heading."""
    hx, hy = seen.half_extents[0], seen.half_extents[1]
    sides = [(seen.yaw, hx), (seen.yaw + math.pi / 2, hy)]
    if hx > hy:
        sides.reverse()
    across = heading_yaw + math.pi / 2
    out = []
    for k, (yaw, half) in enumerate(sides):
        if k and half >= STRADDLE_HALF:
            continue  # not between the fingers that way: a different grasp, not an equal one
        turn = math.atan2(math.sin(yaw - across), math.cos(yaw - across))
        yaw = across + (turn - math.pi if turn > math.pi / 2 else turn + math.pi if turn < -math.pi / 2 else turn)
        out.append((yaw, half))
    return out


STRADDLE_HALF = 0.037  # m: an object narrower than twice this goes between the open fingers


@dataclass(frozen=True)
class Grasp:
    """Pick `name` from `surface`: line up, move the arm (collision-free when the scene plans motion) to a
    pre-grasp beside it (side grasp) or above it (top grasp), approach the last centimetres in a straight
    line until the hand touches it, close the fingers and attach on contact, lift and back off.

    The grasp follows `grasp_kind(surface, target_entry)` and the pose perception saw (`seen`); `slip`
    injects a failure (the grasp lets go on lifting), used to test recovery."""

    name: str
    surface: Surface
    seen: SeenObject
    slip: bool = False
    target_entry: str = "front"

    @property
    def kind(self) -> str:
        return grasp_kind(self.surface, self.target_entry)

    def execute(self, scene: Scene) -> Result:
        robot = scene.robot
        if robot.held is not None:
            return Result(False, "grasp", f"hand is not empty (holds body {robot.held})")
        body = scene.bodies.get(self.name)
        if body is None:
            return Result(False, "grasp", f"no body called {self.name!r} in the world")
        return self._top(scene, body) if self.kind == "top" else self._side(scene, body)

    def _side(self, scene: Scene, body: int) -> Result:
        robot, cid = scene.robot, scene.client
        center = np.asarray(self.seen.position, float)
        # Square up to the face of the object that looks most towards the robot's side, so the hand
        # meets it flat (a corner first would spin it) and it is carried, and set down, square.
        yaw, depth, width = _facing(self.seen, self.surface.approach.yaw)
        pose, why = _standoff_pose(scene, self.surface, center, {body}, yaw)
        if pose is None:
            return Result(False, "grasp", why)
        res = _slide(scene, pose, set())
        if not res.ok:
            return Result(False, "grasp", res.reason)
        _work_at(scene, pose, _lift_for(robot, center[2]))
        d = pose.heading
        orn = side_grasp_orientation(d)
        # Open no wider than needed (open fingers push neighbours); shut for an object too wide to go
        # between them, so the hand meets its face flat instead of a finger catching a corner and
        # shoving it sideways (into its neighbour, dragged off the table on the way back).
        robot.command_fingers(_opening(width) if width < 0.037 else 0.0)
        pre = center - d * (depth + 0.10)
        # Narrow objects go between the fingers; wide ones are approached until the hand touches them
        # (up to 2 cm past where perception put the face: a yawed box's nearest face may lie behind it).
        grip = center - d * (depth - min(0.035, depth)) if width < 0.037 else center - d * (depth - 0.02)
        ok, why = _reach(scene, pre, orn, link=GRASP_LINK, purpose=f"pre-grasp of {self.name}")
        if not ok:
            _carry(scene)
            return Result(False, "grasp", f"could not reach the pre-grasp: {why}")
        z0 = p.getBasePositionAndOrientation(body, physicsClientId=cid)[0][2]
        ok, why = _move_line(robot, pre, grip, orn, link=GRASP_LINK, step=0.01,
                             stop=lambda: robot.touching(body))
        return self._close_and_lift(scene, body, z0, why, orn, retreat=-d * 0.15, kind="side")

    def _top(self, scene: Scene, body: int) -> Result:
        robot, cid = scene.robot, scene.client
        center = np.asarray(self.seen.position, float)
        # Its top as far up as its longest side could reach: an object lying over is found by touch.
        top = center[2] + max(self.seen.half_extents)
        # From a box, the hand lines up over its rim (a toy to take out again after it fell over in there
        # had no stand-off free of the near wall: toys participant 4, seed 319).
        lift = max(_top_lift(robot, top), _rim_lift(scene, self.surface))
        pose, why = _standoff_pose(scene, self.surface, (center[0], center[1], top), {body}, reach=0.55,
                                   top=True, lift=lift)
        if pose is None:
            return Result(False, "grasp", why)
        if lift > robot.lift + 1e-6:
            _work_at(scene, robot.pose, lift)
        res = _slide(scene, pose, set())
        if not res.ok:
            return Result(False, "grasp", res.reason)
        _work_at(scene, pose, lift)
        pre = np.array([center[0], center[1], top + 0.09])
        # Across its narrower side, or turned a quarter when that is as good a grasp and the first way
        # has no collision-free arm pose above it or at the grip (the hand, 22 cm along its fingers,
        # would hit a tall neighbour over the toy, or on the way down knock it off the table: toys
        # participant 4, seeds 304 and 314). Narrow objects go between the finger tips (down to 3.5 cm
        # below their top, not below the middle); wider ones are approached until the hand touches their top.
        choice = None
        for fyaw, half_w in _top_finger_yaws(self.seen, pose.yaw):
            straddle = half_w < STRADDLE_HALF
            grip_z = max(center[2], center[2] + self.seen.half_extents[2] - 0.035) if straddle else center[2]
            orns = (top_grasp_orientation(fyaw), top_grasp_orientation(fyaw + math.pi))
            q = _joint_goal(scene, pre, orns, link=GRASP_LINK)
            if q is None:
                continue
            way = (q, half_w, straddle, grip_z)
            choice = choice or way
            # the arm at the grip, reached straight down from there (the tips kept clear of the table)
            grip = robot.ik([center[0], center[1], grip_z + 0.02], _link_orientation(robot, q, GRASP_LINK),
                            link=GRASP_LINK, seed=q, tol=0.015)
            if grip is not None and (scene.motion is None or scene.motion.is_free(grip, {body})):
                choice = way  # clear all the way down
                break
        q, half_w, straddle, grip_z = choice if choice is not None else (None, 0.0, False, center[2])
        robot.command_fingers(_opening(half_w) if straddle else 0.0)
        purpose = f"pre-grasp of {self.name} from above"
        if q is None:
            ok, why = False, f"no collision-free arm solution at {np.round(pre, 3).tolist()} for the {purpose}"
        else:
            ok, why = _move_to(scene, q, purpose)
        orn = robot.link_pose(GRASP_LINK)[1]
        if not ok:
            _carry(scene)
            return Result(False, "grasp", f"could not reach the pre-grasp above {self.name}: {why}")
        z0 = p.getBasePositionAndOrientation(body, physicsClientId=cid)[0][2]
        ok, why = _move_line(robot, pre, np.array([center[0], center[1], grip_z]), orn, link=GRASP_LINK,
                             step=0.01, stop=lambda: robot.touching(body))
        return self._close_and_lift(scene, body, z0, why, orn, retreat=np.array([0.0, 0.0, 0.08]), kind="top")

    def _close_and_lift(self, scene: Scene, body: int, z0: float, why: str, orn, retreat, kind: str) -> Result:
        robot, cid = scene.robot, scene.client
        if not robot.touching(body):
            # Fingers straddle narrow objects without touching: close them to make contact.
            robot.command_fingers(0.0, force=60.0)
            for _ in range(60):
                p.stepSimulation(physicsClientId=cid)
                robot.advance(PHYSICS_DT)
        if not robot.touching(body):
            _back_off(scene, retreat, orn)
            return Result(False, "grasp", f"hand never touched {self.name} ({why or 'reached the grasp point'})")
        robot.command_fingers(0.0, force=60.0)
        for _ in range(30):
            p.stepSimulation(physicsClientId=cid)
            robot.advance(PHYSICS_DT)
        robot.attach(body, at_contact=kind == "top")
        robot.held_grasp = kind
        hand = np.array(robot.link_pose(GRASP_LINK)[0])
        _move_line(robot, hand, hand + np.array([0, 0, 0.04]), orn, link=GRASP_LINK, step=0.02)
        if self.slip:
            robot.release()
            robot.command_fingers(0.04)
        up = np.array(robot.link_pose(GRASP_LINK)[0])
        _move_line(robot, up, up + retreat, orn, link=GRASP_LINK, step=0.04)
        for _ in range(30):
            p.stepSimulation(physicsClientId=cid)
            robot.advance(PHYSICS_DT)
        z1 = p.getBasePositionAndOrientation(body, physicsClientId=cid)[0][2]
        _carry(scene)
        if robot.held != body or z1 < z0 + 0.02:
            robot.release()
            robot.command_fingers(0.04)
            return Result(False, "grasp", f"{self.name} slipped out of the hand while lifting",
                          (("lifted_m", round(z1 - z0, 3)), ("grasp", kind)))
        return Result(True, "grasp", details=(("lifted_m", round(z1 - z0, 3)), ("grasp", kind)))


FINGER_SLACK = 0.012  # m: fingers open this much wider than the object's half width (and than where they are)


def _opening(half_across: float) -> float:
    """Finger opening (each side, m) for taking an object `half_across` wide between the fingers."""
    return float(min(0.04, half_across + FINGER_SLACK))


def _let_go(robot: MobileManipulator) -> None:
    """Release the held object, open the fingers just clear of it (not fully: they would push its
    neighbours) and give it 20 physics steps to settle before the hand moves away."""
    robot.release()
    now = max(p.getJointState(robot.arm_id, j, physicsClientId=robot.client)[0] for j in FINGER_JOINTS)
    robot.command_fingers(_opening(now))
    for _ in range(20):
        p.stepSimulation(physicsClientId=robot.client)
        robot.advance(PHYSICS_DT)


def _back_off(scene: Scene, retreat, orn) -> None:
    robot = scene.robot
    robot.command_fingers(0.04)
    hand = np.array(robot.link_pose(GRASP_LINK)[0])
    _move_line(robot, hand, hand + np.asarray(retreat), orn, link=GRASP_LINK, step=0.04)
    _carry(scene)


# ----- place -------------------------------------------------------------------------------------------

def free_spot(surface: Surface, occupants: list[SeenObject], footprint: tuple[float, float],
              *, margin: float = 0.02, step: float = 0.01, hand: tuple[float, float] | None = None,
              tall: tuple[SeenObject, ...] = ()) -> tuple[float, float] | None:
    """Centre (x, y) on `surface` where a footprint (half sizes along x, y) fits between the seen
    occupants with `margin` to spare; None when the board is full.

    First it looks for a spot beside every occupant (one row, so that nothing hides another's front
    marker from the room cameras), nearest the middle of the board's width, a little in front of its
    middle in depth; only a full row lets it put the object in front of or behind another. With `hand`
    (half sizes of the hand's floor-plan box over the spot) the hand keeps `margin` from the `tall`
    occupants too (those reaching up to the hand as it lets go)."""
    lo, hi = np.asarray(surface.lo), np.asarray(surface.hi)
    fx, fy = footprint
    xs = np.arange(lo[0] + fx + margin, hi[0] - fx - margin + 1e-9, step)
    ys = np.arange(lo[1] + fy + margin, hi[1] - fy - margin + 1e-9, step)
    if len(xs) == 0 or len(ys) == 0:
        return None
    gx, gy = np.meshgrid(xs, ys, indexing="ij")
    a = surface.approach
    heading = np.array([math.cos(a.yaw), math.sin(a.yaw)])
    lateral = np.array([-heading[1], heading[0]])
    mid = (lo[:2] + hi[:2]) / 2
    rel = np.stack([gx - mid[0], gy - mid[1]], axis=-1)
    across = np.abs(rel @ lateral)
    depth = rel @ heading  # negative = towards the robot
    span = np.abs((hi[:2] - lo[:2]) @ heading) / 2
    cost = across + 0.5 * np.abs(depth + 0.3 * span)
    foot = np.array([fx, fy])
    apart_any = np.ones_like(gx, dtype=bool)
    apart_row = np.ones_like(gx, dtype=bool)
    for occ in occupants:
        ox, oy = occ.position[0], occ.position[1]
        hx, hy = occ.footprint
        apart_any &= (np.abs(gx - ox) >= fx + hx + margin) | (np.abs(gy - oy) >= fy + hy + margin)
        # apart along the board's width: compare extents projected on the lateral axis
        reach = abs(foot @ lateral) + abs(np.array([hx, hy]) @ lateral) + margin
        apart_row &= np.abs((gx - ox) * lateral[0] + (gy - oy) * lateral[1]) >= reach
    if hand is not None:
        for occ in tall:
            ox, oy = occ.position[0], occ.position[1]
            hx, hy = occ.footprint
            clear = (np.abs(gx - ox) >= hand[0] + hx + margin) | (np.abs(gy - oy) >= hand[1] + hy + margin)
            apart_any &= clear
            apart_row &= clear
    for free in (apart_row, apart_any):
        if free.any():
            c = np.where(free, cost, np.inf)
            i = np.unravel_index(np.argmin(c), c.shape)
            return float(gx[i]), float(gy[i])
    return None


def stack_spot(surface: Surface, occupants: list[SeenObject], half, *, overhang: float = 0.2,
               margin: float = 0.01) -> tuple[float, float, float, float] | None:
    """(x, y, support z, yaw) for setting an object of half extents `half` flat on top of one occupant of
    a full box: centred on the lowest-topped occupant whose top it covers with at most `overhang` of its
    own size hanging over (a book on a book), square to it, under the box's top and clear of every
    other occupant's top; None when no occupant can carry it."""
    hx, hy, hz = float(half[0]), float(half[1]), float(half[2])
    best = None
    for base in occupants:
        bx, by, bz = base.half_extents
        top = base.position[2] + bz
        if top + 2 * hz > surface.hi[2] or not surface.contains((base.position[0], base.position[1], surface.lo[2])):
            continue
        for yaw, (ax, ay) in ((base.yaw, (hx, hy)), (base.yaw + math.pi / 2, (hy, hx))):
            if ax > bx * (1 + overhang) + 1e-9 or ay > by * (1 + overhang) + 1e-9:
                continue
            me = SeenObject("", (base.position[0], base.position[1], top + hz), (hx, hy, hz), yaw)
            fx, fy = me.footprint
            clash = any(o is not base and o.position[2] + o.half_extents[2] > top - 0.005
                        and abs(o.position[0] - base.position[0]) < fx + o.footprint[0] + margin
                        and abs(o.position[1] - base.position[1]) < fy + o.footprint[1] + margin
                        for o in occupants)
            if not clash and (best is None or top < best[2]):
                best = (float(base.position[0]), float(base.position[1]), float(top), float(yaw))
            break
    return best


def _held_tilt(robot: MobileManipulator) -> float:
    """Degrees the held object's own up axis leans from vertical now (0 when nothing is held)."""
    if robot.held is None or robot._held_offset is None:
        return 0.0
    _, orn = p.getBasePositionAndOrientation(robot.held, physicsClientId=robot.client)
    up = np.asarray(p.getMatrixFromQuaternion(orn)).reshape(3, 3)[:, 2]
    return float(np.degrees(np.arccos(np.clip(up[2], -1.0, 1.0))))


def _held_in_hand(robot: MobileManipulator) -> np.ndarray:
    """Where the held object's centre is now in the hand's own frame (as physics holds it: the grasp
    constraint acts at the hand's centre of mass, so this is not quite the offset it was attached with)."""
    hand_pos, hand_orn = robot.link_pose(HAND_LINK)
    pos, _ = p.getBasePositionAndOrientation(robot.held, physicsClientId=robot.client)
    inv_pos, inv_orn = p.invertTransform(hand_pos, hand_orn)
    return np.asarray(p.multiplyTransforms(inv_pos, inv_orn, pos, (0, 0, 0, 1))[0])


def _standing_orientation(robot: MobileManipulator, heading) -> tuple | None:
    """Hand quaternion pointing along horizontal `heading` that holds the object in hand upright (its
    own up axis vertical), from how it sits in the hand; None if its up axis lies along the hand's
    approach axis (no level hand can stand it up)."""
    rel = np.asarray(p.getMatrixFromQuaternion(robot._held_offset[1])).reshape(3, 3)
    u = rel[:, 2]                      # the object's up axis in the hand frame
    u = u - u[2] * np.array([0.0, 0.0, 1.0])
    if np.linalg.norm(u) < 0.7:
        return None
    u /= np.linalg.norm(u)
    a = np.column_stack([[0.0, 0.0, 1.0], u, np.cross([0.0, 0.0, 1.0], u)])
    d = np.asarray(heading, dtype=float)
    d = d / np.linalg.norm(d)
    b = np.column_stack([d, [0.0, 0.0, 1.0], np.cross(d, [0.0, 0.0, 1.0])])
    return _quat_from_matrix(b @ a.T)


def _held_half_extents(client: int, body: int) -> np.ndarray:
    """Half extents of a box-shaped body in its own frame (x, y, z)."""
    shape = p.getCollisionShapeData(body, -1, physicsClientId=client)[0]
    return np.asarray(shape[3], dtype=float) / 2


def _yaw_of(client: int, body: int) -> float:
    _, orn = p.getBasePositionAndOrientation(body, physicsClientId=client)
    m = np.asarray(p.getMatrixFromQuaternion(orn)).reshape(3, 3)
    return math.atan2(m[1, 0], m[0, 0])


@dataclass(frozen=True)
class Place:
    """Put the held object `name` on `surface` at a free spot among `occupants` (what perception sees
    there). Shelves and tables ("front" entry): line up, move the arm to just in front of the spot, slide
    it in, lower, release, pull out. Open boxes ("top" entry, after a top grasp): move the arm over the
    box around its walls, turn the object square to the box, lower it the last centimetres, release, lift
    out. Then it settles; the result says whether it rests inside the surface's volume (the brain checks
    the rest: upright, at rest, seen there)."""

    name: str
    surface: Surface
    occupants: tuple[SeenObject, ...] = ()
    topple: bool = False  # fault injection: the object is let go with a spin that knocks it over

    def execute(self, scene: Scene) -> Result:
        robot = scene.robot
        body = scene.bodies.get(self.name)
        if body is None or robot.held != body:
            return Result(False, "place", f"not holding {self.name}")
        if self.surface.entry == "top":
            if robot.held_grasp != "top":
                return Result(False, "place", f"cannot lower {self.name} into {self.surface.name}: it was "
                                              "grasped from the side (open boxes need a top grasp)")
            return self._into(scene, body)
        if robot.held_grasp == "top" and _held_tilt(robot) <= 45.0 and self.surface.open_top:
            return self._into(scene, body)  # taken from above (out of a box): set down on the table from above
        return self._onto(scene, body)

    def _settled(self, scene: Scene, body: int, ok: bool, why: str, spot, yaw: float | None = None,
                 floor: float | None = None) -> Result:
        robot, cid = scene.robot, scene.client
        if self.topple:
            # A push about the object's own x axis, as if a finger caught it on letting go: it falls on
            # its back (front face up), where the cameras above a box can see that it lies over.
            _, orn = p.getBasePositionAndOrientation(body, physicsClientId=cid)
            axis = np.asarray(p.getMatrixFromQuaternion(orn)).reshape(3, 3)[:, 0]
            # (a sleeping body drops a velocity set before the step that wakes it: wake it, step, push)
            wake(cid, body)
            p.stepSimulation(physicsClientId=cid)
            robot.advance(PHYSICS_DT)
            p.resetBaseVelocity(body, [0, 0, 0.3], (-12.0 * axis).tolist(), physicsClientId=cid)
        for _ in range(scene.settle_steps):
            p.stepSimulation(physicsClientId=cid)
            robot.advance(PHYSICS_DT)
        pos, _ = p.getBasePositionAndOrientation(body, physicsClientId=cid)
        rest = {"at": tuple(round(v, 3) for v in pos), "spot": (round(spot[0], 3), round(spot[1], 3))}
        if yaw is not None:
            rest["yaw"] = float(yaw)  # the yaw it was set down with (its front along -y of that)
        if floor is not None:
            rest["floor"] = float(floor)  # what it was set down on: the board, or an occupant's top
        if not ok:
            return Result(False, "place", f"could not put {self.name} down: {why}", tuple(rest.items()))
        if not self.surface.contains(pos, margin=0.01):
            return Result(False, "place", f"{self.name} did not come to rest on {self.surface.name}",
                          tuple(rest.items()))
        return Result(True, "place", details=tuple(rest.items()))

    def _into(self, scene: Scene, body: int) -> Result:
        robot, cid = scene.robot, scene.client
        half = _held_half_extents(cid, body)
        hand_pos, hand_orn = robot.link_pose(HAND_LINK)
        # The object turns with the hand: set it down square to the box (its front towards the robot).
        rel = _yaw_of(cid, body) - finger_yaw(hand_orn)
        # Square to the box, front towards the robot, or turned a quarter; on top of an occupant it
        # covers (a book on a book) when the floor is full. Each way in is tried until the arm reaches one.
        # Letting go, the fingers open across the object (`_opening` + FINGER_PAD either side) and the hand
        # hangs over it: a spot keeps both clear of neighbours (of those tall enough to reach the hand).
        obj_pos, _ = p.getBasePositionAndOrientation(body, physicsClientId=cid)
        drop = float(hand_pos[2] - obj_pos[2])
        palm = float(hand_pos[2] - p.getAABB(robot.arm_id, HAND_LINK, physicsClientId=cid)[0][2])
        across_x = abs(math.cos(rel)) >= abs(math.sin(rel))   # the fingers close along the object's own x
        open_half = np.array(half, dtype=float)
        k = 0 if across_x else 1
        open_half[k] = max(open_half[k], _opening(open_half[k]) + FINGER_PAD)
        ways = []
        for want in (self.surface.approach.yaw - math.pi / 2, self.surface.approach.yaw):
            seen = SeenObject(self.name, (0.0, 0.0, 0.0), tuple(open_half), want)
            closing = want if across_x else want + math.pi / 2
            hand = SeenObject("hand", (0.0, 0.0, 0.0), (HAND_HALF_ALONG, HAND_HALF_ACROSS, 0.0), closing).footprint
            palm_z = self.surface.lo[2] + half[2] + 0.012 + drop - palm
            tall = tuple(o for o in self.occupants if o.position[2] + o.half_extents[2] > palm_z - 0.01)
            spot = free_spot(self.surface, list(self.occupants), seen.footprint, hand=hand, tall=tall)
            if spot is not None:
                ways.append((spot, self.surface.lo[2], want))
        if self.surface.entry == "top":
            stack = stack_spot(self.surface, list(self.occupants), half)
            if stack is not None:
                ways.append((stack[:2], stack[2], stack[3]))
        if not ways:
            return Result(False, "place", f"no free space in {self.surface.name} for {self.name}")
        # Lining up, the load hangs in the carry pose over the box's near wall: the mount rides high
        # enough for its bottom to clear the rim (a picture book held flat hung 3 cm below a toy box's
        # rim at the usual working height, so no stand-off was free; toys participant 2, seed 502).
        clear = _rim_lift(scene, self.surface)
        ok, why = False, ""
        for spot, floor, want in ways:
            target = np.array([spot[0], spot[1], floor + half[2] + 0.012])
            # Up to working height first: a tall load hanging from the hand clears a table's top.
            lift = max(_top_lift(robot, target[2] + half[2]), clear)
            pose, why = _standoff_pose(scene, self.surface, (spot[0], spot[1], target[2] + half[2]), {body},
                                       reach=0.55, top=True, lift=lift)
            if pose is None:
                continue
            if lift > robot.lift + 1e-6:
                _work_at(scene, robot.pose, lift)
            res = _slide(scene, pose, set())
            if not res.ok:
                why = res.reason
                continue
            _work_at(scene, pose, lift)
            in_hand = _held_in_hand(robot)
            obj_pos, _ = p.getBasePositionAndOrientation(body, physicsClientId=cid)
            below = float(obj_pos[2] - p.getAABB(body, physicsClientId=cid)[0][2])  # its reach below its centre
            # The planned move ends over the spot with the object clear above the box's walls, and it goes
            # straight down from there: a planned path that hugs the rim lets the load, lagging behind the
            # arm, catch on the wall's edge and hang outside it (toys participant 14, seed 314).
            low = target + np.array([0.0, 0.0, 0.08])
            above = low.copy()
            if self.surface.rim is not None:
                above[2] = max(low[2], self.surface.rim + RIM_CLEAR + below)
            # The hand turned either way round sets the object down on the same footprint (turned a half
            # turn): the joints nearest the arm's now are tried first. (Only the one nearer across the
            # heading, as before, could mean a near-full turn of the wrist that swept the load through the
            # box's contents and took the planner a second or more to get round: toys participant 10,
            # seed 510; only the nearest, one from which the arm could not go straight down: seed 305.)
            now, turns = robot.arm_joints(), []
            for fyaw in (want - rel, want - rel + math.pi):
                orn_k = top_grasp_orientation(fyaw)
                # Where the hand goes for the object to be at a point: the object's place in the hand, turned
                # as the hand will be (not only its drop below the hand: a grasp off its middle shifts it).
                offset_k = np.asarray(p.multiplyTransforms((0, 0, 0), orn_k, in_hand.tolist(), (0, 0, 0, 1))[0])
                q = _joint_goal(scene, above - offset_k, orn_k, link=HAND_LINK)
                if q is not None:
                    turns.append((float(np.abs(q - now).sum()), fyaw, q, orn_k, offset_k))
            purpose = f"move of {self.name} over {self.surface.name}"
            if not turns:
                why = f"no collision-free arm solution at {np.round(above, 3).tolist()} for the {purpose}"
                continue
            for _, fyaw, q, orn, offset in sorted(turns, key=lambda t: t[0]):
                set_yaw = fyaw + rel
                ok, why = _move_to(scene, q, purpose)
                reached = ok
                if ok and above[2] > low[2] + 1e-6:
                    ok, why = _move_line(robot, above - offset, low - offset, orn, link=HAND_LINK, step=0.02)
                if ok:
                    # The last centimetres straight down; blocked well short (a neighbour, the wall), it is
                    # not dropped from there: back up and try the next way in.
                    ok, why = _move_line(robot, low - offset, target - offset, orn, link=HAND_LINK, step=0.01)
                    short = float(robot.link_pose(HAND_LINK)[0][2] - (target - offset)[2])
                    if not ok and short <= RELEASE_ABOVE:
                        ok, why = True, ""  # close enough: let go from here
                if ok:
                    shift = float(np.linalg.norm(_held_in_hand(robot) - in_hand))
                    if shift > HELD_SHIFT:  # caught on something on the way: letting go would drop it there
                        ok, why = False, f"{self.name} was pushed {shift:.2f} m out of its place in the hand on the way in"
                if reached and not ok:
                    hand = np.array(robot.link_pose(HAND_LINK)[0])
                    _move_line(robot, hand, above - offset, orn, link=HAND_LINK, step=0.02)
                if ok:
                    break
            if ok:
                break
        if not ok:
            _carry(scene)  # still holding it: the executor re-plans with the object in hand
            return Result(False, "place", f"could not put {self.name} into {self.surface.name}: {why}")
        _let_go(robot)
        hand = np.array(robot.link_pose(HAND_LINK)[0])
        # Straight up until the fingertips clear the rim: from there the arm's way back to its carry pose
        # is a straight joint move, where from inside the box it took a search of ~1 s past the wall.
        rise = 0.12
        if self.surface.rim is not None:
            rise = max(rise, self.surface.rim + RIM_CLEAR - _hand_bottom(robot))
        up = hand + np.array([0.0, 0.0, rise])
        _move_line(robot, hand, up, orn, link=HAND_LINK, step=0.04)
        # ... and back at that height to over the carry spot: a straight joint move from over the box to
        # the carry pose sagged into the box or its contents (5 of 5 in toys participant 2, seed 502).
        if self.surface.rim is not None:
            m, h = robot.mount_position(), robot.pose.heading
            back = np.array([m[0] + h[0] * CARRY_TOP_FORWARD, m[1] + h[1] * CARRY_TOP_FORWARD, up[2]])
            _move_line(robot, np.array(robot.link_pose(HAND_LINK)[0]), back, orn, link=HAND_LINK, step=0.05)
        _carry(scene, near=True, down=True)
        return self._settled(scene, body, ok, why, spot, set_yaw, floor)

    def _onto(self, scene: Scene, body: int) -> Result:
        robot, cid = scene.robot, scene.client
        lo, hi = p.getAABB(body, physicsClientId=cid)
        half = (np.asarray(hi) - np.asarray(lo)) / 2
        stand = _held_tilt(robot) > 45.0  # lying over in the hand (picked up fallen): stand it up here
        if stand:
            orn_up = _standing_orientation(robot, self.surface.approach.heading)
            if orn_up is None:
                return Result(False, "place", f"cannot stand {self.name} up: it lies along the hand")
            r_obj = np.asarray(p.getMatrixFromQuaternion(
                p.multiplyTransforms((0, 0, 0), orn_up, *robot._held_offset)[1])).reshape(3, 3)
            half = np.abs(r_obj) @ _held_half_extents(cid, body)
        # The object keeps its yaw relative to the hand; after lining up, the hand points like the
        # approach pose, so its footprint there is the current one rotated by the change of heading.
        dyaw = self.surface.approach.yaw - robot.pose.yaw
        c, s = abs(math.cos(dyaw)), abs(math.sin(dyaw))
        foot = (half[0] * c + half[1] * s, half[0] * s + half[1] * c)
        spot = free_spot(self.surface, list(self.occupants), foot)
        if spot is None:
            return Result(False, "place", f"no free space on {self.surface.name} for {self.name}")
        board = self.surface.lo[2]
        target = np.array([spot[0], spot[1], board + half[2] + 0.012])
        if target[2] + half[2] > self.surface.hi[2]:
            return Result(False, "place", f"{self.name} is too tall for {self.surface.name}")
        pose, why = _standoff_pose(scene, self.surface, target, {body})
        if pose is None:
            return Result(False, "place", why)
        res = _slide(scene, pose, set())
        if not res.ok:
            return Result(False, "place", res.reason)
        _work_at(scene, pose, _lift_for(robot, target[2]))
        d = pose.heading
        orn = _standing_orientation(robot, d) if stand else side_grasp_orientation(d)
        # the object's centre relative to the hand, with the hand as it will be when setting it down
        offset = np.asarray(p.multiplyTransforms((0, 0, 0), orn, robot._held_offset[0], (0, 0, 0, 1))[0])
        # Where the front edge of the surface is, seen from the robot: slide in from just outside it.
        edge = min(np.dot(np.asarray(corner[:2]) - target[:2], d[:2])
                   for corner in ((self.surface.lo[0], self.surface.lo[1]), (self.surface.hi[0], self.surface.lo[1]),
                                  (self.surface.lo[0], self.surface.hi[1]), (self.surface.hi[0], self.surface.hi[1])))
        depth = abs(half[0] * d[0]) + abs(half[1] * d[1])
        lift = np.array([0, 0, 0.01])
        in_obj = target + lift
        # Planned motion brings the object to just in front of its spot when the way in is free (a spot
        # near the front edge); otherwise to just outside the edge, and it slides in level from there.
        near = target - d * min(0.08, max(0.0, -(edge - depth - 0.04))) + lift
        outside = target + d * (edge - depth - 0.04) + lift
        ok, why = False, ""
        tries = ((near, 0.3, "just in front of its spot on"), (outside, None, "in front of"))
        for pre, timeout, where in (tries if scene.motion is not None else tries[1:]):
            ok, why = _reach(scene, pre - offset, orn, link=HAND_LINK, timeout=timeout,
                             purpose=f"move of {self.name} {where} {self.surface.name}")
            if ok:
                break
        if not ok:
            _carry(scene)  # still holding it: the executor re-plans with the object in hand
            return Result(False, "place", f"could not put {self.name} onto {self.surface.name}: {why}")
        ok, why = _move_line(robot, pre - offset, in_obj - offset, orn, link=HAND_LINK, step=0.03)
        if ok:
            ok, why = _move_line(robot, in_obj - offset, target - offset, orn, link=HAND_LINK, step=0.01)
        _let_go(robot)
        hand = np.array(robot.link_pose(HAND_LINK)[0])
        _move_line(robot, hand, hand - d * (0.2 + max(0.0, -edge)), orn, link=HAND_LINK, step=0.05)
        _carry(scene)
        return self._settled(scene, body, ok, why, spot)
