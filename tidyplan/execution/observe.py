"""The robot looking at its world: the simulator's renders handed to perception as Views, with the room's
container volumes; what comes back is perception's, never the simulator's ground truth."""

from __future__ import annotations

from typing import Iterable

from tidyplan.perception import ContainerVolume, Perception, PinholeCamera, View, perceive


def as_view(image) -> View:
    """Perception's View of a rendered image (`sim.camera.Image`: name, rgb, depth, pinhole camera)."""
    cam = image.camera
    return View(image.name, image.rgb, image.depth, PinholeCamera(cam.K, cam.world_from_camera, cam.width, cam.height))


def containers(world) -> list[ContainerVolume]:
    """Every location of `world` (a `sim.world.World`) as a ContainerVolume, the table flagged as one."""
    return [ContainerVolume(l.name, l.volume_lo, l.volume_hi, is_table=(l.kind == "table"))
            for l in world.locations.values()]


def perceive_world(world, names: Iterable[str] | None = None, *, catalog=None, scale: float = 1.0,
                   expected: Iterable[str] | None = None) -> tuple[Perception, list]:
    """Render the world's views (`names`, all by default, at `scale` x resolution) and run perception
    with `catalog` (the world's own by default); (Perception, the sim renders). An unknown view name
    raises sim's SceneError."""
    from tidyplan.sim.observe import render_views

    renders = render_views(world, names, scale=scale)
    result = perceive([as_view(r.view) for r in renders], catalog or world.catalog, containers(world),
                      expected=world.bodies.keys() if expected is None else expected)
    return result, renders
