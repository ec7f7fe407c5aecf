"""`tidyplan probe`: a new user answers the k-means probes (terminal, or a file), and gets her arrangement."""

import csv
import subprocess
import sys

import yaml

import tidyplan
from tidyplan.cli import main
from tidyplan.preferences import PreferenceModel
from tidyplan.preferences.probing import select_probes


from test_preferences_grouping import TASTES


def _truth(groups):
    where = {o: i for i, objs in enumerate(groups) for o in objs}
    return lambda a, b: 1.0 if where.get(a) == where.get(b) else 0.0


def test_the_questions_are_the_papers_kmeans_probes_and_answers_come_back_from_the_file(fitted_files, tmp_path):
    _, _, model_path, _ = fitted_files
    model = PreferenceModel.load(model_path)
    questions = tmp_path / "q.csv"
    assert main(["probe", "--model", str(model_path), "-P", "6", "--seed", "2", "--questions", str(questions)]) == 0
    rows = list(csv.DictReader(questions.open()))
    asked = [(r["object_a"], r["object_b"]) for r in rows]
    assert asked == select_probes(model, 6, list(model.pairs_), seed=2) == tidyplan.probe(model, 6, seed=2)
    assert all(r["rating"] == "" for r in rows)
    # a user who keeps things by one of the crowd's tastes answers them
    taste = TASTES["by use"]
    truth = _truth(taste)
    with questions.open("w") as fh:
        fh.write("object_a,object_b,rating\n" + "".join(f"{a},{b},{truth(a, b):g}\n" for a, b in asked))
    ratings, arrangement = tmp_path / "r.csv", tmp_path / "arr.yaml"
    assert main(["probe", "--model", str(model_path), "-P", "6", "--answers", str(questions), "--ratings", str(ratings),
                 "--arrangement", str(arrangement), "--containers", str(len(taste))]) == 0
    predicted = list(csv.DictReader(ratings.open()))
    n = len(model.objects_)
    assert len(predicted) == n * (n - 1) // 2
    assert sum(r["source"] == "answer" for r in predicted) == 6
    assert all(0.0 <= float(r["rating"]) <= 1.0 for r in predicted)
    placed = yaml.safe_load(arrangement.read_text())
    assert sorted(placed) == sorted(model.objects_)
    # six answers are enough to recover most of her arrangement: most same-group pairs share a container
    together = [placed[a] == placed[b] for g in taste for i, a in enumerate(g) for b in g[i + 1:]]
    assert sum(together) / len(together) >= 0.7


def test_the_terminal_asks_each_pair_and_takes_y_m_n(fitted_files, tmp_path):
    _, _, model_path, _ = fitted_files
    out = tmp_path / "arr.yaml"
    # answers typed at the prompt (piped here): an invalid reply is asked again, 's' skips, then stop with q
    typed = "y\nwhat\nn\ns\nm\nq\n"
    done = subprocess.run([sys.executable, "-m", "tidyplan", "probe", "--model", str(model_path), "-P", "5",
                           "--arrangement", str(out)], input=typed, capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stderr
    assert done.stderr.count("[1/5]") == 1 and done.stderr.count("[2/5]") == 2  # asked again after 'what'
    assert "please answer y, m, n, s or q (not 'what')" in done.stderr
    assert "fitted the user from 3 answers" in done.stderr
    assert yaml.safe_load(out.read_text())


def test_no_usable_answer_is_a_clear_error(fitted_files, tmp_path, capsys):
    _, _, model_path, _ = fitted_files
    empty = tmp_path / "a.csv"
    empty.write_text("object_a,object_b,rating\nsalt,pepper,\n")
    assert main(["probe", "--model", str(model_path), "--answers", str(empty)]) == 3
    assert "no answer on a pair the model knows" in capsys.readouterr().err
    assert main(["probe", "--model", str(model_path), "--objects", "salt,unicorn"]) == 4
