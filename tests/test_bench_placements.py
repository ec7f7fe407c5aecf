"""The placement bench runs the seeds it is told (held-out runs are one command: --seed0)."""

import json
import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "bench"))

import bench_placements  # noqa: E402


@pytest.mark.slow
def test_seed0_sets_the_first_episodes_seed_and_the_results_say_which_seeds_ran(tmp_path, capsys):
    rows, out = tmp_path / "rows.jsonl", tmp_path / "placements.json"
    assert bench_placements.main(["--scenarios", "groceries", "--episodes", "1", "--seed0", "121",
                                  "--rows", str(rows), "--out", str(out)]) == 0
    row = json.loads(rows.read_text().splitlines()[0])
    assert (row["scenario"], row["seed"], row["user"]) == ("groceries", 121, 0)
    assert json.loads(out.read_text())["seed0"] == 121
    assert "seeds 121-121" in capsys.readouterr().out
