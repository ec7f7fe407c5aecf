"""Scene files: which object is where, the world's furniture, extra camera views (pure data, no pybullet).

A scene file is the planning contract's SCENE.yaml, `{robot: <location>, locations: [...], objects:
{<object>: <location>}}`, with optional keys the simulator reads: `seed` (jitter of positions and yaws),
`world: {shelves: 6, boxes: 0, table: true}`, `placements: {<object>: {u: m, v: m, yaw: deg}}` (an exact
spot on its location: `u` across the width from its centre, `v` depth from the front edge, `yaw` from
facing front), and `views: {<name>: {eye: [x,y,z], target: [x,y,z], up: [0,0,1], fov: 60, width: 640,
height: 480}}`.

A room file (ROOM.yaml, the user's own world) has `furniture:` instead of `world:`: a list of pieces
`{shelf: NAME, shelves: N or [names bottom up], at: [x, y], facing: -y, width, depth, pitch, bottom}`,
`{table: NAME, at, facing, size: [width, depth], height}`, `{box: NAME, at, facing, size, height}`;
`objects:` then maps each name (kept exactly as written) to its location or to `{on: LOCATION,
size: [w, d, h], colour: [r, g, b(, a)], like: CATALOG_NAME}`; `home: [x, y, yaw_deg]` parks the robot.
Names keep their case and spelling end to end (`WD-40` stays `WD-40`); names differing only in case clash.
"""

from __future__ import annotations

import math
import re
import unicodedata
from dataclasses import dataclass, field, replace
from typing import Mapping

from .errors import SceneError

_SHELF = re.compile(r"^shelf_([1-9][0-9]*)$")
_BOX = re.compile(r"^box_([1-9][0-9]*)$")

MAX_SHELVES, MAX_BOXES = 8, 6   # what the room has space (and the views have pixels) for
MAX_VIEW_PIXELS = 2048          # the longest side of a rendered view
# Names follow tidyplan's one rule (tidyplan.naming; sim imports nothing of tidyplan, so it is restated
# here and a test keeps the two equal): NFC, surrounding whitespace trimmed, case kept, no control characters.
_CONTROL = re.compile(r"[\x00-\x1f\x7f-\x9f\u2028\u2029\u200e\u200f\u202a-\u202e\u2066-\u2069]")


def object_name(raw: object, *, what: str = "object name") -> str:
    """`raw` as NFC text with surrounding whitespace trimmed; SceneError if empty, not text or with controls."""
    if not isinstance(raw, str):
        raise SceneError(f"{what} must be text, not {raw!r}")
    name = (raw if raw.isascii() else unicodedata.normalize("NFC", raw)).strip()
    if not name:
        raise SceneError(f"empty {what} ({raw!r})")
    if _CONTROL.search(name):
        raise SceneError(f"{what} {name!r} holds a control character")
    return name


def case_key(name: str) -> str:
    """The form two names share when they differ only in case."""
    return name.casefold()


SCENE_KEYS = frozenset({"robot", "locations", "objects", "capacity", "holding", "seed", "world", "placements",
                        "views"})
VIEW_KEYS = frozenset({"eye", "target", "up", "fov", "width", "height"})


FACINGS = {"+x": (1.0, 0.0), "-x": (-1.0, 0.0), "+y": (0.0, 1.0), "-y": (0.0, -1.0)}
KINDS = ("shelf", "table", "box")


@dataclass(frozen=True)
class Furniture:
    """One piece of furniture: `kind` shelf (unit), table or box; `front` is the world (x, y) of the middle
    of its open/front edge and `facing` the side it is reached from ("+x", "-x", "+y", "-y": pieces stand
    square to the walls); `width` across the front, `depth` front to back; `height` is a table's top or a
    box's wall; a shelf unit's `shelves` are its location names bottom up, `bottom` the lowest board's
    top surface and `pitch` board to board. `view` names its room camera(s)."""

    kind: str
    name: str
    front: tuple[float, float]
    facing: str
    width: float
    depth: float
    height: float = 0.0
    shelves: tuple[str, ...] = ()
    bottom: float = 0.08
    pitch: float = 0.26
    view: str = ""

    def location_names(self) -> tuple[str, ...]:
        return self.shelves if self.kind == "shelf" else (self.name,)

    @property
    def out(self) -> tuple[float, float]:
        """Unit vector from the piece towards the side it is reached from."""
        return FACINGS[self.facing]

    @property
    def centre(self) -> tuple[float, float]:
        fx, fy = self.out
        return (self.front[0] - fx * self.depth / 2, self.front[1] - fy * self.depth / 2)


@dataclass(frozen=True)
class ObjectLook:
    """How a scene wants one object printed: its own `size` (w, d, h) and/or `colour` (RGBA), or those of
    catalog entry `like`; unset fields come from the catalog entry of its own name, else the default."""

    size: tuple[float, float, float] | None = None
    colour: tuple[float, float, float, float] | None = None
    like: str | None = None


@dataclass(frozen=True)
class WorldSpec:
    """Furniture of the room: the default room (a shelf unit with `shelves` shelves, `boxes` floor boxes,
    a table or not), or, when `furniture` is given, exactly those pieces (a user's own room, whose
    `shelves`/`boxes`/`table` are then unused)."""

    shelves: int = 6
    boxes: int = 0
    table: bool = True
    furniture: tuple[Furniture, ...] = ()
    home: tuple[float, float, float] | None = None  # robot parking (x, y, yaw rad); None: the default

    def __post_init__(self):
        if self.furniture:
            return  # a user's room: sim.room checked its pieces
        for key, top, low in (("shelves", MAX_SHELVES, 1), ("boxes", MAX_BOXES, 0)):
            value = getattr(self, key)
            if isinstance(value, bool) or not isinstance(value, int) or not low <= value <= top:
                raise SceneError(f"the world holds {low}-{top} {key}, not {value!r} (shelves 1-{MAX_SHELVES}, "
                                 f"boxes 0-{MAX_BOXES})")
        if not isinstance(self.table, bool):
            raise SceneError(f"'table' is true or false, not {self.table!r}")

    def location_names(self) -> tuple[str, ...]:
        if self.furniture:
            return tuple(n for piece in self.furniture for n in piece.location_names())
        names = [f"shelf_{k}" for k in range(1, self.shelves + 1)]
        names += [f"box_{k}" for k in range(1, self.boxes + 1)]
        if self.table:
            names.append("table")
        return tuple(names)

    @staticmethod
    def for_locations(names, shelves: int = 6) -> "WorldSpec":
        """The smallest world holding every named location (shelf_k, box_k, table); SceneError otherwise."""
        boxes, max_shelf = 0, 0
        for name in names:
            if m := _SHELF.match(name):
                max_shelf = max(max_shelf, int(m.group(1)))
            elif m := _BOX.match(name):
                boxes = max(boxes, int(m.group(1)))
            elif name != "table":
                raise SceneError(f"unknown location {name!r}: the world has shelf_1..shelf_N, box_1..box_N and table")
            if max_shelf > MAX_SHELVES or boxes > MAX_BOXES:
                raise SceneError(f"unknown location {name!r}: the world has at most {MAX_SHELVES} shelves "
                                 f"(shelf_1..shelf_{MAX_SHELVES}) and {MAX_BOXES} boxes")
        return WorldSpec(shelves=max(shelves, max_shelf), boxes=boxes, table=True)


@dataclass(frozen=True)
class CameraSpec:
    """A pinhole camera as data: pose (eye, target, up in world metres), vertical field of view, pixels."""

    eye: tuple[float, float, float]
    target: tuple[float, float, float]
    up: tuple[float, float, float] = (0.0, 0.0, 1.0)
    fov: float = 60.0
    width: int = 640
    height: int = 480
    near: float = 0.05
    far: float = 12.0  # beyond the room diagonal, so no wall is clipped away

    def __post_init__(self):
        for what, vec in (("eye", self.eye), ("target", self.target), ("up", self.up)):
            if len(vec) != 3 or not all(isinstance(x, (int, float)) and math.isfinite(x) for x in vec):
                raise SceneError(f"camera {what} must be 3 finite numbers, not {vec!r}")
        look = [t - e for t, e in zip(self.target, self.eye)]
        if math.hypot(*look) < 1e-6:
            raise SceneError(f"camera eye and target are the same point {self.eye}")
        cross = (look[1] * self.up[2] - look[2] * self.up[1], look[2] * self.up[0] - look[0] * self.up[2],
                 look[0] * self.up[1] - look[1] * self.up[0])
        if math.hypot(*cross) < 1e-9 * max(math.hypot(*self.up), 1e-300) * math.hypot(*look):
            raise SceneError(f"camera up {self.up} is zero or along the line of sight")
        if not (isinstance(self.fov, (int, float)) and 0 < self.fov < 180):
            raise SceneError(f"camera fov must be between 0 and 180 degrees, not {self.fov!r}")
        for what, n in (("width", self.width), ("height", self.height)):
            if isinstance(n, bool) or not isinstance(n, int) or not 8 <= n <= MAX_VIEW_PIXELS:
                raise SceneError(f"camera {what} must be a whole number of pixels 8..{MAX_VIEW_PIXELS}, not {n!r}")
        if not (0 < self.near < self.far < math.inf):
            raise SceneError(f"camera near/far must satisfy 0 < near < far, not {self.near!r}/{self.far!r}")

    def scaled(self, factor: float) -> "CameraSpec":
        """The same camera with `factor` times the pixels (for quick low-resolution renders)."""
        return replace(self, width=max(8, round(self.width * factor)), height=max(8, round(self.height * factor)))


@dataclass(frozen=True)
class Placement:
    """An exact spot on a location: `u` across from its centre, `v` back from its front edge (m), yaw (deg)."""

    u: float
    v: float
    yaw: float = 0.0

    def __post_init__(self):
        if not all(isinstance(x, (int, float)) and math.isfinite(x) for x in (self.u, self.v, self.yaw)):
            raise SceneError(f"placement u, v, yaw must be finite numbers, not {(self.u, self.v, self.yaw)}")


@dataclass(frozen=True)
class SceneSpec:
    """Everything needed to build a world: objects by location, furniture, seed, placements, views."""

    objects: Mapping[str, str]
    world: WorldSpec = field(default_factory=WorldSpec)
    seed: int = 0
    robot: str | None = None
    placements: Mapping[str, Placement] = field(default_factory=dict)
    views: Mapping[str, CameraSpec] = field(default_factory=dict)
    source: str | None = None
    looks: Mapping[str, ObjectLook] = field(default_factory=dict)

    def __post_init__(self):
        if isinstance(self.seed, bool) or not isinstance(self.seed, int) or self.seed < 0:
            raise SceneError(f"seed must be a whole number >= 0, not {self.seed!r}", path=self.source)
        known = set(self.world.location_names())
        for obj, loc in self.objects.items():
            if loc not in known:
                raise SceneError(f"object {obj!r} is on {loc!r}, which this world lacks (it has {sorted(known)})",
                                 path=self.source)
        for obj in self.placements:
            if obj not in self.objects:
                raise SceneError(f"placement for {obj!r}, which is not among the scene's objects", path=self.source)

    @property
    def locations(self) -> tuple[str, ...]:
        return self.world.location_names()

    def kind_of(self, location: str) -> str:
        """"shelf", "table" or "box" for one of this scene's locations."""
        for piece in self.world.furniture:
            if location in piece.location_names():
                return piece.kind
        return "table" if location == "table" else ("box" if _BOX.match(location) else "shelf")

    def arrangement(self) -> dict[str, list[str]]:
        """Ground truth as an arrangement: container -> sorted objects (the table included if used)."""
        out: dict[str, list[str]] = {}
        for obj, loc in self.objects.items():
            out.setdefault(loc, []).append(obj)
        return {loc: sorted(objs) for loc, objs in sorted(out.items())}

    def to_dict(self) -> dict:
        """The scene as plain data, ready for `yaml.safe_dump` (reads back equal with `scene_from_dict`)."""
        data: dict = {
            "robot": self.robot,
            "locations": list(self.locations),
            "objects": dict(self.objects),
            "seed": self.seed,
            "world": {"shelves": self.world.shelves, "boxes": self.world.boxes, "table": self.world.table},
        }
        if self.robot is None:
            del data["robot"]
        if self.placements:
            data["placements"] = {o: {"u": p.u, "v": p.v, "yaw": p.yaw} for o, p in self.placements.items()}
        if self.views:
            data["views"] = {n: {"eye": list(c.eye), "target": list(c.target), "up": list(c.up), "fov": c.fov,
                                 "width": c.width, "height": c.height} for n, c in self.views.items()}
        return data


def _vec(value, n, what, path, line):
    try:
        out = tuple(_number(v, what) for v in value)
    except (TypeError, ValueError, SceneError):
        raise SceneError(f"{what}: expected {n} finite numbers, got {value!r}", path=path, line=line) from None
    if len(out) != n:
        raise SceneError(f"{what}: expected {n} finite numbers, got {value!r}", path=path, line=line)
    return out


def _number(value, what: str) -> float:
    """A finite float from a YAML number (not a bool, not text); SceneError otherwise."""
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        raise SceneError(f"{what} must be a finite number, not {value!r}")
    return float(value)


def _whole(value, what: str) -> int:
    """An int from a YAML whole number (not a bool, a float or text); SceneError otherwise."""
    if isinstance(value, bool) or not isinstance(value, int):
        raise SceneError(f"{what} must be a whole number, not {value!r}")
    return value


def scene_from_dict(data, *, source: str | None = None, lines: Mapping[tuple[str, ...], int] | None = None) -> SceneSpec:
    """Build a SceneSpec from parsed YAML (`tidyplan.execution.files.load_scene` reads the file through
    tidyplan's input boundary and passes the data and key lines); SceneError names file, line and value."""
    lines = lines or {}
    if not isinstance(data, dict):
        raise SceneError("a scene is a mapping with an 'objects' mapping", path=source)
    if "furniture" in data:
        from .room import room_from_dict

        return room_from_dict(data, source=source, lines=lines)
    unknown = sorted((str(k) for k in data if k not in SCENE_KEYS))
    if unknown:
        raise SceneError(f"unknown scene key {unknown[0]!r} (a scene has {', '.join(sorted(SCENE_KEYS))})",
                         path=source, line=lines.get((unknown[0],)))
    objects = data.get("objects")
    if not isinstance(objects, dict) or not objects:
        raise SceneError("a scene needs a non-empty 'objects' mapping {object: location}", path=source,
                         line=lines.get(("objects",)))
    clean: dict[str, str] = {}
    spelt: dict[str, str] = {}  # case_key -> the spelling in the file
    for obj, loc in objects.items():
        line = lines.get(("objects", str(obj)))
        if not isinstance(obj, str) or not obj.strip():
            raise SceneError(f"object name {obj!r} is not a non-empty string", path=source, line=line)
        try:
            name = object_name(obj)
        except SceneError as exc:
            raise SceneError(str(exc), path=source, line=line) from None
        if not isinstance(loc, str):
            raise SceneError(f"object {obj!r}: location must be a name, got {loc!r}", path=source, line=line)
        if not (_SHELF.match(loc.strip()) or _BOX.match(loc.strip()) or loc.strip() == "table"):
            raise SceneError(f"object {obj!r}: unknown location {loc!r} (the world has shelf_k, box_k, table)",
                             path=source, line=line)
        other = spelt.setdefault(case_key(name), obj)
        if other != obj:
            raise SceneError(f"objects {other!r} and {obj!r} are one name (they differ only in case or "
                             "surrounding spaces); spell them the same or differently", path=source, line=line)
        clean[name] = loc.strip()
    world_data = data.get("world") or {}
    if not isinstance(world_data, dict):
        raise SceneError(f"'world' must be a mapping, got {world_data!r}", path=source, line=lines.get(("world",)))
    unknown = set(world_data) - {"shelves", "boxes", "table"}
    if unknown:
        raise SceneError(f"unknown world keys {sorted(map(str, unknown))} (a world has shelves, boxes, table)",
                         path=source, line=lines.get(("world",)))
    locations = data.get("locations") or []
    if not isinstance(locations, list) or not all(isinstance(l, str) for l in locations):
        raise SceneError("'locations' must be a list of names", path=source, line=lines.get(("locations",)))
    try:
        shelves = _whole(world_data.get("shelves", 6), "world shelves")
        needed = WorldSpec.for_locations(list(clean.values()) + locations, shelves=min(max(shelves, 1), MAX_SHELVES))
        world = WorldSpec(
            shelves=_whole(world_data.get("shelves", needed.shelves), "world shelves"),
            boxes=_whole(world_data.get("boxes", needed.boxes), "world boxes"),
            table=world_data.get("table", True),
        )
    except SceneError as exc:
        raise SceneError(str(exc), path=source, line=lines.get(("world",)) or lines.get(("locations",))) from None
    placements, views, seed = scene_extras(data, source, lines)
    robot = data.get("robot")
    return SceneSpec(objects=clean, world=world, seed=seed, robot=None if robot is None else str(robot),
                     placements=placements, views=views, source=source)


def scene_extras(data: Mapping, source: str | None, lines: Mapping) -> tuple[dict, dict, int]:
    """(placements, views, seed) of a scene or room mapping; SceneError names the file and line."""
    placements = {}
    placement_data = data.get("placements") or {}
    if not isinstance(placement_data, dict):
        raise SceneError("'placements' must map object -> {u, v, yaw}", path=source, line=lines.get(("placements",)))
    for obj, p in placement_data.items():
        line = lines.get(("placements", str(obj)))
        if not isinstance(p, dict) or not {"u", "v"} <= set(p) or not set(p) <= {"u", "v", "yaw"}:
            raise SceneError(f"placement of {obj!r}: expected {{u: m, v: m, yaw: deg}}, got {p!r}", path=source, line=line)
        try:
            placements[object_name(obj)] = Placement(_number(p["u"], "u"), _number(p["v"], "v"),
                                                     _number(p.get("yaw", 0.0), "yaw"))
        except SceneError as exc:
            raise SceneError(f"placement of {obj!r}: {exc}", path=source, line=line) from None
    views = {}
    view_data = data.get("views") or {}
    if not isinstance(view_data, dict):
        raise SceneError("'views' must map a view name -> {eye, target, ...}", path=source, line=lines.get(("views",)))
    for name, v in view_data.items():
        line = lines.get(("views", str(name)))
        if not isinstance(v, dict) or not {"eye", "target"} <= set(v):
            raise SceneError(f"view {name!r}: expected {{eye: [x,y,z], target: [x,y,z], ...}}", path=source, line=line)
        extra = sorted(str(k) for k in set(v) - VIEW_KEYS)
        if extra:
            raise SceneError(f"view {name!r}: unknown key {extra[0]!r} (a view has {', '.join(sorted(VIEW_KEYS))})",
                             path=source, line=lines.get(("views", str(name), extra[0])) or line)
        try:
            views[str(name)] = CameraSpec(
                eye=_vec(v["eye"], 3, f"view {name!r} eye", source, line),
                target=_vec(v["target"], 3, f"view {name!r} target", source, line),
                up=_vec(v.get("up", (0, 0, 1)), 3, f"view {name!r} up", source, line),
                fov=_number(v.get("fov", 60.0), "fov"),
                width=_whole(v.get("width", 640), "width"),
                height=_whole(v.get("height", 480), "height"),
            )
        except SceneError as exc:
            raise SceneError(f"view {name!r}: {exc}" if exc.path is None else str(exc), path=source, line=line) from None
    seed = data.get("seed", 0)
    if isinstance(seed, bool) or not isinstance(seed, int) or seed < 0:
        raise SceneError(f"seed must be a whole number >= 0, got {seed!r}", path=source, line=lines.get(("seed",)))
    return placements, views, seed


def scene_from_arrangement(arrangement: Mapping[str, list[str]], seed: int = 0, *, shelves: int = 6,
                           robot: str | None = None, source: str | None = None) -> SceneSpec:
    """A scene holding each container's objects (container -> objects); the world grows boxes as named."""
    objects: dict[str, str] = {}
    spelt: dict[str, str] = {}  # case_key -> spelling
    for container, names in arrangement.items():
        if isinstance(names, str) or not hasattr(names, "__iter__"):
            raise SceneError(f"container {container!r}: expected a list of objects, got {names!r}", path=source)
        for name in names:
            key = object_name(str(name))
            other = spelt.setdefault(case_key(key), key)
            if other in objects:
                raise SceneError(f"object {key!r} is in both {objects[other]!r} and {container!r}" if other == key
                                 else f"objects {other!r} and {key!r} differ only in case; spell them the same "
                                      "or differently", path=source)
            objects[key] = str(container)
    try:
        # every named container stands in the room, also one that holds nothing now
        world = WorldSpec.for_locations([*objects.values(), *map(str, arrangement)], shelves=shelves)
    except SceneError as exc:
        raise SceneError(str(exc), path=source) from None
    return SceneSpec(objects=objects, world=world, seed=seed, robot=robot, source=source)
