"""Perception from camera images with OpenCV only: ArUco detection, 3D localisation, containers."""
