"""The pictures an episode report shows: room renders with each object located, camera views with markers.

These functions take a built `sim.world.World` (so they need pybullet); the rest of tidyplan.report does not.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from tidyplan.atomic import atomic_write_bytes

# Above the room's corner, looking at the shelf unit and the table (the episode's overview).
ROOM_CAMERA = dict(eye=(1.4, -2.9, 2.2), target=(-0.2, 1.2, 0.7), fov=60.0, width=800, height=600)
MIN_VISIBLE_PX = 6  # fewer visible pixels than this: the object is hidden, labelled where it projects


def _write_png(path: Path, rgb: np.ndarray) -> None:
    import cv2

    ok, buf = cv2.imencode(".png", cv2.cvtColor(np.ascontiguousarray(rgb[..., :3]), cv2.COLOR_RGB2BGR))
    if not ok:
        raise OSError(f"could not encode {path}")
    atomic_write_bytes(path, buf.tobytes())


def labelled_render(world, path: str | Path, title: str, camera: dict | None = None) -> dict:
    """Render the room from `camera` (ROOM_CAMERA by default) into the PNG `path` and locate every object
    in it: the centroid of its visible pixels (from pybullet's segmentation), or, when it is hidden, where
    its centre projects. Returns {"image", "width", "height", "title", "labels": {name: [u, v]},
    "hidden": [names]} for report.json; objects outside the frame are left out."""
    from tidyplan.sim.camera import render
    from tidyplan.sim.scene import CameraSpec

    path = Path(path)
    shot = render(world.client, CameraSpec(**(camera or ROOM_CAMERA)), "room", segmentation=True)
    rgb, seg = shot.view.rgb, shot.segmentation
    h, w = rgb.shape[:2]
    body_of = np.where(seg >= 0, seg & ((1 << 24) - 1), -1)
    labels: dict[str, list[float]] = {}
    hidden = []
    for name, body in sorted(world.bodies.items()):
        vs, us = np.nonzero(body_of == body)
        if len(us) >= MIN_VISIBLE_PX:
            labels[name] = [round(float(us.mean()), 1), round(float(vs.mean()), 1)]
            continue
        centre = np.asarray(world.object_pose(name)[0], float)
        uv = shot.view.camera.project(centre[None, :])[0]
        if np.all(np.isfinite(uv)) and 0 <= uv[0] < w and 0 <= uv[1] < h:
            labels[name] = [round(float(uv[0]), 1), round(float(uv[1]), 1)]
            hidden.append(name)
    _write_png(path, rgb)
    return {"image": path.name, "width": int(w), "height": int(h), "title": title, "labels": labels,
            "hidden": hidden}


def labelled_renders(world, out_dir: str | Path, stage: str, title: str) -> dict[str, dict]:
    """labelled_render of the room overview and of each of the world's own cameras (shelves, table;
    not the boxes'), into STAGE-NAME.png in `out_dir`; {view name: entry}."""
    from dataclasses import asdict

    out_dir = Path(out_dir)
    cams = {"room": dict(ROOM_CAMERA)}
    for name, spec in world.views.items():
        if not name.startswith("boxes"):
            cams[name] = {k: v for k, v in asdict(spec).items()}
    return {name: labelled_render(world, out_dir / f"{stage}-{name}.png", title, cam) for name, cam in cams.items()}


def camera_views(world, perception, renders, out_dir: str | Path) -> list[dict]:
    """Write each camera's render with the markers perception decoded drawn on it (views/NAME.png in
    `out_dir`); returns [{"name", "image", "decoded"}] for report.json."""
    from tidyplan.perception.draw import draw_detections

    out_dir = Path(out_dir)
    (out_dir / "views").mkdir(parents=True, exist_ok=True)
    entries = []
    for r in renders:
        img = draw_detections(r.view, perception, world.catalog)
        decoded = sum(1 for m in perception.markers if m.detection.view == r.view.name)
        rel = f"views/{r.view.name.replace('/', '_').replace(' ', '_')}.png"
        _write_png(out_dir / rel, img)
        entries.append({"name": r.view.name, "image": rel, "decoded": decoded})
    return entries
