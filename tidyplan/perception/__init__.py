"""Perception from camera images with OpenCV only: ArUco detection, 3D localisation, containers.

`perceive(views, catalog, containers, expected)` -> `Perception` (observed arrangement, objects on the
table, objects elsewhere, unseen, duplicates, unknown marker ids). Modules: `views` (the image + pinhole
data perception is given), `detect` (cv2.aruco.ArucoDetector), `localise` (depth-plane position, IPPE_SQUARE
orientation), `fuse` (faces -> object centres, clustering across views), `arrangement` (containers),
`draw` (detections drawn on a render). Nothing here imports pybullet.
"""

from tidyplan.perception.arrangement import ContainerVolume, ObservedObject, Perception, UnknownMarker, perceive
from tidyplan.perception.views import PinholeCamera, View

__all__ = ["ContainerVolume", "ObservedObject", "Perception", "PinholeCamera", "UnknownMarker", "View", "perceive"]
