"""The written homes (synthetic, independent of our trees): their data and their experiment."""

import json

import pytest

from tidyplan.experiments.written_homes import SPLITS, written_cases


def test_both_halves_are_eighty_small_homes_of_their_own():
    halves = {s: written_cases(s) for s in SPLITS}
    assert {s: len(c) for s, c in halves.items()} == {"dev": 80, "test": 80}
    names = [c.name for cases in halves.values() for c in cases]
    assert len(set(names)) == 160  # no home in both halves
    # and no writer: a home's name starts with its writer's letter
    assert {n[0] for n in (c.name for c in halves["dev"])}.isdisjoint(c.name[0] for c in halves["test"])
    for case in halves["dev"] + halves["test"]:
        assert 2 <= len(case.arrangement) <= 6, case.name
        assert all(1 <= len(objs) <= 3 for objs in case.arrangement.values()), case.name
        assert 4 <= len(case.truth) <= 12, case.name
        placed = {o for objs in case.arrangement.values() for o in objs}
        assert not placed & set(case.truth), case.name
        assert all(rs and rs <= set(case.arrangement) for rs in case.truth.values()), case.name
    # the halves were written apart: no arrangement of one is in the other
    homes = {s: {frozenset((k, frozenset(v)) for k, v in c.arrangement.items()) for c in cases}
             for s, cases in halves.items()}
    assert not homes["dev"] & homes["test"]


def test_the_expected_calibration_error_weighs_each_bin_by_its_placements():
    from tidyplan.experiments.housekeep import expected_calibration_error

    rows = [["0.2-0.4", 10, 0.3, 0.5], ["0.8-1.0", 30, 0.9, 0.9]]  # 10 placements 0.2 under, 30 exact
    assert expected_calibration_error(rows) == pytest.approx(10 * 0.2 / 40)
    assert expected_calibration_error([]) != expected_calibration_error([])  # NaN with no rows


def test_an_unknown_half_is_named():
    with pytest.raises(ValueError, match="'val'"):
        written_cases("val")


def test_evaluate_written_homes_scores_ours_as_place_does(tmp_path, capsys):
    from tidyplan.cli import main
    from tidyplan.experiments.housekeep import OURS, default_experts, default_voters
    from tidyplan.preferences.experts.placement import place_objects

    assert main(["evaluate", "written-homes", "--out", str(tmp_path), "--quiet"]) == 0
    out = capsys.readouterr().out
    assert "Written homes (SYNTHETIC" in out and "held out" in out
    doc = json.loads((tmp_path / "written-homes.json").read_text())
    assert doc["synthetic"] is True and doc["paper_rows"]
    assert (tmp_path / "written-homes_accuracy.png").stat().st_size > 0
    # ours' test figure is what `tidyplan place`'s own function gives, home by home
    experts, voters = list(default_experts().values()), default_voters()
    right = total = 0
    for case in written_cases("test"):
        placed = place_objects(case.arrangement, list(case.truth), experts, container_voters=voters).assignment
        right += sum(placed[o] in rs for o, rs in case.truth.items())
        total += len(case.truth)
    assert doc["data"][OURS]["test"]["accuracy"] == pytest.approx(right / total)
    assert doc["data"][OURS]["test"]["n"] == total
    mf = doc["data"]["most-filled container"]
    assert doc["data"][OURS]["dev"]["accuracy"] > mf["dev"]["accuracy"]
    assert "SYNTHETIC data written for tidyplan by helper sessions" in out and doc["origin"].startswith("written")
    # each half's writers add up to the half
    writers = next(t for t in doc["tables"] if t["title"] == "Per writer")["rows"]
    for half in ("dev", "test"):
        mine = [r for r in writers if r[0] == half]
        assert len(mine) == 2 and sum(r[3] for r in mine) == doc["data"][OURS][half]["n"]
        assert sum(r[3] * r[4] for r in mine) / sum(r[3] for r in mine) == pytest.approx(doc["data"][OURS][half]["accuracy"])
    # the ECE is that of the calibration table printed
    from tidyplan.experiments.housekeep import expected_calibration_error

    table = next(t for t in doc["tables"] if t["title"].startswith("Calibration"))
    for half in ("dev", "test"):
        rows = [r[1:] for r in table["rows"] if r[0] == half]
        assert sum(r[1] for r in rows) == doc["data"][OURS][half]["n"]
        assert doc["data"]["ece"][half] == pytest.approx(expected_calibration_error(rows))
