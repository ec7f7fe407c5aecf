"""Boxes, top grasps, collision-free arm motion and placements judged as a person would (real pybullet)."""

import math

import numpy as np
import pybullet as p
import pytest

from robot_world import _box, seen_as_is, small_world
from tidyplan.sim.primitives import Grasp, Navigate, Place, SeenObject, Surface, grasp_kind
from tidyplan.sim.robot import BasePose
from tidyplan.sim.scene import scene_from_dict
from tidyplan.sim.world import build_world, physics_client
from tidyplan.execution.effects import UPRIGHT_DEG, judge_physics, judge_seen
from tidyplan.execution.observe import perceive_world


@pytest.fixture
def box_world():
    """The small world plus an open box (0.4 x 0.4 m, walls 0.2 m) on the floor beside the table."""
    cid, scene, surfaces = small_world({"tea": ((0.03, 0.03, 0.06), (1.0, -0.2))})
    walls = [_box(cid, [0.21, 0.01, 0.1], [0.3, 1.3 + s * 0.21, 0.1]) for s in (-1, 1)]
    walls += [_box(cid, [0.01, 0.21, 0.1], [0.3 + s * 0.21, 1.3, 0.1]) for s in (-1, 1)]
    scene.obstacles = tuple(scene.obstacles) + tuple(walls)
    surfaces["box"] = Surface("box", BasePose(0.3, 0.55, math.pi / 2), (0.1, 1.1, 0.0), (0.5, 1.5, 0.6), "top",
                              rim=0.2)
    scene.plan_arm_motion(seed=1)
    yield scene, surfaces
    p.disconnect(cid)


def test_the_grasp_follows_the_targets_entry():
    table = Surface("table", BasePose(0, 0, 0), (0, 0, 0.7), (1, 1, 1))
    box = Surface("box_1", BasePose(0, 0, 0), (0, 0, 0), (1, 1, 1), "top")
    assert grasp_kind(table, "top") == "top"      # into a box: from above
    assert grasp_kind(table, "front") == "side"   # onto a shelf: from the side
    assert grasp_kind(box, "front") == "top"      # out of a box: from above


def test_a_top_grasp_lowers_an_object_into_an_open_box_upright(box_world):
    scene, surfaces = box_world
    assert Navigate(surfaces["table"].approach, "table").execute(scene).ok
    grasp = Grasp("tea", surfaces["table"], seen_as_is(scene, "tea"), target_entry="top").execute(scene)
    assert grasp.ok, grasp.reason
    assert dict(grasp.details)["grasp"] == "top"
    assert Navigate(surfaces["box"].approach, "box").execute(scene).ok
    placed = Place("tea", surfaces["box"]).execute(scene)
    assert placed.ok, placed.reason
    pos, orn = p.getBasePositionAndOrientation(scene.bodies["tea"], physicsClientId=scene.client)
    assert surfaces["box"].contains(pos) and pos[2] < 0.2          # inside, below the rim
    up = np.asarray(p.getMatrixFromQuaternion(orn)).reshape(3, 3)[:, 2]
    assert math.degrees(math.acos(up[2])) < UPRIGHT_DEG
    # the way over the wall was planned: some motion needed more than a straight joint move
    records = scene.motion.records
    assert records and all(r.solved for r in records if "over box" in r.purpose)


def test_a_load_comes_into_a_box_over_its_walls_with_room_to_spare_then_straight_down(box_world):
    # Toys participant 14, seed 314: the planned move ended low in the box and its path hugged the rim;
    # the load, lagging behind the arm in physics, caught on the near wall's edge and was let go outside.
    from tidyplan.sim.primitives import RIM_CLEAR

    scene, surfaces = box_world
    robot, tea = scene.robot, scene.bodies["tea"]
    inner_lo, inner_hi = np.array([0.1, 1.1]), np.array([0.5, 1.5])
    lowest_over_a_wall = []

    def watch(_seconds):  # every physics step and drive: where the load is while it is in the hand
        if robot.held == tea:
            pos, orn = p.getBasePositionAndOrientation(tea, physicsClientId=scene.client)
            half = np.abs(np.asarray(p.getMatrixFromQuaternion(orn)).reshape(3, 3)) @ np.array([0.03, 0.03, 0.06])
            lo, hi = np.asarray(pos) - half, np.asarray(pos) + half
            inside = np.all(np.asarray(lo[:2]) >= inner_lo) and np.all(np.asarray(hi[:2]) <= inner_hi)
            near = np.all(np.asarray(hi[:2]) >= inner_lo - 0.02) and np.all(np.asarray(lo[:2]) <= inner_hi + 0.02)
            if near and not inside:  # above a wall (or beside one)
                lowest_over_a_wall.append(lo[2])

    assert Navigate(surfaces["table"].approach, "table").execute(scene).ok
    assert Grasp("tea", surfaces["table"], seen_as_is(scene, "tea"), target_entry="top").execute(scene).ok
    assert Navigate(surfaces["box"].approach, "box").execute(scene).ok
    robot.clock = watch
    placed = Place("tea", surfaces["box"]).execute(scene)
    robot.clock = None
    assert placed.ok, placed.reason
    assert lowest_over_a_wall and min(lowest_over_a_wall) > 0.2 + RIM_CLEAR - 0.015, min(lowest_over_a_wall)
    pos, orn = p.getBasePositionAndOrientation(tea, physicsClientId=scene.client)
    assert surfaces["box"].contains(pos) and pos[2] < 0.2
    up = np.asarray(p.getMatrixFromQuaternion(orn)).reshape(3, 3)[:, 2]
    assert math.degrees(math.acos(up[2])) < UPRIGHT_DEG


def test_a_planned_arm_path_into_a_box_keeps_clear_at_every_step(box_world):
    scene, surfaces = box_world
    robot, motion = scene.robot, scene.motion
    robot.place_base(BasePose(0.3, 0.55, math.pi / 2), 0.45)
    start = robot.arm_joints()
    goal = robot.ik([0.3, 1.3, 0.12], p.getQuaternionFromEuler([math.pi, 0, 0]), tol=0.02)
    assert goal is not None and motion.is_free(goal)
    path = motion.plan(goal, purpose="into the box")
    assert path is not None, motion.records[-1].reason
    dense = [a + (b - a) * k / 20 for a, b in zip(path[:-1], path[1:]) for k in range(21)]
    assert all(motion.is_free(q) for q in dense)
    assert np.allclose(path[0], start) and np.allclose(path[-1], goal)
    straight = [start + (goal - start) * k / 40 for k in range(41)]
    # a path with detours exists only because the straight joint move would hit something
    assert len(path) == 2 or not all(motion.is_free(q) for q in straight)


def test_a_goal_inside_furniture_is_refused_with_a_reason(box_world):
    scene, _ = box_world
    robot, motion = scene.robot, scene.motion
    robot.place_base(BasePose(0.2, 0.0, 0.0), 0.75)
    inside = robot.ik([1.1, 0.0, 0.5], p.getQuaternionFromEuler([math.pi, 0, 0]), tol=0.05)  # in the table
    assert inside is not None
    assert motion.plan(inside, purpose="into the table") is None
    assert "collision" in motion.records[-1].reason


def test_physics_judges_upright_at_rest_and_inside():
    from tidyplan.sim.world import RestState

    upright = RestState("tea", "box_1", (0, 0, 0.05), 3.0, 0.0, 0.0)
    assert judge_physics(upright, "box_1").ok
    lying = RestState("tea", "box_1", (0, 0, 0.03), 90.0, 0.0, 0.0)
    v = judge_physics(lying, "box_1")
    assert not v.ok and not v.upright and "not upright" in v.reason()
    assert not judge_physics(RestState("tea", "box_1", (0, 0, 0.05), 0.0, 0.2, 0.0), "box_1").ok   # moving
    assert not judge_physics(RestState("tea", "box_2", (0, 0, 0.05), 0.0, 0.0, 0.0), "box_1").ok  # elsewhere


def test_perception_sees_a_leaning_object_in_a_box_as_not_upright():
    spec = scene_from_dict({"objects": {"robot figure": "box_1", "ball": "box_1"}, "world": {"boxes": 1}, "seed": 3})
    with physics_client() as cid:
        world = build_world(cid, spec)
        seen, _ = perceive_world(world, ["boxes_1"])
        loc = world.locations["box_1"]
        height = world.catalog["robot figure"].size[2]
        assert judge_seen(seen.objects["robot figure"], "box_1", loc.surface_z, height).ok
        # lean it 35 degrees (a snapshot: perception sees one image, physics is not stepped)
        body = world.bodies["robot figure"]
        pos, orn = p.getBasePositionAndOrientation(body, physicsClientId=cid)
        yaw = p.getEulerFromQuaternion(orn)[2]
        lean = p.multiplyTransforms((0, 0, 0), p.getQuaternionFromEuler([0, 0, yaw]),
                                    (0, 0, 0), p.getQuaternionFromEuler([math.radians(35), 0, 0]))[1]
        p.resetBasePositionAndOrientation(body, pos, lean, physicsClientId=cid)
        assert judge_physics(world.rest_state("robot figure"), "box_1").upright is False
        seen, _ = perceive_world(world, ["boxes_1"])
        figure = seen.objects["robot figure"]
        verdict = judge_seen(figure, "box_1", loc.surface_z, height)
        assert not verdict.upright and 25 < verdict.tilt_deg < 45


def test_a_base_parked_closer_to_a_box_than_its_radius_can_still_drive_away_but_not_into_it():
    from tidyplan.sim.primitives import _grid_path

    box = [(0.0, 0.0, 1.0, 1.0)]
    assert _grid_path((1.2, 0.5), (3.0, 3.0), box, 0.4, (-4, -4, 4, 4)) is not None
    assert _grid_path((1.2, 0.5), (0.5, 0.5), box, 0.4, (-4, -4, 4, 4)) is None


def test_a_square_section_brick_rolled_onto_its_side_lies_as_meant_a_figure_on_its_side_does_not():
    from tidyplan.execution.effects import SHAPE_TOL, as_meant

    spec = scene_from_dict({"objects": {"large blue brick": "box_1", "robot figure": "box_1"},
                            "world": {"boxes": 1}, "seed": 3})
    with physics_client() as cid:
        world = build_world(cid, spec)
        loc = world.locations["box_1"]

        def rest(name, roll, pitch, settle=True):
            body = world.bodies[name]
            pos, orn = p.getBasePositionAndOrientation(body, physicsClientId=cid)
            yaw = p.getEulerFromQuaternion(orn)[2]
            w, d, h = world.catalog[name].size
            turned = p.multiplyTransforms((0, 0, 0), p.getQuaternionFromEuler([0, 0, yaw]),
                                          (0, 0, 0), p.getQuaternionFromEuler([roll, pitch, 0]))[1]
            m = np.abs(np.asarray(p.getMatrixFromQuaternion(turned)).reshape(3, 3))
            z = loc.surface_z + (m @ np.array([w, d, h]))[2] / 2 + 0.002
            p.resetBasePositionAndOrientation(body, (pos[0], pos[1], z), turned, physicsClientId=cid)
            for _ in range(240 if settle else 0):
                p.stepSimulation(physicsClientId=cid)
            return world.rest_state(name)

        # 0.12 x 0.06 x 0.06: rolled a quarter about its long (x) axis it has the same height and footprint
        rolled = rest("large blue brick", -math.pi / 2, 0.0)   # front face (and its marker) up
        verdict = judge_physics(rolled, "box_1")
        assert rolled.tilt_deg > 80 and verdict.upright and verdict.ok, verdict
        # ... perception agrees: the front marker it sees facing up is level and at half the brick's height
        seen, _ = perceive_world(world, ["boxes_1"])
        assert judge_seen(seen.objects["large blue brick"], "box_1", loc.surface_z, 0.06).upright
        # stood on its end (pitched a quarter) it is 0.12 tall: not as meant
        assert not judge_physics(rest("large blue brick", 0.0, math.pi / 2), "box_1").upright
        # upside down on its top: same height and footprint, still not how it was meant to lie
        assert not judge_physics(rest("large blue brick", math.pi, 0.0, settle=False), "box_1").upright
        # a 0.07 x 0.05 x 0.15 figure on its side is 0.05 tall, not 0.15
        assert not judge_physics(rest("robot figure", math.pi / 2, 0.0), "box_1").upright
    # the rule itself: within SHAPE_TOL of the standing height and footprint
    quarter = ((1, 0, 0), (0, 0, -1), (0, 1, 0))          # own y axis vertical
    assert as_meant(quarter, (0.12, 0.06, 0.06)) and as_meant(quarter, (0.12, 0.06 + SHAPE_TOL / 2, 0.06))
    assert not as_meant(quarter, (0.12, 0.06 + 2 * SHAPE_TOL, 0.06))


def test_a_small_toy_beside_a_tall_one_is_taken_from_above_with_the_hand_turned_a_quarter():
    # Toys participant 4, seed 304 (and 3, seed 318): a 6 x 6 cm brick beside a teddy bear on the table.
    # Across the heading the hand (22 cm along its fingers) would hit the bear at every arm pose over the
    # brick; the brick is square, so turned a quarter the fingers take it just as well and clear the bear.
    from tidyplan.sim.primitives import GRASP_LINK, _joint_goal, _standoff_pose, _top_finger_yaws, _top_lift
    from tidyplan.sim.robot import top_grasp_orientation

    cid, scene, surfaces = small_world({"brick": ((0.03, 0.03, 0.02), (1.0, 0.0)),
                                        "bear": ((0.075, 0.06, 0.12), (1.0, 0.14))})
    try:
        scene.plan_arm_motion(seed=1)
        ways = _top_finger_yaws(seen_as_is(scene, "brick"), 0.0)
        assert [round(abs(math.sin(y)), 3) for y, _ in ways] == [1.0, 0.0]  # across the heading first
        assert Navigate(surfaces["table"].approach, "table").execute(scene).ok
        bear = np.asarray(p.getBasePositionAndOrientation(scene.bodies["bear"], physicsClientId=cid)[0])
        # the way across the heading has no collision-free arm pose over the brick from where the grasp stands
        first = Grasp("brick", surfaces["table"], seen_as_is(scene, "brick"), target_entry="top")
        robot, pre = scene.robot, np.array([1.0, 0.0, 0.76 + 0.03 + 0.09])
        pose, _ = _standoff_pose(scene, surfaces["table"], (1.0, 0.0, 0.79), {scene.bodies["brick"]}, reach=0.55,
                                 top=True)
        here, lift = robot.pose, robot.lift
        robot.place_base(pose, _top_lift(robot, 0.79))
        assert _joint_goal(scene, pre, [top_grasp_orientation(ways[0][0] + k * math.pi) for k in (0, 1)],
                           link=GRASP_LINK) is None
        assert _joint_goal(scene, pre, [top_grasp_orientation(ways[1][0] + k * math.pi) for k in (0, 1)],
                           link=GRASP_LINK) is not None
        robot.place_base(here, lift)
        res = first.execute(scene)
        assert res.ok, res.reason
        assert scene.robot.held == scene.bodies["brick"]
        moved = np.asarray(p.getBasePositionAndOrientation(scene.bodies["bear"], physicsClientId=cid)[0]) - bear
        assert np.linalg.norm(moved) < 0.005, moved                                 # the bear was not touched
        # a narrow toy is never turned to close across its long side (that would not fit between the fingers)
        stick = SeenObject("stick", (1.0, 0.0, 0.8), (0.02, 0.06, 0.02), 0.0)
        assert len(_top_finger_yaws(stick, 0.0)) == 1
    finally:
        p.disconnect(cid)
