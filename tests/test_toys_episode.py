"""The toys setting end to end: real pybullet, perception, preference engine, planner; toppling caught and undone."""

import pytest

from tidyplan.episode import EpisodeConfig, run_episode

pytestmark = pytest.mark.slow


def _placed_as_a_person_means(res, o) -> None:
    """`o` ended inside its planned box, upright (or lying as meant) and at rest by physics, and perception,
    which must see it, says the same."""
    checks = res.scores["per_object"][o]["checks"]
    assert checks["physics"]["ok"] and checks["physics"]["where"] == res.assignment[o], (o, checks)
    assert checks["perception"] is not None, (o, "perception did not see it", checks)
    assert checks["perception"]["ok"] and checks["perception"]["where"] == res.assignment[o], (o, checks)


def test_a_toys_episode_puts_every_toy_into_its_box_upright_by_physics_and_by_perception(tmp_path):
    # participant 0, seed 2: its large blue brick (0.12 x 0.06 x 0.06) used to end rolled a quarter about
    # its long axis and be set aside; standing or rolled, it has the same height and footprint
    cfg = EpisodeConfig(scenario="toys", user=0, seed=2, n_table=2, images=False, cache_dir=str(tmp_path))
    res = run_episode(cfg, progress=lambda msg: None)
    assert res.execution["ok"], res.execution["reason"]
    assert all(res.assignment[o].startswith("box_") for o in res.table_objects)
    assert res.execution["motion"]["plans"] > 0
    for o in res.table_objects:
        _placed_as_a_person_means(res, o)
    s = res.scores
    assert s["achieved_physics"] == s["n"] == s["achieved_seen"] == s["seen"] and s["toppled_physics"] == 0


def test_a_toppled_placement_is_detected_and_the_toy_stood_up_again(tmp_path):
    cfg = EpisodeConfig(scenario="toys", user=0, seed=4, n_table=2, images=False, cache_dir=str(tmp_path),
                        faults=(("robot figure", "topple"),))
    res = run_episode(cfg, progress=lambda msg: None)
    steps = res.execution["steps"]
    failed = [s for s in steps if not s["ok"]]
    assert failed and "not upright" in failed[0]["reason"]          # the check caught it
    assert res.execution["replans"] >= 1
    # recovery: picked up where it lay, stood up on the table, taken to its box again
    after = steps[steps.index(failed[0]) + 1:]
    assert ("pick", ["robot figure", res.assignment["robot figure"]]) in [(s["action"], s["args"]) for s in after]
    assert res.execution["ok"], res.execution["reason"]
    for o in res.table_objects:
        _placed_as_a_person_means(res, o)
