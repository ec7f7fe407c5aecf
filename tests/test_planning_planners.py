"""Every registered planner that is installed solves the same tidy problems, and each plan replays to the goal."""

import pytest

from planning_replay import reaches_goal
from tidyplan.planning import PLANNERS, Scene, build_problem, installed_planners, lower_bound, solve
from tidyplan.planning.synthetic import random_task

INSTALLED = installed_planners()

SMALL = {
    "paper's robot run": (
        Scene("table", ["table", "shelf_1", "shelf_2", "shelf_3"],
              {"coffee": "table", "rice": "table", "tea": "shelf_2", "pasta": "shelf_3"}),
        {"coffee": "shelf_2", "rice": "shelf_3"},
    ),
    "odd names, robot elsewhere": (
        Scene("Shelf 2", ["kitchen table", "Shelf 1", "Shelf 2"],
              {"olive oil": "kitchen table", "Café (ground)": "Shelf 2", "7-up": "Shelf 1"}),
        {"olive oil": "Shelf 1", "Café (ground)": "kitchen table", "7-up": "Shelf 2"},
    ),
    "synthetic 4 objects": random_task(4, 3, seed=3),
}


def test_the_registry_has_the_planners_the_issue_names():
    for name in ("fd", "pyperplan-lib", "pyperplan", "fast-downward", "fast-downward-opt"):
        assert name in PLANNERS
    assert {"fd", "pyperplan-lib"} <= set(INSTALLED)


@pytest.mark.parametrize("planner", INSTALLED)
@pytest.mark.parametrize("case", sorted(SMALL))
def test_every_installed_planner_plan_replays_to_the_goal(planner, case):
    scene, assignment = SMALL[case]
    plan = solve(build_problem(scene, assignment), planner=planner, timeout=60)
    assert plan.planner == planner
    assert reaches_goal(scene, assignment, plan.steps()), plan.steps()
    assert len(plan) >= lower_bound(scene, assignment)
    if PLANNERS[planner].optimal:
        assert len(plan) == lower_bound(scene, assignment)


@pytest.mark.parametrize("seed", range(6))
def test_the_lower_bound_is_what_an_optimal_planner_finds(seed):
    scene, assignment = random_task(3 + seed % 3, 2 + seed % 2, seed=seed, on_table=0.4)
    plan = solve(build_problem(scene, assignment), planner="fd", params={"alias": "seq-opt-lmcut"}, timeout=60)
    assert reaches_goal(scene, assignment, plan.steps())
    assert len(plan) == lower_bound(scene, assignment)


def test_pyperplan_search_and_heuristic_are_selectable():
    scene, assignment = SMALL["paper's robot run"]
    problem = build_problem(scene, assignment)
    for params in ({"search": "astar", "heuristic": "lmcut"}, {"search": "ehs", "heuristic": "hadd"},
                   {"search": "gbf", "heuristic": "hff", "preferred": "true"}, {"search": "bfs"}):
        plan = solve(problem, planner="pyperplan-lib", params=params, timeout=60)
        assert reaches_goal(scene, assignment, plan.steps()), params


def test_engine_parameters_pass_through_to_unified_planning():
    scene, assignment = SMALL["paper's robot run"]
    plan = solve(build_problem(scene, assignment), planner="pyperplan",
                 params={"search": "astar", "heuristic": "lmcut"}, timeout=60)
    assert len(plan) == lower_bound(scene, assignment)  # A* with an admissible heuristic is optimal


def test_a_user_planner_registers_and_runs(tmp_path):
    from tidyplan.planning import planners

    def greedy_by_hand(task):
        # A user's own planner: moves each misplaced object in turn (knows only this tiny problem).
        task.plan.write_text("(pick coffee table)\n(navigate table shelf_2)\n(place coffee shelf_2)\n")

    try:
        planners.register_planner("by-hand", function=greedy_by_hand, description="test planner")
        with pytest.raises(ValueError):
            planners.register_planner("by-hand", function=greedy_by_hand)
        scene = Scene("table", ["table", "shelf_2"], {"coffee": "table"})
        plan = solve(build_problem(scene, {"coffee": "shelf_2"}), planner="by-hand")
        assert plan.steps()[-1] == ("place", ("coffee", "shelf_2"))
    finally:
        PLANNERS.pop("by-hand", None)


def test_an_external_planner_runs_from_a_command_template():
    import shlex
    import sys

    scene, assignment = SMALL["synthetic 4 objects"]
    # Fast Downward's driver is a real external planner that follows the IPC plan-file convention.
    from tidyplan.planning.planners import _fd_driver

    template = f"cmd:{shlex.quote(sys.executable)} {shlex.quote(str(_fd_driver()))} --plan-file {{plan}} " \
               f"--alias lama-first {{domain}} {{problem}}"
    plan = solve(build_problem(scene, assignment), planner=template, timeout=60)
    assert reaches_goal(scene, assignment, plan.steps())
    # Without {plan} the planner writes `sas_plan` in its working directory, as Fast Downward does.
    template = f"cmd:{shlex.quote(sys.executable)} {shlex.quote(str(_fd_driver()))} --alias lama-first {{domain}} {{problem}}"
    plan = solve(build_problem(scene, assignment), planner=template, timeout=60)
    assert reaches_goal(scene, assignment, plan.steps())


def test_any_unified_planning_engine_by_name():
    scene, assignment = SMALL["paper's robot run"]
    plan = solve(build_problem(scene, assignment), planner="up:pyperplan-opt", timeout=60)
    assert len(plan) == lower_bound(scene, assignment)


def test_capacity_domain_respects_a_full_shelf():
    # shelf_1 holds two objects and is full; the assignment sends a third there and one of the two away.
    scene = Scene("table", ["table", "shelf_1", "shelf_2"],
                  {"jam": "shelf_1", "honey": "shelf_1", "coffee": "table"}, capacity={"shelf_1": 2, "shelf_2": 2})
    assignment = {"coffee": "shelf_1", "jam": "shelf_2"}
    for planner in ("fd", "pyperplan-lib"):
        plan = solve(build_problem(scene, assignment, domain="tidy-capacity"), planner=planner, timeout=60)
        steps = plan.steps()
        assert reaches_goal(scene, assignment, steps, capacity=scene.capacities), steps
        place_coffee = next(i for i, (a, args) in enumerate(steps)
                            if a.startswith("place") and args[:2] == ("coffee", "shelf_1"))
        first_pick_there = next(i for i, (a, args) in enumerate(steps) if a.startswith("pick") and args[1] == "shelf_1")
        assert first_pick_there < place_coffee  # room was made on the full shelf first
        assert {a for a, _ in plan.primitives()} <= {"navigate", "pick", "place"}
        assert all(len(args) == 2 for _, args in plan.primitives())
    # The plain domain ignores capacity and overfills, which is why the variant exists.
    plain = solve(build_problem(scene, {"coffee": "shelf_1"}), planner="fd")
    with pytest.raises(AssertionError, match="full"):
        reaches_goal(scene, {"coffee": "shelf_1"}, plain.steps(), capacity=scene.capacities)


def test_a_held_object_is_placed_first():
    scene = Scene("table", ["table", "shelf_1"], {"tea": "table"}, holding="coffee")
    plan = solve(build_problem(scene, {"coffee": "shelf_1", "tea": "shelf_1"}))
    assert plan.steps()[:2] == [("navigate", ("table", "shelf_1")), ("place", ("coffee", "shelf_1"))]


@pytest.mark.parametrize("n_objects, n_shelves", [(20, 3), (20, 6), (20, 12)])
def test_the_default_planner_stays_within_ten_percent_of_the_lower_bound(n_objects, n_shelves):
    scene, assignment = random_task(n_objects, n_shelves, seed=0)
    plan = solve(build_problem(scene, assignment), timeout=60)
    assert reaches_goal(scene, assignment, plan.steps())
    assert len(plan) <= 1.10 * lower_bound(scene, assignment)


@pytest.mark.slow
@pytest.mark.parametrize("n_objects, n_shelves", [(40, 3), (40, 6), (40, 12), (80, 3), (80, 6), (80, 12)])
def test_the_default_planner_stays_within_ten_percent_at_40_and_80_objects(n_objects, n_shelves):
    scene, assignment = random_task(n_objects, n_shelves, seed=0)
    plan = solve(build_problem(scene, assignment), timeout=120)
    assert reaches_goal(scene, assignment, plan.steps())
    assert len(plan) <= 1.10 * lower_bound(scene, assignment)
