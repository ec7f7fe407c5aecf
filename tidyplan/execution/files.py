"""The simulator's input files (scene, catalog) read through tidyplan's input boundary into sim's data.

sim/ builds worlds from plain data and imports nothing of tidyplan, so the brain reads the files: bounded,
decoded and parsed by `tidyplan.inputs.load_yaml` (no aliases, no deep nesting, no key twice), then
handed with their key lines to `sim.scene.scene_from_dict` / `sim.catalog.catalog_from_dict`. Every
failure is an InputError naming the file and line.
"""

from __future__ import annotations

from pathlib import Path

from tidyplan.errors import input_errors_from
from tidyplan.inputs import load_yaml


def load_scene(path: str | Path):
    """The `sim.scene.SceneSpec` of a scene YAML file; InputError with file and line when malformed."""
    from tidyplan.sim.errors import SceneError
    from tidyplan.sim.scene import scene_from_dict

    doc = load_yaml(path, what="scene file")
    with input_errors_from(SceneError):
        return scene_from_dict(doc.data, source=str(path), lines=doc.lines)


def load_catalog(path: str | Path | None = None):
    """The `sim.catalog.Catalog` in a catalog YAML file (the shipped one for None); InputError when malformed."""
    from tidyplan.sim.catalog import catalog_from_dict, load_catalog as shipped
    from tidyplan.sim.errors import SceneError

    with input_errors_from(SceneError):
        if path is None:
            return shipped()
        doc = load_yaml(path, what="catalog")
        return catalog_from_dict(doc.data, source=str(path), lines=doc.lines)
