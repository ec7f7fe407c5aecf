"""Whole-scene perception: detect, locate and fuse over views, then read off which object is in which container."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Iterable, Mapping

import numpy as np

from tidyplan.perception.detect import Detection, detect_markers
from tidyplan.perception.fuse import Cluster, cluster, face_of, object_estimate
from tidyplan.perception.localise import MarkerPose, locate
from tidyplan.perception.views import View

# the side length handed to PnP; it scales only PnP's translation, which is not used (depth gives position)
UNKNOWN_MARKER_SIDE = 0.05
CONTAINER_TOL = 0.01
# Gates against misreads. Seen in the benchmark: at a grazing angle the decoder read a quad spanning a top
# marker and the face below it as another class's id. A real marker is flat (planarity), has the size the
# catalog prints for its class and face, and is not seen edge-on; sightings failing any test are set aside.
MAX_VIEW_ANGLE = 65.0
MIN_PLANARITY = 0.9
SIDE_TOLERANCE = 0.2   # measured / catalog side length may differ by this fraction


@dataclass(frozen=True)
class ContainerVolume:
    """An axis-aligned box (world metres) whose contents belong to container `name`; tables are not containers."""

    name: str
    lo: tuple[float, float, float]
    hi: tuple[float, float, float]
    is_table: bool = False

    def contains(self, point, tol: float = CONTAINER_TOL) -> bool:
        p = np.asarray(point, dtype=float)
        return bool(np.all(p >= np.asarray(self.lo) - tol) and np.all(p <= np.asarray(self.hi) + tol))


@dataclass(frozen=True)
class ObservedObject:
    """An object perception is sure of: centre (3,), yaw (rad), location name or None, views that saw it,
    and how far its up axis leans from vertical as its markers show it (deg)."""

    name: str
    marker_id: int
    position: np.ndarray
    yaw: float
    location: str | None
    views: tuple[str, ...]
    faces: tuple[str, ...]
    tilt_deg: float = 0.0


@dataclass(frozen=True)
class UnknownMarker:
    """A decoded marker id the catalog lacks, where it was seen (marker centre), and from which views."""

    marker_id: int
    position: np.ndarray
    views: tuple[str, ...]


@dataclass(frozen=True)
class Perception:
    """What the robot saw. `arrangement` maps each container to the objects in it (empty ones left out),
    `on_table` / `elsewhere` list objects on a table / in no known volume, `unseen` the expected objects no
    view showed, `duplicates` the objects whose marker appeared at separate places (centres given) and which
    are therefore left out of everything else, `unknown_markers` ids the catalog does not know."""

    objects: Mapping[str, ObservedObject]
    arrangement: Mapping[str, tuple[str, ...]]
    on_table: tuple[str, ...]
    elsewhere: tuple[str, ...]
    unseen: tuple[str, ...]
    duplicates: Mapping[str, tuple[np.ndarray, ...]]
    unknown_markers: tuple[UnknownMarker, ...]
    markers: tuple[MarkerPose, ...] = field(default=(), repr=False)
    undecodable: tuple[Detection, ...] = field(default=(), repr=False)
    rejected: tuple[tuple[MarkerPose, str], ...] = field(default=(), repr=False)

    def to_dict(self) -> dict:
        """Plain data for YAML: lists and rounded numbers only."""
        def xyz(v):
            return [round(float(c), 4) for c in v]

        return {
            "arrangement": {c: list(objs) for c, objs in self.arrangement.items()},
            "table": list(self.on_table),
            "elsewhere": {n: xyz(self.objects[n].position) for n in self.elsewhere},
            "unseen": list(self.unseen),
            "duplicates": {n: [xyz(p) for p in ps] for n, ps in self.duplicates.items()},
            "unknown_markers": [{"id": m.marker_id, "position": xyz(m.position), "views": list(m.views)}
                                for m in self.unknown_markers],
            "set_aside": [{"id": m.detection.marker_id, "view": m.detection.view, "why": why}
                          for m, why in self.rejected]
                         + [{"id": d.marker_id, "view": d.view, "why": "no usable depth inside the marker"}
                            for d in self.undecodable],
            "objects": {n: {"location": o.location, "position": xyz(o.position),
                            "yaw_deg": round(float(np.degrees(o.yaw)), 1), "views": list(o.views)}
                        for n, o in sorted(self.objects.items())},
        }


def locate_all(views: Iterable[View], catalog, dictionary_name: str | None = None):
    """Detect and locate every marker in every view: (located marker poses, detections whose depth failed)."""
    dictionary_name = dictionary_name or getattr(catalog, "dictionary", "DICT_4X4_250")
    poses: list[MarkerPose] = []
    failed: list[Detection] = []
    for view in views:
        for det in detect_markers(view, dictionary_name):
            # PnP's rotation does not depend on the marker's size (only its translation does, which we take
            # from depth), so which face's size we pass is immaterial
            pose = locate(det, view, UNKNOWN_MARKER_SIDE)
            if pose is None:
                failed.append(det)
            else:
                poses.append(pose)
    return poses, failed


def perceive(views: Iterable[View], catalog, containers: Iterable[ContainerVolume],
             expected: Iterable[str] | None = None) -> Perception:
    """Fuse all views into a Perception; objects in `expected` that no view showed are listed as unseen.

    `catalog.by_marker(id)` must return the class printed with that id (name, size, marker_side) or None.
    Never guesses: a marker in two places is a duplicate, an unknown id is reported with its position;
    sightings failing `implausibility` (edge-on, not flat, wrong size for the id) are set aside in
    `rejected` with the reason.
    """
    containers = list(containers)
    located, failed = locate_all(views, catalog)
    verdicts = [(m, implausibility(m, catalog)) for m in located]
    poses = [m for m, why in verdicts if why is None]
    oblique = [(m, why) for m, why in verdicts if why is not None]
    by_id: dict[int, list] = {}
    for pose in poses:
        kind = catalog.by_marker(pose.detection.marker_id)
        est = object_estimate(pose, kind, printed_face(pose, kind))
        if est is not None:
            by_id.setdefault(pose.detection.marker_id, []).append(est)
    objects: dict[str, ObservedObject] = {}
    duplicates: dict[str, tuple[np.ndarray, ...]] = {}
    unknown: list[UnknownMarker] = []
    for marker_id, estimates in sorted(by_id.items()):
        groups: list[Cluster] = cluster(estimates)
        kind = catalog.by_marker(marker_id)
        if kind is None:
            unknown.extend(UnknownMarker(marker_id, g.centre, g.views) for g in groups)
            continue
        if len(groups) > 1:
            duplicates[kind.name] = tuple(g.centre for g in groups)
            continue
        g = groups[0]
        location = _location_of(g.centre, containers)
        faces = tuple(sorted({e.face for e in g.estimates}))
        objects[kind.name] = ObservedObject(kind.name, marker_id, g.centre, g.yaw, location, g.views, faces,
                                            g.tilt_deg)
    tables = {c.name for c in containers if c.is_table}
    arrangement: dict[str, list[str]] = {}
    on_table, elsewhere = [], []
    for name, obj in sorted(objects.items()):
        if obj.location is None:
            elsewhere.append(name)
        elif obj.location in tables:
            on_table.append(name)
        else:
            arrangement.setdefault(obj.location, []).append(name)
    order = [c.name for c in containers]
    arrangement_sorted = {c: tuple(arrangement[c]) for c in order if c in arrangement}
    seen = set(objects) | set(duplicates)
    unseen = tuple(sorted(set(expected or ()) - seen))
    return Perception(objects, arrangement_sorted, tuple(on_table), tuple(elsewhere), unseen, duplicates,
                      tuple(unknown), tuple(poses), tuple(failed), tuple(oblique))


def implausibility(marker: MarkerPose, catalog) -> str | None:
    """Why a sighting does not look like a real, correctly read marker (None if it does): seen edge-on,
    not flat, or (for a known id) not as large as the catalog prints it on the face its normal indicates."""
    if marker.view_angle > MAX_VIEW_ANGLE:
        return f"seen edge-on ({marker.view_angle:.0f} deg > {MAX_VIEW_ANGLE:.0f})"
    if marker.planarity < MIN_PLANARITY:
        return f"not flat ({marker.planarity:.0%} of its depth pixels on one plane)"
    kind = catalog.by_marker(marker.detection.marker_id)
    if kind is None:
        return None
    face = printed_face(marker, kind)
    expected = kind.marker_side(face) if face else None
    if expected is None:
        return f"{kind.name} has no marker on a face pointing that way"
    if abs(marker.side_m / expected - 1.0) > SIDE_TOLERANCE:
        return f"{1000 * marker.side_m:.0f} mm across, {kind.name}'s {face} marker is {1000 * expected:.0f} mm"
    return None


def printed_face(marker: MarkerPose, kind) -> str | None:
    """Which of `kind`'s printed markers `marker` is: the face its normal suggests ("top" facing up,
    "front" standing), unless only the other face's marker is that large: then the object lies over
    (on its back, the front marker faces up; on its front or side, the top marker stands). None when
    it faces down, or for an unknown class, the face its normal suggests."""
    face = face_of(marker)
    if face is None or kind is None:
        return face

    def fits(f: str) -> bool:
        side = kind.marker_side(f)
        return side is not None and abs(marker.side_m / side - 1.0) <= SIDE_TOLERANCE

    other = "front" if face == "top" else "top"
    return other if not fits(face) and fits(other) else face


def _location_of(point, containers: list[ContainerVolume]) -> str | None:
    hits = [c for c in containers if c.contains(point)]
    if not hits:
        return None
    p = np.asarray(point, dtype=float)
    return min(hits, key=lambda c: float(np.linalg.norm((np.asarray(c.lo) + np.asarray(c.hi)) / 2 - p))).name
