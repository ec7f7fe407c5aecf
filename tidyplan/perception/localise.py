"""Locate a detected marker in 3D: position from the depth image, orientation from solvePnP (IPPE_SQUARE)."""

from __future__ import annotations

from dataclasses import dataclass

import cv2
import numpy as np

from tidyplan.perception.detect import Detection
from tidyplan.perception.views import View

PLANE_TOL = 0.002   # m; a printed marker is flat, so its depth pixels lie on one plane to depth precision


@dataclass(frozen=True)
class MarkerPose:
    """A marker in world coordinates: centre (3,), rotation (3x3; columns x right, y up, z out of the marker:
    PnP's in-plane axes squared up to the depth-plane normal), that normal, its shortest image side (px),
    and the evidence used to reject misreads: viewing angle, 3D side length, planarity."""

    detection: Detection
    centre: np.ndarray
    rotation: np.ndarray
    depth_normal: np.ndarray
    side_px: float
    view_angle: float  # degrees between the marker's normal and its line of sight to the camera
    side_m: float      # side length measured in 3D (corner rays meeting the depth plane)
    planarity: float   # share of the marker's depth pixels on one plane (a real marker: ~1)

    @property
    def normal(self) -> np.ndarray:
        return self.rotation[:, 2]


def _diagonal_centre(c: np.ndarray) -> np.ndarray:
    """Image of the marker centre: where the diagonals cross (exact under perspective, unlike the mean)."""
    p0, p1, p2, p3 = c
    d1, d2 = p2 - p0, p3 - p1
    a = np.array([d1, -d2]).T
    try:
        t = np.linalg.solve(a, p1 - p0)[0]
    except np.linalg.LinAlgError:
        return c.mean(axis=0)
    return p0 + t * d1


def _plane_from_depth(view: View, corners: np.ndarray, shrink: float = 0.8):
    """Least-squares plane (unit normal towards the camera, a point on it, share of the pixels within PLANE_TOL
    of it) through the depth pixels inside the marker, shrunk towards its centre so no background pixel at the
    edges leaks in; None if too few pixels."""
    centre = corners.mean(axis=0)
    poly = (centre + shrink * (corners - centre)).astype(np.float32)
    x0, y0 = np.floor(poly.min(axis=0)).astype(int)
    x1, y1 = np.ceil(poly.max(axis=0)).astype(int)
    h, w = view.depth.shape
    x0, y0, x1, y1 = max(x0, 0), max(y0, 0), min(x1, w - 1), min(y1, h - 1)
    if x1 <= x0 or y1 <= y0:
        return None
    mask = np.zeros((y1 - y0 + 1, x1 - x0 + 1), np.uint8)
    cv2.fillConvexPoly(mask, np.round(poly - [x0, y0]).astype(np.int32), 1)
    vs, us = np.nonzero(mask)
    pts = np.stack([us + x0, vs + y0], axis=1).astype(np.float64)
    z = view.depth[pts[:, 1].astype(int), pts[:, 0].astype(int)].astype(np.float64)
    ok = np.isfinite(z)
    if ok.sum() < 6:
        return None
    pts, z = pts[ok], z[ok]
    K = view.camera.K
    xyz = np.stack([(pts[:, 0] - K[0, 2]) / K[0, 0] * z, (pts[:, 1] - K[1, 2]) / K[1, 1] * z, z], axis=1)
    all_xyz = xyz
    for _ in range(2):  # refit once without the points far off the first plane (e.g. an occluder's edge)
        mean = xyz.mean(axis=0)
        _, _, vt = np.linalg.svd(xyz - mean, full_matrices=False)
        n = vt[2]
        keep = np.abs((all_xyz - mean) @ n) < PLANE_TOL
        if keep.sum() < 6:
            break
        xyz = all_xyz[keep]
    if n @ mean > 0:  # make it face the camera (camera at the origin)
        n = -n
    planarity = float((np.abs((all_xyz - mean) @ n) < PLANE_TOL).mean())
    return n, mean, planarity


def locate(detection: Detection, view: View, side: float) -> MarkerPose | None:
    """World pose of `detection` (a marker of black-square side `side` m); None if the depth there is unusable.

    The centre is where the ray through the image centre of the marker meets the plane fitted to the depth
    pixels (millimetre-accurate); the rotation is the IPPE_SQUARE solution whose normal agrees best with that
    plane (a small marker's PnP is ambiguous between two tilts).
    """
    plane = _plane_from_depth(view, detection.corners)
    if plane is None:
        return None
    n_cam, point, planarity = plane
    K = view.camera.K
    c_px = _diagonal_centre(detection.corners)
    rays = np.column_stack([(np.vstack([c_px, detection.corners]) - K[:2, 2]) / [K[0, 0], K[1, 1]], np.ones(5)])
    denom = rays @ n_cam
    if np.any(np.abs(denom) < 1e-6):
        return None
    hits = rays * ((point @ n_cam) / denom)[:, None]
    centre_cam, corners_cam = hits[0], hits[1:]
    side_m = float(np.linalg.norm(corners_cam - np.roll(corners_cam, -1, axis=0), axis=1).mean())
    s = side / 2
    obj = np.array([[-s, s, 0], [s, s, 0], [s, -s, 0], [-s, -s, 0]], dtype=np.float64)
    n_sol, rvecs, _, _ = cv2.solvePnPGeneric(obj, detection.corners.astype(np.float64), K, None,
                                             flags=cv2.SOLVEPNP_IPPE_SQUARE)
    if n_sol == 0:
        return None
    rots = [cv2.Rodrigues(r)[0] for r in rvecs]
    best = max(rots, key=lambda r: float(r[:, 2] @ n_cam))
    # keep PnP's in-plane direction but take the (far steadier) depth-plane normal as the z axis
    x = best[:, 0] - (best[:, 0] @ n_cam) * n_cam
    x /= np.linalg.norm(x)
    best = np.stack([x, np.cross(n_cam, x), n_cam], axis=1)
    T = view.camera.world_from_camera
    R_world = T[:3, :3] @ best
    sides = np.linalg.norm(detection.corners - np.roll(detection.corners, -1, axis=0), axis=1)
    angle = float(np.degrees(np.arccos(np.clip(-centre_cam @ n_cam / np.linalg.norm(centre_cam), -1.0, 1.0))))
    return MarkerPose(detection, T[:3, :3] @ centre_cam + T[:3, 3], R_world, T[:3, :3] @ n_cam, float(sides.min()),
                      angle, side_m, planarity)
