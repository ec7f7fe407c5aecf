"""Geometry of the room: where furniture stands, container volumes, approach poses, object spots.

Pure numbers (no pybullet), so planners and perception can use the same geometry the world is built from.
World frame: metres, z up, floor at z = 0, room walls at |x|, |y| = ROOM_HALF. In the default room the
shelf unit stands against the +y wall with its open side facing -y; the table stands near the -y wall,
approached from +y; boxes stand in a row along the -x wall, approached from +x. A user's room
(`WorldSpec.furniture`, read by sim.room) places its own pieces; the same code lays out both.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Mapping

import numpy as np

from .catalog import Catalog
from .errors import SceneError
from .scene import FACINGS, CameraSpec, Furniture, SceneSpec, WorldSpec

ROOM_HALF = 3.0
WALL_HEIGHT = 1.0

SHELF_WIDTH = 1.0          # inner width along x
SHELF_DEPTH = 0.35         # inner depth along y
SHELF_FRONT_Y = 2.25       # the open side
SHELF_BOTTOM = 0.08        # top surface of the lowest board
SHELF_PITCH = 0.26         # board to board
BOARD = 0.02               # board and panel thickness

TABLE_CENTRE = (0.0, -1.6)
TABLE_SIZE = (1.0, 0.6)    # along x, along y
TABLE_HEIGHT = 0.72
TABLE_TOP = 0.03

BOX_INNER = (0.6, 0.5)     # across (along y), depth (along x)
BOX_HEIGHT = 0.2
BOX_WALL = 0.015
BOX_X = -2.2               # centre x of the box row
BOX_PITCH = 0.7

APPROACH_STANDOFF = 0.55   # base centre to the front edge of a location
SIDE_MARGIN = 0.02         # kept free at the sides of a surface
FRONT_MARGIN = 0.03        # kept free behind the front edge
GAP = 0.02                 # least gap between neighbouring objects
YAW_JITTER_DEG = 10.0
TIGHT_YAW_DEG = 3.0        # jitter and gap when a location is nearly full
TIGHT_GAP = 0.01
LAYER_DROP = 0.01          # a second layer in a box is dropped from this high above the first
DEPTH_JITTER = 0.03


@dataclass(frozen=True)
class Pose2D:
    """A base pose on the floor: x, y (m) and heading yaw (rad, 0 = +x)."""

    x: float
    y: float
    yaw: float


@dataclass(frozen=True)
class Location:
    """A place objects rest on or in: its surface rectangle, the volume that counts as 'in it', approach pose.

    `surface_lo`/`surface_hi` bound the supporting surface (z equal at both); `volume_lo`/`volume_hi` the
    axis-aligned box whose contents belong to this location; `front_yaw` is the yaw an object has when its
    front faces the approach side; `(u, v)` local coordinates run across the width from the centre and back
    from the front edge.
    """

    name: str
    kind: str                       # "shelf", "table" or "box"
    surface_lo: tuple[float, float, float]
    surface_hi: tuple[float, float, float]
    volume_lo: tuple[float, float, float]
    volume_hi: tuple[float, float, float]
    approach: Pose2D
    front_yaw: float
    front_centre: tuple[float, float]   # world (x, y) of the middle of the front edge
    width: float
    depth: float
    rim: float | None = None            # z of the top of its walls (a box), None where it has none

    @property
    def surface_z(self) -> float:
        return self.surface_lo[2]

    def contains(self, point, tol: float = 0.0) -> bool:
        """Whether a world point lies in this location's volume (grown by `tol` metres)."""
        p = np.asarray(point, dtype=float)
        return bool(np.all(p >= np.asarray(self.volume_lo) - tol) and np.all(p <= np.asarray(self.volume_hi) + tol))

    def to_world(self, u: float, v: float) -> tuple[float, float]:
        """World (x, y) of local (u across from centre, v back from the front edge)."""
        c, s = math.cos(self.front_yaw), math.sin(self.front_yaw)
        # u runs along the object's x axis at front_yaw, v along its y axis (into the location)
        return (self.front_centre[0] + u * c - v * s, self.front_centre[1] + u * s + v * c)


def _shelf_z(k: int) -> float:
    return SHELF_BOTTOM + (k - 1) * SHELF_PITCH


def furniture(world: WorldSpec) -> tuple[Furniture, ...]:
    """The pieces of `world`: its own `furniture`, or the default room's shelf unit, boxes and table."""
    if world.furniture:
        return world.furniture
    pieces = [Furniture("shelf", "shelf_unit", (0.0, SHELF_FRONT_Y), "-y", SHELF_WIDTH, SHELF_DEPTH,
                        shelves=tuple(f"shelf_{k}" for k in range(1, world.shelves + 1)),
                        bottom=SHELF_BOTTOM, pitch=SHELF_PITCH, view="shelves")] if world.shelves else []
    across, deep = BOX_INNER
    for k in range(1, world.boxes + 1):
        cy = -BOX_PITCH * (world.boxes - 1) / 2 + (k - 1) * BOX_PITCH
        pieces.append(Furniture("box", f"box_{k}", (BOX_X + deep / 2, cy), "+x", across, deep, BOX_HEIGHT,
                                view=f"boxes_{k}"))
    if world.table:
        (cx, cy), (sx, sy) = TABLE_CENTRE, TABLE_SIZE
        pieces.append(Furniture("table", "table", (cx, cy + sy / 2), "+y", sx, sy, TABLE_HEIGHT, view="table"))
    return tuple(pieces)


def front_yaw(piece: Furniture) -> float:
    """The yaw an object has when its front (-y face) looks out of `piece` towards whoever reaches in."""
    fx, fy = FACINGS[piece.facing]
    return math.atan2(fx, -fy)


def local_to_world(piece: Furniture, u: float, v: float) -> tuple[float, float]:
    """World (x, y) of the piece's local (u across from the front centre, v back from the front edge)."""
    fx, fy = FACINGS[piece.facing]
    # u runs along (-fy, fx) (an object's x axis at front_yaw), v along -f (into the piece)
    return (piece.front[0] - u * fy - v * fx, piece.front[1] + u * fx - v * fy)


def local_box(piece: Furniture, half_uvz, centre_uvz) -> tuple[tuple[float, float, float], tuple[float, float, float]]:
    """A box given in the piece's frame (half extents and centre along u, v, z) in world axes."""
    hu, hv, hz = half_uvz
    x, y = local_to_world(piece, centre_uvz[0], centre_uvz[1])
    fx, _ = FACINGS[piece.facing]
    half = (hv, hu, hz) if fx else (hu, hv, hz)
    return half, (x, y, centre_uvz[2])


def _rect(piece: Furniture, z: float) -> tuple[tuple[float, float, float], tuple[float, float, float]]:
    """(lo, hi) world corners of the piece's inner footprint at height z."""
    corners = [local_to_world(piece, u, v) for u in (-piece.width / 2, piece.width / 2) for v in (0.0, piece.depth)]
    xs, ys = [c[0] for c in corners], [c[1] for c in corners]
    return (min(xs), min(ys), z), (max(xs), max(ys), z)


def shelf_z(piece: Furniture, k: int) -> float:
    """Top surface of board k (1 = lowest) of a shelf unit; k = N + 1 is its top board."""
    return piece.bottom + (k - 1) * piece.pitch


def _location(piece: Furniture, name: str, z: float, top: float, rim: float | None = None) -> Location:
    lo, hi = _rect(piece, z)
    fx, fy = FACINGS[piece.facing]
    ax, ay = piece.front[0] + fx * APPROACH_STANDOFF, piece.front[1] + fy * APPROACH_STANDOFF
    return Location(name, piece.kind, lo, hi, lo, (hi[0], hi[1], top), Pose2D(ax, ay, math.atan2(-fy, -fx)),
                    front_yaw(piece), piece.front, piece.width, piece.depth, rim)


def locations(world: WorldSpec) -> dict[str, Location]:
    """Every location of `world` by name, in the order of its pieces (default room: shelves, boxes, table)."""
    out: dict[str, Location] = {}
    for piece in furniture(world):
        if piece.kind == "shelf":
            for k, name in enumerate(piece.shelves, start=1):
                out[name] = _location(piece, name, shelf_z(piece, k), shelf_z(piece, k + 1) - BOARD)
        elif piece.kind == "box":
            # the volume reaches well above the rim: a pile in a box still belongs to the box
            out[piece.name] = _location(piece, piece.name, BOX_WALL, piece.height + 0.4, rim=piece.height)
        else:
            out[piece.name] = _location(piece, piece.name, piece.height, piece.height + 0.4)
    return out


def default_views(world: WorldSpec) -> dict[str, CameraSpec]:
    """Fixed room cameras that together see every location's front (shelves, tables) or top (boxes)."""
    views: dict[str, CameraSpec] = {}
    order = {"shelf": 0, "table": 1, "box": 2}
    for piece in sorted(furniture(world), key=lambda piece: order[piece.kind]):
        fx, fy = FACINGS[piece.facing]
        if piece.kind == "shelf":
            n = len(piece.shelves)
            top = shelf_z(piece, n + 1)
            eye_xy = (piece.front[0] + fx * 0.85, piece.front[1] + fy * 0.85)
            look_xy = (piece.front[0] - fx * 0.1, piece.front[1] - fy * 0.1)
            # one horizontal view per three shelves keeps markers above ~20 px at 640x480
            for i in range(max(1, math.ceil(n / 3))):
                lo_k = 1 + 3 * i
                hi_k = min(n, lo_k + 2)
                z = (shelf_z(piece, lo_k) + min(shelf_z(piece, hi_k + 1), top)) / 2
                views[f"{piece.view}_{lo_k}_{hi_k}"] = CameraSpec(eye=(*eye_xy, z), target=(*look_xy, z))
        elif piece.kind == "table":
            cx, cy = piece.centre
            views[piece.view] = CameraSpec(eye=(cx + fx * 0.75, cy + fy * 0.75, piece.height + 0.65),
                                           target=(cx, cy, piece.height))
        else:
            cx, cy = piece.centre
            # one camera per box, close above its open top (small toys carry top markers of ~3 cm), leaning
            # a little back from the approach side so the box's near wall hides nothing
            views[piece.view] = CameraSpec(eye=(cx + fx * 0.2, cy + fy * 0.2, 0.95),
                                           target=(cx - fx * 0.05, cy - fy * 0.05, 0.0), up=(-fx, -fy, 0.0))
    return views


def closeup_views(world: WorldSpec) -> dict[str, CameraSpec]:
    """A second look at each shelf unit's top shelf: a camera level with its board, closer than the room
    camera that looks up at it from below (whose line of sight grazes the board's front edge and hides the
    lower part of small flat objects' markers there, e.g. tuna). Named "closeup_<top shelf>"."""
    views = {}
    for piece in furniture(world):
        if piece.kind != "shelf":
            continue
        fx, fy = FACINGS[piece.facing]
        z = shelf_z(piece, len(piece.shelves))
        views[f"closeup_{piece.shelves[-1]}"] = CameraSpec(
            eye=(piece.front[0] + fx * 0.7, piece.front[1] + fy * 0.7, z + 0.09),
            target=(piece.front[0] - fx * 0.1, piece.front[1] - fy * 0.1, z + 0.06))
    return views


@dataclass(frozen=True)
class ObjectSpot:
    """Where an object is spawned: its location, world centre (x, y, z) and yaw (rad)."""

    name: str
    location: str
    position: tuple[float, float, float]
    yaw: float


def _footprint(width: float, depth: float, yaw_bound: float) -> tuple[float, float]:
    c, s = abs(math.cos(yaw_bound)), abs(math.sin(yaw_bound))
    return width * c + depth * s, width * s + depth * c


def _rows(names, catalog: Catalog, width: float, jitter: float, gap: float) -> list[list[str]]:
    """First-fit rows, left to right in the given order, each no wider than `width`."""
    rows: list[list[str]] = [[]]
    used = 0.0
    for name in names:
        w, _ = _footprint(catalog[name].size[0], catalog[name].size[1], jitter)
        if rows[-1] and used + gap + w > width:
            rows.append([])
            used = 0.0
        used += (gap if rows[-1] else 0.0) + w
        rows[-1].append(name)
    return [r for r in rows if r]


def _row_depth(row, catalog: Catalog, jitter: float) -> float:
    return max(_footprint(catalog[n].size[0], catalog[n].size[1], jitter)[1] for n in row)


def _plan(names, catalog: Catalog, loc: Location, rng) -> tuple[list[list[list[str]]], float, float]:
    """(layers of rows of names, yaw jitter, gap) for the objects packed on `loc`.

    One row with the full jitter if it fits, else one row packed tighter (less yaw, smaller gaps), else
    several rows with the shortest objects in front so the taller ones behind still show their front
    markers over them. Rows that do not fit the depth start a new layer on top (a pile; boxes only).
    """
    order = [names[i] for i in rng.permutation(len(names))]
    usable = loc.width - 2 * SIDE_MARGIN
    for jitter, gap in ((math.radians(YAW_JITTER_DEG), GAP), (math.radians(TIGHT_YAW_DEG), TIGHT_GAP)):
        rows = _rows(order, catalog, usable, jitter, gap)
        if len(rows) == 1:
            return [rows], jitter, gap
    order = sorted(order, key=lambda n: catalog[n].size[2])  # stable: the seeded order among equals
    rows = _rows(order, catalog, usable, jitter, gap)
    layers: list[list[list[str]]] = [[]]
    depth = FRONT_MARGIN
    for row in rows:
        d = _row_depth(row, catalog, jitter)
        if layers[-1] and depth + d > loc.depth + 1e-9:
            layers.append([])
            depth = FRONT_MARGIN
        layers[-1].append(row)
        depth += d + gap
    return layers, jitter, gap


def object_spots(scene: SceneSpec, catalog: Catalog) -> dict[str, ObjectSpot]:
    """Seeded spawn spots for every object: rows from the front of each location, random gaps and yaws.

    Objects with an explicit placement go exactly there; the rest are packed left to right in rows (see
    `_plan`), each row's free width split among its gaps at random (seeded), each yaw jittered. A box
    whose floor is full gets a second layer dropped on top; a shelf or table that cannot hold its
    objects in one layer raises SceneError.
    """
    rng = np.random.default_rng(scene.seed)
    locs = locations(scene.world)
    catalog = catalog.with_objects(scene.objects, scene.looks)
    spots: dict[str, ObjectSpot] = {}
    by_loc: dict[str, list[str]] = {}
    for name, loc in scene.objects.items():
        by_loc.setdefault(loc, []).append(name)
    for loc_name in locs:
        names = by_loc.get(loc_name, [])
        if not names:
            continue
        loc = locs[loc_name]
        packed = [n for n in names if n not in scene.placements]
        layers, jitter, gap = _plan(packed, catalog, loc, rng) if packed else ([], 0.0, GAP)
        if len(layers) > 1 and loc.kind != "box":
            raise SceneError(
                f"{loc_name} cannot hold its {len(names)} objects ({', '.join(sorted(names))}): "
                f"they need more than its {loc.width:.2f} x {loc.depth:.2f} m", path=scene.source)
        usable = loc.width - 2 * SIDE_MARGIN
        base_z = loc.surface_z
        for layer in layers:
            v_front = FRONT_MARGIN
            for row in layer:
                feet = [_footprint(catalog[n].size[0], catalog[n].size[1], jitter) for n in row]
                row_depth = max(d for _, d in feet)
                slack = usable - sum(w for w, _ in feet) - gap * (len(row) - 1)
                gaps = rng.dirichlet(np.ones(len(row) + 1)) * max(slack, 0.0)
                u = -usable / 2 + gaps[0]
                for (w, d), name, extra in zip(feet, row, gaps[1:]):
                    room = max(min(DEPTH_JITTER, loc.depth - v_front - d, row_depth - d), 0.0)
                    v = v_front + d / 2 + rng.uniform(0.0, room)
                    yaw = loc.front_yaw + rng.uniform(-jitter, jitter)
                    x, y = loc.to_world(u + w / 2, v)
                    z = base_z + catalog[name].size[2] / 2 + LAYER_DROP * (base_z > loc.surface_z)
                    spots[name] = ObjectSpot(name, loc_name, (x, y, z), yaw)
                    u += w + gap + extra
                v_front += row_depth + gap
            base_z += max(catalog[n].size[2] for row in layer for n in row)
        for name in names:
            if name in scene.placements:
                p = scene.placements[name]
                if not (abs(p.u) <= loc.width / 2 and 0.0 <= p.v <= loc.depth):
                    raise SceneError(f"placement of {name!r} (u={p.u:g}, v={p.v:g}) is off {loc_name}, which spans "
                                     f"u -{loc.width / 2:g}..{loc.width / 2:g} and v 0..{loc.depth:g} m",
                                     path=scene.source)
                x, y = loc.to_world(p.u, p.v)
                z = loc.surface_z + catalog[name].size[2] / 2
                spots[name] = ObjectSpot(name, loc_name, (x, y, z), loc.front_yaw + math.radians(p.yaw))
    return {name: spots[name] for name in scene.objects}


def location_of_point(point, locs: Mapping[str, Location], tol: float = 0.01) -> str | None:
    """The location whose volume holds `point` (the nearest-centre one if volumes overlap), else None."""
    hits = [loc for loc in locs.values() if loc.contains(point, tol)]
    if not hits:
        return None
    p = np.asarray(point, dtype=float)
    return min(hits, key=lambda l: float(np.linalg.norm((np.asarray(l.volume_lo) + l.volume_hi) / 2 - p))).name
