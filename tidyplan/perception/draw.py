"""Draw what perception saw onto a render: marker outlines, ids and object names."""

from __future__ import annotations

import cv2
import numpy as np

from tidyplan.perception.arrangement import Perception
from tidyplan.perception.views import View


def draw_detections(view: View, perception: Perception, catalog) -> np.ndarray:
    """A copy of `view.rgb` with each marker found in this view outlined (green known, red unknown,
    orange duplicate) and labelled with its object name; returns an RGB uint8 image."""
    img = view.rgb.copy()
    for pose in perception.markers:
        det = pose.detection
        if det.view != view.name:
            continue
        kind = catalog.by_marker(det.marker_id)
        if kind is None:
            colour, label = (230, 30, 30), f"? id {det.marker_id}"
        elif kind.name in perception.duplicates:
            colour, label = (255, 150, 0), f"{kind.name} (twice)"
        else:
            colour, label = (40, 200, 60), kind.name
        pts = det.corners.round().astype(np.int32).reshape(-1, 1, 2)
        cv2.polylines(img, [pts], True, colour, 2, cv2.LINE_AA)
        x, y = det.corners.min(axis=0).astype(int)
        cv2.putText(img, label, (int(x), max(int(y) - 4, 10)), cv2.FONT_HERSHEY_SIMPLEX, 0.4, (0, 0, 0), 3, cv2.LINE_AA)
        cv2.putText(img, label, (int(x), max(int(y) - 4, 10)), cv2.FONT_HERSHEY_SIMPLEX, 0.4, colour, 1, cv2.LINE_AA)
    return img
