"""ROOM.yaml, the user's own room: furniture pieces with their sizes and places, objects with their looks.

Format (every size in metres; see README "Your own room" and sim/scenes/my_room.yaml)::

    seed: 7
    home: [1.8, -0.4, 180]          # where the robot parks to let the cameras look: x, y, yaw (deg)
    furniture:
      - {shelf: pantry, shelves: 4, at: [0.0, 2.42], facing: -y, width: 1.0, depth: 0.35, pitch: 0.26}
      - {shelf: rack, shelves: [rack low, rack high], at: [2.4, 1.0], facing: -x}
      - {table: kitchen table, at: [0.0, -1.6], facing: +y, size: [1.0, 0.6], height: 0.72}
      - {box: toy box, at: [-2.2, 0.0], facing: +x, size: [0.6, 0.5], height: 0.2}
    objects:
      WD-40: {on: pantry_2, size: [0.06, 0.06, 0.2], colour: [0.1, 0.3, 0.8]}
      olive oil: pantry_2               # a catalog entry: its size, colour and marker
      Earl Grey: {on: kitchen table, like: tea}
      Mystery Jar: kitchen table        # a name the catalog lacks: default size, a free marker

`at` is the centre of the piece's footprint, `facing` the side it is reached from (pieces stand square
to the walls). A shelf unit's shelves are named `NAME_1..NAME_N` bottom up, or as listed.
"""

from __future__ import annotations

import math
from typing import Mapping

from . import layout
from .errors import SceneError
from .scene import FACINGS, Furniture, ObjectLook, SceneSpec, WorldSpec, case_key, object_name, scene_extras

KEYS = {"furniture", "objects", "seed", "home", "placements", "views", "robot", "locations"}
PIECE_KEYS = {
    "shelf": {"shelf", "shelves", "at", "facing", "width", "depth", "pitch", "bottom"},
    "table": {"table", "at", "facing", "size", "height"},
    "box": {"box", "at", "facing", "size", "height"},
}
DEFAULT_FACING = {"shelf": "-y", "table": "+y", "box": "+x"}

# What this robot can reach and its hand can enter (checked, with the limit named in the error).
LIMITS = {
    "shelf width": (0.4, 2.0), "shelf depth": (0.25, 0.6), "shelf pitch": (0.22, 0.4),
    "shelf bottom": (0.03, 1.0), "top shelf": (0.0, 1.9),
    "table width": (0.4, 2.0), "table depth": (0.4, 1.2), "table height": (0.45, 0.95),
    "box width": (0.3, 1.0), "box depth": (0.3, 1.0), "box height": (0.1, 0.35),
    "object side": (0.02, 0.5),
}
PARK = layout.APPROACH_STANDOFF + 0.20  # front edge to where the base waits (the approach plus park-back)
BASE_RADIUS = 0.40                      # the navigator's clearance around the base
WALL_CLEAR = 0.1                        # kept free between a piece and the room's walls


def _where(source, lines, *path):
    return {"path": source, "line": lines.get(tuple(str(p) for p in path))}


def _number(value, what: str, at: dict) -> float:
    if isinstance(value, bool):
        raise SceneError(f"{what}: expected a number, got {value!r}", **at)
    try:
        out = float(value)
    except (TypeError, ValueError):
        raise SceneError(f"{what}: expected a number, got {value!r}", **at) from None
    if not math.isfinite(out):
        raise SceneError(f"{what}: expected a finite number, got {value!r}", **at)
    return out


def _numbers(value, n: tuple[int, ...], what: str, at: dict) -> tuple[float, ...]:
    if isinstance(value, (str, bytes)) or not hasattr(value, "__len__") or len(value) not in n:
        raise SceneError(f"{what}: expected {' or '.join(map(str, n))} numbers, got {value!r}", **at)
    return tuple(_number(v, what, at) for v in value)


def _within(value: float, limit: str, at: dict) -> float:
    lo, hi = LIMITS[limit]
    if not lo <= value <= hi:
        raise SceneError(f"{limit} {value:g} m is outside what this robot handles ({lo:g}-{hi:g} m)", **at)
    return value


def _piece(entry, i: int, source, lines) -> Furniture:
    at = _where(source, lines, "furniture", f"#{i}")
    kinds = [k for k in PIECE_KEYS if isinstance(entry, dict) and k in entry]
    if len(kinds) != 1:
        raise SceneError(f"furniture item {i + 1}: expected a mapping with one of 'shelf: NAME', 'table: NAME', "
                         f"'box: NAME', got {entry!r}", **at)
    kind = kinds[0]
    unknown = sorted(set(entry) - PIECE_KEYS[kind], key=str)
    if unknown:
        raise SceneError(f"{kind} {entry[kind]!r}: unknown key {unknown[0]!r} (known: "
                         f"{', '.join(sorted(PIECE_KEYS[kind]))})", **at)
    try:
        name = object_name(entry[kind], what=f"furniture item {i + 1}'s {kind} name")
    except SceneError as exc:
        raise SceneError(str(exc), **at) from None
    what = f"{kind} {name!r}"
    if "at" not in entry:
        raise SceneError(f"{what}: needs 'at: [x, y]' (the centre of its footprint)", **at)
    cx, cy = _numbers(entry["at"], (2,), f"{what} at", at)
    facing = str(entry.get("facing", DEFAULT_FACING[kind])).strip()
    if facing not in FACINGS:
        raise SceneError(f"{what}: facing {facing!r} is not one of {', '.join(FACINGS)} (the side it is reached "
                         "from; pieces stand square to the walls)", **at)
    if kind == "shelf":
        width = _within(_number(entry.get("width", layout.SHELF_WIDTH), f"{what} width", at), "shelf width", at)
        depth = _within(_number(entry.get("depth", layout.SHELF_DEPTH), f"{what} depth", at), "shelf depth", at)
        pitch = _within(_number(entry.get("pitch", layout.SHELF_PITCH), f"{what} pitch", at), "shelf pitch", at)
        bottom = _within(_number(entry.get("bottom", layout.SHELF_BOTTOM), f"{what} bottom", at), "shelf bottom", at)
        shelves = entry.get("shelves", 1)
        if isinstance(shelves, bool) or not isinstance(shelves, (int, list)):
            raise SceneError(f"{what}: shelves must be a count or a list of names (bottom up), got {shelves!r}", **at)
        if isinstance(shelves, int):
            if shelves < 1:
                raise SceneError(f"{what}: needs at least one shelf, got {shelves}", **at)
            names = tuple(f"{name}_{k}" for k in range(1, shelves + 1))
        else:
            if not shelves:
                raise SceneError(f"{what}: needs at least one shelf", **at)
            try:
                names = tuple(object_name(s, what=f"{what} shelf name") for s in shelves)
            except SceneError as exc:
                raise SceneError(str(exc), **at) from None
        _within(bottom + (len(names) - 1) * pitch, "top shelf", at)
        height = 0.0
    else:
        default = layout.TABLE_SIZE if kind == "table" else layout.BOX_INNER
        width, depth = _numbers(entry.get("size", default), (2,), f"{what} size", at)
        _within(width, f"{kind} width", at)
        _within(depth, f"{kind} depth", at)
        default_h = layout.TABLE_HEIGHT if kind == "table" else layout.BOX_HEIGHT
        height = _within(_number(entry.get("height", default_h), f"{what} height", at), f"{kind} height", at)
        names, pitch, bottom = (), layout.SHELF_PITCH, layout.SHELF_BOTTOM
    fx, fy = FACINGS[facing]
    front = (cx + fx * depth / 2, cy + fy * depth / 2)
    return Furniture(kind, name, front, facing, width, depth, height, names, bottom, pitch, view=name)


def _footprint(piece: Furniture) -> tuple[float, float, float, float]:
    """(xmin, ymin, xmax, ymax) of the piece on the floor (outer panels included, roughly)."""
    cx, cy = piece.centre
    fx, _ = piece.out
    half_across, half_deep = piece.width / 2 + 0.03, piece.depth / 2 + 0.03
    hx, hy = (half_deep, half_across) if fx else (half_across, half_deep)
    return cx - hx, cy - hy, cx + hx, cy + hy


def _distance(point, box) -> float:
    x, y = point
    dx = max(box[0] - x, 0.0, x - box[2])
    dy = max(box[1] - y, 0.0, y - box[3])
    return math.hypot(dx, dy)


def check_room(pieces: tuple[Furniture, ...], home, source, lines) -> None:
    """SceneError if a piece leaves the room, overlaps another, or leaves its base spot no floor."""
    limit = layout.ROOM_HALF - WALL_CLEAR
    taken: dict[str, str] = {}
    for i, piece in enumerate(pieces):
        at = _where(source, lines, "furniture", f"#{i}")
        what = f"{piece.kind} {piece.name!r}"
        for loc in piece.location_names() + ((piece.name,) if piece.kind == "shelf" else ()):
            key = case_key(loc)
            if key in taken and not (loc == piece.name and taken[key] == piece.name):
                raise SceneError(f"{what}: the name {loc!r} is used twice (also by {taken[key]!r})", **at)
            taken[key] = piece.name
        box = _footprint(piece)
        if min(box) < -limit or max(box) > limit:
            raise SceneError(f"{what}: its footprint x {box[0]:.2f}..{box[2]:.2f}, y {box[1]:.2f}..{box[3]:.2f} "
                             f"leaves the room (walls at +-{layout.ROOM_HALF:g} m)", **at)
        park = (piece.front[0] + piece.out[0] * PARK, piece.front[1] + piece.out[1] * PARK)
        if max(abs(park[0]), abs(park[1])) > layout.ROOM_HALF - 0.1 - BASE_RADIUS:
            raise SceneError(f"{what}: the robot reaches it from {piece.facing}, standing at ({park[0]:.2f}, "
                             f"{park[1]:.2f}), which is too close to the wall; turn it or move it into the room", **at)
        for j, other in enumerate(pieces):
            if j == i:
                continue
            ob = _footprint(other)
            if j > i and box[0] < ob[2] and ob[0] < box[2] and box[1] < ob[3] and ob[1] < box[3]:
                raise SceneError(f"{what} overlaps {other.kind} {other.name!r} on the floor", **at)
            if _distance(park, ob) < BASE_RADIUS:
                raise SceneError(f"{what}: the robot's spot in front of it ({park[0]:.2f}, {park[1]:.2f}) is "
                                 f"blocked by {other.kind} {other.name!r}", **at)
    if home is not None:
        for piece in pieces:
            if _distance(home[:2], _footprint(piece)) < BASE_RADIUS:
                raise SceneError(f"home ({home[0]:.2f}, {home[1]:.2f}) is on or beside {piece.kind} "
                                 f"{piece.name!r}", **_where(source, lines, "home"))


def _look(name: str, value, locations: tuple[str, ...], source, lines) -> tuple[str, ObjectLook | None]:
    at = _where(source, lines, "objects", name)
    if isinstance(value, str):
        loc, look = value.strip(), None
    elif isinstance(value, dict):
        # YAML 1.1 reads a bare `on:` key as the boolean true
        value = {("on" if k is True else k): v for k, v in value.items()}
        unknown = sorted(set(value) - {"on", "size", "colour", "color", "like"}, key=str)
        if unknown:
            raise SceneError(f"object {name!r}: unknown key {unknown[0]!r} (known: on, size, colour, like)", **at)
        if not isinstance(value.get("on"), str):
            raise SceneError(f"object {name!r}: needs 'on: LOCATION', got {value!r}", **at)
        loc = value["on"].strip()
        size = value.get("size")
        if size is not None:
            size = _numbers(size, (3,), f"object {name!r} size", at)
            for side in size:
                _within(side, "object side", at)
        colour = value.get("colour", value.get("color"))
        if colour is not None:
            colour = _numbers(colour, (3, 4), f"object {name!r} colour", at)
            if not all(0.0 <= c <= 1.0 for c in colour):
                raise SceneError(f"object {name!r}: colour components must be 0..1, got {list(colour)}", **at)
            colour = colour + (1.0,) * (4 - len(colour))
        like = value.get("like")
        if like is not None and (not isinstance(like, str) or not like.strip()):
            raise SceneError(f"object {name!r}: like must name a catalog entry, got {like!r}", **at)
        look = ObjectLook(size, colour, like.strip() if like else None)
    else:
        raise SceneError(f"object {name!r}: expected a location or {{on: LOCATION, size, colour, like}}, "
                         f"got {value!r}", **at)
    if loc not in locations:
        raise SceneError(f"object {name!r} is on {loc!r}, which this room lacks (it has {', '.join(locations)})", **at)
    return loc, look


def room_from_dict(data: Mapping, *, source: str | None = None, lines: Mapping | None = None) -> SceneSpec:
    """A SceneSpec of the user's own room from a parsed ROOM.yaml; SceneError names file, line, value."""
    lines = lines or {}
    unknown = sorted(set(data) - KEYS, key=str)
    if unknown:
        raise SceneError(f"unknown room key {unknown[0]!r} (known: {', '.join(sorted(KEYS))})",
                         **_where(source, lines, unknown[0]))
    furniture = data.get("furniture")
    if not isinstance(furniture, list) or not furniture:
        raise SceneError("'furniture' must be a non-empty list of shelf/table/box pieces",
                         **_where(source, lines, "furniture"))
    pieces = tuple(_piece(entry, i, source, lines) for i, entry in enumerate(furniture))
    home = None
    if data.get("home") is not None:
        x, y, yaw = _numbers(data["home"], (3,), "home [x, y, yaw_deg]", _where(source, lines, "home"))
        home = (x, y, math.radians(yaw))
    check_room(pieces, home, source, lines)
    locations = tuple(n for p in pieces for n in p.location_names())
    objects = data.get("objects")
    if not isinstance(objects, dict) or not objects:
        raise SceneError("a room needs a non-empty 'objects' mapping {object: location or {on: ...}}",
                         **_where(source, lines, "objects"))
    placed: dict[str, str] = {}
    looks: dict[str, ObjectLook] = {}
    spelt: dict[str, str] = {}
    for raw, value in objects.items():
        at = _where(source, lines, "objects", raw)
        try:
            name = object_name(raw)
        except SceneError as exc:
            raise SceneError(str(exc), **at) from None
        other = spelt.setdefault(case_key(name), name)
        if other != name:
            raise SceneError(f"objects {other!r} and {name!r} are one name (they differ only in case); spell "
                             "them the same or differently", **at)
        placed[name], look = _look(name, value, locations, source, lines)
        if look is not None:
            looks[name] = look
    placements, views, seed = scene_extras(data, source, lines)
    robot = data.get("robot")
    world = WorldSpec(shelves=0, boxes=0, table=False, furniture=pieces, home=home)
    return SceneSpec(objects=placed, world=world, seed=seed, robot=None if robot is None else str(robot),
                     placements=placements, views=views, source=source, looks=looks)
