"""Perceive a simulated scene: render the room cameras, decode ArUco markers, print the observed arrangement.

`tidyplan perceive SCENE.yaml` builds the scene in pybullet (headless) and prints, as YAML, which objects
each container holds, which lie on the table, which no view showed, and any duplicate or unknown markers.
`tidyplan perceive --arrangement ARR.yaml --seed S` first builds a scene from an arrangement file
(container -> objects; shelf_1..shelf_6, box_k and table), and also prints what it was given and whether
perception agrees. The scenes are synthetic.
"""

from __future__ import annotations

import argparse
import sys

from tidyplan.cli.options import seed
from tidyplan.errors import InputError, TidyplanError


class PerceptionIncomplete(TidyplanError):
    """--strict and something was unseen, duplicated or unknown."""

    exit_code = 20


def configure(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("scene", nargs="?", help="scene YAML ({objects: {object: location}, seed, views, ...})")
    parser.add_argument("--arrangement", metavar="ARR.yaml", help="build the scene from this arrangement file")
    parser.add_argument("--seed", type=seed, default=None, help="jitter seed for --arrangement (default 0)")
    parser.add_argument("--views", nargs="+", metavar="VIEW", help="views to use (default: all the world's views)")
    parser.add_argument("--save-images", metavar="DIR", help="write each render, with detections drawn, as PNG")
    parser.add_argument("--catalog", metavar="CATALOG.yaml", help="object catalog (default: the shipped one)")
    parser.add_argument("-o", "--output", metavar="OUT.yaml", help="also write the observed arrangement file")
    parser.add_argument("--strict", action="store_true", help="exit 20 if anything was unseen, duplicated or unknown")


def run(args: argparse.Namespace) -> int:
    from tidyplan.sim.errors import SceneError
    from tidyplan.errors import input_errors_from

    with input_errors_from(SceneError):  # the world's file errors are input errors here (exit 3)
        return _run(args)


def _run(args: argparse.Namespace) -> int:
    from pathlib import Path

    import cv2
    import yaml

    from tidyplan.sim.scene import scene_from_arrangement
    from tidyplan.sim.world import build_world, physics_client
    from tidyplan.atomic import atomic_write_bytes, atomic_write_text
    from tidyplan.execution.files import load_catalog, load_scene
    from tidyplan.execution.observe import as_view, perceive_world
    from tidyplan.perception.draw import draw_detections
    from tidyplan.preferences.ratings import read_arrangement

    if (args.scene is None) == (args.arrangement is None):
        raise InputError("give either a SCENE.yaml or --arrangement ARR.yaml (exactly one)")
    if args.seed is not None and args.arrangement is None:
        raise InputError("--seed goes with --arrangement (a scene file has its own 'seed')")
    catalog = load_catalog(args.catalog)
    given = None
    if args.arrangement:
        given = read_arrangement(args.arrangement)
        scene = scene_from_arrangement(given, seed=args.seed or 0, source=args.arrangement)
    else:
        scene = load_scene(args.scene)
    with physics_client() as client:
        world = build_world(client, scene, catalog)
        names = args.views
        if names:
            unknown = [n for n in names if n not in world.views]
            if unknown:
                raise InputError(f"unknown view(s) {unknown}; choose from {sorted(world.views)}")
        result, renders = perceive_world(world, names)
        if args.save_images:
            out_dir = Path(args.save_images)
            for r in renders:
                img = draw_detections(as_view(r.view), result, world.catalog)
                ok, png = cv2.imencode(".png", img[:, :, ::-1])
                atomic_write_bytes(out_dir / f"{r.view.name}.png", png.tobytes())
                atomic_write_bytes(out_dir / f"{r.view.name}_raw.png", cv2.imencode(".png", r.view.rgb[:, :, ::-1])[1].tobytes())
            print(f"tidyplan perceive: wrote {2 * len(renders)} images to {out_dir}", file=sys.stderr)
    report = result.to_dict()
    if given is not None:
        observed = {c: list(objs) for c, objs in result.arrangement.items()}
        if result.on_table:
            observed["table"] = list(result.on_table)
        given_clean = {c: sorted(str(o).strip() for o in objs) for c, objs in given.items() if objs}
        report["given"] = given_clean
        report["agrees_with_given"] = observed == given_clean
    sys.stdout.write(yaml.safe_dump(report, sort_keys=False, allow_unicode=True, default_flow_style=None, width=110))
    if args.output:
        atomic_write_text(args.output, yaml.safe_dump({c: list(o) for c, o in result.arrangement.items()},
                                                      sort_keys=False, allow_unicode=True))
    if args.strict and (result.unseen or result.duplicates or result.unknown_markers):
        raise PerceptionIncomplete(
            f"unseen {list(result.unseen)}, duplicates {sorted(result.duplicates)}, "
            f"unknown ids {[m.marker_id for m in result.unknown_markers]}")
    return 0
