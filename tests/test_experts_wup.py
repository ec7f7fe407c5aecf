"""WUP as the paper defines it, on small hand-made trees, and the hierarchy loaders."""

import pytest

from tidyplan.errors import InputError
from tidyplan.preferences.experts.google_taxonomy import load_google_taxonomy
from tidyplan.preferences.experts.hierarchy import Hierarchy
from tidyplan.preferences.experts.wup import best_wup, wup
from tidyplan.preferences.experts.yaml_tree import parse_yaml_hierarchy

TREE = """
name: shop
tree:
  groceries:
    canned foods:
      canned vegetables: [canned corn]
      canned tuna: null
    drinks: [coffee, tea]
    breakfast: [coffee, cereal]
"""


def node(h, name):
    (n,) = h.lookup(name)
    return n


def test_wup_matches_hand_computed_depths():
    h = parse_yaml_hierarchy(TREE)
    # depths (edges from the root "groceries"): canned foods 1, canned vegetables 2, canned corn 3, canned tuna 2
    assert wup(h, node(h, "canned corn"), node(h, "canned tuna")) == pytest.approx(1 / (0.5 * (3 + 2)))  # 0.4
    assert wup(h, node(h, "coffee"), node(h, "tea")) == pytest.approx(1 / (0.5 * (2 + 2)))
    assert wup(h, node(h, "canned vegetables"), node(h, "canned corn")) == pytest.approx(2 / (0.5 * (2 + 3)))
    assert wup(h, node(h, "tea"), node(h, "cereal")) == 0.0  # only the root in common
    assert wup(h, node(h, "tea"), node(h, "tea")) == 1.0


def test_a_node_with_two_parents_takes_the_best_path():
    h = parse_yaml_hierarchy(TREE)
    coffee = node(h, "coffee")
    assert len(h.parents[coffee]) == 2  # listed under drinks and under breakfast: one node
    assert wup(h, coffee, node(h, "cereal")) == pytest.approx(0.5)  # via breakfast
    assert wup(h, coffee, node(h, "tea")) == pytest.approx(0.5)  # via drinks
    assert best_wup(h, h.lookup("coffee") + h.lookup("canned corn"), h.lookup("cereal")) == pytest.approx(0.5)


def test_yaml_errors_name_the_line():
    with pytest.raises(InputError, match=r"<string>:4:"):
        parse_yaml_hierarchy("name: x\ntree:\n  a:\n    - [b, c]: d\n")  # a mapping key that is a list
    with pytest.raises(InputError, match="cycle"):
        parse_yaml_hierarchy("tree:\n  a:\n    b:\n      a: null\n")
    with pytest.raises(InputError, match=r":4: synonyms for 'nope'"):
        parse_yaml_hierarchy("tree:\n  a: [b]\nsynonyms:\n  nope: [c]\n")


EXCERPT = """# Google_Product_Taxonomy_Version: test excerpt written for tidyplan's tests
1 - Food & Drinks
2 - Food & Drinks > Beverages
3 - Food & Drinks > Beverages > Coffee
4 - Food & Drinks > Beverages > Tea & Infusions
5 - Food & Drinks > Food Items > Candy & Chocolate
6 - Home > Kitchen > Accessories
7 - Toys > Accessories
"""


def test_google_taxonomy_loader(tmp_path):
    f = tmp_path / "taxonomy.txt"
    f.write_text(EXCERPT)
    h = load_google_taxonomy(f)
    coffee, tea = node(h, "coffee"), node(h, "tea & infusions")
    # root (file) 0 > Food & Drinks 1 > Beverages 2 > Coffee 3
    assert wup(h, coffee, tea) == pytest.approx(2 / 3)
    assert h.lookup("chocolate") == h.lookup("candy & chocolate")  # "&" alternatives are synonyms
    assert len(h.lookup("accessories")) == 2  # same label under two parents: two nodes
    assert "Food Items" in h.labels  # an ancestor never listed on its own line is created
    f.write_text(EXCERPT + "8 - Toys >  > Dolls\n")
    with pytest.raises(InputError, match=r"taxonomy.txt:9:"):
        load_google_taxonomy(f)


def test_hierarchy_cache_round_trip(tmp_path):
    h = parse_yaml_hierarchy(TREE)
    h.save(tmp_path / "h.npz")
    back = Hierarchy.load(tmp_path / "h.npz")
    assert back.labels == h.labels and back.parents == h.parents and back.names == h.names
    (tmp_path / "bad.npz").write_bytes(b"not a cache")
    with pytest.raises(InputError, match="bad.npz"):
        Hierarchy.load(tmp_path / "bad.npz")
