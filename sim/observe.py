"""The simulator's side of seeing: render the room cameras, and judge which printed markers a view really
shows (ground truth for tests and benchmarks). Perception itself is the brain's (tidyplan.execution.observe)."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Iterable

import cv2
import numpy as np

from .camera import Render, render
from .errors import SceneError
from .world import MarkerTruth, World

MIN_SIDE_PX = 12.0        # below this a 6-cell marker has < 2 px per cell: not reliably decodable
MIN_VISIBLE = 0.98        # share of the marker's pixels that must show the marker itself (not an occluder)
FRAME_MARGIN_PX = 3.0    # the whole marker must lie this far inside the frame
MAX_VIEW_ANGLE = 60.0     # degrees between the marker normal and the line of sight (perception drops > 65)


def render_views(world: World, names: Iterable[str] | None = None, *, scale: float = 1.0,
                 segmentation: bool = False) -> list[Render]:
    """Render the named views (all of `world.views` by default), optionally at `scale` x resolution."""
    names = list(world.views) if names is None else list(names)
    unknown = [n for n in names if n not in world.views]
    if unknown:
        raise SceneError(f"unknown view(s) {unknown}; this world has {sorted(world.views)}")
    out = []
    for name in names:
        cam = world.views[name] if scale == 1.0 else world.views[name].scaled(scale)
        out.append(render(world.client, cam, name, segmentation=segmentation))
    return out


@dataclass(frozen=True)
class VisibleMarker:
    """A printed marker a view shows whole: which one, its centre (world), its shortest side in pixels."""

    marker: MarkerTruth
    centre: np.ndarray
    side_px: float


def visible_markers(world: World, rendered: Render) -> list[VisibleMarker]:
    """Markers `rendered` (made with segmentation=True) shows unoccluded, facing the camera, big enough."""
    if rendered.segmentation.size == 0:
        raise ValueError("visible_markers needs a render made with segmentation=True")
    cam = rendered.view.camera
    eye = cam.world_from_camera[:3, 3]
    seg = rendered.segmentation
    h, w = seg.shape
    out = []
    for m in world.markers:
        centre, R = world.marker_pose(m)
        to_eye = eye - centre
        cos = float(R[:, 2] @ to_eye / np.linalg.norm(to_eye))
        if cos < np.cos(np.radians(MAX_VIEW_ANGLE)):
            continue
        s = m.side / 2
        corners = centre + np.array([[-s, s, 0], [s, s, 0], [s, -s, 0], [-s, -s, 0]]) @ R.T
        uv = cam.project(corners)
        m_px = FRAME_MARGIN_PX
        if (not np.all(np.isfinite(uv)) or uv.min() < m_px or uv[:, 0].max() > w - 1 - m_px
                or uv[:, 1].max() > h - 1 - m_px):
            continue
        side_px = float(np.linalg.norm(uv - np.roll(uv, -1, axis=0), axis=1).min())
        if side_px < MIN_SIDE_PX:
            continue
        mask = np.zeros((h, w), np.uint8)
        cv2.fillConvexPoly(mask, uv.round().astype(np.int32), 1)
        inside = mask.astype(bool)
        code = world.bodies[m.name] + ((m.link + 1) << 24)
        if inside.sum() and float((seg[inside] == code).mean()) >= MIN_VISIBLE:
            out.append(VisibleMarker(m, centre, side_px))
    return out
