"""Perception against the simulator's ground truth: real renders, real ArUco decoding, real depth."""

import subprocess
import sys

import cv2
import numpy as np
import pybullet as p
import pytest

from tidyplan.sim.catalog import load_catalog
from tidyplan.sim.markers import SHIPPED, marker_image
from tidyplan.sim.observe import render_views, visible_markers
from tidyplan.sim.scene import CameraSpec, Placement, SceneSpec, WorldSpec, scene_from_arrangement
from tidyplan.sim.world import build_world, physics_client
from tidyplan.execution.observe import as_view, containers, perceive_world
from tidyplan.perception import perceive
from tidyplan.perception.detect import detect_markers
from tidyplan.perception.draw import draw_detections

GROCERIES_17 = {
    "shelf_1": ["beans", "corn", "tuna"],
    "shelf_2": ["pasta", "rice"],
    "shelf_3": ["olive oil", "vinegar", "salt", "pepper"],
    "shelf_4": ["cereal", "coffee"],
    "shelf_5": ["sugar", "flour"],
    "shelf_6": ["spices"],
    "table": ["cake mix", "tea", "tomato sauce"],
}


@pytest.fixture(scope="module")
def client():
    with physics_client() as c:
        yield c


def test_perceived_arrangement_is_the_simulated_one(client):
    world = build_world(client, scene_from_arrangement(GROCERIES_17, seed=11))
    result, renders = perceive_world(world)
    truth = world.arrangement()
    assert dict(result.arrangement) == {k: tuple(v) for k, v in truth.items() if k != "table"}
    assert list(result.on_table) == truth["table"]
    assert not result.unseen and not result.duplicates and not result.unknown_markers and not result.elsewhere
    for name, obj in result.objects.items():
        assert np.linalg.norm(obj.position - world.object_pose(name)[0]) < 0.01, name
        assert abs(np.degrees(np.angle(np.exp(1j * (obj.yaw - world.object_yaw(name)))))) < 5, name
    # every marker the simulator says a view shows whole was decoded in that view
    for r in renders:
        decoded = {d.marker_id for d in detect_markers(as_view(r.view))}
        seg = render_views(world, [r.view.name], segmentation=True)[0]
        shown = {v.marker.marker_id for v in visible_markers(world, seg)}
        assert shown <= decoded, (r.view.name, shown - decoded)


def test_camera_model_matches_pybullet_exactly(client):
    """Intrinsics and pose derived from pybullet's matrices: truth corners project onto detected corners and
    depth pixels back-project onto the surface they show."""
    world = build_world(client, scene_from_arrangement({"table": ["cereal", "tuna"]}, seed=0))
    r = render_views(world, ["table"])[0]
    truth = {m.marker_id * 10 + (m.face == "top"): m for m in world.markers}
    dets = detect_markers(as_view(r.view))
    assert len(dets) >= 3
    residuals = []
    for det in dets:
        best = None
        for face in ("front", "top"):
            m = truth.get(det.marker_id * 10 + (face == "top"))
            if m is None:
                continue
            centre, R = world.marker_pose(m)
            s = m.side / 2
            uv = r.view.camera.project(centre + np.array([[-s, s, 0], [s, s, 0], [s, -s, 0], [-s, -s, 0]]) @ R.T)
            if best is None or np.abs(uv - det.corners).max() < np.abs(best).max():
                best = det.corners - uv
        assert np.abs(best).max() < 3.0  # corner detection noise on a ~30 px marker
        residuals.append(best)
    # no systematic shift: a half-pixel convention error would show up here as ~0.5 px
    assert np.abs(np.concatenate(residuals).mean(axis=0)).max() < 0.25
    # every depth pixel showing a top marker back-projects onto that marker's plane
    seg = render_views(world, ["table"], segmentation=True)[0]
    for m in world.markers:
        if m.face != "top":
            continue
        centre, R = world.marker_pose(m)
        rows, cols = np.nonzero(seg.segmentation == world.bodies[m.name] + ((m.link + 1) << 24))
        assert len(rows) > 50
        pts = as_view(seg.view).camera.back_project(np.stack([cols, rows], axis=1), seg.view.depth[rows, cols])
        assert np.abs((pts - centre) @ R[:, 2]).max() < 2e-3, m.name


def _occlusion_scene(extra_views):
    return SceneSpec(
        objects={"cereal": "table", "tuna": "table", "jam": "table"},
        world=WorldSpec(shelves=6), seed=0,
        placements={"cereal": Placement(0.0, 0.08), "tuna": Placement(0.0, 0.2), "jam": Placement(0.3, 0.1)},
        views=extra_views,
    )


def test_an_object_hidden_in_one_view_is_found_from_another(client):
    low = CameraSpec(eye=(0.0, -0.9, 0.82), target=(0.0, -1.6, 0.80), width=320, height=240)
    above = CameraSpec(eye=(0.0, -1.45, 1.55), target=(0.0, -1.62, 0.72), width=320, height=240)
    world = build_world(client, _occlusion_scene({"low": low, "above": above}))
    only_low, _ = perceive_world(world, ["low"])
    assert "tuna" in only_low.unseen and "cereal" in only_low.on_table
    both, _ = perceive_world(world, ["low", "above"])
    assert set(both.on_table) == {"cereal", "tuna", "jam"} and not both.unseen
    assert both.objects["tuna"].views == ("above",)
    assert np.linalg.norm(both.objects["tuna"].position - world.object_pose("tuna")[0]) < 0.01


def test_an_object_hidden_from_every_view_is_reported_unseen(client):
    scene = SceneSpec(objects={"cereal": "shelf_2", "pepper": "shelf_2", "rice": "shelf_3"}, seed=0,
                      placements={"cereal": Placement(0.0, 0.06), "pepper": Placement(0.0, 0.27)})
    world = build_world(client, scene)
    assert world.container_of("pepper") == "shelf_2"  # it is there...
    segs = render_views(world, segmentation=True)
    assert not any(v.marker.name == "pepper" for r in segs for v in visible_markers(world, r))  # ...but hidden
    result, _ = perceive_world(world)
    assert result.unseen == ("pepper",)
    assert dict(result.arrangement) == {"shelf_2": ("cereal",), "shelf_3": ("rice",)}


def test_a_marker_missing_from_the_catalog_is_reported_not_guessed(client):
    world = build_world(client, scene_from_arrangement({"shelf_2": ["olive oil", "garden gnome"], "shelf_5": ["tea"]},
                                                         seed=2))
    gnome_id = world.catalog["garden gnome"].marker_id
    robot_knows = world.catalog.without(["garden gnome"])
    result, _ = perceive_world(world, catalog=robot_knows, expected=["olive oil", "tea"])
    assert [m.marker_id for m in result.unknown_markers] == [gnome_id]
    gnome_at = world.object_pose("garden gnome")[0]
    assert np.linalg.norm(result.unknown_markers[0].position[:2] - gnome_at[:2]) < 0.06
    assert dict(result.arrangement) == {"shelf_2": ("olive oil",), "shelf_5": ("tea",)}
    assert "garden gnome" not in result.objects and not result.unseen


def test_a_marker_seen_in_two_places_is_a_duplicate_not_a_guess(client):
    world = build_world(client, scene_from_arrangement({"shelf_2": ["olive oil"], "shelf_5": ["vinegar"]}, seed=0))
    # misprint vinegar's labels with olive oil's marker: the same id now sits on two shelves
    from tidyplan.sim.markers import marker_png
    tex = p.loadTexture(str(marker_png(world.catalog["olive oil"].marker_id)), physicsClientId=client)
    for m in world.markers:
        if m.name == "vinegar":
            p.changeVisualShape(world.bodies["vinegar"], m.link, textureUniqueId=tex, physicsClientId=client)
    result, renders = perceive_world(world, expected=["olive oil", "vinegar"])
    assert set(result.duplicates) == {"olive oil"} and len(result.duplicates["olive oil"]) == 2
    assert "olive oil" not in result.objects and not result.arrangement
    assert result.unseen == ("vinegar",)
    drawn = draw_detections(as_view(renders[0].view), result, world.catalog)
    assert drawn.shape == renders[0].view.rgb.shape and (drawn != renders[0].view.rgb).any()


def test_boxes_are_containers_seen_from_above(client):
    world = build_world(client, scene_from_arrangement(
        {"box_1": ["teddy bear", "ball"], "box_2": ["toy car", "large red brick"], "box_3": ["puzzle book"]}, seed=4))
    result, _ = perceive_world(world)
    truth = world.arrangement()
    assert {k: list(v) for k, v in result.arrangement.items()} == truth


def test_shipped_marker_textures_are_what_cv2_aruco_draws():
    cat = load_catalog()
    for cls in cat.classes.values():
        png = cv2.imread(str(SHIPPED / f"{cat.dictionary.lower()}_{cls.marker_id:03d}.png"), cv2.IMREAD_GRAYSCALE)
        assert png is not None and np.array_equal(png, marker_image(cls.marker_id, cat.dictionary)), cls.name


def test_perception_imports_no_pybullet():
    code = ("import sys, tidyplan.perception, tidyplan.perception.draw, tidyplan.perception.fuse;"
            "assert 'pybullet' not in sys.modules")
    subprocess.run([sys.executable, "-c", code], check=True)


GROCERY_SET = ["cake mix", "flour", "sugar", "olive oil", "pepper", "salt", "spices", "vinegar", "cereal",
               "coffee", "tea", "corn", "pasta", "rice", "tomato sauce", "tuna", "beans"]


@pytest.mark.slow
def test_random_grocery_scenes_meet_the_quality_goals(client):
    """The issue's claim on 10 seeded scenes (the benchmark runs 50): every wholly visible marker decoded
    with its right id, object centres within 1 cm, every perceived object in its true container."""
    visible = found = 0
    for seed in range(100, 110):
        rng = np.random.default_rng(seed)
        names = [GROCERY_SET[i] for i in rng.permutation(len(GROCERY_SET))]
        n_table = int(rng.integers(2, 6))
        arr = {"table": names[:n_table]}
        for n in names[n_table:]:
            arr.setdefault(f"shelf_{int(rng.integers(1, 7))}", []).append(n)
        world = build_world(client, scene_from_arrangement(arr, seed=seed))
        segs = render_views(world, segmentation=True)
        result = perceive([as_view(r.view) for r in segs], world.catalog, containers(world), expected=world.bodies)
        assert not result.unknown_markers and not result.duplicates
        for r in segs:
            used = {m.detection.marker_id for m in result.markers if m.detection.view == r.view.name}
            shown = {v.marker.marker_id for v in visible_markers(world, r)}
            visible += len(shown)
            found += len(shown & used)
            assert used <= {m.marker_id for m in world.markers}  # no id that is not printed
        for name, obj in result.objects.items():
            assert np.linalg.norm(obj.position - world.object_pose(name)[0]) < 0.01
            assert obj.location == world.container_of(name)
    assert found / visible >= 0.99


def test_a_misread_at_a_grazing_angle_is_set_aside_not_taken_as_a_second_object(client):
    """Found by the benchmark: in this scene the lower-shelf view reads tomato sauce's top marker, seen
    almost edge-on together with the face below it, as sugar's id. Flatness and size give it away."""
    arr = {"table": ["corn", "olive oil", "spices", "coffee", "cereal"], "shelf_4": ["rice", "vinegar"],
           "shelf_2": ["pasta", "sugar", "tuna", "flour", "salt"], "shelf_1": ["tomato sauce", "cake mix", "pepper"],
           "shelf_6": ["beans"], "shelf_5": ["tea"]}
    world = build_world(client, scene_from_arrangement(arr, seed=106))
    result, _ = perceive_world(world, ["shelves_1_3"])
    sugar = world.catalog["sugar"].marker_id
    misreads = [(m, why) for m, why in result.rejected if m.detection.marker_id == sugar]
    assert misreads and "not flat" in misreads[0][1]
    assert not result.duplicates and result.objects["sugar"].location == "shelf_2"
    assert any(entry["id"] == sugar for entry in result.to_dict()["set_aside"])  # reported, not dropped silently


def test_a_crowded_shelf_keeps_every_object_in_view(client):
    """Eight groceries on one shelf (as one synthetic participant put them) are packed into one front row,
    tighter, rather than hiding one behind another."""
    crowded = ["cereal", "coffee", "olive oil", "pepper", "salt", "sugar", "tea", "tomato sauce"]
    world = build_world(client, scene_from_arrangement({"shelf_2": crowded, "shelf_5": ["rice"]}, seed=9))
    result, _ = perceive_world(world)
    assert result.arrangement["shelf_2"] == tuple(sorted(crowded)) and not result.unseen


def test_a_full_box_gets_a_pile_that_still_belongs_to_the_box(client):
    toys = ["teddy bear", "plush rabbit", "plush dog", "plush elephant", "knight figure", "pirate figure",
            "robot figure", "superhero figure", "large red brick", "picture book", "comic book", "puzzle book",
            "fire truck", "toy truck"]
    scene = scene_from_arrangement({"box_1": toys, "box_2": ["ball"]}, seed=2)
    world = build_world(client, scene)
    floor = world.locations["box_1"].surface_z
    resting_on_others = [n for n in toys if world.object_pose(n)[0][2] - world.catalog[n].size[2] / 2 > floor + 0.01]
    assert resting_on_others  # the floor was full: a second layer
    assert world.arrangement() == {"box_1": sorted(toys), "box_2": ["ball"]}
    result, _ = perceive_world(world)
    # whatever the pile hides is reported unseen; nothing is put in the wrong box
    assert set(result.arrangement.get("box_1", ())) | set(result.unseen) == set(toys)
    assert result.arrangement["box_2"] == ("ball",)
