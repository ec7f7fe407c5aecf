"""Benchmark perception on synthetic scenes: recall, wrong ids, position error, containers, time per view.

Part 1: N seeded random scenes of the 17 grocery objects of the participants' arrangement set, 2-5 of
them on the table and the rest on 6 shelves, seen from the world's default views at 640x480. Ground
truth (which markers a view shows whole, object poses, containers) comes from the simulator. Part 2: a
sweep of camera distance and viewing angle for a small and a large marker. Everything here is synthetic;
the paper reports no perception figures (it used fiducials and a Kinect), so the anchors are the issue's
goals. Usage: python bench/bench_perception.py [--scenes 50] [--plot out/bench_perception.png]
"""

from __future__ import annotations

import argparse
import math
import os
import sys
import time

import numpy as np

from tidyplan.sim.camera import render
from tidyplan.sim.observe import render_views, visible_markers
from tidyplan.sim.scene import CameraSpec, Placement, SceneSpec, scene_from_arrangement
from tidyplan.sim.world import build_world, physics_client
from tidyplan.execution.observe import as_view, containers
from tidyplan.perception import perceive
from tidyplan.perception.detect import detect_markers
from tidyplan.perception.fuse import face_of
from tidyplan.perception.localise import locate

GROCERIES_17 = ["cake mix", "flour", "sugar", "olive oil", "pepper", "salt", "spices", "vinegar", "cereal",
                "coffee", "tea", "corn", "pasta", "rice", "tomato sauce", "tuna", "beans"]
MATCH_RADIUS = 0.03   # a located marker within this of a printed marker with its id is that marker


def random_arrangement(seed: int) -> dict[str, list[str]]:
    rng = np.random.default_rng(seed)
    names = [GROCERIES_17[i] for i in rng.permutation(len(GROCERIES_17))]
    n_table = int(rng.integers(2, 6))
    arr: dict[str, list[str]] = {"table": names[:n_table]}
    for name in names[n_table:]:
        arr.setdefault(f"shelf_{int(rng.integers(1, 7))}", []).append(name)
    return arr


def scenes_part(n_scenes: int):
    rows = {"visible": 0, "found": 0, "extra": 0, "wrong": 0, "objects": 0, "seen": 0, "unseen_visible": 0,
            "container_ok": 0, "container_n": 0, "dups": 0, "unknown": 0, "caught": 0, "lost": 0}
    lost_why: dict[str, int] = {}
    obj_err, marker_err = [], []
    by_dist: dict[str, list[int]] = {}
    by_angle: dict[str, list[int]] = {}
    t_render, t_detect, t_locate, t_scene, t_scene_render, t_bare = [], [], [], [], [], []
    with physics_client() as client, physics_client() as bare_client:
        # anchor, timed in the same run under the same load: a bare 640x480 TinyRenderer frame of a floor
        import pybullet as pb

        col = pb.createCollisionShape(pb.GEOM_BOX, halfExtents=[3, 3, 0.05], physicsClientId=bare_client)
        pb.createMultiBody(0, col, basePosition=[0, 0, -0.05], physicsClientId=bare_client)
        bare_cam = CameraSpec(eye=(0.0, -1.0, 1.0), target=(0.0, 0.0, 0.0))
        for seed in range(n_scenes):
            world = build_world(client, scene_from_arrangement(random_arrangement(seed), seed=seed))
            segs = render_views(world, segmentation=True)
            # timing: the renders perception itself would use (no segmentation), then the stages
            t0 = time.perf_counter()
            render(bare_client, bare_cam)
            t_bare.append(time.perf_counter() - t0)
            t0 = time.perf_counter()
            plain = render_views(world)
            t_scene_render.append(time.perf_counter() - t0)
            t_render.extend([(time.perf_counter() - t0) / len(plain)])
            for r in plain:
                a = time.perf_counter()
                dets = detect_markers(as_view(r.view))
                b = time.perf_counter()
                for d in dets:
                    locate(d, as_view(r.view), 0.05)
                c = time.perf_counter()
                t_detect.append(b - a)
                t_locate.append(c - b)
            t0 = time.perf_counter()
            result = perceive([as_view(r.view) for r in plain], world.catalog, containers(world), expected=world.bodies)
            t_scene.append(time.perf_counter() - t0)
            t_scene_render[-1] += t_scene[-1]
            # recall and wrong ids per view against the simulator's visibility
            printed = {}
            for m in world.markers:
                printed.setdefault(m.marker_id, []).append((m, world.marker_pose(m)[0]))
            visible_objects = set()
            for r in segs:
                eye = r.view.camera.world_from_camera[:3, 3]
                vis = {(v.marker.name, v.marker.face): v for v in visible_markers(world, r)}
                visible_objects |= {k[0] for k in vis}
                found = set()
                for pose in (mp for mp in result.markers if mp.detection.view == r.view.name):
                    cands = printed.get(pose.detection.marker_id, [])
                    best = min(cands, key=lambda mc: np.linalg.norm(mc[1] - pose.centre), default=None)
                    if best is None or np.linalg.norm(best[1] - pose.centre) > MATCH_RADIUS:
                        rows["wrong"] += 1
                        continue
                    key = (best[0].name, best[0].face)
                    marker_err.append(float(np.linalg.norm(best[1] - pose.centre)))
                    if key in vis:
                        found.add(key)
                    else:
                        rows["extra"] += 1
                for key, v in vis.items():
                    dist = float(np.linalg.norm(v.centre - eye))
                    _, R = world.marker_pose(v.marker)
                    ang = math.degrees(math.acos(np.clip(R[:, 2] @ (eye - v.centre) / dist, -1, 1)))
                    hit = int(key in found)
                    by_dist.setdefault(f"{0.25 * math.floor(dist / 0.25):.2f}-{0.25 * math.floor(dist / 0.25) + 0.25:.2f} m", []).append(hit)
                    by_angle.setdefault(f"{20 * math.floor(ang / 20):2d}-{20 * math.floor(ang / 20) + 20:2d} deg", []).append(hit)
                rows["visible"] += len(vis)
                rows["found"] += len(found)
            for pose, why in result.rejected:  # sightings the plausibility gate set aside: misreads or true ones?
                cands = printed.get(pose.detection.marker_id, [])
                near = any(np.linalg.norm(mc[1] - pose.centre) <= MATCH_RADIUS for mc in cands)
                rows["lost" if near else "caught"] += 1
                if near:
                    reason = why.split(" (")[0].split(",")[0]
                    lost_why[reason] = lost_why.get(reason, 0) + 1
            rows["objects"] += len(world.bodies)
            rows["seen"] += len(result.objects)
            rows["unseen_visible"] += len(set(result.unseen) & visible_objects)
            rows["dups"] += len(result.duplicates)
            rows["unknown"] += len(result.unknown_markers)
            for name, obj in result.objects.items():
                obj_err.append(float(np.linalg.norm(obj.position - world.object_pose(name)[0])))
                truth = world.container_of(name)
                rows["container_n"] += 1
                rows["container_ok"] += int(obj.location == truth)
            print(f"scene {seed + 1}/{n_scenes}: {rows['found']}/{rows['visible']} visible markers found so far",
                  file=sys.stderr)
    rows["lost_why"] = ", ".join(f"{k}: {v}" for k, v in sorted(lost_why.items())) or "-"
    return rows, np.array(obj_err), np.array(marker_err), by_dist, by_angle, \
        dict(render=t_render, detect=t_detect, locate=t_locate, scene=t_scene, scene_render=t_scene_render,
             bare=t_bare)


def sweep_part(repeats: int = 3):
    """Detection rate and position error of one object's front marker against distance and angle."""
    out = []
    rng = np.random.default_rng(0)
    with physics_client() as client:
        for name in ("tuna", "cereal"):
            world = build_world(client, SceneSpec(objects={name: "table"}, seed=0,
                                                  placements={name: Placement(0.0, 0.15)}))
            front = next(m for m in world.markers if m.name == name and m.face == "front")
            centre, R = world.marker_pose(front)
            normal = R[:, 2]
            for dist in (0.5, 1.0, 1.5, 2.0, 2.5):
                for angle in (0, 30, 50, 65):
                    hits, errs = 0, []
                    for _ in range(repeats):
                        a = math.radians(angle + rng.uniform(-3, 3))
                        c, s = math.cos(a), math.sin(a)
                        d = np.array([c * normal[0] - s * normal[1], s * normal[0] + c * normal[1], 0.0])
                        eye = centre + dist * d + np.array([0, 0, 0.05])
                        aim = centre + rng.uniform(-0.05, 0.05, 3)
                        cam = CameraSpec(eye=tuple(eye), target=tuple(aim))
                        r = render(client, cam, "sweep")
                        dets = [dd for dd in detect_markers(as_view(r.view)) if dd.marker_id == front.marker_id]
                        poses = [locate(dd, as_view(r.view), front.side) for dd in dets]
                        poses = [pp for pp in poses if pp is not None and face_of(pp) == "front"]
                        if poses:
                            hits += 1
                            errs.append(float(np.linalg.norm(poses[0].centre - centre)))
                    out.append((name, front.side, dist, angle, hits / repeats, float(np.median(errs)) if errs else float("nan")))
            print(f"sweep {name} done", file=sys.stderr)
    return out


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--scenes", type=int, default=50)
    ap.add_argument("--repeats", type=int, default=8)
    ap.add_argument("--plot", default="out/bench_perception.png")
    args = ap.parse_args(argv)
    load = os.getloadavg()
    rows, obj_err, marker_err, by_dist, by_angle, t = scenes_part(args.scenes)
    ms = lambda xs: 1000 * float(np.median(xs))
    recall = rows["found"] / max(rows["visible"], 1)
    cont = rows["container_ok"] / max(rows["container_n"], 1)
    print(f"\n## Perception on {args.scenes} synthetic grocery scenes (17 objects, 2-5 on the table, 640x480 default views)")
    print(f"load average at start: {load[0]:.2f} {load[1]:.2f} {load[2]:.2f} (2 cores shared)\n")
    print("| measure | ours | goal (issue) |")
    print("|---|---|---|")
    print(f"| recall of visible markers | {recall:.2%} ({rows['found']}/{rows['visible']}) | >= 99% |")
    print(f"| wrong ids (located decodes matching no printed marker) | {rows['wrong']} | 0 |")
    print(f"| misreads caught by the plausibility gate / true sightings it dropped | {rows['caught']} / {rows['lost']} ({rows['lost_why']}) | - |")
    print(f"| extra correct decodes (markers judged not whole-visible) | {rows['extra']} | - |")
    print(f"| object centre error median / 95% / max | {1000 * np.median(obj_err):.1f} / {1000 * np.percentile(obj_err, 95):.1f} / {1000 * obj_err.max():.1f} mm | <= 10 mm |")
    print(f"| marker centre error median / max | {1000 * np.median(marker_err):.1f} / {1000 * marker_err.max():.1f} mm | - |")
    print(f"| container right (objects perceived) | {cont:.2%} ({rows['container_ok']}/{rows['container_n']}) | 100% |")
    print(f"| objects perceived / present | {rows['seen']}/{rows['objects']} | - |")
    print(f"| unseen although a marker was visible | {rows['unseen_visible']} | 0 |")
    print(f"| duplicates / unknown ids reported | {rows['dups']} / {rows['unknown']} | 0 / 0 |")
    print(f"| render per 640x480 view (median) | {ms(t['render']):.0f} ms | 50-100 ms (machine fact, idle) |")
    print(f"| anchor: bare 640x480 TinyRenderer frame, same run (median) | {ms(t['bare']):.0f} ms | - |")
    print(f"| our view render / bare frame | {np.median(t['render']) / np.median(t['bare']):.2f} | - |")
    print(f"| detection per view (median) | {ms(t['detect']):.1f} ms | a few ms |")
    print(f"| 3D localisation of a view's markers (median) | {ms(t['locate']):.1f} ms | - |")
    print(f"| perceive a scene, images given (median, {len(t['scene'])} scenes) | {ms(t['scene']):.0f} ms | < 500 ms |")
    print(f"| perceive a scene incl. rendering its views (median / max) | {ms(t['scene_render']):.0f} / {1000 * max(t['scene_render']):.0f} ms | < 500 ms |")
    print(f"| the same in bare-frame units (load-independent) | {np.median(t['scene_render']) / np.median(t['bare']):.1f} frames | < 500 ms = 5-10 frames at 50-100 ms |")
    print("\n| camera distance | recall | n |\n|---|---|---|")
    for k in sorted(by_dist):
        print(f"| {k} | {np.mean(by_dist[k]):.2%} | {len(by_dist[k])} |")
    print("\n| viewing angle | recall | n |\n|---|---|---|")
    for k in sorted(by_angle):
        print(f"| {k} | {np.mean(by_angle[k]):.2%} | {len(by_angle[k])} |")
    sweep = sweep_part(args.repeats)
    print(f"\n## Sweep: one front marker on the table, camera at distance d and angle off its normal ({args.repeats} jittered repeats)\n")
    angles = sorted({s[3] for s in sweep})
    print("| marker | distance | " + " | ".join(f"{a} deg: found, err" for a in angles) + " |")
    print("|---|---|" + "---|" * len(angles))
    for name in ("tuna", "cereal"):
        side = next(s[1] for s in sweep if s[0] == name)
        for dist in sorted({s[2] for s in sweep}):
            cells = []
            for a in angles:
                _, _, _, _, rate, err = next(s for s in sweep if s[0] == name and s[2] == dist and s[3] == a)
                cells.append(f"{rate:.0%}, {'-' if math.isnan(err) else f'{1000 * err:.1f} mm'}")
            print(f"| {name} ({1000 * side:.0f} mm) | {dist:.2f} m | " + " | ".join(cells) + " |")
    if args.plot:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt

        fig, axes = plt.subplots(1, 2, figsize=(10, 4))
        for name, style in (("tuna", "--"), ("cereal", "-")):
            for a in angles:
                pts = sorted((s[2], s[4], s[5]) for s in sweep if s[0] == name and s[3] == a)
                axes[0].plot([q[0] for q in pts], [q[1] for q in pts], style, marker="o", label=f"{name} {a} deg")
                axes[1].plot([q[0] for q in pts], [1000 * q[2] for q in pts], style, marker="o", label=f"{name} {a} deg")
        axes[0].set(xlabel="camera distance (m)", ylabel="detection rate", title="front marker found (640x480)")
        axes[1].set(xlabel="camera distance (m)", ylabel="marker centre error (mm)", title="position error (depth)")
        axes[0].legend(fontsize=7)
        fig.suptitle("tidyplan perception sweep (synthetic pybullet renders)")
        fig.tight_layout()
        os.makedirs(os.path.dirname(args.plot) or ".", exist_ok=True)
        fig.savefig(args.plot, dpi=90)
        print(f"\nplot: {args.plot}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
