"""Wu-Palmer similarity as the paper defines it: depth(LCA) / (0.5 (depth(a) + depth(b))), best path."""

from __future__ import annotations

from tidyplan.preferences.experts.hierarchy import Hierarchy


def wup_paths(paths_a, paths_b) -> float:
    """The best WUP over every pair of root paths (root first, node last) of two nodes.

    Along a pair of paths the LCA is the deepest node the two share as a common prefix; depths are
    in edges from the root. Paths from different roots share nothing (0).
    """
    best = 0.0
    for pa in paths_a:
        for pb in paths_b:
            if pa[0] != pb[0]:
                continue
            common = 0
            for x, y in zip(pa, pb):
                if x != y:
                    break
                common += 1
            denom = 0.5 * ((len(pa) - 1) + (len(pb) - 1))
            if denom > 0:
                best = max(best, (common - 1) / denom)
    return best


def wup(h: Hierarchy, a: int, b: int) -> float:
    """WUP of nodes `a` and `b`, maximised over their root paths (a node may have several parents).

    1.0 for the same non-root node, 0.0 when only a root is shared.
    """
    return wup_paths(h.root_paths(a), h.root_paths(b))


def best_wup(h: Hierarchy, senses_a, senses_b) -> float:
    """The highest WUP over all sense pairs (a word like "salt" first means a chemical)."""
    return max((wup(h, a, b) for a in senses_a for b in senses_b), default=0.0)
