"""The simulated world: scenes build as written, objects rest in their containers, bases have floor space."""

import math

import numpy as np
import pybullet as p
import pytest

from tidyplan.sim import layout
from tidyplan.sim.catalog import load_catalog
from tidyplan.sim.scene import scene_from_arrangement, scene_from_dict
from tidyplan.sim.world import build_world, physics_client
from tidyplan.sim.errors import SceneError
from tidyplan.errors import InputError
from tidyplan.execution.files import load_catalog as load_catalog_file, load_scene

GROCERY_ARRANGEMENT = {
    "shelf_1": ["beans", "corn", "tuna", "tomato sauce"],
    "shelf_2": ["pasta", "rice"],
    "shelf_3": ["olive oil", "vinegar", "salt", "pepper", "spices"],
    "shelf_4": ["cereal", "coffee", "tea"],
    "shelf_5": ["sugar", "flour", "cake mix"],
    "table": ["jam", "honey", "bread"],
}


@pytest.fixture(scope="module")
def client():
    with physics_client() as c:
        yield c


def test_objects_come_to_rest_in_the_containers_the_scene_names(client):
    scene = scene_from_arrangement(GROCERY_ARRANGEMENT, seed=3)
    world = build_world(client, scene)
    assert world.arrangement() == scene.arrangement()
    for name in scene.objects:
        assert world.container_of(name) == scene.objects[name]
        pos, orn = world.object_pose(name)
        # resting upright: z axis still up, bottom on the surface
        up = np.asarray(p.getMatrixFromQuaternion(orn)).reshape(3, 3)[:, 2]
        assert up[2] > 0.99, name
        size = world.catalog[name].size
        assert pos[2] - size[2] / 2 == pytest.approx(world.locations[scene.objects[name]].surface_z, abs=3e-3)


def test_same_seed_same_world_other_seed_other_world(client):
    scene = scene_from_arrangement(GROCERY_ARRANGEMENT, seed=7)
    first = build_world(client, scene)
    a = {n: first.object_pose(n)[0] for n in scene.objects}
    again = build_world(client, scene)
    b = {n: again.object_pose(n)[0] for n in scene.objects}
    other = build_world(client, scene_from_arrangement(GROCERY_ARRANGEMENT, seed=8))
    c = {n: other.object_pose(n)[0] for n in scene.objects}
    assert all(np.allclose(a[n], b[n], atol=1e-9) for n in a)
    assert max(float(np.linalg.norm(a[n] - c[n])) for n in a) > 0.02


def test_unknown_names_get_a_free_marker_and_default_size(client):
    scene = scene_from_arrangement({"shelf_2": ["olive oil", "garden gnome"], "table": ["rubber duck"]}, seed=0)
    world = build_world(client, scene)
    shipped = load_catalog()
    gnome, duck = world.catalog["garden gnome"], world.catalog["rubber duck"]
    assert gnome.size == shipped.default_size
    used = {c.marker_id for c in shipped.classes.values()}
    assert gnome.marker_id not in used and duck.marker_id not in used and gnome.marker_id != duck.marker_id
    assert world.container_of("garden gnome") == "shelf_2" and world.container_of("rubber duck") == "table"


def test_every_approach_pose_has_free_floor_for_a_mobile_base(client):
    scene = scene_from_arrangement({"shelf_1": ["beans"], "box_6": ["ball"], "table": ["jam"]}, seed=0)
    world = build_world(client, scene)
    radius = 0.3  # a base footprint the size of a small mobile manipulator
    col = p.createCollisionShape(p.GEOM_CYLINDER, radius=radius, height=0.3, physicsClientId=client)
    for loc in world.locations.values():
        probe = p.createMultiBody(0, col, basePosition=[loc.approach.x, loc.approach.y, 0.16], physicsClientId=client)
        for piece, body in world.furniture.items():
            if piece == "floor":
                continue
            assert not p.getClosestPoints(probe, body, 0.0, physicsClientId=client), (loc.name, piece)
        # the base faces the location: its heading points at the front edge
        fx, fy = loc.front_centre
        heading = math.atan2(fy - loc.approach.y, fx - loc.approach.x)
        assert abs(math.remainder(heading - loc.approach.yaw, 2 * math.pi)) < 1e-6
        p.removeBody(probe, physicsClientId=client)


def test_saved_state_restores_poses(client):
    world = build_world(client, scene_from_arrangement({"table": ["jam", "honey"]}, seed=0))
    before = world.object_pose("jam")[0]
    with world.saved_state():
        p.resetBasePositionAndOrientation(world.bodies["jam"], [0, 0, 2], [0, 0, 0, 1], physicsClientId=client)
        assert world.container_of("jam") is None
    assert np.allclose(world.object_pose("jam")[0], before)


def test_scene_file_errors_name_the_file_and_line(tmp_path):
    path = tmp_path / "scene.yaml"
    path.write_text("robot: table\nobjects:\n  olive oil: shelf_2\n  tuna: shelf_9x\n")
    with pytest.raises(InputError, match=r"scene.yaml:4: .*shelf_9x"):
        load_scene(path)
    path.write_text("objects:\n  olive oil: shelf_2\nseed: [1]\n")
    with pytest.raises(InputError, match=r"scene.yaml:3: seed"):
        load_scene(path)
    path.write_text("objects:\n  olive oil: shelf_2\n  tuna: shelf_2\nseed: 4\n")
    scene = load_scene(path)
    assert scene.objects == {"olive oil": "shelf_2", "tuna": "shelf_2"} and scene.seed == 4


def test_an_overfull_location_is_an_error_not_a_pile():
    scene = scene_from_arrangement({"shelf_1": [f"thing {i}" for i in range(40)]}, seed=0)
    with pytest.raises(SceneError, match="shelf_1 cannot hold"):
        layout.object_spots(scene, load_catalog())


def test_a_scene_written_out_reads_back_equal(tmp_path):
    import yaml

    from tidyplan.sim.scene import CameraSpec, Placement, SceneSpec, WorldSpec

    scene = SceneSpec(objects={"ball": "box_2", "tea": "shelf_3"}, world=WorldSpec(shelves=6, boxes=2), seed=9,
                      robot="table", placements={"tea": Placement(0.1, 0.05, 5.0)},
                      views={"close": CameraSpec(eye=(0, 1, 1), target=(0, 2, 1))})
    path = tmp_path / "scene.yaml"
    path.write_text(yaml.safe_dump(scene.to_dict()))
    again = load_scene(path)
    assert again == SceneSpec(**{**scene.__dict__, "source": str(path)})


def test_catalog_errors_name_the_file_and_the_entry(tmp_path):
    bad = tmp_path / "catalog.yaml"
    bad.write_text("objects:\n  tea: {marker: 3, size: [0.1, 0.1]}\n")
    with pytest.raises(InputError, match=r"catalog.yaml:2: object 'tea' size: expected 3 finite numbers"):
        load_catalog_file(bad)
    bad.write_text("objects:\n  tea: {marker: 3}\n  rice: {marker: 3}\n")
    with pytest.raises(InputError, match="marker id 3 is used by both 'tea' and 'rice'"):
        load_catalog_file(bad)
    shipped = load_catalog()
    for name in ["olive oil", "cake mix", "teddy bear", "red door block", "blue car base block"]:
        assert name in shipped


def test_an_arrangement_with_an_object_in_two_containers_is_refused(tmp_path):
    from tidyplan.preferences.ratings import read_arrangement

    arr = tmp_path / "arr.yaml"
    arr.write_text("shelf_1: [tea, rice]\nshelf_2: [Tea]\n")
    with pytest.raises(InputError, match=r"arr.yaml:2: object names 'tea' \(line 1\) and 'Tea' differ only in case"):
        read_arrangement(arr)
    with pytest.raises(SceneError, match="'tea' and 'Tea' differ only in case"):
        scene_from_arrangement({"shelf_1": ["tea", "rice"], "shelf_2": ["Tea"]}, source=str(arr))
    with pytest.raises(SceneError, match="'tea' is in both 'shelf_1' and 'shelf_2'"):
        scene_from_arrangement({"shelf_1": ["tea", "rice"], "shelf_2": [" tea"]}, source=str(arr))
    arr.write_text("shelf_1: tea\n")
    with pytest.raises(InputError, match=r"arr.yaml:1: container 'shelf_1': expected a list"):
        read_arrangement(arr)
    with pytest.raises(SceneError, match="unknown location 'cupboard'"):
        scene_from_arrangement({"cupboard": ["tea"]})


def test_resting_objects_sleep_yet_fall_push_and_settle_as_without_sleep():
    # Objects at rest sleep (5x cheaper physics steps in a room of resting toys). Whatever happens to one
    # after it fell asleep must come out as if it never slept: tipped by hand and settled it leans on the
    # wall exactly as an object that never slept; pushed by another, it is moved.
    import math

    spec = scene_from_dict({"objects": {"robot figure": "box_1", "ball": "box_1"}, "world": {"boxes": 1}, "seed": 3})
    outcome = {}
    for sleeping in (True, False):
        with physics_client() as cid:
            world = build_world(cid, spec)
            if not sleeping:
                for body in world.bodies.values():
                    p.changeDynamics(body, -1, activationState=p.ACTIVATION_STATE_DISABLE_SLEEPING, physicsClientId=cid)
            for _ in range(720):  # 3 s at rest: past the 2 s after which a still object sleeps
                p.stepSimulation(physicsClientId=cid)
            body = world.bodies["robot figure"]
            pos, orn = p.getBasePositionAndOrientation(body, physicsClientId=cid)
            lean = p.multiplyTransforms((0, 0, 0), orn, (0, 0, 0), p.getQuaternionFromEuler([math.radians(30), 0, 0]))[1]
            p.resetBasePositionAndOrientation(body, (pos[0], pos[1], pos[2] + 0.01), lean, physicsClientId=cid)
            world.settle(480)
            ball = world.bodies["ball"]
            before = np.asarray(p.getBasePositionAndOrientation(ball, physicsClientId=cid)[0])
            col = p.createCollisionShape(p.GEOM_BOX, halfExtents=[0.04, 0.04, 0.04], physicsClientId=cid)
            pusher = p.createMultiBody(2.0, col, basePosition=(before + [0.0, 0.1, 0.0]).tolist(), physicsClientId=cid)
            for _ in range(60):  # slides into the ball from the side
                p.resetBaseVelocity(pusher, [0.0, -0.5, 0.0], [0, 0, 0], physicsClientId=cid)
                p.stepSimulation(physicsClientId=cid)
            moved = np.linalg.norm(np.asarray(p.getBasePositionAndOrientation(ball, physicsClientId=cid)[0]) - before)
            outcome[sleeping] = (world.rest_state("robot figure").tilt_deg, moved)
    assert outcome[True][0] > 25 and abs(outcome[True][0] - outcome[False][0]) < 1.0, outcome
    assert outcome[True][1] > 0.01 and outcome[False][1] > 0.01, outcome
