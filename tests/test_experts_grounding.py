"""Free-text names find sensible nodes; names no hierarchy knows make the expert abstain, saying why."""

import pytest

from tidyplan.preferences.experts.registry import make_expert
from tidyplan.preferences.experts.wordnet import wordnet_available

needs_wordnet = pytest.mark.skipif(not wordnet_available(),
                                   reason="WordNet is not installed (Debian: wordnet-base wordnet-sense-index)")


def labels(expert, name):
    g = expert.ground(name)
    return {expert.hierarchy.labels[n] for n in g.nodes}


@needs_wordnet
def test_awkward_names_find_sensible_wordnet_senses():
    wn = make_expert("wordnet")
    assert labels(wn, "olive oil") == {"olive_oil.n.01"}  # a multi-word entry, exact
    assert "can.n.01" in labels(wn, "Coke can")  # head noun, the brand kept as a modifier
    assert wn.ground("Coke can").modifiers == ("coke",)
    assert labels(wn, "dark purple shirt") == {"shirt.n.01"}
    assert "brick.n.01" in labels(wn, "Lego brick")
    assert "knife.n.01" in labels(wn, "knives")  # irregular plural from WordNet's exception list
    assert "jersey.n.03" in labels(wn, "T-Shirts")  # case, hyphen and plural
    assert wn.similarity("salt", "pepper") > wn.similarity("salt", "shirt")  # best over senses


def test_awkward_names_in_a_store_hierarchy():
    hh = make_expert("household")
    assert hh.ground("Lego brick").how == "exact"
    assert hh.ground("knives").matched == "knife"  # suffix rule, no exception list needed
    assert hh.ground("bottle of water").found
    assert hh.ground("dark purple shirt").matched == "shirt"
    colour = make_expert("colour")
    assert colour.ground("dark purple shirt").matched == "dark purple"
    assert colour.similarity("dark purple shirt", "purple dinosaur") > colour.similarity("dark purple shirt", "red ball")


@pytest.mark.parametrize("name", ["xqzzy blorf", "asdfgh", "the", ""])
def test_nonsense_names_abstain_with_a_reason(name):
    experts = [make_expert("household"), make_expert("grocer-a")]
    if wordnet_available():
        experts.append(make_expert("wordnet"))
    for e in experts:
        g = e.ground(name)
        assert not g.found and g.reason
        assert e.similarity(name, "milk") is None


@needs_wordnet
def test_a_receptacle_is_grounded_by_what_its_definition_says_it_holds():
    wn = make_expert("wordnet")
    assert "book.n.02" in labels(wn, "receptacle: bookshelf")  # "a shelf on which to keep books"
    assert "food.n.02" in labels(wn, "receptacle: fridge")  # via its parent "refrigerator"
    assert "hand_tool.n.01" in labels(wn, "receptacle: tool box")
    assert "shoe.n.01" in labels(wn, "receptacle: shoe rack")  # no definition: what the name says
    assert not wn.ground("receptacle: shelf_2").found
    # household senses win over others: "can" is not also a body part
    assert "buttocks.n.01" not in labels(wn, "Coke can")


@needs_wordnet
def test_names_our_tree_lacks_reach_it_through_wordnet_ancestors():
    hh = make_expert("household")
    g = hh.ground("baguette")  # not in our tree; WordNet: baguette -> French bread -> bread
    assert g.how.startswith("via") and labels(hh, "baguette") == {"bread"}
    assert "fresh produce" in labels(hh, "kohlrabi")
    assert not hh.ground("xqzzy blorf").found


def test_leading_words_name_the_kind_when_nothing_else_is_found():
    hh = make_expert("household")
    assert hh.ground("toy zeppelin").how == "leading words as its kind"
    assert labels(hh, "toy zeppelin") == {"toys"}
