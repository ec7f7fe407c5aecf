"""What perception is given: camera images with their pinhole model and pose (plain arrays, no simulator)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class PinholeCamera:
    """OpenCV pinhole model: `K` (3x3, pixel centres at integers), `world_from_camera` (4x4; camera x right,
    y down, z forward), image `width` x `height` in pixels."""

    K: np.ndarray
    world_from_camera: np.ndarray
    width: int
    height: int

    def project(self, points_world) -> np.ndarray:
        """Pixel (u, v) of each world point, shape (N, 2); points behind the camera come out NaN."""
        p = np.atleast_2d(np.asarray(points_world, dtype=float))
        cam_from_world = np.linalg.inv(self.world_from_camera)
        pc = p @ cam_from_world[:3, :3].T + cam_from_world[:3, 3]
        z = np.where(pc[:, 2] > 1e-9, pc[:, 2], np.nan)
        return np.stack([self.K[0, 0] * pc[:, 0] / z + self.K[0, 2], self.K[1, 1] * pc[:, 1] / z + self.K[1, 2]], axis=1)

    def back_project(self, uv, depth) -> np.ndarray:
        """World points at pixels `uv` (N, 2) with optical-axis depths `depth` (N,), shape (N, 3)."""
        uv = np.atleast_2d(np.asarray(uv, dtype=float))
        z = np.asarray(depth, dtype=float).reshape(-1)
        x = (uv[:, 0] - self.K[0, 2]) / self.K[0, 0] * z
        y = (uv[:, 1] - self.K[1, 2]) / self.K[1, 1] * z
        pc = np.stack([x, y, z], axis=1)
        return pc @ self.world_from_camera[:3, :3].T + self.world_from_camera[:3, 3]


@dataclass(frozen=True)
class View:
    """One camera image: `rgb` (H, W, 3) uint8, `depth` (H, W) metres along the optical axis (inf = nothing)."""

    name: str
    rgb: np.ndarray
    depth: np.ndarray
    camera: PinholeCamera
