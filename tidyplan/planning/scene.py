"""The planner's view of the world (Scene) and container assignments, read from YAML with line numbers."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any, Iterable, Mapping

from tidyplan import inputs as _inputs
from tidyplan.errors import InputError, UnknownObjectError
from tidyplan.naming import object_name


def _pairs(value: Mapping | Iterable) -> tuple:
    items = value.items() if isinstance(value, Mapping) else value
    return tuple((k, v) for k, v in items)


@dataclass(frozen=True)
class Scene:
    """Where the robot and every object are. `objects` maps object → location; `holding` is the object
    in the gripper (not also in `objects`); `capacity` maps a location to how many objects it holds in
    all (only the tidy-capacity domain uses it; locations without one are unlimited)."""

    robot: str
    locations: tuple[str, ...]
    objects: tuple[tuple[str, str], ...]
    capacity: tuple[tuple[str, int], ...] = ()
    holding: str | None = None

    def __post_init__(self):
        # Accept lists and dicts from callers; store tuples so a Scene is hashable and immutable.
        object.__setattr__(self, "locations", tuple(self.locations))
        object.__setattr__(self, "objects", _pairs(self.objects))
        object.__setattr__(self, "capacity", _pairs(self.capacity))
        for what, name in [("robot location", self.robot)] + [("location", l) for l in self.locations]:
            _check_name(name, what)
        if len(set(self.locations)) != len(self.locations):
            dup = sorted({l for l in self.locations if self.locations.count(l) > 1})
            raise InputError(f"locations listed twice: {dup}")
        if not self.locations:
            raise InputError("a scene needs at least one location")
        if self.robot not in self.locations:
            raise UnknownObjectError(f"robot location {self.robot!r} is not among the locations {list(self.locations)}")
        seen = set()
        for obj, loc in self.objects:
            _check_name(obj, "object")
            if obj in seen:
                raise InputError(f"object {obj!r} listed twice")
            seen.add(obj)
            if loc not in self.locations:
                raise UnknownObjectError(f"object {obj!r} is at {loc!r}, which is not among the locations")
        if self.holding is not None:
            _check_name(self.holding, "held object")
            if self.holding in seen:
                raise InputError(f"object {self.holding!r} is both held and at a location")
        for loc, cap in self.capacity:
            if loc not in self.locations:
                raise UnknownObjectError(f"capacity given for {loc!r}, which is not among the locations")
            if isinstance(cap, bool) or not isinstance(cap, int) or cap < 0:
                raise InputError(f"capacity of {loc!r} must be a whole number >= 0, not {cap!r}")

    @property
    def object_locations(self) -> dict[str, str]:
        return dict(self.objects)

    @property
    def capacities(self) -> dict[str, int]:
        return dict(self.capacity)

    @property
    def all_objects(self) -> list[str]:
        """Every object in the scene, the held one included."""
        return [o for o, _ in self.objects] + ([self.holding] if self.holding is not None else [])

    def to_dict(self) -> dict[str, Any]:
        """The SCENE.yaml form of this scene."""
        d: dict[str, Any] = {"robot": self.robot, "locations": list(self.locations), "objects": dict(self.objects)}
        if self.capacity:
            d["capacity"] = dict(self.capacity)
        if self.holding is not None:
            d["holding"] = self.holding
        return d

    @classmethod
    def from_dict(cls, data: Any, *, path: str | None = None, lines: Mapping | None = None) -> "Scene":
        """A Scene from SCENE.yaml's mapping; raises InputError naming the file, line and value."""
        lines = lines or {}
        if not isinstance(data, Mapping):
            raise InputError("a scene must be a mapping with robot, locations and objects", path=path, line=1)
        unknown = sorted(set(data) - {"robot", "locations", "objects", "capacity", "holding"}, key=str)
        if unknown:
            raise InputError(f"unknown scene key {unknown[0]!r}", path=path, line=lines.get((unknown[0],)))
        for key in ("robot", "locations", "objects"):
            if key not in data:
                raise InputError(f"scene has no {key!r}", path=path)
        locations = data["locations"]
        if not isinstance(locations, list):
            raise InputError("'locations' must be a list", path=path, line=lines.get(("locations",)))
        objects = data["objects"] if data["objects"] is not None else {}
        if not isinstance(objects, Mapping):
            raise InputError("'objects' must map object -> location", path=path, line=lines.get(("objects",)))
        capacity = data.get("capacity") or {}
        if not isinstance(capacity, Mapping):
            raise InputError("'capacity' must map location -> number", path=path, line=lines.get(("capacity",)))
        for key, value in objects.items():
            if not isinstance(key, str) or not isinstance(value, str):
                raise InputError(f"object entry {key!r}: {value!r} must be text: text", path=path,
                                 line=lines.get(("objects", key)))

        def name(raw, what, *line_key):  # the one normalisation rule (NFC, trimmed), at the entry's line
            if not isinstance(raw, str):
                return raw  # Scene names the wrong type
            try:
                return object_name(raw, what=what)
            except InputError as exc:
                raise InputError(str(exc), path=path, line=lines.get(line_key)) from None

        locations = [name(l, "location name", "locations", l) for l in locations]
        clean = {}
        for key, value in objects.items():
            obj = name(key, "object name", "objects", key)
            if obj in clean:
                raise InputError(f"object {obj!r} listed twice", path=path, line=lines.get(("objects", key)))
            clean[obj] = name(value, "location name", "objects", key)
        capacity = {name(k, "location name", "capacity", k): v for k, v in capacity.items()}
        holding = data.get("holding")
        holding = None if holding is None else name(holding, "held object name", "holding")
        try:
            return cls(name(data["robot"], "robot location", "robot"), locations, clean, capacity, holding)
        except InputError as exc:
            # Re-raise with the file and, where we can find it, the line of the offending value.
            line = _line_for(str(exc), lines)
            raise type(exc)(str(exc), path=path, line=line) from None

    @classmethod
    def load(cls, path: str | Path) -> "Scene":
        """Read SCENE.yaml (`{robot, locations, objects[, capacity, holding]}`)."""
        data, lines = load_yaml(path)
        return cls.from_dict(data, path=str(path), lines=lines)


def _check_name(name: Any, what: str) -> None:
    if not isinstance(name, str) or not name.strip():
        raise InputError(f"{what} name must be non-empty text, not {name!r}")


def _line_for(message: str, lines: Mapping) -> int | None:
    # The first quoted value in the message that is a key we know the line of.
    for key, line in sorted(lines.items(), key=lambda kv: -len(kv[0])):
        if key and isinstance(key[-1], str) and repr(key[-1]) in message:
            return line
    return None


def load_yaml(path: str | Path) -> tuple[Any, dict[tuple, int]]:
    """YAML data and the 1-based line of every mapping key and list item, by key path; read through the
    one input boundary (`tidyplan.inputs.load_yaml`: bounded, no aliases, no key twice)."""
    doc = _inputs.load_yaml(path)
    return doc.data, doc.lines


def load_assignment(path: str | Path) -> dict[str, str]:
    """Read an assignment `{object: container}` (what `tidyplan arrange`/`place` write); an arrangement
    `{container: [objects]}` is accepted too. Raises InputError with the line of a bad entry."""
    data, lines = load_yaml(path)
    if data is None or data == {}:  # an empty file (or only comments) assigns nothing: surely not what was meant
        raise InputError("empty assignment (expected lines object: container)", path=str(path))
    if not isinstance(data, Mapping):
        raise InputError("an assignment must map object -> container", path=str(path), line=1)
    values = list(data.values())
    assignment: dict[str, str] = {}
    if values and all(isinstance(v, list) for v in values):
        for container, objs in data.items():
            for obj in objs:
                if not isinstance(obj, str) or not isinstance(container, str):
                    raise InputError(f"arrangement entry {container!r}: {obj!r} must be text",
                                     path=str(path), line=lines.get((container,)))
                line = lines.get((container, obj))
                obj, container = _name(obj, path, line), _name(container, path, line)
                if obj in assignment:
                    raise InputError(f"object {obj!r} is in both {assignment[obj]!r} and {container!r}",
                                     path=str(path), line=line)
                assignment[obj] = container
        return assignment
    for obj, container in data.items():
        line = lines.get((obj,)) or lines.get((str(obj),))
        if not isinstance(obj, str) or not isinstance(container, str):
            raise InputError(f"assignment entry {obj!r}: {container!r} must be object: container (text)",
                             path=str(path), line=line)
        name = _name(obj, path, line)
        if name in assignment:
            raise InputError(f"object {name!r} assigned twice", path=str(path), line=line)
        assignment[name] = _name(container, path, line)
    return assignment


def _name(raw: str, path, line) -> str:
    try:
        return object_name(raw)
    except InputError as exc:
        raise InputError(str(exc), path=str(path), line=line) from None
