"""The learned container choice reads each home for what it follows: names, categories or sizes."""

import json

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from tidyplan.errors import InputError
from tidyplan.preferences.experts.choice import ContainerChooser, Prior, fit_prior, fit_weights, softmax
from tidyplan.preferences.experts.placement import PAPER_SETTINGS, place_new_objects, place_objects
from tidyplan.preferences.experts.registry import make_expert, resolve_experts


@pytest.fixture(scope="module")
def household():
    return resolve_experts(["household"])


def test_the_fit_recovers_the_weights_that_generated_the_choices():
    rng = np.random.default_rng(0)
    true = np.array([2.0, -1.0, 0.5])
    X = rng.normal(size=(3000, 4, 3))
    choice = np.array([rng.choice(4, p=p) for p in softmax(X @ true)])
    Y = np.eye(4, dtype=bool)[choice]
    w = fit_weights(X, Y, np.zeros(3), strength=1e-3)
    assert np.allclose(w, true, atol=0.15)
    # a strong prior keeps the weights where the prior puts them
    assert np.allclose(fit_weights(X[:5], Y[:5], np.array([9.0, 9.0, 9.0]), strength=1e6), 9.0, atol=1e-2)


def test_a_home_sorted_by_category_places_new_things_by_category(household):
    arrangement = {"fridge": ["milk", "cheese", "butter", "yogurt"], "pantry": ["pasta", "rice", "flour", "cereal"],
                   "tool box": ["hammer", "screwdriver", "wrench"]}
    placed = place_objects(arrangement, ["ham", "oatmeal", "pliers"], household)
    assert placed.assignment == {"ham": "fridge", "oatmeal": "pantry", "pliers": "tool box"}
    assert all(placed.source[o] == "experts" and 1 / 3 < placed.confidence[o] <= 1 for o in placed.assignment)
    assert abs(sum(placed.scores["ham"].values()) - 1) < 1e-9


def test_a_home_where_everything_new_goes_to_the_biggest_box_learns_to_trust_sizes():
    # no expert at all: the containers' sizes are the only vote, and the fullest one wins
    arrangement = {"big bin": [f"thing {i}" for i in range(9)], "small bin": ["thing 9"], "tiny bin": ["thing 10"]}
    chooser = ContainerChooser(Prior({}, 1.0)).fit(arrangement, [], ["thing 11"])
    p = chooser.probabilities("thing 11")
    assert max(p, key=p.get) == "big bin" and chooser.weights_[-1] > 0
    assert chooser.n_examples_ == 9  # the single-object bins teach nothing when left out


def test_fit_returns_self_and_explains_every_voter(household):
    chooser = ContainerChooser().fit({"fridge": ["milk", "cheese"], "shelf": ["book", "novel"]}, household, ["jam"])
    assert isinstance(chooser, ContainerChooser) and np.all(np.isfinite(chooser.weights_))
    votes = chooser.explain("jam")
    assert set(votes) == {e.name for e in household} | {"size"}
    assert set(votes["embedding"]["votes"]) == {"fridge", "shelf"}


def test_the_paper_method_is_the_papers_mixture_exactly(household):
    arrangement = {"fridge": ["milk", "cheese"], "pantry": ["pasta", "cereal"]}
    ours = place_objects(arrangement, ["yogurt", "rice"], household, method="paper")
    paper = place_new_objects(arrangement, ["yogurt", "rice"], household, **PAPER_SETTINGS)
    assert ours.assignment == paper.assignment and ours.scores == paper.scores


def test_bad_methods_and_thresholds_are_named(household):
    with pytest.raises(InputError, match="unknown placement method 'magic'"):
        place_objects({"a": ["milk"]}, ["jam"], household, method="magic")
    with pytest.raises(InputError, match="minimum confidence"):
        place_objects({"a": ["milk"]}, ["jam"], household, min_confidence=1.5)
    with pytest.raises(InputError, match="no containers"):
        place_objects({}, ["jam"], household)


def test_a_prior_round_trips_and_a_broken_one_is_named(tmp_path, household):
    homes = [({"fridge": ["milk", "cheese"], "shelf": ["book", "novel"]}, None, household)]
    prior = fit_prior(homes, ridge=1.0, strength=2.0, note="test")
    path = tmp_path / "prior.json"
    prior.save(path)
    assert Prior.load(path) == prior
    path.write_text(json.dumps({"weights": {"size": "NaN"}}))
    with pytest.raises(InputError, match="prior.json"):
        Prior.load(path)
    path.write_text("[1, 2")
    with pytest.raises(InputError, match=r"prior.json:1: placement prior is not valid JSON"):
        Prior.load(path)


def test_the_shipped_prior_loads_and_weighs_the_default_experts(household):
    from tidyplan.preferences.experts.choice import default_prior

    prior = default_prior()
    assert prior.weights["size"] > 0
    assert all(any(k.startswith(e.name + ".") for k in prior.weights) for e in household)


def test_a_home_sorted_by_material_or_size_is_read_as_such(household):
    # "plastic fork" is a fork like "metal fork", but this home keeps things by what they are made of
    arrangement = {"bin A": ["plastic cup", "plastic bottle", "plastic spoon", "plastic plate"],
                   "bin B": ["metal can", "metal fork", "metal tray", "metal bowl"],
                   "bin C": ["wooden spoon", "wooden block", "wooden bowl", "wooden box"]}
    placed = place_objects(arrangement, ["plastic fork", "metal cup", "wooden tray"], household)
    assert placed.assignment == {"plastic fork": "bin A", "metal cup": "bin B", "wooden tray": "bin C"}
    by_size = {"box 1": ["small ball", "small car", "small doll"], "box 2": ["large ball", "large truck", "large bear"]}
    assert place_objects(by_size, ["small truck", "large doll"], household).assignment == {
        "small truck": "box 1", "large doll": "box 2"}


def test_the_episode_places_objects_nobody_rated_through_the_learned_choice():
    from tidyplan.episode import place_unrated, provenance
    from tidyplan.preferences import PreferenceModel, Ratings

    records = []
    for u in range(12):  # a crowd that keeps baking things apart from drinks; nobody rated cake mix
        records += [(f"u{u}", "flour", "sugar", 1), (f"u{u}", "coffee", "tea", 1), (f"u{u}", "flour", "tea", 0),
                    (f"u{u}", "sugar", "coffee", 0), (f"u{u}", "flour", "coffee", 0), (f"u{u}", "sugar", "tea", 0)]
    model = PreferenceModel(seed=0).fit(Ratings.from_records(records))
    shelves = ["shelf_1", "shelf_2", "shelf_3"]
    observed = {"shelf_1": ["flour"], "shelf_2": ["tea"]}
    placed = place_unrated(model, resolve_experts(["groceries"]), observed, shelves, ["sugar", "cake mix"])
    assert list(placed.assignment) == ["cake mix"] and placed.assignment["cake mix"] == "shelf_1"
    why = provenance({"sugar": "shelf_1", "cake mix": "shelf_1"}, placed)
    assert why["sugar"]["source"] == "collaborative model" and why["sugar"]["confidence"] is None
    assert why["cake mix"]["source"] == "experts" and 1 / 3 < why["cake mix"]["confidence"] <= 1
    assert place_unrated(model, resolve_experts(["groceries"]), observed, shelves, ["sugar"]) is None


def test_a_weight_with_its_own_huge_penalty_stays_at_the_prior():
    rng = np.random.default_rng(1)
    true = np.array([2.0, -1.0])
    X = rng.normal(size=(2000, 3, 2))
    Y = np.eye(3, dtype=bool)[[rng.choice(3, p=p) for p in softmax(X @ true)]]
    w = fit_weights(X, Y, np.array([0.0, 5.0]), strength=np.array([1e-3, 1e9]))
    assert abs(w[1] - 5.0) < 1e-4 and abs(w[0] - 2.0) > 0.05  # the free one moves, not to the truth
    assert np.isfinite(w).all()


class _Sorter:
    """A voter that knows one attribute: rho = 1 for objects whose first word matches, else 0."""

    def __init__(self, name, word_index):
        self.name, self.i = name, word_index

    def ground(self, obj):
        from tidyplan.preferences.experts.expert import Grounding

        return Grounding(obj, (0,), obj, "test")

    def similarity_matrix(self, objects, needed=None):
        keys = [o.split()[self.i] if len(o.split()) > self.i else o for o in objects]
        return np.array([[float(a == b) for b in keys] for a in keys])


def test_a_home_scales_the_voter_it_follows_as_a_whole():
    # both voters start equal in the prior; this home sorts by colour (first word), not by kind (second)
    colour, kind = _Sorter("colour", 0), _Sorter("kind", 1)
    arrangement = {"box A": ["red ball", "red car", "red doll"], "box B": ["blue ball", "blue car", "blue doll"]}
    weights = {f"{v}.{f}": 1.0 for v in ("colour", "kind") for f in ("mean", "max", "name", "knn")}
    frozen = Prior(weights, strength=1e6)
    scaled = Prior(weights, strength=1e6, scale_strength=1.0)
    assert ContainerChooser(frozen).fit(arrangement, [colour, kind]).fitted_weights_[:4] == pytest.approx(1.0, abs=1e-3)
    chooser = ContainerChooser(scaled).fit(arrangement, [colour, kind], ["red truck"])
    w = dict(zip(chooser.feature_names_, chooser.fitted_weights_))
    assert w["colour.mean"] > 1.1 and w["kind.mean"] < 1.0
    assert w["colour.mean"] == pytest.approx(w["colour.max"])  # one scale for the whole voter
    p = chooser.probabilities("red truck")
    assert max(p, key=p.get) == "box A"


def test_a_big_home_moves_its_weights_no_further_than_its_per_example_penalty_allows():
    arrangement = {"big bin": [f"thing {i}" for i in range(30)], "small bin": ["thing 30", "thing 31"]}
    loose = ContainerChooser(Prior({}, 1.0)).fit(arrangement, [])
    held = ContainerChooser(Prior({}, 1.0, per_example=10.0)).fit(arrangement, [])
    assert held.prior.ridge(held.n_examples_) == 1.0 + 10.0 * 32
    assert 0 < held.fitted_weights_[-1] < loose.fitted_weights_[-1] / 5


def test_a_heavier_home_pulls_the_prior_towards_what_it_shows():
    by_size = ({"big bin": [f"thing {i}" for i in range(8)], "small bin": ["thing 8", "thing 9"]}, None, [])
    against = ({"big bin": [f"item {i}" for i in range(8)], "small bin": ["item 8", "item 9", "item 10", "item 11"]},
               {f"item {i}": ("small bin",) for i in range(8)}, [])
    light = fit_prior([by_size + (1.0,), against + (1.0,)]).weights["size"]
    heavy = fit_prior([by_size + (10.0,), against + (1.0,)]).weights["size"]
    assert heavy > light


def test_a_prior_keeps_its_penalties_through_a_file(tmp_path):
    prior = Prior({"size": 1.0}, 30.0, "note", per_example=2.0, scale_strength=1.0)
    path = tmp_path / "prior.json"
    prior.save(path)
    assert Prior.load(path) == prior
    path.write_text(json.dumps({"weights": {"size": 1.0}, "scale_strength": -1}))
    with pytest.raises(InputError, match="scale_strength"):
        Prior.load(path)
    path.write_text(json.dumps({"weights": {"size": 1.0}, "per_example": "lots"}))
    with pytest.raises(InputError, match="prior.json"):
        Prior.load(path)


class _Stretched:
    """Another expert's similarities stretched about 0.5 by `factor` (a voter whose votes vary more)."""

    def __init__(self, expert, factor, name):
        self.expert, self.factor, self.name = expert, factor, name

    def ground(self, obj):
        return self.expert.ground(obj)

    def similarity_matrix(self, objects, needed=None):
        return 0.5 + self.factor * (self.expert.similarity_matrix(objects) - 0.5)


def test_each_voter_is_scaled_by_its_spread_relative_to_the_reference(household):
    from tidyplan.preferences.experts.choice import PER_EXPERT, Votes, vote_spreads

    embedding = next(e for e in household if e.name == "embedding")
    wide = _Stretched(embedding, 3.0, "wide")
    homes = [({"fridge": ["milk", "cheese", "butter"], "shelf": ["book", "novel", "atlas"], "tool box": ["hammer", "saw"]},
              None, [embedding, wide])]
    spreads = vote_spreads([homes], reference="embedding")
    assert spreads["embedding"] == 1.0 and spreads["wide"] == pytest.approx(3.0)
    assert vote_spreads([homes], reference="wordnet") == {}  # a reference that is not there scales nothing
    arrangement = homes[0][0]
    plain = Votes(arrangement, ["jam"], [embedding, wide]).features(["jam"])
    scaled = Votes(arrangement, ["jam"], [embedding, wide], spreads).features(["jam"])
    # after the division the two voters' similarity votes (mean, max, name) are the same; the soft
    # nearest-neighbour count is no linear function of them; the size vote is nobody's and stays
    P = len(PER_EXPERT)
    assert np.allclose(scaled[..., :3], scaled[..., P:P + 3]) and np.allclose(scaled[..., :P], plain[..., :P])
    assert np.allclose(scaled[..., P:2 * P], plain[..., P:2 * P] / 3.0)
    assert np.allclose(scaled[..., -1], plain[..., -1])
    prior = fit_prior(homes, spreads=spreads)
    assert prior.spreads == spreads


def test_a_prior_keeps_its_spreads_and_a_bad_spread_is_named(tmp_path):
    path = tmp_path / "prior.json"
    prior = Prior({"size": 0.5, "embedding.mean": 1.0}, 2.0, "test", spreads={"embedding": 0.34})
    prior.save(path)
    assert Prior.load(path) == prior
    for bad in (0, -1, "NaN"):
        path.write_text(json.dumps({"weights": {"size": 1.0}, "spreads": {"embedding": bad}}))
        with pytest.raises(InputError, match=r"prior.json.*spreads must be finite and > 0.*embedding"):
            Prior.load(path)
    path.write_text(json.dumps({"weights": {"size": 1.0}, "spreads": [1, 2]}))
    with pytest.raises(InputError, match="prior.json.*not a placement prior"):
        Prior.load(path)


def test_the_temperature_undoes_over_and_under_confidence():
    from tidyplan.preferences.experts.choice import fit_temperature

    rng = np.random.default_rng(3)
    Z = rng.normal(size=(4000, 4)) * 2.0
    Y = np.eye(4, dtype=bool)[[rng.choice(4, p=p) for p in softmax(Z)]]
    assert fit_temperature(Z, Y) == pytest.approx(1.0, rel=0.1)
    assert fit_temperature(Z * 2.0, Y) == pytest.approx(2.0, rel=0.1)  # logits twice too sure
    assert fit_temperature(Z / 2.0, Y) == pytest.approx(0.5, rel=0.1)  # half as sure as they should be
    assert fit_temperature(Z[:2] * 2.0, Y[:2]) == 1.0  # two examples say nothing


def test_the_temperature_moves_the_confidence_not_the_placement(household):
    arrangement = {"fridge": ["milk", "cheese", "butter", "yogurt"], "pantry": ["pasta", "rice", "flour", "cereal"],
                   "tool box": ["hammer", "screwdriver", "wrench", "saw"]}
    new = ["ham", "oatmeal", "pliers", "cream"]
    chooser = ContainerChooser().fit(arrangement, household, new)
    fitted = {o: chooser.probabilities(o) for o in new}
    t, chooser.temperature_ = chooser.temperature_, 1.0
    plain = {o: chooser.probabilities(o) for o in new}
    assert t != 1.0
    for o in new:
        assert max(fitted[o], key=fitted[o].get) == max(plain[o], key=plain[o].get)
        assert (max(fitted[o].values()) > max(plain[o].values())) == (t < 1.0)
    placed = place_objects(arrangement, ["ham"], household)
    assert placed.temperature == pytest.approx(t)
    from tidyplan.cli.place import explain

    assert f"divided by {t:.2f}, this home's temperature" in explain(placed, "ham")


def test_a_home_of_kinds_in_unnamed_boxes_follows_the_objects_not_the_biggest_box():
    # the prior, learned mostly on Housekeep's rooms, sends all of this to the big box; the home's own
    # examples say that each box is one kind of thing, and the embedding alone follows them
    embedding = resolve_experts(["embedding"])
    arrangement = {"box a": ["spoon", "plate", "bowl", "cup", "frying pan", "kettle", "ladle", "colander"],
                   "box b": ["hammer", "screwdriver"], "box c": ["sock", "shirt"], "box d": ["novel", "atlas"]}
    new = {"pliers": "box b", "wrench": "box b", "jacket": "box c", "scarf": "box c", "dictionary": "box d",
           "fork": "box a"}
    placed = place_objects(arrangement, list(new), embedding)
    assert placed.assignment == new
    # names that say nothing: the embedding's centroid vote without its name fit leads
    assert max(placed.starts, key=placed.starts.get) == "embedding alone (centroid only)"
    assert sum(placed.starts.values()) == pytest.approx(1.0)
    from tidyplan.cli.place import explain

    assert "% embedding alone (centroid only)" in explain(placed, "pliers")


def test_the_starts_are_weighed_by_the_leave_one_out_fit_and_tiny_homes_take_them_equally():
    from tidyplan.preferences.experts.choice import FROM_PRIOR, mix_starts

    names = ["embedding.mean", "embedding.max", "embedding.name", "embedding.knn", "embedding.centroid", "size"]
    rng = np.random.default_rng(1)
    X = rng.normal(size=(40, 3, 6))
    w0 = np.array([0.0, 0.0, 0.0, 0.0, 0.0, 2.0])  # a prior that trusts sizes alone
    by_size = np.eye(3, dtype=bool)[(X[:, :, 5]).argmax(axis=1)]
    by_kind = np.eye(3, dtype=bool)[(X[:, :, 4] + X[:, :, 2]).argmax(axis=1)]
    shares, w = mix_starts(X, by_size, names, w0, w0)
    assert shares[FROM_PRIOR] > 0.99 and w[-1] > 0
    shares, w = mix_starts(X, by_kind, names, w0, w0)
    assert shares["embedding alone (centroid and name)"] > 0.99 and w[4] > 0 and w[2] > 0 and abs(w[-1]) < 0.1
    fitted = np.array([0.5, 0, 0, 0, 0, 1.0])
    shares, w = mix_starts(X[:2], by_kind[:2], names, w0, fitted)  # two examples say nothing
    assert list(shares) == [FROM_PRIOR, "the prior without container sizes", "embedding alone (centroid and name)",
                            "embedding alone (centroid only)"]
    assert set(shares.values()) == {0.25}
    assert w == pytest.approx([0.125, 0, 0.25, 0, 0.5, 0.25])  # the four starts' mean


def test_a_home_of_one_or_two_objects_a_box_goes_by_kind_not_by_the_bigger_box():
    # No leave-one-out example to learn from (a box of one object gives none): the prior alone, learned
    # mostly on Housekeep's big rooms, sent every new object to the box of two.
    embedding = resolve_experts(["embedding"])
    arrangement = {"box a": ["saucepan", "colander"], "box b": ["novel"], "box c": ["teddy bear"]}
    new = {"frying pan": "box a", "kettle": "box a", "dictionary": "box b", "magazine": "box b",
           "toy car": "box c", "doll": "box c"}
    placed = place_objects(arrangement, list(new), embedding)
    assert placed.assignment == new
    assert set(placed.starts.values()) == {0.25} and placed.examples == 2  # the saucepan's and the colander's
    from tidyplan.cli.place import explain

    assert "in equal shares (the placed objects give 2 leave-one-out examples, too few" in explain(placed, "kettle")
    assert placed.temperature == 0.5  # FEW_TEMPERATURE: no container voter speaks in a home of boxes
    alone = place_objects({"box a": ["saucepan"], "box b": ["novel"], "box c": ["teddy bear"]}, ["kettle"], embedding)
    text = explain(alone, "kettle")  # nothing was fitted to a home of no example: its prior is the prior
    assert alone.examples == 0 and "give 0 leave-one-out examples" in text
    assert "25% the prior, 25%" in text and "fitted to this home" not in text
    empty = place_objects({"box a": [], "box b": [], "toys": []}, ["kettle"], embedding)  # nothing placed yet
    assert empty.placed == 0 and alone.placed == 3
    assert "in equal shares (no container holds an object yet)" in explain(empty, "kettle")


def test_the_centroid_vote_is_the_cosine_to_the_containers_centroid_with_the_object_left_out():
    from tidyplan.preferences.experts.choice import PER_EXPERT, Votes

    embedding = resolve_experts(["embedding"])[0]
    arrangement = {"drawer": ["fork", "spoon", "ladle"], "tool box": ["hammer", "pliers"]}
    votes = Votes(arrangement, ["knife"], [embedding])
    names = ["fork", "spoon", "ladle", "hammer", "pliers", "knife"]
    V = dict(zip(names, embedding.embeddings.vectors([embedding.ground(o).matched for o in names]).astype(float)))
    col = PER_EXPERT.index("centroid")
    for obj in ("knife", "fork"):  # a new object, and a placed one (left out of its own drawer)
        for k, c in enumerate(arrangement):
            centre = sum(V[m] for m in arrangement[c] if m != obj)
            expected = V[obj] @ centre / np.linalg.norm(centre)
            assert votes.raw[0][votes.index[obj], k, col] == pytest.approx(expected, abs=1e-6)


def test_start_only_votes_keep_the_priors_weight_in_the_prior_and_in_the_home():
    from tidyplan.preferences.experts.choice import START_ONLY

    embedding = resolve_experts(["embedding"])
    arrangement = {"drawer": ["fork", "spoon", "ladle"], "tool box": ["hammer", "pliers", "wrench"],
                   "closet": ["shirt", "sock", "jacket"]}
    prior = fit_prior([(arrangement, None, embedding)])
    assert prior.weights and not any(n.rpartition(".")[2] in START_ONLY for n in prior.weights)
    chooser = ContainerChooser(prior).fit(arrangement, embedding, ["knife"])
    fitted = dict(zip(chooser.feature_names_, chooser.fitted_weights_))
    assert fitted["embedding.centroid"] == pytest.approx(0.0, abs=1e-6) and fitted["embedding.mean"] != 0.0
    # the embedding's own starts are what use it
    assert dict(zip(chooser.feature_names_, chooser.weights_))["embedding.centroid"] > 0.0


def test_a_home_sorted_into_lights_and_darks_is_read_by_the_lightness_tree(household):
    lightness = make_expert("lightness")
    assert lightness.ground("light blue shirt").matched == "light blue" and not lightness.ground("red shirt").found
    assert lightness.similarity("light blue shirt", "white socks") > lightness.similarity("light blue shirt", "navy jeans")
    # the colour tree groups hues: there the light blue shirt sits with the navy jeans
    assert make_expert("colour").similarity("light blue shirt", "navy jeans") > 0.5
    arrangement = {"left basket": ["white t-shirt", "cream sweater", "beige socks", "yellow blouse"],
                   "right basket": ["black jeans", "navy hoodie", "charcoal trousers", "brown sweater"]}
    new = {"ivory blouse": "left basket", "light blue shirt": "left basket", "khaki shorts": "left basket",
           "maroon scarf": "right basket", "dark grey socks": "right basket", "navy socks": "right basket"}
    assert place_objects(arrangement, list(new), household).assignment == new
    without = [e for e in household if e.name != "lightness"]
    assert place_objects(arrangement, list(new), without).assignment != new


def test_an_empty_container_is_judged_by_its_name():
    # A new box with nothing in it yet: until 22 Dec its similarity votes were the mean of the others',
    # and a teddy bear went in with the books.
    arrangement = {"box a": ["wok", "saucepan"], "box b": ["novel", "atlas"], "toys": []}
    placed = place_objects(arrangement, ["teddy bear", "toy car", "frying pan", "dictionary"],
                           resolve_experts(["household"]))
    assert placed.assignment == {"teddy bear": "toys", "toy car": "toys", "frying pan": "box a",
                                 "dictionary": "box b"}
    embedding = resolve_experts(["embedding"])
    arrangement = {"cookware": ["wok", "saucepan"], "tableware": ["dinner plate", "soup bowl"], "batteries": []}
    assert place_objects(arrangement, ["button cell"], embedding).assignment == {"button cell": "batteries"}


def test_an_empty_containers_votes_are_its_names_and_its_size_stays_nought():
    from tidyplan.preferences.experts.choice import PER_EXPERT, Votes

    embedding = resolve_experts(["embedding"])[0]
    votes = Votes({"drawer": ["fork", "spoon"], "first aid kit": []}, ["bandage"], [embedding])
    raw = votes.raw[0][votes.index["bandage"]]
    vote = dict(zip(PER_EXPERT, raw[1]))  # the kit's: its name as its one object
    assert vote["mean"] == pytest.approx(vote["name"]) and vote["max"] == pytest.approx(vote["name"])
    assert vote["knn"] == pytest.approx(5 * vote["name"])  # log exp(5 (rho - 1)) + 5 (choice.KNN_SHARPNESS)
    assert vote["centroid"] == pytest.approx(2 * vote["name"] - 1)  # the cosine itself
    size = votes.features(["bandage"])[0, :, -1]
    assert size[0] - size[1] == pytest.approx(np.log(3))  # log(1 + 2) - log(1 + 0): the kit still holds nothing


NAMES = ["fridge", "shelf", "box a", "toys", "???", "drawer", "bin 2"]
THINGS = ["milk", "novel", "teddy bear", "fork", "jenga", "zqxv", "red sock", "AA batteries", "plate", "2"]


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(st.lists(st.sampled_from(NAMES), min_size=1, max_size=5, unique=True), st.data())
def test_any_home_gets_a_container_for_every_object(household, names, data):
    # Homes of any shape: empty containers, containers of one object, names no expert knows, a container
    # name with no word in it. Every new object gets one of the home's containers, probabilities that sum
    # to one. (An object name with no word in it is a named error: test_experts_embedding.py.)
    things = data.draw(st.permutations(THINGS))
    cut = data.draw(st.integers(0, len(things) - 1))  # 0: every container empty
    placed, new = things[:cut], things[cut:]
    arrangement = {c: [] for c in names}
    for obj in placed:
        arrangement[data.draw(st.sampled_from(names))].append(obj)
    result = place_objects(arrangement, new, household)
    again = place_objects(arrangement, new, household)
    assert result.assignment == again.assignment  # no hidden randomness
    for obj in new:
        probs = result.scores[obj]
        assert result.assignment[obj] in arrangement and set(probs) == set(arrangement)
        assert all(np.isfinite(v) and 0.0 <= v <= 1.0 for v in probs.values())
        assert sum(probs.values()) == pytest.approx(1.0)
        assert result.confidence[obj] == pytest.approx(max(probs.values()))


def test_a_small_home_sharpens_what_its_voters_know_not_a_guess_from_sizes_alone():
    from tidyplan.cli.place import explain

    wordnet = resolve_experts(["wordnet"])
    home = {"shelf a": ["hammer", "wrench"], "shelf b": []}  # two examples: below MIN_SHARE_EXAMPLES
    at_one = place_objects(home, ["screwdriver", "qzxv"], wordnet)
    assert at_one.temperature == 0.5 and at_one.source["qzxv"] == "container sizes"
    assert at_one.temperatures == {"screwdriver": 0.5, "qzxv": 1.0}  # what each object's logits were divided by
    # no voter knows "qzxv": its guess from the sizes keeps temperature 1, so --min-confidence 0.7 still
    # leaves it unplaced (at 0.5 it would have had 0.80)
    assert at_one.confidence["qzxv"] < 0.7 < at_one.confidence["screwdriver"]
    kept = place_objects(home, ["screwdriver", "qzxv"], wordnet, min_confidence=0.7).assignment
    assert kept == {"screwdriver": "shelf a", "qzxv": None}
    assert "divided by 0.50, the temperature of a home of fewer than 3 leave-one-out examples where no " \
           "container voter speaks" in explain(at_one, "screwdriver")
    assert "divided by" not in explain(at_one, "qzxv")


def test_a_small_home_where_the_crowd_speaks_keeps_temperature_one():
    from tidyplan.preferences.experts.crowd import CrowdVoter

    crowd = CrowdVoter.load()
    home = {"fridge": ["milk"], "shelf": ["book"], "bottom cabinet": ["bleach"]}  # a kitchen's receptacles
    assert crowd.knows_home(home)
    embedding = resolve_experts(["embedding"])
    assert place_objects(home, ["yogurt"], embedding, container_voters=[crowd]).temperature == 1.0
    assert place_objects(home, ["yogurt"], embedding).temperature == 0.5


def test_a_home_of_pairs_sharpens_its_temperature_by_what_leave_one_out_leaves_out():
    from tidyplan.cli.place import explain
    from tidyplan.preferences.experts.choice import LOO_SHRINK_POWER, loo_shrink

    # leave-one-out judges a container of two by one object: the fitted temperature is too high there
    home = {"box a": ["hammer", "wrench"], "box b": ["sock", "shirt"], "box c": ["novel", "atlas"]}
    pairs = 0.5 ** LOO_SHRINK_POWER
    assert loo_shrink(home) == pytest.approx(pairs)
    assert loo_shrink({**home, "box d": []}) == pytest.approx(pairs)  # an empty container gives no example
    assert loo_shrink({"shelf": ["a", "b", "c"], "box": ["d"]}) == pytest.approx((2 / 3) ** LOO_SHRINK_POWER)
    assert loo_shrink({"shelf": ["a"], "box": ["d"]}) == 1.0
    assert loo_shrink({"only": ["a", "b", "c", "d"]}) == 1.0  # one container: nothing to choose between
    wordnet = resolve_experts(["wordnet"])
    chooser = ContainerChooser().fit(home, wordnet, ["pliers", "qzxv"])
    assert chooser.n_examples_ == 6 and chooser.fitted_temperature_ != 1.0
    assert chooser.temperature_ == pytest.approx(chooser.fitted_temperature_ * pairs)
    assert chooser.temperature("pliers") == chooser.temperature_
    assert chooser.temperature("qzxv") == chooser.fitted_temperature_  # a guess from sizes alone: as fitted
    placed = place_objects(home, ["pliers", "qzxv"], wordnet)
    assert placed.temperatures == {"pliers": pytest.approx(chooser.temperature_),
                                   "qzxv": pytest.approx(chooser.fitted_temperature_)}
    assert "this home's temperature" in explain(placed, "pliers")
    assert "the temperature fitted to this home's examples, as a guess from container sizes alone" \
           in explain(placed, "qzxv")


def test_a_home_of_one_container_keeps_the_few_example_temperatures():
    wordnet = resolve_experts(["wordnet"])
    placed = place_objects({"only": ["hammer", "wrench", "saw", "drill"]}, ["pliers", "qzxv"], wordnet)
    assert placed.examples == 0 and placed.temperatures == {"pliers": 0.5, "qzxv": 1.0}


def test_where_the_crowd_speaks_the_fitted_temperature_stays():
    from tidyplan.preferences.experts.choice import loo_shrink
    from tidyplan.preferences.experts.crowd import CrowdVoter

    crowd = CrowdVoter.load()
    home = {"fridge": ["milk", "cheese"], "shelf": ["book", "vase"], "bottom cabinet": ["bleach", "sponge"]}
    assert crowd.knows_home(home)
    embedding = resolve_experts(["embedding"])
    heard = ContainerChooser().fit(home, embedding, ["yogurt"], [crowd])
    assert heard.n_examples_ == 6 and heard.temperature_ == heard.fitted_temperature_
    alone = ContainerChooser().fit(home, embedding, ["yogurt"])
    assert alone.temperature_ == pytest.approx(alone.fitted_temperature_ * loo_shrink(home))
