"""Benchmark: placing new objects with the experts, and what start-up costs (hierarchy loading).

Prints a table of medians over repeats, ours beside the anchors measured in the same run:
- the issue's goal: place 10 new objects among 10 known ones well under 50 ms after start-up;
- loading WordNet from our npz cache vs. NLTK's own WordNet reader start-up on the same files.
Run: python bench/bench_placement.py [--repeats N]
"""

from __future__ import annotations

import argparse
import os
import statistics
import sys
import time

ARRANGEMENT = {
    "fridge": ["milk", "cheese", "eggs"],
    "pantry": ["pasta", "rice", "cereal"],
    "cutlery drawer": ["fork", "spoon"],
    "bookshelf": ["novel", "dictionary"],
}
NEW = ["yogurt", "butter", "crackers", "oatmeal", "knife", "teaspoon", "cookbook", "atlas", "ketchup", "noodles"]


def median_ms(fn, repeats: int) -> float:
    times = []
    for _ in range(repeats):
        t = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t)
    return 1000 * statistics.median(times)


def fresh(experts):
    """The same hierarchies with empty grounding/similarity memos (a new command's first placement)."""
    from tidyplan.preferences.experts.expert import Expert

    return [Expert(e.name, e.hierarchy, e.grounding, e.default, e.modifiers) for e in experts]


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=15)
    args = parser.parse_args()
    from tidyplan.preferences.experts import registry
    from tidyplan.preferences.experts.placement import place_new_objects
    from tidyplan.preferences.experts.wordnet import cache_dir, load_wordnet, wordnet_available, wordnet_source

    rows = []
    load = os.getloadavg()
    for cached in (registry.make_expert, registry._shipped_tree, registry._wordnet):
        cached.cache_clear()
    t = time.perf_counter()
    experts = registry.resolve_experts(["household"])
    startup = 1000 * (time.perf_counter() - t)
    rows.append(("start-up: load the household experts (WordNet from cache, YAML trees)", startup, None, ""))
    if wordnet_available():
        rows.append(("load WordNet hierarchy from our npz cache", median_ms(load_wordnet, args.repeats), None, ""))
        import nltk
        from nltk.corpus.reader.wordnet import WordNetCorpusReader

        from tidyplan.preferences.experts.wordnet import prepare_nltk_corpus

        root = prepare_nltk_corpus(wordnet_source(), cache_dir())
        if str(root) not in nltk.data.path:
            nltk.data.path.insert(0, str(root))

        def nltk_reader():
            import warnings
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")
                WordNetCorpusReader(nltk.data.find("corpora/wordnet"), None)

        anchor = median_ms(nltk_reader, max(3, args.repeats // 3))
        rows[-1] = rows[-1][:2] + (anchor, "NLTK WordNetCorpusReader start-up")
    cold = median_ms(lambda: place_new_objects(ARRANGEMENT, NEW, fresh(experts)), args.repeats)
    warm = median_ms(lambda: place_new_objects(ARRANGEMENT, NEW, experts), args.repeats)
    rows.append(("place 10 new among 10 known, first time (groundings computed)", cold, 50.0, "goal: well under 50 ms"))
    rows.append(("place 10 new among 10 known, again (groundings memoised)", warm, 50.0, "goal: well under 50 ms"))
    print(f"bench_placement: load average {load[0]:.2f} {load[1]:.2f} {load[2]:.2f} (shared machine), "
          f"medians of {args.repeats} repeats, WordNet {'on' if wordnet_available() else 'absent'}")
    print(f"| {'measurement':<72} | {'ours ms':>9} | {'anchor ms':>9} | {'ours/anchor':>11} | anchor |")
    print(f"|{'-' * 74}|{'-' * 11}|{'-' * 11}|{'-' * 13}|--------|")
    for what, ours, anchor, note in rows:
        ratio = f"{ours / anchor:.3f}" if anchor else ""
        a = f"{anchor:.1f}" if anchor else ""
        print(f"| {what:<72} | {ours:9.1f} | {a:>9} | {ratio:>11} | {note} |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
