"""Camera renders: pybullet view/projection matrices, the exact OpenCV intrinsics they imply, RGB + depth.

Plain arrays and a pinhole model only; the brain (tidyplan.execution.observe) hands them to perception."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pybullet as p

from .scene import CameraSpec

# OpenGL camera (x right, y up, looking down -z) to OpenCV camera (x right, y down, looking down +z)
_GL_TO_CV = np.diag([1.0, -1.0, -1.0, 1.0])


@dataclass(frozen=True)
class Pinhole:
    """OpenCV pinhole model of a render: `K` (3x3, pixel centres at integers), `world_from_camera` (4x4;
    camera x right, y down, z forward), image `width` x `height` in pixels."""

    K: np.ndarray
    world_from_camera: np.ndarray
    width: int
    height: int

    def project(self, points_world) -> np.ndarray:
        """Pixel (u, v) of each world point, shape (N, 2); points behind the camera come out NaN."""
        pts = np.atleast_2d(np.asarray(points_world, dtype=float))
        cam_from_world = np.linalg.inv(self.world_from_camera)
        pc = pts @ cam_from_world[:3, :3].T + cam_from_world[:3, 3]
        z = np.where(pc[:, 2] > 1e-9, pc[:, 2], np.nan)
        return np.stack([self.K[0, 0] * pc[:, 0] / z + self.K[0, 2], self.K[1, 1] * pc[:, 1] / z + self.K[1, 2]], axis=1)


@dataclass(frozen=True)
class Image:
    """One rendered camera image: `rgb` (H, W, 3) uint8, `depth` (H, W) metres along the optical axis
    (inf = nothing hit), and the camera that took it."""

    name: str
    rgb: np.ndarray
    depth: np.ndarray
    camera: Pinhole


def matrices(cam: CameraSpec) -> tuple[list[float], list[float]]:
    """pybullet's (view, projection) matrices for `cam`, as the flat column-major lists it uses."""
    view = p.computeViewMatrix(cam.eye, cam.target, cam.up)
    proj = p.computeProjectionMatrixFOV(cam.fov, cam.width / cam.height, cam.near, cam.far)
    return list(view), list(proj)


def pinhole(cam: CameraSpec) -> Pinhole:
    """The OpenCV model of `cam`, derived from pybullet's own matrices (not re-derived from the fov).

    NDC x = (P00 X + P02 Z_gl) / -Z_gl. TinyRenderer maps NDC to screen by (x_ndc + 1) W / 2 and samples
    each pixel at its integer screen coordinate, then flips the rows, so pixel u = (x_ndc + 1) W / 2 and row
    v = H - 1 - (y_ndc + 1) H / 2. Hence fx = P00 W / 2, cx = (1 - P02) W / 2, fy = P11 H / 2 and
    cy = (1 + P12) H / 2 - 1 (checked against rendered marker corners: no residual shift).
    """
    view, proj = matrices(cam)
    P = np.asarray(proj, dtype=float).reshape(4, 4).T
    V = np.asarray(view, dtype=float).reshape(4, 4).T
    w, h = cam.width, cam.height
    K = np.array([
        [P[0, 0] * w / 2, 0.0, (1 - P[0, 2]) * w / 2],
        [0.0, P[1, 1] * h / 2, (1 + P[1, 2]) * h / 2 - 1.0],
        [0.0, 0.0, 1.0],
    ])
    cv_from_world = _GL_TO_CV @ V
    return Pinhole(K=K, world_from_camera=np.linalg.inv(cv_from_world), width=w, height=h)


def linear_depth(buffer: np.ndarray, near: float, far: float) -> np.ndarray:
    """Metric depth along the optical axis from pybullet's [0, 1] depth buffer; inf where nothing was hit."""
    d = np.asarray(buffer, dtype=np.float64)
    z = far * near / (far - (far - near) * d)
    return np.where(d >= 1.0 - 1e-7, np.inf, z).astype(np.float32)


@dataclass(frozen=True)
class Render:
    """A rendered image plus the simulator's segmentation (body id | (link index + 1) << 24, -1 = none)."""

    view: Image
    segmentation: np.ndarray


def render(client: int, cam: CameraSpec, name: str = "view", *, segmentation: bool = False) -> Render:
    """Render `cam` with TinyRenderer in physics client `client`; segmentation only if asked (it costs time)."""
    view_m, proj_m = matrices(cam)
    flags = p.ER_SEGMENTATION_MASK_OBJECT_AND_LINKINDEX if segmentation else p.ER_NO_SEGMENTATION_MASK
    _, _, rgba, depth, seg = p.getCameraImage(
        cam.width, cam.height, view_m, proj_m, renderer=p.ER_TINY_RENDERER, flags=flags,
        shadow=0, lightDirection=[0.4, -0.6, 1.0], physicsClientId=client)
    rgb = np.asarray(rgba, dtype=np.uint8).reshape(cam.height, cam.width, 4)[:, :, :3].copy()
    depth_m = linear_depth(np.asarray(depth, dtype=np.float64).reshape(cam.height, cam.width), cam.near, cam.far)
    seg_arr = np.asarray(seg, dtype=np.int64).reshape(cam.height, cam.width) if segmentation else np.empty((0, 0), np.int64)
    return Render(Image(name, rgb, depth_m, pinhole(cam)), seg_arr)
