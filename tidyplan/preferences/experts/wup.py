"""Wu-Palmer similarity as the paper defines it: depth(LCA) / (0.5 (depth(a) + depth(b))), best path."""

from __future__ import annotations

from tidyplan.preferences.experts.hierarchy import Hierarchy


def wup(h: Hierarchy, a: int, b: int) -> float:
    """WUP of nodes `a` and `b`, maximised over every pair of root paths (several parents).

    Depths are in edges from the root; along a chosen pair of paths the LCA is the deepest node the
    two paths share as a common prefix. 1.0 for the same non-root node, 0.0 when only a root is shared.
    """
    if a == b:
        return 1.0 if h.parents[a] else 0.0
    best = 0.0
    for pa in h.root_paths(a):
        for pb in h.root_paths(b):
            if pa[0] != pb[0]:
                continue
            common = 0
            for x, y in zip(pa, pb):
                if x != y:
                    break
                common += 1
            lca_depth = common - 1
            denom = 0.5 * ((len(pa) - 1) + (len(pb) - 1))
            if denom > 0:
                best = max(best, lca_depth / denom)
    return best


def best_wup(h: Hierarchy, senses_a, senses_b) -> float:
    """The highest WUP over all sense pairs (a word like "salt" first means a chemical)."""
    return max((wup(h, a, b) for a in senses_a for b in senses_b), default=0.0)
