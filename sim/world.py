"""Build the pybullet world of a scene: room, shelf units, tables, boxes, marker-printed objects at rest."""

from __future__ import annotations

import contextlib
import math
from dataclasses import dataclass, field
from typing import Iterator, Mapping

import numpy as np
import pybullet as p

from . import layout
from .catalog import Catalog, ObjectClass, load_catalog
from .layout import Location, ObjectSpot
from .markers import QUAD_OBJ, marker_png, quad_scale
from .scene import CameraSpec, Furniture, SceneSpec

WOOD = (0.72, 0.56, 0.38, 1.0)
TABLE_WOOD = (0.55, 0.40, 0.26, 1.0)
BOX_BLUE = (0.35, 0.55, 0.75, 1.0)
FLOOR_GREY = (0.78, 0.78, 0.76, 1.0)
WALL_WHITE = (0.92, 0.92, 0.88, 1.0)

OBJECT_MASS = 0.3
SLEEP_SPEED = 0.01          # m/s (and rad/s): an object slower than this for 2 s sleeps until touched
QUAD_OFFSET = 0.001        # marker quad sits this far in front of its face, so it never z-fights the box
SETTLE_STEPS = 240         # one simulated second at pybullet's default 240 Hz


@dataclass(frozen=True)
class MarkerTruth:
    """A marker the simulator printed: object, face, id, the link carrying its quad, black-square side (m).
    `World.marker_pose` gives its centre and rotation now."""

    name: str
    face: str
    marker_id: int
    link: int
    side: float


@dataclass(frozen=True)
class RestState:
    """Physics facts about an object now: the location holding its centre (None if none), its centre,
    the tilt of its own up axis from vertical (deg; 0 upright, 90 on its side, 180 upside down), its
    speed (m/s) and spin (rad/s); `rotation` (its 3x3 orientation, rows, empty if not given) and `size`
    (its box's full extents x, y, z in its own frame) let a judge tell which face it rests on."""

    name: str
    location: str | None
    position: tuple[float, float, float]
    tilt_deg: float
    speed: float
    spin: float
    rotation: tuple[tuple[float, float, float], ...] = ()
    size: tuple[float, float, float] | None = None


@dataclass(frozen=True)
class World:
    """A built world in physics client `client`.

    `bodies` maps object name -> body id, `furniture` maps "floor", "walls", "shelf_unit", "table", "box_k"
    -> body id, `locations` holds each location's geometry (surface AABB, volume, approach pose), `views`
    the default room cameras plus the scene's own, `markers` every printed marker (object, face, link).
    """

    client: int
    scene: SceneSpec
    catalog: Catalog
    locations: Mapping[str, Location]
    bodies: Mapping[str, int]
    furniture: Mapping[str, int]
    views: Mapping[str, CameraSpec]
    markers: tuple[MarkerTruth, ...] = field(default=())

    def object_pose(self, name: str) -> tuple[np.ndarray, np.ndarray]:
        """(position xyz, quaternion xyzw) of object `name` now; KeyError if it is not in this world."""
        pos, orn = p.getBasePositionAndOrientation(self.bodies[name], physicsClientId=self.client)
        return np.asarray(pos), np.asarray(orn)

    def object_yaw(self, name: str) -> float:
        """Heading (rad) of object `name`'s x axis in the floor plane."""
        _, orn = self.object_pose(name)
        m = np.asarray(p.getMatrixFromQuaternion(orn)).reshape(3, 3)
        return math.atan2(m[1, 0], m[0, 0])

    def container_of(self, name: str) -> str | None:
        """Ground truth: the location whose volume holds object `name`'s centre now, None if none does."""
        pos, _ = self.object_pose(name)
        return layout.location_of_point(pos, self.locations)

    def rest_state(self, name: str) -> RestState:
        """Ground truth: where object `name` is, how far it leans and how fast it moves now."""
        pos, orn = self.object_pose(name)
        rot = np.asarray(p.getMatrixFromQuaternion(orn)).reshape(3, 3)
        up = rot[:, 2]
        lin, ang = p.getBaseVelocity(self.bodies[name], physicsClientId=self.client)
        size = p.getCollisionShapeData(self.bodies[name], -1, physicsClientId=self.client)[0][3]
        return RestState(name, layout.location_of_point(pos, self.locations), tuple(float(v) for v in pos),
                         float(np.degrees(np.arccos(np.clip(up[2], -1.0, 1.0)))),
                         float(np.linalg.norm(lin)), float(np.linalg.norm(ang)),
                         tuple(tuple(float(v) for v in row) for row in rot), tuple(float(v) for v in size))

    def arrangement(self) -> dict[str, list[str]]:
        """Ground truth from the physics state: location -> sorted objects (objects nowhere are left out)."""
        out: dict[str, list[str]] = {}
        for name in self.bodies:
            loc = self.container_of(name)
            if loc is not None:
                out.setdefault(loc, []).append(name)
        return {k: sorted(v) for k, v in sorted(out.items())}

    def surface_aabb(self, location: str) -> tuple[np.ndarray, np.ndarray]:
        """(lo, hi) corners of the supporting surface of `location` (equal z)."""
        loc = self.locations[location]
        return np.asarray(loc.surface_lo), np.asarray(loc.surface_hi)

    def marker_pose(self, marker: MarkerTruth) -> tuple[np.ndarray, np.ndarray]:
        """(centre, 3x3 rotation) of a printed marker now; the rotation's z column is its outward normal."""
        state = p.getLinkState(self.bodies[marker.name], marker.link, computeForwardKinematics=True,
                               physicsClientId=self.client)
        pos, orn = state[4], state[5]
        return np.asarray(pos), np.asarray(p.getMatrixFromQuaternion(orn)).reshape(3, 3)

    def settle(self, steps: int = SETTLE_STEPS) -> None:
        """Step the physics `steps` times so everything comes to rest (sleeping objects are woken first:
        one moved by hand since it fell asleep settles from where it is now)."""
        for body in self.bodies.values():
            wake(self.client, body)
        for _ in range(steps):
            p.stepSimulation(physicsClientId=self.client)

    @contextlib.contextmanager
    def saved_state(self) -> Iterator[int]:
        """Save the physics state on entry and restore it on exit (yields the state id)."""
        state = p.saveState(physicsClientId=self.client)
        try:
            yield state
        finally:
            p.restoreState(stateId=state, physicsClientId=self.client)
            p.removeState(state, physicsClientId=self.client)


def _static_body(client: int, parts, colour) -> int:
    """One fixed body made of boxes; `parts` are (half extents, centre) in world coordinates."""
    halves = [list(h) for h, _ in parts]
    centres = [list(c) for _, c in parts]
    col = p.createCollisionShapeArray([p.GEOM_BOX] * len(parts), halfExtents=halves, collisionFramePositions=centres,
                                      physicsClientId=client)
    vis = p.createVisualShapeArray([p.GEOM_BOX] * len(parts), halfExtents=halves, visualFramePositions=centres,
                                   rgbaColors=[list(colour)] * len(parts), physicsClientId=client)
    return p.createMultiBody(baseMass=0, baseCollisionShapeIndex=col, baseVisualShapeIndex=vis,
                             physicsClientId=client)


def _build_room(client: int) -> dict[str, int]:
    r, t = layout.ROOM_HALF, 0.05
    floor = _static_body(client, [((r, r, t), (0, 0, -t))], FLOOR_GREY)
    hz = layout.WALL_HEIGHT / 2
    walls = _static_body(client, [
        ((r, t, hz), (0, r + t, hz)), ((r, t, hz), (0, -r - t, hz)),
        ((t, r, hz), (r + t, 0, hz)), ((t, r, hz), (-r - t, 0, hz)),
    ], WALL_WHITE)
    return {"floor": floor, "walls": walls}


def _build_shelf_unit(client: int, piece: Furniture) -> int:
    w, d, b = piece.width, piece.depth, layout.BOARD
    top = layout.shelf_z(piece, len(piece.shelves) + 1)
    parts = []
    for k in range(1, len(piece.shelves) + 2):  # the shelves' boards plus the top board
        parts.append(layout.local_box(piece, (w / 2, d / 2, b / 2), (0, d / 2, layout.shelf_z(piece, k) - b / 2)))
    for side in (-1, 1):
        parts.append(layout.local_box(piece, (b / 2, d / 2, top / 2), (side * (w / 2 + b / 2), d / 2, top / 2)))
    parts.append(layout.local_box(piece, (w / 2 + b, b / 2, top / 2), (0, d + b / 2, top / 2)))
    return _static_body(client, parts, WOOD)


def _build_table(client: int, piece: Furniture) -> int:
    w, d, h, t, leg = piece.width, piece.depth, piece.height, layout.TABLE_TOP, 0.025
    parts = [layout.local_box(piece, (w / 2, d / 2, t / 2), (0, d / 2, h - t / 2))]
    for iu in (-1, 1):
        for iv in (-1, 1):
            parts.append(layout.local_box(piece, (leg, leg, (h - t) / 2),
                                          (iu * (w / 2 - 0.05), d / 2 + iv * (d / 2 - 0.05), (h - t) / 2)))
    return _static_body(client, parts, TABLE_WOOD)


def _build_box(client: int, piece: Furniture) -> int:
    t, h = layout.BOX_WALL, piece.height
    hu, hv = piece.width / 2, piece.depth / 2
    parts = [
        layout.local_box(piece, (hu + t, hv + t, t / 2), (0, hv, t / 2)),
        layout.local_box(piece, (hu + t, t / 2, h / 2), (0, -t / 2, h / 2)),
        layout.local_box(piece, (hu + t, t / 2, h / 2), (0, 2 * hv + t / 2, h / 2)),
        layout.local_box(piece, (t / 2, hv, h / 2), (-hu - t / 2, hv, h / 2)),
        layout.local_box(piece, (t / 2, hv, h / 2), (hu + t / 2, hv, h / 2)),
    ]
    return _static_body(client, parts, BOX_BLUE)


def _face_frames(cls: ObjectClass) -> list[tuple[str, tuple, tuple]]:
    """(face, position, quaternion) of each marker quad in the object frame; the quad faces its +z."""
    w, d, h = cls.size
    frames = []
    if cls.marker_side("front") is not None:
        # +90 deg about x turns the quad's +z into -y: the front face looks down the object's -y axis
        frames.append(("front", (0.0, -d / 2 - QUAD_OFFSET, 0.0), tuple(p.getQuaternionFromEuler((math.pi / 2, 0, 0)))))
    if cls.marker_side("top") is not None:
        frames.append(("top", (0.0, 0.0, h / 2 + QUAD_OFFSET), (0.0, 0.0, 0.0, 1.0)))
    return frames


def wake(client: int, body: int) -> None:
    """Wake `body` if it sleeps (resting objects sleep: `_build_object`): moved by hand rather than by a
    contact, a sleeping body would otherwise stay frozen where it was put. It wakes at the next physics
    step; a velocity set on it before that step is dropped (step once first, then push)."""
    p.changeDynamics(body, -1, activationState=p.ACTIVATION_STATE_WAKE_UP, physicsClientId=client)


def _build_object(client: int, cls: ObjectClass, spot: ObjectSpot, dict_name: str,
                  textures: dict[int, int]) -> tuple[int, list[MarkerTruth]]:
    half = [s / 2 for s in cls.size]
    col = p.createCollisionShape(p.GEOM_BOX, halfExtents=half, physicsClientId=client)
    vis = p.createVisualShape(p.GEOM_BOX, halfExtents=half, rgbaColor=list(cls.colour), physicsClientId=client)
    frames = _face_frames(cls)
    link_vis = []
    for face, _, _ in frames:
        side = cls.marker_side(face) * quad_scale(dict_name)
        link_vis.append(p.createVisualShape(p.GEOM_MESH, fileName=str(QUAD_OBJ), meshScale=[side, side, 1.0],
                                            rgbaColor=[1, 1, 1, 1], physicsClientId=client))
    n = len(frames)
    body = p.createMultiBody(
        baseMass=OBJECT_MASS, baseCollisionShapeIndex=col, baseVisualShapeIndex=vis,
        basePosition=[spot.position[0], spot.position[1], spot.position[2] + 0.002],
        baseOrientation=p.getQuaternionFromEuler((0, 0, spot.yaw)),
        linkMasses=[1e-4] * n, linkCollisionShapeIndices=[-1] * n, linkVisualShapeIndices=link_vis,
        linkPositions=[list(f[1]) for f in frames], linkOrientations=[list(f[2]) for f in frames],
        linkInertialFramePositions=[[0, 0, 0]] * n, linkInertialFrameOrientations=[[0, 0, 0, 1]] * n,
        linkParentIndices=[0] * n, linkJointTypes=[p.JOINT_FIXED] * n, linkJointAxis=[[0, 0, 1]] * n,
        physicsClientId=client)
    if cls.marker_id not in textures:
        textures[cls.marker_id] = p.loadTexture(str(marker_png(cls.marker_id, dict_name)), physicsClientId=client)
    truths = []
    for link, (face, _, _) in enumerate(frames):
        p.changeVisualShape(body, link, textureUniqueId=textures[cls.marker_id], rgbaColor=[1, 1, 1, 1],
                            physicsClientId=client)
        truths.append(MarkerTruth(cls.name, face, cls.marker_id, link, cls.marker_side(face)))
    # An object at rest sleeps (physics skips it until something touches it): a room of 26 resting toys
    # costs 5x less per step. It falls asleep only after 2 s slower than SLEEP_SPEED, the effect checks'
    # own "at rest" (tidyplan.execution.effects.REST_SPEED), so nothing still sliding or tipping freezes.
    p.changeDynamics(body, -1, lateralFriction=0.8, activationState=p.ACTIVATION_STATE_ENABLE_SLEEPING,
                     sleepThreshold=SLEEP_SPEED ** 2, physicsClientId=client)
    return body, truths


def build_world(client: int, scene: SceneSpec, catalog: Catalog | None = None, *, settle: bool = True) -> World:
    """Build `scene` in physics client `client` (reset first) and let the objects come to rest.

    Unknown object names get default-sized classes with free marker ids (`catalog.with_objects`); the
    returned World's `catalog` is the one the world was printed with. Raises SceneError if a location
    cannot hold its objects.
    """
    catalog = (catalog or load_catalog()).with_objects(scene.objects, scene.looks)
    spots = layout.object_spots(scene, catalog)
    p.resetSimulation(physicsClientId=client)
    p.setGravity(0, 0, -9.81, physicsClientId=client)
    furniture = _build_room(client)
    locs = layout.locations(scene.world)
    builders = {"shelf": _build_shelf_unit, "table": _build_table, "box": _build_box}
    for piece in layout.furniture(scene.world):
        furniture[piece.name] = builders[piece.kind](client, piece)
    textures: dict[int, int] = {}
    bodies: dict[str, int] = {}
    markers: list[MarkerTruth] = []
    for name, spot in spots.items():
        bodies[name], truths = _build_object(client, catalog[name], spot, catalog.dictionary, textures)
        markers.extend(truths)
    views = {**layout.default_views(scene.world), **layout.closeup_views(scene.world), **scene.views}
    world = World(client, scene, catalog, locs, bodies, furniture, views, tuple(markers))
    if settle:
        world.settle()
    return world


@contextlib.contextmanager
def physics_client(mode: int | None = None) -> Iterator[int]:
    """A fresh pybullet client (p.DIRECT unless told otherwise), disconnected on exit; yields its id."""
    client = p.connect(p.DIRECT if mode is None else mode)
    try:
        yield client
    finally:
        p.disconnect(physicsClientId=client)
