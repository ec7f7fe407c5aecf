"""Find ArUco markers in a camera image with cv2.aruco.ArucoDetector (OpenCV 5 API)."""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import cv2
import numpy as np

from tidyplan.perception.views import View

EDGE_PX = 2.0


@dataclass(frozen=True)
class Detection:
    """One decoded marker in one view: its id and the 4 image corners (TL, TR, BR, BL of the marker), px."""

    view: str
    marker_id: int
    corners: np.ndarray


@lru_cache(maxsize=8)
def detector(dictionary_name: str = "DICT_4X4_250") -> cv2.aruco.ArucoDetector:
    """A detector for the named predefined dictionary, with sub-pixel corner refinement."""
    code = getattr(cv2.aruco, dictionary_name, None)
    if not isinstance(code, int):
        raise ValueError(f"unknown ArUco dictionary {dictionary_name!r}")
    params = cv2.aruco.DetectorParameters()
    # sub-pixel corners make PnP and the marker-centre ray steadier on markers only ~20 px wide
    params.cornerRefinementMethod = cv2.aruco.CORNER_REFINE_SUBPIX
    # any positive value drops whole markers whose (thresholded) quiet zone runs into the image edge; markers
    # actually cut by the edge are dropped in detect_markers instead, by their corners
    params.minDistanceToBorder = 0
    return cv2.aruco.ArucoDetector(cv2.aruco.getPredefinedDictionary(code), params)


def detect_markers(view: View, dictionary_name: str = "DICT_4X4_250") -> list[Detection]:
    """Every marker decoded in `view.rgb`, in detector order (an empty list if none)."""
    grey = cv2.cvtColor(view.rgb, cv2.COLOR_RGB2GRAY)
    corners, ids, _ = detector(dictionary_name).detectMarkers(grey)
    if ids is None:
        return []
    h, w = grey.shape
    out = []
    for c, i in zip(corners, ids.ravel()):
        c = np.asarray(c, dtype=np.float64).reshape(4, 2)
        if c.min() < EDGE_PX or c[:, 0].max() > w - 1 - EDGE_PX or c[:, 1].max() > h - 1 - EDGE_PX:
            continue  # a marker cut by the image edge: its corners (and maybe its id) are not trustworthy
        out.append(Detection(view.name, int(i), c))
    return out
