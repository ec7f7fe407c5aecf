"""A mobile manipulator: a kinematic base with a lift carrying a Franka Panda, a head camera, a gripper."""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Callable

import numpy as np
import pybullet as p
import pybullet_data

from .budget import Budget
from .world import wake

PANDA_URDF = "franka_panda/panda.urdf"
ARM_JOINTS = (0, 1, 2, 3, 4, 5, 6)
FINGER_JOINTS = (9, 10)
HAND_LINK = 8
GRASP_LINK = 11  # panda_grasptarget: the point between the finger tips
FINGER_LINKS = (9, 10)
PHYSICS_DT = 1.0 / 240.0  # pybullet's default time step
DRIVE_SPEED = 0.5  # m/s and rad/s the kinematic base is taken to move at (the simulated clock of driving)
# A tucked arm pose, elbow up, hand forward and down; IK starts its search from here.
TUCK = (0.0, -0.6, 0.0, -2.4, 0.0, 1.9, 0.785)
# Hand pointing straight ahead, about (0.57, 0, 0.57) m from the mount: IK's rest pose for side grasps.
READY = (0.0, -0.3, 0.0, -2.4, 0.0, 3.65, 0.785)
# Wrist flipped, hand ahead and slightly below the mount: the second branch, for low targets.
LOW = (0.0, 0.4, 0.0, -2.0, 0.0, 0.8, 0.785)
ARM_LIMITS = ((-2.9671, 2.9671), (-1.8326, 1.8326), (-2.9671, 2.9671), (-3.0718, -0.0698),
              (-2.9671, 2.9671), (-0.0175, 3.7525), (-2.9671, 2.9671))


@dataclass(frozen=True)
class BasePose:
    """Where the base stands on the floor: position (m) and heading (rad, 0 = facing +x)."""

    x: float
    y: float
    yaw: float

    @property
    def heading(self) -> np.ndarray:
        return np.array([math.cos(self.yaw), math.sin(self.yaw), 0.0])

    def ahead(self, distance: float, lateral: float = 0.0) -> np.ndarray:
        """The floor point `distance` ahead of the base and `lateral` to its left."""
        c, s = math.cos(self.yaw), math.sin(self.yaw)
        return np.array([self.x + distance * c - lateral * s, self.y + distance * s + lateral * c, 0.0])


@dataclass(frozen=True)
class RobotSpec:
    """The robot's geometry as data: base footprint, arm mount, lift range, head camera."""

    base_half_extents: tuple[float, float, float] = (0.28, 0.24, 0.15)
    mount_forward: float = 0.18     # arm mount ahead of the base centre (m)
    lift_range: tuple[float, float] = (0.15, 1.6)  # height of the arm mount above the floor (m)
    travel_lift: float = 1.0        # lift height while driving: the tucked hand clears tables (m)
    radius: float = 0.40            # footprint radius the navigator keeps clear of obstacles (m)
    park_back: float = 0.20         # park this far behind a location's approach pose (room for the arm)
    reach: float = 0.60             # comfortable horizontal distance from the mount to a grasp point (m)
    camera_height: float = 1.65     # head camera on a mast above the base centre (m)
    max_joint_force: float = 240.0
    base_rgba: tuple[float, float, float, float] = (0.25, 0.27, 0.32, 1.0)


@dataclass
class MobileManipulator:
    """A Panda on a kinematic base and lift in pybullet client `client`.

    The base and the lift move kinematically (like a well-localised holonomic base); the arm and the
    fingers are motor-driven and stepped in physics, so they push and collide with the world.
    """

    client: int
    spec: RobotSpec = field(default_factory=RobotSpec)
    pose: BasePose = field(default_factory=lambda: BasePose(0.0, 0.0, 0.0))
    lift: float = 0.6
    base_id: int = -1
    mast_id: int = -1
    arm_id: int = -1
    held: int | None = None
    held_grasp: str = ""  # "side" or "top": how the object in hand was taken (its carry pose follows)
    _grasp_constraint: int | None = None
    _held_offset: tuple | None = None  # object pose in the hand frame while held
    # Told every stretch of simulated motion as it passes, in seconds (a video recorder, a GUI pacer).
    clock: Callable[[float], None] | None = None
    # The CPU allowance of the skill running now (the brain starts one per step): physics stepping and IK
    # check it, so no skill runs unbounded; an overrun raises sim.budget.BudgetExceeded.
    budget: Budget = field(default_factory=Budget)

    def __post_init__(self) -> None:
        cid = self.client
        hx, hy, hz = self.spec.base_half_extents
        col = p.createCollisionShape(p.GEOM_BOX, halfExtents=[hx, hy, hz], physicsClientId=cid)
        vis = p.createVisualShape(p.GEOM_BOX, halfExtents=[hx, hy, hz], rgbaColor=self.spec.base_rgba,
                                  physicsClientId=cid)
        self.base_id = p.createMultiBody(0.0, col, vis, basePosition=[0, 0, hz], physicsClientId=cid)
        # The mast the arm's carriage rides up and down on; the head camera sits on top of it.
        mh = (self.spec.camera_height - 2 * hz) / 2
        mcol = p.createCollisionShape(p.GEOM_BOX, halfExtents=[0.05, 0.09, mh], physicsClientId=cid)
        mvis = p.createVisualShape(p.GEOM_BOX, halfExtents=[0.05, 0.09, mh], rgbaColor=self.spec.base_rgba,
                                   physicsClientId=cid)
        self.mast_id = p.createMultiBody(0.0, mcol, mvis, basePosition=[0, 0, 2 * hz + mh], physicsClientId=cid)
        p.setAdditionalSearchPath(pybullet_data.getDataPath(), physicsClientId=cid)
        self.arm_id = p.loadURDF(PANDA_URDF, useFixedBase=True,
                                 physicsClientId=cid)
        # The base box and the arm never collide with each other (the arm sits on the base).
        for link in range(-1, p.getNumJoints(self.arm_id, physicsClientId=cid)):
            for part in (self.base_id, self.mast_id):
                p.setCollisionFilterPair(part, self.arm_id, -1, link, 0, physicsClientId=cid)
        for j in FINGER_JOINTS:
            p.changeDynamics(self.arm_id, j, lateralFriction=1.5, physicsClientId=cid)
        self.set_arm(TUCK)
        self.set_fingers(0.04)
        self.place_base(self.pose, self.lift)

    # ----- kinematic base and lift -------------------------------------------------------------
    def mount_position(self, pose: BasePose | None = None, lift: float | None = None) -> np.ndarray:
        pose = pose or self.pose
        lift = self.lift if lift is None else lift
        pt = pose.ahead(self.spec.mount_forward)
        pt[2] = lift
        return pt

    def place_base(self, pose: BasePose, lift: float | None = None) -> None:
        """Teleport base, lift and (if held) the object in hand to `pose`; no collision check here."""
        cid = self.client
        lift = self.lift if lift is None else float(np.clip(lift, *self.spec.lift_range))
        self.pose, self.lift = pose, lift
        orn = p.getQuaternionFromEuler([0, 0, pose.yaw])
        hz = self.spec.base_half_extents[2]
        p.resetBasePositionAndOrientation(self.base_id, [pose.x, pose.y, hz], orn, physicsClientId=cid)
        mast = pose.ahead(0.02)
        mast[2] = (self.spec.camera_height + 2 * hz) / 2
        p.resetBasePositionAndOrientation(self.mast_id, mast.tolist(), orn, physicsClientId=cid)
        p.resetBasePositionAndOrientation(self.arm_id, self.mount_position().tolist(), orn, physicsClientId=cid)
        self._carry_held()

    def advance(self, seconds: float) -> None:
        """Report `seconds` of simulated motion (a physics step, a stretch of driving) to `clock`; raises
        sim.budget.BudgetExceeded when the running skill's budget is used up."""
        self.budget.check()
        if self.clock is not None:
            self.clock(seconds)

    def _carry_held(self) -> None:
        if self.held is None or self._held_offset is None:
            return
        hand_pos, hand_orn = self.link_pose(HAND_LINK)
        pos, orn = p.multiplyTransforms(hand_pos, hand_orn, *self._held_offset)
        p.resetBasePositionAndOrientation(self.held, pos, orn, physicsClientId=self.client)
        p.resetBaseVelocity(self.held, [0, 0, 0], [0, 0, 0], physicsClientId=self.client)
        wake(self.client, self.held)

    # ----- arm -----------------------------------------------------------------------------------
    def link_pose(self, link: int) -> tuple[tuple, tuple]:
        s = p.getLinkState(self.arm_id, link, computeForwardKinematics=True, physicsClientId=self.client)
        return s[4], s[5]

    def arm_joints(self) -> np.ndarray:
        return np.array([p.getJointState(self.arm_id, j, physicsClientId=self.client)[0] for j in ARM_JOINTS])

    def pose_arm(self, q) -> None:
        """Put the arm's joints at `q` instantly and nothing else (no motors, no physics, the held object
        left where it is): a scratch state for queries, which put the joints they found back."""
        for j, v in zip(ARM_JOINTS, q):
            p.resetJointState(self.arm_id, j, float(v), physicsClientId=self.client)

    def set_arm(self, q) -> None:
        """Reset the arm joints to `q` (no physics); used to start from a known pose."""
        self.pose_arm(q)
        p.setJointMotorControlArray(self.arm_id, ARM_JOINTS, p.POSITION_CONTROL, targetPositions=list(q),
                                    forces=[self.spec.max_joint_force] * 7, physicsClientId=self.client)
        self._carry_held()

    def set_fingers(self, width_each: float) -> None:
        for j in FINGER_JOINTS:
            p.resetJointState(self.arm_id, j, width_each, physicsClientId=self.client)
        self.command_fingers(width_each)

    def command_fingers(self, width_each: float, force: float = 40.0) -> None:
        p.setJointMotorControlArray(self.arm_id, FINGER_JOINTS, p.POSITION_CONTROL,
                                    targetPositions=[width_each] * 2, forces=[force] * 2,
                                    physicsClientId=self.client)

    def ik(self, position, orientation, *, link: int = GRASP_LINK, tol: float = 0.01,
           rest=LOW, seed=None, plain: bool = False) -> np.ndarray | None:
        """Joint angles putting `link` at `position`/`orientation`, or None if IK misses by > `tol` m.

        The search starts at `seed` (default: `rest`) and is pulled towards `rest` in the null space;
        with `plain`, where that misses, plain IK from the same start is tried too. It runs on a scratch
        copy of the joint state, which is restored afterwards.
        """
        self.budget.check()
        cid, arm = self.client, self.arm_id
        saved = self.arm_joints()
        start = rest if seed is None else seed
        arm_lo, arm_hi = np.array([lo for lo, _ in ARM_LIMITS]), np.array([hi for _, hi in ARM_LIMITS])

        def error() -> float:
            return float(np.linalg.norm(np.array(self.link_pose(link)[0]) - np.asarray(position)))

        def search(limits: dict, clip: bool):
            """Up to 4 IK calls, each re-seeded from the last answer (that converges where one call does
            not); answers are clipped to the joint limits, or (`clip` False) one past them ends the search."""
            self.pose_arm(start)
            q = None  # the answer the joints are set to (the error is measured there)
            for _ in range(4):
                sol = p.calculateInverseKinematics(arm, link, list(position), list(orientation), maxNumIterations=200,
                                                   residualThreshold=1e-5, physicsClientId=cid, **limits)
                new = np.array(sol[:7])
                if clip:
                    new = np.clip(new, arm_lo, arm_hi)
                elif np.any(new < arm_lo) or np.any(new > arm_hi):
                    break  # past a joint limit: the last answer within them stands (or none)
                q = new
                self.pose_arm(q)
                if error() < tol * 0.3:
                    break
            return q

        lower, upper = list(arm_lo) + [0.0, 0.0], list(arm_hi) + [0.04, 0.04]
        q = search(dict(lowerLimits=lower, upperLimits=upper, jointRanges=[hi - lo for lo, hi in zip(lower, upper)],
                        restPoses=list(rest) + [0.04, 0.04]), clip=True)
        err = error()
        if err > tol and plain:
            # The null-space search (pulled towards `rest`) stalls short of some poses the arm reaches
            # well, e.g. the hand pointing down over a box a little above the mount; plain IK from the
            # same start finds them.
            q = search({}, clip=False)
            err = error() if q is not None else math.inf
        self.pose_arm(saved)
        return q if err <= tol else None

    def drive_arm(self, q, *, max_steps: int = 240, tol: float = 0.02) -> bool:
        """Drive the arm to `q` under position control, stepping physics; True if it got there.

        While an object is held its grasp constraint carries it along (it collides on the way).
        """
        cid, arm = self.client, self.arm_id
        p.setJointMotorControlArray(arm, ARM_JOINTS, p.POSITION_CONTROL, targetPositions=list(q),
                                    forces=[self.spec.max_joint_force] * 7,
                                    positionGains=[0.08] * 7, physicsClientId=cid)
        for step in range(max_steps):
            p.stepSimulation(physicsClientId=cid)
            self.advance(PHYSICS_DT)
            if step % 8 == 7 and np.max(np.abs(self.arm_joints() - np.asarray(q))) < tol:
                return True
        return bool(np.max(np.abs(self.arm_joints() - np.asarray(q))) < tol)

    # ----- gripper and holding ---------------------------------------------------------------
    def touching(self, body: int) -> bool:
        """True if a finger or the hand is in contact with `body`."""
        for link in FINGER_LINKS + (HAND_LINK,):
            if p.getContactPoints(self.arm_id, body, linkIndexA=link, physicsClientId=self.client):
                return True
        return False

    def attach(self, body: int, *, at_contact: bool = True) -> None:
        """Hold `body` rigidly where it is now relative to the hand (attach-on-contact grasp).

        `at_contact=False` keeps the older hold of side grasps: the constraint takes the link-frame
        offset at the hand's centre of mass, so physics holds the object 4 cm further along the approach
        than `_held_offset` says (the shelf skills were tuned and measured with it; see docs/episodes.md)."""
        cid = self.client
        hand_pos, hand_orn = self.link_pose(HAND_LINK)
        obj_pos, obj_orn = p.getBasePositionAndOrientation(body, physicsClientId=cid)
        inv_pos, inv_orn = p.invertTransform(hand_pos, hand_orn)
        rel_pos, rel_orn = p.multiplyTransforms(inv_pos, inv_orn, obj_pos, obj_orn)
        # The constraint's parent frame is given in the hand's centre-of-mass frame, 4 cm from its link
        # frame along the approach axis: from there it holds the object where it is now. (Given the
        # link-frame offset it pulled the load 4 cm further along the approach than the motion planner,
        # the place skills and `_carry_held` put it, and a load lowered into a box caught on the wall.)
        c_pos, c_orn = rel_pos, rel_orn
        if at_contact:
            state = p.getLinkState(self.arm_id, HAND_LINK, computeForwardKinematics=True, physicsClientId=cid)
            com_inv = p.invertTransform(state[0], state[1])
            c_pos, c_orn = p.multiplyTransforms(com_inv[0], com_inv[1], obj_pos, obj_orn)
        self._grasp_constraint = p.createConstraint(
            self.arm_id, HAND_LINK, body, -1, p.JOINT_FIXED, [0, 0, 0], c_pos, [0, 0, 0],
            parentFrameOrientation=c_orn, physicsClientId=cid)
        p.changeConstraint(self._grasp_constraint, maxForce=400.0, physicsClientId=cid)
        self.held, self._held_offset = body, (rel_pos, rel_orn)

    def release(self) -> int | None:
        """Let go of the held object; returns its body id (None if nothing was held)."""
        body = self.held
        if self._grasp_constraint is not None:
            p.removeConstraint(self._grasp_constraint, physicsClientId=self.client)
        if body is not None:
            wake(self.client, body)  # let go, it falls and settles in physics (never frozen where it was)
        self.held, self._grasp_constraint, self._held_offset = None, None, None
        self.held_grasp = ""
        return body

    # ----- camera ----------------------------------------------------------------------------
    def head_camera(self, target) -> tuple[np.ndarray, np.ndarray]:
        """(eye, target) of the head camera on its mast, looking at world point `target`."""
        eye = self.pose.ahead(0.02)
        eye[2] = self.spec.camera_height + 0.05
        return eye, np.asarray(target, dtype=float)

    def bodies(self) -> tuple[int, int, int]:
        return self.base_id, self.mast_id, self.arm_id


def side_grasp_orientation(direction) -> tuple:
    """Hand quaternion whose approach axis (local z) points along horizontal `direction`, fingers
    closing horizontally, so the hand is flat enough to slide between shelf boards."""
    d = np.asarray(direction, dtype=float)
    d[2] = 0.0
    d /= np.linalg.norm(d)
    y = np.cross([0.0, 0.0, 1.0], d)   # fingers open sideways
    x = np.cross(y, d)                 # completes a right-handed frame (points down)
    m = np.column_stack([x, y, d])
    return _quat_from_matrix(m)


def top_grasp_orientation(finger_yaw: float) -> tuple:
    """Hand quaternion pointing straight down (approach axis -z) with the fingers closing along the
    horizontal direction `finger_yaw` (rad): the grasp for lifting things off a table and into boxes."""
    c, s = math.cos(finger_yaw), math.sin(finger_yaw)
    y = np.array([c, s, 0.0])
    z = np.array([0.0, 0.0, -1.0])
    return _quat_from_matrix(np.column_stack([np.cross(y, z), y, z]))


def finger_yaw(orientation) -> float:
    """Horizontal direction (rad) the fingers of a hand at quaternion `orientation` close along."""
    m = np.asarray(p.getMatrixFromQuaternion(orientation)).reshape(3, 3)
    return math.atan2(m[1, 1], m[0, 1])


def _quat_from_matrix(m: np.ndarray) -> tuple:
    tr = m[0, 0] + m[1, 1] + m[2, 2]
    if tr > 0:
        s = math.sqrt(tr + 1.0) * 2
        w, x, y, z = 0.25 * s, (m[2, 1] - m[1, 2]) / s, (m[0, 2] - m[2, 0]) / s, (m[1, 0] - m[0, 1]) / s
    elif m[0, 0] > m[1, 1] and m[0, 0] > m[2, 2]:
        s = math.sqrt(1.0 + m[0, 0] - m[1, 1] - m[2, 2]) * 2
        w, x, y, z = (m[2, 1] - m[1, 2]) / s, 0.25 * s, (m[0, 1] + m[1, 0]) / s, (m[0, 2] + m[2, 0]) / s
    elif m[1, 1] > m[2, 2]:
        s = math.sqrt(1.0 + m[1, 1] - m[0, 0] - m[2, 2]) * 2
        w, x, y, z = (m[0, 2] - m[2, 0]) / s, (m[0, 1] + m[1, 0]) / s, 0.25 * s, (m[1, 2] + m[2, 1]) / s
    else:
        s = math.sqrt(1.0 + m[2, 2] - m[0, 0] - m[1, 1]) * 2
        w, x, y, z = (m[1, 0] - m[0, 1]) / s, (m[0, 2] + m[2, 0]) / s, (m[1, 2] + m[2, 1]) / s, 0.25 * s
    return (x, y, z, w)
