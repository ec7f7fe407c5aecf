"""A small world of the robot tests' own: a floor, a table and a two-board shelf, built in pybullet."""

from __future__ import annotations

import math

import numpy as np
import pybullet as p
import pybullet_data

from tidyplan.sim.primitives import Scene, SeenObject, Surface
from tidyplan.sim.robot import BasePose, MobileManipulator


def _box(cid, half, pos, rgba=(0.6, 0.45, 0.3, 1.0), mass=0.0, yaw=0.0):
    col = p.createCollisionShape(p.GEOM_BOX, halfExtents=half, physicsClientId=cid)
    vis = p.createVisualShape(p.GEOM_BOX, halfExtents=half, rgbaColor=rgba, physicsClientId=cid)
    body = p.createMultiBody(mass, col, vis, basePosition=pos,
                             baseOrientation=p.getQuaternionFromEuler([0, 0, yaw]), physicsClientId=cid)
    if mass > 0:
        p.changeDynamics(body, -1, lateralFriction=0.9, physicsClientId=cid)
    return body


def small_world(objects: dict[str, tuple[tuple[float, float, float], tuple[float, float]]] | None = None):
    """(client, scene, surfaces): a table (top 0.72 m) at x≈1.2 and a shelf with boards at 0.30 and
    0.75 m at y≈1.5, objects (name -> (half extents, table xy)) resting on the table."""
    cid = p.connect(p.DIRECT)
    p.setGravity(0, 0, -9.81, physicsClientId=cid)
    p.setAdditionalSearchPath(pybullet_data.getDataPath(), physicsClientId=cid)
    floor = p.loadURDF("plane.urdf", physicsClientId=cid)
    table = _box(cid, [0.35, 0.6, 0.36], [1.25, 0.0, 0.36])
    parts = [
        _box(cid, [0.45, 0.02, 0.6], [-1.0, 1.72, 0.6]),      # back
        _box(cid, [0.02, 0.22, 0.6], [-1.47, 1.5, 0.6]),      # sides
        _box(cid, [0.02, 0.22, 0.6], [-0.53, 1.5, 0.6]),
        _box(cid, [0.45, 0.22, 0.02], [-1.0, 1.5, 0.28]),     # boards (tops at 0.30, 0.75, 1.20)
        _box(cid, [0.45, 0.22, 0.02], [-1.0, 1.5, 0.73]),
        _box(cid, [0.45, 0.22, 0.02], [-1.0, 1.5, 1.18]),
    ]
    surfaces = {
        "table": Surface("table", BasePose(0.2, 0.0, 0.0), (0.9, -0.6, 0.72), (1.6, 0.6, 1.1)),
        "shelf_1": Surface("shelf_1", BasePose(-1.0, 0.5, math.pi / 2), (-1.45, 1.28, 0.30), (-0.55, 1.70, 0.71)),
        "shelf_2": Surface("shelf_2", BasePose(-1.0, 0.5, math.pi / 2), (-1.45, 1.28, 0.75), (-0.55, 1.70, 1.16)),
    }
    objects = objects or {
        "tea": ((0.03, 0.03, 0.06), (1.0, -0.2)),
        "cereal": ((0.035, 0.07, 0.09), (1.05, 0.2)),
    }
    bodies = {}
    for name, (half, (x, y)) in objects.items():
        bodies[name] = _box(cid, list(half), [x, y, 0.72 + half[2] + 0.001], rgba=(0.2, 0.5, 0.8, 1), mass=0.3)
    for _ in range(60):
        p.stepSimulation(physicsClientId=cid)
    robot = MobileManipulator(cid, pose=BasePose(0.0, -0.8, 0.0))
    scene = Scene(cid, robot, bodies, obstacles=(table, *parts), floor=floor, bounds=(-2.5, -2.5, 2.5, 2.5))
    return cid, scene, surfaces


def seen_as_is(scene, name) -> SeenObject:
    """What perfect perception would report of `name`: its bounding box's centre and half extents."""
    lo, hi = p.getAABB(scene.bodies[name], physicsClientId=scene.client)
    lo, hi = np.array(lo), np.array(hi)
    return SeenObject(name, tuple((lo + hi) / 2), tuple((hi - lo) / 2))
