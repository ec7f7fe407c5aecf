"""Ratings: survey CSV in and out, arrangement files as the paper's 0/1 probes, and every promised error."""

import numpy as np
import pytest

from tidyplan.errors import InputError, UnknownObjectError
from tidyplan.preferences import (
    Ratings,
    pair_key,
    probes_from_arrangement,
    read_arrangement,
    read_pairs_csv,
)

SURVEY = """user,object_a,object_b,rating
alice,salt,pepper,yes
alice,pasta,rice,1
alice,"olive oil, extra virgin",vinegar,maybe
bob,pepper,salt,no
bob,rice,pasta,0.5

bob,tea,coffee,0
"""


def write(tmp_path, name, text):
    path = tmp_path / name
    path.write_text(text)
    return str(path)


def test_survey_csv_reads_words_numbers_quoting_and_pair_order(tmp_path):
    ratings = Ratings.from_csv(write(tmp_path, "survey.csv", SURVEY))
    assert len(ratings) == 6
    assert ratings.users == ["alice", "bob"]
    # (pepper, salt) and (salt, pepper) are one pair; the comma inside the quoted name survives.
    assert ratings.user_ratings("alice") == {
        ("pepper", "salt"): 1.0, ("pasta", "rice"): 1.0, ("olive oil, extra virgin", "vinegar"): 0.5}
    assert ratings.user_ratings("bob") == {("pepper", "salt"): 0.0, ("pasta", "rice"): 0.5,
                                           ("coffee", "tea"): 0.0}
    assert len(ratings.pairs) == 4
    assert "olive oil, extra virgin" in ratings.objects
    csr = ratings.to_csr()
    assert csr.shape == (4, 2) and csr.nnz == 6
    assert csr[ratings.pair_index[("pepper", "salt")], ratings.user_index["alice"]] == 1.0


def test_csv_round_trip_keeps_every_rating(tmp_path):
    ratings = Ratings.from_csv(write(tmp_path, "survey.csv", SURVEY))
    out = tmp_path / "out.csv"
    ratings.to_csv(out)
    again = Ratings.from_csv(out)
    assert sorted(again.records()) == sorted(ratings.records())
    assert out.read_text().splitlines()[0] == "user,object_a,object_b,rating"


@pytest.mark.parametrize("body, line, needle", [
    ("alice,salt,pepper,perhaps\n", 2, "unknown rating 'perhaps'"),
    ("alice,salt,pepper,0.7\n", 2, "unknown rating '0.7'"),
    ("alice,salt,pepper,1\nalice,salt,salt,1\n", 3, "pair of an object with itself: 'salt'"),
    ("alice,salt,pepper,1\nalice,pepper,salt,0\n", 3, "user 'alice' rates pair ('pepper', 'salt') twice with "
                                                      "two values: 1 (line 2) and 0"),
    ("alice,salt,pepper\n", 2, "expected 4 fields"),
    ("alice,,pepper,1\n", 2, "empty object name"),
])
def test_bad_rows_name_file_line_and_value(tmp_path, body, line, needle):
    path = write(tmp_path, "bad.csv", "user,object_a,object_b,rating\n" + body)
    with pytest.raises(InputError) as exc:
        Ratings.from_csv(path)
    assert str(exc.value).startswith(f"{path}:{line}: ")
    assert needle in str(exc.value)
    assert exc.value.exit_code == 3


def test_empty_and_headerless_files_are_refused(tmp_path):
    empty = write(tmp_path, "empty.csv", "\n\n")
    with pytest.raises(InputError, match=r"empty\.csv: empty file"):
        Ratings.from_csv(empty)
    headerless = write(tmp_path, "noheader.csv", "alice,salt,pepper,1\n")
    with pytest.raises(InputError, match=r"noheader\.csv:1: expected the header user,object_a,object_b,rating, "
                                         r"got 'alice,salt,pepper,1'"):
        Ratings.from_csv(headerless)
    only_header = write(tmp_path, "header.csv", "user,object_a,object_b,rating\n")
    with pytest.raises(InputError, match="no ratings"):
        Ratings.from_csv(only_header)
    with pytest.raises(InputError, match="no such file"):
        Ratings.from_csv(tmp_path / "missing.csv")


def test_repeated_identical_rating_is_kept_once_not_an_error():
    ratings = Ratings.from_records([("a", "x", "y", 1), ("a", "y", "x", "yes"), ("b", "x", "y", 0)])
    assert len(ratings) == 2


def test_pair_key_is_order_free_and_refuses_self_pairs():
    assert pair_key("salt", "pepper") == pair_key("pepper", "salt") == ("pepper", "salt")
    with pytest.raises(InputError, match="itself"):
        pair_key("salt", "salt")


def test_with_user_adds_a_column_and_replaces_reobserved_pairs():
    ratings = Ratings.from_records([("a", "x", "y", 1), ("a", "x", "z", 0), ("b", "y", "z", 0.5)])
    grown = ratings.with_user("c", {("y", "x"): 0, ("w", "x"): 1})
    assert grown.users == ["a", "b", "c"] and len(grown) == 5 and len(ratings) == 3  # original untouched
    assert grown.user_ratings("c") == {("x", "y"): 0.0, ("w", "x"): 1.0}
    updated = grown.with_user("a", {("x", "y"): 0.5})
    assert updated.user_ratings("a") == {("x", "y"): 0.5, ("x", "z"): 0.0}
    assert len(updated) == 5
    with pytest.raises(UnknownObjectError):
        ratings.user_ratings("nobody")


def test_subset_users_drops_pairs_only_others_rated():
    ratings = Ratings.from_records([("a", "x", "y", 1), ("b", "x", "z", 0), ("c", "y", "z", 0.5), ("c", "x", "y", 0)])
    sub = ratings.subset_users(["c", "a"])
    assert sub.users == ["c", "a"]
    assert set(sub.pairs) == {("x", "y"), ("y", "z")}
    assert sub.user_ratings("c") == {("y", "z"): 0.5, ("x", "y"): 0.0}
    assert sub.user_ratings("a") == {("x", "y"): 1.0}


ARRANGEMENT = """# a user's shelves
shelf_1: [salt, pepper, spices]
shelf_2:
  - pasta
  - rice
shelf_3: []
shelf_4:
"""


def test_arrangement_becomes_the_papers_probe_ratings(tmp_path):
    arrangement = read_arrangement(write(tmp_path, "arr.yaml", ARRANGEMENT))
    assert arrangement == {"shelf_1": ["salt", "pepper", "spices"], "shelf_2": ["pasta", "rice"],
                           "shelf_3": [], "shelf_4": []}
    probes = probes_from_arrangement(arrangement)
    assert len(probes) == 10  # all pairs of the 5 objects
    assert probes[pair_key("salt", "pepper")] == 1.0 and probes[pair_key("rice", "pasta")] == 1.0
    assert probes[pair_key("salt", "rice")] == 0.0 and probes[pair_key("spices", "pasta")] == 0.0
    assert sum(probes.values()) == 4  # 3 pairs on shelf_1, 1 on shelf_2


def test_object_in_two_containers_names_both(tmp_path):
    path = write(tmp_path, "arr.yaml", "shelf_1: [salt, pepper]\nshelf_2:\n  - rice\n  - salt\n")
    with pytest.raises(InputError) as exc:
        read_arrangement(path)
    assert str(exc.value) == (f"{path}:4: object 'salt' is in two containers: 'shelf_1' (line 1) and 'shelf_2'")
    with pytest.raises(InputError, match="two containers"):
        probes_from_arrangement({"a": ["salt"], "b": ["salt"]})


def test_yaml_words_stay_object_names(tmp_path):
    # YAML 1.1 would read `no` and `on` as booleans; an arrangement keeps them as names.
    arrangement = read_arrangement(write(tmp_path, "arr.yaml", "box: [no, on, 1]\n"))
    assert arrangement == {"box": ["no", "on", "1"]}


@pytest.mark.parametrize("text, needle", [
    ("", "empty arrangement file"),
    ("- salt\n- pepper\n", "expected a mapping"),
    ("shelf_1: salt\n", "expected a list of objects"),
    ("shelf_1: [salt\n", "not valid YAML"),
])
def test_bad_arrangements_are_refused(tmp_path, text, needle):
    with pytest.raises(InputError, match=needle):
        read_arrangement(write(tmp_path, "bad.yaml", text))


def test_pairs_csv_with_and_without_ratings(tmp_path):
    probes = read_pairs_csv(write(tmp_path, "p.csv", "object_a,object_b,rating\nsalt,pepper,yes\nrice,pasta,0\n"),
                            with_rating=True)
    assert probes == {("pepper", "salt"): 1.0, ("pasta", "rice"): 0.0}
    pairs = read_pairs_csv(write(tmp_path, "q.csv", "salt,pepper\ntea,coffee\n"), with_rating=False)
    assert list(pairs) == [("pepper", "salt"), ("coffee", "tea")]
    with pytest.raises(InputError, match=r"r\.csv:2: missing rating"):
        read_pairs_csv(write(tmp_path, "r.csv", "salt,pepper,1\ntea,coffee\n"), with_rating=True)


def test_ratings_arrays_are_consistent():
    ratings = Ratings.from_records([("a", "x", "y", 1), ("b", "x", "z", 0), ("a", "y", "z", "maybe")])
    assert ratings.shape == (3, 2)
    np.testing.assert_array_equal(np.sort(ratings.values), [0.0, 0.5, 1.0])
    assert ratings.rows.dtype == np.int64 and ratings.cols.max() == 1


def test_spreadsheet_csv_with_byte_order_mark_reads(tmp_path):
    path = tmp_path / "excel.csv"
    path.write_bytes("\ufeffuser,object_a,object_b,rating\r\nann,salt,pepper,yes\r\n".encode("utf-8"))
    assert Ratings.from_csv(path).user_ratings("ann") == {("pepper", "salt"): 1.0}


def test_to_csv_refuses_ratings_it_could_not_read_back(tmp_path):
    ratings = Ratings(pairs=[("a", "b")], users=["u"], rows=[0], cols=[0], values=[0.7])
    with pytest.raises(InputError, match="is not 0, 0.5 or 1"):
        ratings.to_csv(tmp_path / "x.csv")
    assert not (tmp_path / "x.csv").exists()
