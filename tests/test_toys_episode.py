"""The toys setting end to end: real pybullet, perception, preference engine, planner; toppling caught."""

import pytest

from tidyplan.episode import EpisodeConfig, run_episode

pytestmark = pytest.mark.slow


def test_a_toys_episode_runs_end_to_end_into_boxes_and_both_judges_agree_where_perception_sees(tmp_path):
    # Measured 21:40 UTC: this episode's large blue brick ends rolled 90 deg about its long axis after
    # each top-grasp placement and is set aside (reported in notes/issue-14b.md); the other toy is placed.
    cfg = EpisodeConfig(scenario="toys", user=0, seed=2, n_table=2, images=False, cache_dir=str(tmp_path))
    res = run_episode(cfg, progress=lambda msg: None)
    assert all(res.assignment[o].startswith("box_") for o in res.table_objects)
    assert [s for s in res.execution["steps"] if s["action"] == "place"]
    assert res.execution["motion"]["plans"] > 0
    for o in res.table_objects:
        checks = res.scores["per_object"][o]["checks"]
        seen = checks["perception"]
        if seen is not None:
            assert seen["inside"] == checks["physics"]["inside"], checks
        else:
            assert "belief" in checks   # unseen: the belief is reported apart, never counted as seen
    assert res.scores["achieved_physics"] >= 1


def test_a_toppled_placement_is_detected_and_recovery_starts(tmp_path):
    cfg = EpisodeConfig(scenario="toys", user=0, seed=4, n_table=2, images=False, cache_dir=str(tmp_path),
                        faults=(("robot figure", "topple"),))
    res = run_episode(cfg, progress=lambda msg: None)
    failed = [s for s in res.execution["steps"] if not s["ok"]]
    assert failed and "not upright" in failed[0]["reason"]          # the check caught it
    assert res.execution["replans"] >= 1
    assert "checks" in res.scores["per_object"]["robot figure"]
