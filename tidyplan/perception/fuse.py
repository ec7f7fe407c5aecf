"""Turn marker poses from several views into one estimate per object; flag duplicates and unknown ids."""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Iterable, Protocol

import numpy as np

from tidyplan.perception.localise import MarkerPose

MERGE_RADIUS = 0.04     # object-centre estimates closer than this belong to one physical object
TOP_COS = math.cos(math.radians(45))   # a marker whose normal is within 45 deg of up is a top marker
PROUD = 0.001           # markers are printed this far in front of their face (sim.world.QUAD_OFFSET)


class ObjectKind(Protocol):
    """What perception needs to know about a class (sim.catalog.ObjectClass fits)."""

    name: str
    marker_id: int
    size: tuple[float, float, float]

    def marker_side(self, face: str) -> float | None: ...


@dataclass(frozen=True)
class FaceEstimate:
    """One marker sighting turned into an object estimate: centre (3,), yaw (rad), which face it was."""

    marker: MarkerPose
    face: str
    centre: np.ndarray
    yaw: float

    @property
    def up(self) -> np.ndarray:
        """The object's up axis this marker implies: a top marker's normal, a front marker's own y axis
        (the printed front marker stands with its y axis along the object's height)."""
        return self.marker.normal if self.face == "top" else self.marker.rotation[:, 1]


@dataclass(frozen=True)
class Cluster:
    """Estimates of one marker id that agree: mean centre, circular-mean yaw, the views and faces seen."""

    marker_id: int
    centre: np.ndarray
    yaw: float
    estimates: tuple[FaceEstimate, ...]

    @property
    def views(self) -> tuple[str, ...]:
        return tuple(sorted({e.marker.detection.view for e in self.estimates}))

    @property
    def tilt_deg(self) -> float:
        """Degrees between the mean up axis its markers imply and vertical (0: standing upright)."""
        up = np.mean([e.up for e in self.estimates], axis=0)
        up = up / max(float(np.linalg.norm(up)), 1e-9)
        return float(np.degrees(np.arccos(np.clip(up[2], -1.0, 1.0))))


def face_of(marker: MarkerPose) -> str | None:
    """'top' for an upward-facing marker, 'front' for a vertical one, None for one facing down (implausible)."""
    up = float(marker.normal[2])
    if up >= TOP_COS:
        return "top"
    if abs(up) < TOP_COS:
        return "front"
    return None


def object_estimate(marker: MarkerPose, kind: ObjectKind | None, face: str | None = "") -> FaceEstimate | None:
    """The object centre implied by `marker` (the marker centre itself for an unknown class); None if the
    marker faces down. `face` says which printed marker it is when known otherwise (by its size: an
    object lying on its back shows its front marker facing up); by default the one its normal suggests."""
    face = face_of(marker) if face == "" else face
    if face is None:
        return None
    x_axis = marker.rotation[:, 0]
    yaw = math.atan2(x_axis[1], x_axis[0])  # the marker's x axis is the object's x axis on both faces
    if kind is None:
        return FaceEstimate(marker, face, marker.centre, yaw)
    w, d, h = kind.size
    inset = (d / 2 if face == "front" else h / 2) + PROUD
    return FaceEstimate(marker, face, marker.centre - inset * marker.normal, yaw)


def _circular_mean(angles: Iterable[float]) -> float:
    a = np.asarray(list(angles))
    return math.atan2(float(np.sin(a).mean()), float(np.cos(a).mean()))


def cluster(estimates: list[FaceEstimate], radius: float = MERGE_RADIUS) -> list[Cluster]:
    """Group one id's estimates by single linkage within `radius`; more than one group = a duplicate."""
    groups: list[list[FaceEstimate]] = []
    for est in estimates:
        near = [g for g in groups if any(np.linalg.norm(est.centre - o.centre) < radius for o in g)]
        merged = [est] + [e for g in near for e in g]
        groups = [g for g in groups if not any(g is n for n in near)] + [merged]
    out = []
    for g in groups:
        centre = np.mean([e.centre for e in g], axis=0)
        out.append(Cluster(g[0].marker.detection.marker_id, centre, _circular_mean(e.yaw for e in g), tuple(g)))
    return sorted(out, key=lambda c: tuple(c.centre))
