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
Names keep their case and spelling end to end (`WD-40` stays `WD-40`).
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Mapping

import yaml

from sim.errors import SceneError, yaml_error

_SHELF = re.compile(r"^shelf_([1-9][0-9]*)$")
_BOX = re.compile(r"^box_([1-9][0-9]*)$")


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
    a table or not), or, when `furniture` is given, exactly those pieces (a user's own room)."""

    shelves: int = 6
    boxes: int = 0
    table: bool = True
    furniture: tuple[Furniture, ...] = ()
    home: tuple[float, float, float] | None = None  # robot parking (x, y, yaw rad); None: the default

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

    def scaled(self, factor: float) -> "CameraSpec":
        """The same camera with `factor` times the pixels (for quick low-resolution renders)."""
        return replace(self, width=max(8, round(self.width * factor)), height=max(8, round(self.height * factor)))


@dataclass(frozen=True)
class Placement:
    """An exact spot on a location: `u` across from its centre, `v` back from its front edge (m), yaw (deg)."""

    u: float
    v: float
    yaw: float = 0.0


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


def _key_lines(text: str) -> dict[tuple[str, ...], int]:
    """1-based line of every mapping key, by its path from the root, so errors can name the line."""
    lines: dict[tuple[str, ...], int] = {}

    def walk(node, path):
        if isinstance(node, yaml.MappingNode):
            for key, value in node.value:
                if isinstance(key, yaml.ScalarNode):
                    lines[path + (key.value,)] = key.start_mark.line + 1
                    walk(value, path + (key.value,))
        elif isinstance(node, yaml.SequenceNode):  # list items by index: ("furniture", "0", "shelf")
            for i, item in enumerate(node.value):
                lines[path + (str(i),)] = item.start_mark.line + 1
                walk(item, path + (str(i),))

    try:
        walk(yaml.compose(text, Loader=yaml.SafeLoader), ())
    except yaml.YAMLError:
        pass
    return lines


def _vec(value, n, what, path, line):
    try:
        out = tuple(float(v) for v in value)
    except (TypeError, ValueError):
        raise SceneError(f"{what}: expected {n} numbers, got {value!r}", path=path, line=line) from None
    if len(out) != n:
        raise SceneError(f"{what}: expected {n} numbers, got {value!r}", path=path, line=line)
    return out


def scene_from_dict(data, *, source: str | None = None, lines: Mapping[tuple[str, ...], int] | None = None) -> SceneSpec:
    """Build a SceneSpec from parsed YAML; SceneError names the file, line and offending value."""
    lines = lines or {}
    if not isinstance(data, dict):
        raise SceneError("a scene is a mapping with an 'objects' mapping", path=source)
    if "furniture" in data:
        from sim.room import room_from_dict

        return room_from_dict(data, source=source, lines=lines)
    objects = data.get("objects")
    if not isinstance(objects, dict) or not objects:
        raise SceneError("a scene needs a non-empty 'objects' mapping {object: location}", path=source,
                         line=lines.get(("objects",)))
    clean: dict[str, str] = {}
    for obj, loc in objects.items():
        line = lines.get(("objects", str(obj)))
        if not isinstance(obj, str) or not obj.strip():
            raise SceneError(f"object name {obj!r} is not a non-empty string", path=source, line=line)
        if not isinstance(loc, str):
            raise SceneError(f"object {obj!r}: location must be a name, got {loc!r}", path=source, line=line)
        if not (_SHELF.match(loc.strip()) or _BOX.match(loc.strip()) or loc.strip() == "table"):
            raise SceneError(f"object {obj!r}: unknown location {loc!r} (the world has shelf_k, box_k, table)",
                             path=source, line=line)
        clean[obj.strip()] = loc.strip()
    world_data = data.get("world") or {}
    if not isinstance(world_data, dict):
        raise SceneError(f"'world' must be a mapping, got {world_data!r}", path=source, line=lines.get(("world",)))
    unknown = set(world_data) - {"shelves", "boxes", "table"}
    if unknown:
        raise SceneError(f"unknown world keys {sorted(unknown)}", path=source, line=lines.get(("world",)))
    try:
        needed = WorldSpec.for_locations(list(clean.values()) + list(data.get("locations") or []),
                                         shelves=int(world_data.get("shelves", 6)))
    except SceneError as exc:
        raise SceneError(str(exc), path=source, line=lines.get(("locations",))) from None
    except (TypeError, ValueError) as exc:
        raise SceneError(f"bad world entry: {exc}", path=source, line=lines.get(("world",))) from None
    try:
        world = WorldSpec(
            shelves=int(world_data.get("shelves", needed.shelves)),
            boxes=int(world_data.get("boxes", needed.boxes)),
            table=bool(world_data.get("table", True)),
        )
    except (TypeError, ValueError) as exc:
        raise SceneError(f"bad world entry: {exc}", path=source, line=lines.get(("world",))) from None
    if not 1 <= world.shelves <= 8 or not 0 <= world.boxes <= 6:
        raise SceneError(f"the world holds 1-8 shelves and 0-6 boxes, not {world}", path=source,
                         line=lines.get(("world",)))
    placements, views, seed = scene_extras(data, source, lines)
    robot = data.get("robot")
    return SceneSpec(objects=clean, world=world, seed=seed, robot=None if robot is None else str(robot),
                     placements=placements, views=views, source=source)


def scene_extras(data: Mapping, source: str | None, lines: Mapping) -> tuple[dict, dict, int]:
    """(placements, views, seed) of a scene or room mapping; SceneError names the file and line."""
    placements = {}
    for obj, p in (data.get("placements") or {}).items():
        line = lines.get(("placements", str(obj)))
        if not isinstance(p, dict) or not {"u", "v"} <= set(p):
            raise SceneError(f"placement of {obj!r}: expected {{u: m, v: m, yaw: deg}}, got {p!r}", path=source, line=line)
        try:
            placements[str(obj).strip()] = Placement(float(p["u"]), float(p["v"]), float(p.get("yaw", 0.0)))
        except (TypeError, ValueError):
            raise SceneError(f"placement of {obj!r}: u, v, yaw must be numbers, got {p!r}", path=source, line=line) from None
    views = {}
    for name, v in (data.get("views") or {}).items():
        line = lines.get(("views", str(name)))
        if not isinstance(v, dict) or not {"eye", "target"} <= set(v):
            raise SceneError(f"view {name!r}: expected {{eye: [x,y,z], target: [x,y,z], ...}}", path=source, line=line)
        try:
            views[str(name)] = CameraSpec(
                eye=_vec(v["eye"], 3, f"view {name!r} eye", source, line),
                target=_vec(v["target"], 3, f"view {name!r} target", source, line),
                up=_vec(v.get("up", (0, 0, 1)), 3, f"view {name!r} up", source, line),
                fov=float(v.get("fov", 60.0)),
                width=int(v.get("width", 640)),
                height=int(v.get("height", 480)),
            )
        except (TypeError, ValueError):
            raise SceneError(f"view {name!r}: bad value in {v!r}", path=source, line=line) from None
    try:
        seed = int(data.get("seed", 0))
    except (TypeError, ValueError):
        raise SceneError(f"seed must be an integer, got {data.get('seed')!r}", path=source, line=lines.get(("seed",))) from None
    return placements, views, seed


def load_scene(path: str | Path) -> SceneSpec:
    """Read a scene YAML file; SceneError with file and line on anything malformed."""
    where = str(path)
    try:
        text = Path(path).read_text(encoding="utf-8")
    except OSError as exc:
        raise SceneError(f"cannot read scene: {exc.strerror}", path=where) from None
    try:
        data = yaml.safe_load(text)
    except yaml.YAMLError as exc:
        raise yaml_error(exc, where) from None
    return scene_from_dict(data, source=where, lines=_key_lines(text))


def scene_from_arrangement(arrangement: Mapping[str, list[str]], seed: int = 0, *, shelves: int = 6,
                           robot: str | None = None, source: str | None = None) -> SceneSpec:
    """A scene holding each container's objects (container -> objects); the world grows boxes as named."""
    objects: dict[str, str] = {}
    for container, names in arrangement.items():
        if isinstance(names, str) or not hasattr(names, "__iter__"):
            raise SceneError(f"container {container!r}: expected a list of objects, got {names!r}", path=source)
        for name in names:
            key = str(name).strip()
            if key in objects:
                raise SceneError(f"object {key!r} is in both {objects[key]!r} and {container!r}", path=source)
            objects[key] = str(container)
    world = WorldSpec.for_locations(objects.values(), shelves=shelves)
    return SceneSpec(objects=objects, world=world, seed=seed, robot=robot, source=source)
