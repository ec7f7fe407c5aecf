"""The mobile manipulator's primitives act in real pybullet physics and say when and why they fail."""

import numpy as np
import pybullet as p
import pytest

from robot_world import seen_as_is, small_world
from tidyplan.sim.primitives import Grasp, Navigate, Place, SeenObject, Surface, free_spot
from tidyplan.sim.robot import BasePose


@pytest.fixture
def world():
    cid, scene, surfaces = small_world()
    yield scene, surfaces
    p.disconnect(cid)


def test_pick_from_table_and_place_on_each_shelf_rests_inside_it(world):
    scene, surfaces = world
    for name, shelf in (("tea", "shelf_1"), ("cereal", "shelf_2")):
        assert Navigate(surfaces["table"].approach, "table").execute(scene).ok
        grasp = Grasp(name, surfaces["table"], seen_as_is(scene, name)).execute(scene)
        assert grasp.ok, grasp.reason
        assert scene.robot.held == scene.bodies[name]
        assert Navigate(surfaces[shelf].approach, shelf).execute(scene).ok
        placed = Place(name, surfaces[shelf]).execute(scene)
        assert placed.ok, placed.reason
        assert scene.robot.held is None
        pos, orn = p.getBasePositionAndOrientation(scene.bodies[name], physicsClientId=scene.client)
        assert surfaces[shelf].contains(pos)
        # upright: it sits on the board, not tipped over
        assert abs(pos[2] - surfaces[shelf].lo[2] - seen_as_is(scene, name).half_extents[2]) < 0.01


def test_navigation_goes_around_the_table_without_touching_it(world):
    scene, surfaces = world
    robot = scene.robot
    robot.place_base(BasePose(0.2, -1.0, 0.0))
    goal = BasePose(2.2, 1.0, np.pi)   # the far side of the table
    res = Navigate(goal, "far side").execute(scene)
    assert res.ok, res.reason
    assert (robot.pose.x, robot.pose.y) == (goal.x, goal.y)


def test_navigation_into_furniture_fails_with_a_reason(world):
    scene, surfaces = world
    res = Navigate(BasePose(1.25, 0.0, 0.0), "inside the table").execute(scene)
    assert not res.ok and "no collision-free path" in res.reason


def test_a_slipping_grasp_is_reported_and_the_object_drops_back(world):
    scene, surfaces = world
    Navigate(surfaces["table"].approach, "table").execute(scene)
    res = Grasp("tea", surfaces["table"], seen_as_is(scene, "tea"), slip=True).execute(scene)
    assert not res.ok and "slipped" in res.reason
    assert scene.robot.held is None
    pos, _ = p.getBasePositionAndOrientation(scene.bodies["tea"], physicsClientId=scene.client)
    assert surfaces["table"].contains(pos, margin=0.05)


def test_free_space_avoids_what_perception_sees_and_a_full_board_has_none():
    board = Surface("s", BasePose(0, -1, np.pi / 2), (-0.4, 0.0, 0.3), (0.4, 0.4, 0.7))
    occupant = SeenObject("rice", (0.0, 0.12, 0.35), (0.05, 0.05, 0.05))
    x, y = free_spot(board, [occupant], (0.04, 0.04))
    assert abs(x) >= 0.05 + 0.04 + 0.02 - 1e-9 or abs(y - 0.12) >= 0.09
    wall = [SeenObject(f"o{i}", (-0.35 + 0.1 * i, 0.2, 0.35), (0.05, 0.2, 0.05)) for i in range(8)]
    assert free_spot(board, wall, (0.04, 0.04)) is None


def test_placing_on_a_full_shelf_fails_and_keeps_holding(world):
    scene, surfaces = world
    Navigate(surfaces["table"].approach, "table").execute(scene)
    assert Grasp("tea", surfaces["table"], seen_as_is(scene, "tea")).execute(scene).ok
    shelf = surfaces["shelf_1"]
    crowd = tuple(SeenObject(f"o{i}", (shelf.lo[0] + 0.05 + 0.1 * i, 1.5, 0.35), (0.05, 0.25, 0.05))
                  for i in range(9))
    res = Place("tea", shelf, crowd).execute(scene)
    assert not res.ok and "no free space" in res.reason
    assert scene.robot.held == scene.bodies["tea"]
