"""The object catalog: per-class box size, colour and ArUco marker id (pure Python, no pybullet)."""

from __future__ import annotations

from dataclasses import dataclass, field
from importlib import resources
from pathlib import Path
from typing import Iterable, Mapping

import yaml

from sim.errors import SceneError, yaml_error

# A marker covers this share of the smaller side of its face, up to MAX_MARKER metres; a face whose
# marker would be smaller than MIN_MARKER carries none (it could not be decoded from the default views).
MARKER_FRACTION = 0.75
MAX_MARKER = 0.06
MIN_MARKER = 0.025

FACES = ("front", "top")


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
        by_marker: dict[int, ObjectClass] = {}
        for cls in self.classes.values():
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
        """This catalog plus a class for every name it lacks (the default size and colour, or the scene's
        `looks[name]`: its own size/colour, or those of catalog entry `like`), unknown names given free
        marker ids in name order; a known name with a look keeps its marker id. Idempotent. SceneError
        if a look's `like` is not in the catalog."""
        looks = looks or {}
        classes = dict(self.classes)
        next_id = max([self.first_free_marker - 1, *self._by_marker]) + 1
        changed = False
        for name in sorted(set(names) | set(looks)):
            look = looks.get(name)
            if look is None and name in classes:
                continue
            base = classes.get(name)
            if look is not None and look.like is not None:
                if look.like not in self.classes:
                    raise SceneError(f"object {name!r}: like {look.like!r} is not in the catalog")
                like = self.classes[look.like]
                size, colour = like.size, like.colour
            else:
                size = base.size if base is not None else self.default_size
                colour = base.colour if base is not None else self.default_colour
            if look is not None:
                size, colour = look.size or size, look.colour or colour
            if name in classes and classes[name].size == tuple(size) and classes[name].colour == tuple(colour):
                continue
            marker = classes[name].marker_id if name in classes else next_id
            if name not in classes:
                next_id += 1
            classes[name] = ObjectClass(name, marker, tuple(size), tuple(colour))
            changed = True
        if not changed:
            return self
        return Catalog(classes, self.dictionary, self.default_size, self.default_colour, self.first_free_marker)

    def without(self, names: Iterable[str]) -> "Catalog":
        """This catalog minus `names` (e.g. to test how perception reports a marker it does not know)."""
        drop = set(names)
        classes = {n: c for n, c in self.classes.items() if n not in drop}
        return Catalog(classes, self.dictionary, self.default_size, self.default_colour, self.first_free_marker)


def _floats(value, n: int, what: str, path: str) -> tuple[float, ...]:
    try:
        out = tuple(float(v) for v in value)
    except (TypeError, ValueError):
        raise SceneError(f"{what}: expected {n} numbers, got {value!r}", path=path) from None
    if len(out) != n:
        raise SceneError(f"{what}: expected {n} numbers, got {value!r}", path=path)
    return out


def load_catalog(path: str | Path | None = None) -> Catalog:
    """Read a catalog YAML (the shipped `sim/assets/catalog.yaml` by default); SceneError names bad entries."""
    if path is None:
        text = resources.files("sim").joinpath("assets/catalog.yaml").read_text(encoding="utf-8")
        where = "sim/assets/catalog.yaml"
    else:
        where = str(path)
        try:
            text = Path(path).read_text(encoding="utf-8")
        except OSError as exc:
            raise SceneError(f"cannot read catalog: {exc.strerror}", path=where) from None
    try:
        data = yaml.safe_load(text)
    except yaml.YAMLError as exc:
        raise yaml_error(exc, where) from None
    if not isinstance(data, dict) or not isinstance(data.get("objects"), dict):
        raise SceneError("a catalog is a mapping with an 'objects' mapping", path=where)
    default = data.get("default", {}) or {}
    classes = {}
    for name, entry in data["objects"].items():
        if not isinstance(entry, dict) or "marker" not in entry:
            raise SceneError(f"object {name!r}: expected a mapping with 'marker', 'size', 'colour'", path=where)
        size = _floats(entry.get("size", default.get("size", (0.08, 0.08, 0.12))), 3, f"object {name!r} size", where)
        if min(size) <= 0:
            raise SceneError(f"object {name!r}: sizes must be positive, got {size}", path=where)
        colour = _floats(entry.get("colour", default.get("colour", (0.6, 0.6, 0.6, 1))), 4, f"object {name!r} colour", where)
        classes[str(name)] = ObjectClass(str(name), int(entry["marker"]), size, colour)
    return Catalog(
        classes,
        dictionary=str(data.get("dictionary", "DICT_4X4_250")),
        default_size=_floats(default.get("size", (0.08, 0.08, 0.12)), 3, "default size", where),
        default_colour=_floats(default.get("colour", (0.6, 0.6, 0.6, 1)), 4, "default colour", where),
        first_free_marker=int(data.get("first_free_marker", 100)),
    )
