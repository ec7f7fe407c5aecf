"""The object catalog: per-class box size, colour and ArUco marker id (pure Python, no pybullet)."""

from __future__ import annotations

import math
import re
from dataclasses import dataclass, field, replace
from importlib import resources
from typing import Iterable, Mapping

import yaml

from .errors import SceneError
from .scene import case_key, object_name

# A marker covers this share of the smaller side of its face, up to MAX_MARKER metres; a face whose
# marker would be smaller than MIN_MARKER carries none (it could not be decoded from the default views).
MARKER_FRACTION = 0.75
MAX_MARKER = 0.06
MIN_MARKER = 0.025

FACES = ("front", "top")

# Markers in each OpenCV predefined ArUco dictionary (ids run 0..size-1).
_SIZED = re.compile(r"^DICT_([4-7])X\1_(50|100|250|1000)$")
_OTHER_DICTIONARIES = {"DICT_ARUCO_ORIGINAL": 1024, "DICT_APRILTAG_16h5": 30, "DICT_APRILTAG_25h9": 35,
                       "DICT_APRILTAG_36h10": 2320, "DICT_APRILTAG_36h11": 587}
CATALOG_KEYS = frozenset({"dictionary", "default", "first_free_marker", "objects"})
ENTRY_KEYS = frozenset({"marker", "size", "colour"})


def dictionary_size(name: str) -> int:
    """How many markers the ArUco dictionary `name` holds; SceneError for a name OpenCV does not have."""
    m = _SIZED.match(name)
    if m:
        return int(m.group(2))
    if name in _OTHER_DICTIONARIES:
        return _OTHER_DICTIONARIES[name]
    raise SceneError(f"unknown ArUco dictionary {name!r} (e.g. DICT_4X4_250)")


@dataclass(frozen=True)
class ObjectClass:
    """One kind of object: `size` is (width, depth, height) in metres, `colour` RGBA in 0..1."""

    name: str
    marker_id: int
    size: tuple[float, float, float]
    colour: tuple[float, float, float, float]

    def marker_side(self, face: str) -> float | None:
        """Side length (m) of the black marker square on `face` ("front" or "top"), None if none."""
        w, d, h = self.size
        if face == "front":
            short = min(w, h)
        elif face == "top":
            short = min(w, d)
        else:
            raise ValueError(f"unknown face {face!r}; expected one of {FACES}")
        side = min(MARKER_FRACTION * short, MAX_MARKER)
        return round(side, 4) if side >= MIN_MARKER else None


@dataclass(frozen=True)
class Catalog:
    """Object classes by name plus the reverse map marker id -> class; `dictionary` names the ArUco set."""

    classes: Mapping[str, ObjectClass]
    dictionary: str = "DICT_4X4_250"
    default_size: tuple[float, float, float] = (0.08, 0.08, 0.12)
    default_colour: tuple[float, float, float, float] = (0.6, 0.6, 0.6, 1.0)
    first_free_marker: int = 100
    _by_marker: Mapping[int, ObjectClass] = field(default_factory=dict, repr=False, compare=False)

    def __post_init__(self):
        size = dictionary_size(self.dictionary)
        by_marker: dict[int, ObjectClass] = {}
        for cls in self.classes.values():
            if isinstance(cls.marker_id, bool) or not isinstance(cls.marker_id, int) or not 0 <= cls.marker_id < size:
                raise SceneError(f"object {cls.name!r}: marker id {cls.marker_id!r} is not in {self.dictionary} "
                                 f"(ids 0..{size - 1})")
            if cls.marker_id in by_marker:
                raise SceneError(
                    f"marker id {cls.marker_id} is used by both {by_marker[cls.marker_id].name!r} and {cls.name!r}"
                )
            by_marker[cls.marker_id] = cls
        object.__setattr__(self, "_by_marker", by_marker)

    def __contains__(self, name: str) -> bool:
        return name in self.classes

    def __getitem__(self, name: str) -> ObjectClass:
        return self.classes[name]

    def by_marker(self, marker_id: int) -> ObjectClass | None:
        """The class printed with `marker_id`, or None for an id the catalog does not know."""
        return self._by_marker.get(int(marker_id))

    def with_objects(self, names: Iterable[str], looks: Mapping | None = None) -> "Catalog":
        """This catalog plus a class for every name it lacks: a name that differs from a class only in case
        takes that class under its own spelling (`Tea` is printed as `tea`, and perceived as `Tea`); any
        other gets a default-sized class with a free id, in name order. `looks[name]` (a scene's
        `ObjectLook`) then gives a class its own size/colour or those of catalog entry `like`, keeping its
        marker id. Idempotent. SceneError when the dictionary has no free ids left or `like` is unknown."""
        looks = looks or {}
        missing = sorted({n for n in [*names, *looks] if n not in self.classes})
        if not missing and not looks:
            return self
        classes = dict(self.classes)
        by_case = {case_key(n): n for n in self.classes}
        new = []
        for name in missing:
            known = by_case.get(case_key(name))
            if known is not None and known in classes:
                classes[name] = replace(classes.pop(known), name=name)
            else:
                new.append(name)
        next_id = max([self.first_free_marker - 1, *self._by_marker]) + 1
        size = dictionary_size(self.dictionary)
        if next_id + len(new) > size:
            raise SceneError(f"{len(new)} objects need markers of their own but {self.dictionary} has only "
                             f"{max(size - next_id, 0)} ids left")
        for name in new:
            classes[name] = ObjectClass(name, next_id, self.default_size, self.default_colour)
            next_id += 1
        for name, look in sorted(looks.items()):
            cls = classes[name]
            dims, colour = cls.size, cls.colour
            if look.like is not None:
                like = self.classes.get(look.like)
                if like is None:
                    raise SceneError(f"object {name!r}: like {look.like!r} is not in the catalog")
                dims, colour = like.size, like.colour
            dims, colour = tuple(look.size or dims), tuple(look.colour or colour)
            if (dims, colour) != (cls.size, cls.colour):
                classes[name] = replace(cls, size=dims, colour=colour)
        if classes == dict(self.classes):
            return self
        return Catalog(classes, self.dictionary, self.default_size, self.default_colour, self.first_free_marker)

    def without(self, names: Iterable[str]) -> "Catalog":
        """This catalog minus `names` (e.g. to test how perception reports a marker it does not know)."""
        drop = set(names)
        classes = {n: c for n, c in self.classes.items() if n not in drop}
        return Catalog(classes, self.dictionary, self.default_size, self.default_colour, self.first_free_marker)


def _floats(value, n: int, what: str, path: str, line: int | None = None) -> tuple[float, ...]:
    if (not isinstance(value, (list, tuple)) or len(value) != n
            or not all(isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v) for v in value)):
        raise SceneError(f"{what}: expected {n} finite numbers, got {value!r}", path=path, line=line)
    return tuple(float(v) for v in value)


def load_catalog() -> Catalog:
    """The shipped catalog, `sim/assets/catalog.yaml` (a catalog file of one's own is read by
    `tidyplan.execution.files.load_catalog`, through tidyplan's input boundary)."""
    where = "sim/assets/catalog.yaml"
    text = resources.files(__package__).joinpath("assets/catalog.yaml").read_text(encoding="utf-8")
    return catalog_from_dict(yaml.safe_load(text), source=where)


def catalog_from_dict(data, *, source: str, lines: Mapping[tuple[str, ...], int] | None = None) -> Catalog:
    """A Catalog from parsed catalog YAML; SceneError names the file, line and entry at fault."""
    where, lines = source, lines or {}
    if not isinstance(data, dict) or not isinstance(data.get("objects"), dict):
        raise SceneError("a catalog is a mapping with an 'objects' mapping", path=where)
    unknown = sorted(str(k) for k in set(data) - CATALOG_KEYS)
    if unknown:
        raise SceneError(f"unknown catalog key {unknown[0]!r} (a catalog has {', '.join(sorted(CATALOG_KEYS))})",
                         path=where, line=lines.get((unknown[0],)))
    default = data.get("default", {}) or {}
    if not isinstance(default, dict) or not set(default) <= {"size", "colour"}:
        raise SceneError("'default' must be {size: [w, d, h], colour: [r, g, b, a]}", path=where,
                         line=lines.get(("default",)))
    default_size = _floats(default.get("size", (0.08, 0.08, 0.12)), 3, "default size", where)
    default_colour = _floats(default.get("colour", (0.6, 0.6, 0.6, 1)), 4, "default colour", where)
    classes = {}
    spelt: dict[str, str] = {}
    for name, entry in data["objects"].items():
        line = lines.get(("objects", str(name)))
        try:
            key = object_name(name)
        except SceneError as exc:
            raise SceneError(str(exc), path=where, line=line) from None
        if spelt.setdefault(case_key(key), key) != key:
            raise SceneError(f"objects {spelt[case_key(key)]!r} and {key!r} differ only in case", path=where, line=line)
        if not isinstance(entry, dict) or "marker" not in entry:
            raise SceneError(f"object {name!r}: expected a mapping with 'marker', 'size', 'colour'", path=where, line=line)
        extra = sorted(str(k) for k in set(entry) - ENTRY_KEYS)
        if extra:
            raise SceneError(f"object {name!r}: unknown key {extra[0]!r} (an entry has marker, size, colour)",
                             path=where, line=line)
        size = _floats(entry.get("size", default_size), 3, f"object {name!r} size", where, line)
        if min(size) <= 0 or max(size) > 2.0:
            raise SceneError(f"object {name!r}: sizes must be between 0 and 2 m, got {size}", path=where, line=line)
        colour = _floats(entry.get("colour", default_colour), 4, f"object {name!r} colour", where, line)
        if not all(0 <= c <= 1 for c in colour):
            raise SceneError(f"object {name!r}: colour components must be in 0..1, got {colour}", path=where, line=line)
        marker = entry["marker"]
        if isinstance(marker, bool) or not isinstance(marker, int):
            raise SceneError(f"object {name!r}: marker must be a whole number, not {marker!r}", path=where, line=line)
        classes[key] = ObjectClass(key, marker, size, colour)
    dictionary = data.get("dictionary", "DICT_4X4_250")
    first_free = data.get("first_free_marker", 100)
    if isinstance(first_free, bool) or not isinstance(first_free, int) or first_free < 0:
        raise SceneError(f"first_free_marker must be a whole number >= 0, not {first_free!r}", path=where,
                         line=lines.get(("first_free_marker",)))
    try:
        return Catalog(classes, dictionary=str(dictionary), default_size=default_size,
                       default_colour=default_colour, first_free_marker=first_free)
    except SceneError as exc:
        raise SceneError(str(exc), path=where) from None
