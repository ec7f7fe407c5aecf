"""No step of the robot runs unbounded: CPU budgets on skills and steps, a cap on re-plans (real pybullet)."""

import json
import math
import time

import pybullet as p
import pytest

from robot_world import small_world
from tidyplan.cli import main
from tidyplan.episode import EpisodeConfig
from tidyplan.errors import InputError
from tidyplan.sim.budget import Budget, BudgetExceeded
from tidyplan.sim.primitives import Grasp, Navigate, SeenObject


def test_a_budget_trips_only_while_it_runs_and_the_earlier_deadline_wins():
    budget = Budget()
    budget.check()                                   # not running: never trips
    assert budget.remaining() == math.inf
    with budget.running(30.0, "outer step"):
        with budget.running(0.0, "inner skill"):
            with pytest.raises(BudgetExceeded, match="the inner skill ran past its budget of 0 CPU s"):
                budget.check()
        budget.check()                               # the outer one still has time
        with budget.running(100.0, "longer"):        # a later deadline does not extend the outer one
            assert budget.remaining() <= 30.0
    assert budget.remaining() == math.inf


def test_a_skill_past_its_budget_stops_at_once_planning_included():
    cid, scene, surfaces = small_world()
    scene.plan_arm_motion(timeout=30.0, seed=1)      # a long planning timeout the budget must cut short
    try:
        robot = scene.robot
        lo, hi = p.getAABB(scene.bodies["tea"], physicsClientId=cid)
        seen = SeenObject("tea", tuple((a + b) / 2 for a, b in zip(lo, hi)), tuple((b - a) / 2 for a, b in zip(lo, hi)))
        assert Navigate(surfaces["table"].approach, "table").execute(scene).ok
        t0 = time.process_time()
        with robot.budget.running(0.02, "pick step"):
            with pytest.raises(BudgetExceeded, match="the pick step ran past its budget of 0.02 CPU s"):
                Grasp("tea", surfaces["table"], seen).execute(scene)
        assert time.process_time() - t0 < 1.0      # stopped near the budget, not at the end of the skill
        goal = robot.arm_joints() + 0.3
        with robot.budget.running(0.0, "place step"):
            with pytest.raises(BudgetExceeded, match="place step"):
                scene.motion.plan(goal, purpose="a move")
        assert scene.motion.records[-1].reason == "the step's budget ran out while planning"
        assert time.process_time() - t0 < 1.5
        # no budget running: the same skill runs to its end again
        robot.release()
        assert Grasp("tea", surfaces["table"], seen).execute(scene).ok
    finally:
        p.disconnect(cid)


def test_the_step_budget_must_be_a_positive_number():
    for bad in (0, -1.0, math.inf, True, "10"):
        with pytest.raises(InputError, match="step_budget"):
            EpisodeConfig(step_budget=bad)


FULL_BOX_ROOM = """\
seed: 3
furniture:
  - box: toy box
    at: [-2.2, 0.0]
    facing: +x
    size: [0.3, 0.3]
    height: 0.2
  - table: table
    at: [0.0, -1.6]
    facing: +y
    size: [1.0, 0.6]
    height: 0.72
objects:
  ball: toy box
  Ball 2: {on: toy box, like: ball}
  Ball 3: {on: toy box, like: ball}
  Ball 4: {on: toy box, like: ball}
  teddy bear: table
"""


def test_an_object_in_hand_whose_box_is_full_is_set_aside_on_the_table_and_the_run_ends(tmp_path, capsys):
    # The runaway of toys participant 4, seed 119: the place of a held object kept failing ("no free
    # space") and, held, it was never set aside, so the executor re-planned forever. Four balls fill this
    # box's floor and none can carry a teddy bear on top.
    room = tmp_path / "room.yaml"
    room.write_text(FULL_BOX_ROOM)
    out = tmp_path / "run"
    code = main(["episode", "--scene", str(room), "--out", str(out), "--no-images", "--cache", str(tmp_path / "cache")])
    capsys.readouterr()
    report = json.loads((out / "report.json").read_text())
    execution = report["execution"]
    assert code == 32 and "teddy bear" in execution["set_aside"]
    assert "no free space in toy box" in execution["set_aside"]["teddy bear"]
    last = execution["steps"][-1]
    assert (last["action"], last["args"], last["ok"]) == ("place", ["teddy bear", "table"], True)  # put down
    assert report["final"]["teddy bear"] == "table" and execution["replans"] <= 4
