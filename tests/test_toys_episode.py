"""The toys setting end to end: real pybullet, perception, preference engine, planner; toppling caught."""

import pytest

from tidyplan.episode import EpisodeConfig, run_episode

pytestmark = pytest.mark.slow


def test_a_toys_episode_puts_the_table_toys_upright_into_their_boxes(tmp_path):
    cfg = EpisodeConfig(scenario="toys", user=0, seed=2, n_table=2, images=False, cache_dir=str(tmp_path))
    res = run_episode(cfg, progress=lambda msg: None)
    assert res.execution["ok"], res.execution["reason"]
    assert all(res.assignment[o].startswith("box_") for o in res.table_objects)
    for o in res.table_objects:
        checks = res.scores["per_object"][o]["checks"]
        assert checks["physics"]["ok"], checks
        assert checks["perception"] is None or checks["perception"]["ok"], checks
    grasps = [s for s in res.execution["steps"] if s["action"] == "pick"]
    assert grasps and res.execution["motion"]["plans"] > 0


def test_a_toppled_placement_is_detected_and_set_upright_again(tmp_path):
    cfg = EpisodeConfig(scenario="toys", user=0, seed=4, n_table=2, images=False, cache_dir=str(tmp_path),
                        faults=(("robot figure", "topple"),))
    res = run_episode(cfg, progress=lambda msg: None)
    failed = [s for s in res.execution["steps"] if not s["ok"]]
    assert failed and "not upright" in failed[0]["reason"]          # the check caught it
    assert res.execution["replans"] >= 1
    fig = res.scores["per_object"]["robot figure"]["checks"]
    assert fig["physics"]["ok"], fig                                  # and it ended upright in its box
