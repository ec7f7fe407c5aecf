"""Homes sorted by someone else's categories: a store's category tree (Google Product Taxonomy format).

Each home is one category node's children as containers (a kitchen category's cookware, tableware,
cutlery), holding a few of the leaf categories below each (woks, gravy boats); the other leaves below them
are the new objects, right in their own category's container. The homes are generated (SYNTHETIC,
seeded); the categories are a real online-store hierarchy that nobody on the team wrote or tuned on,
which is what a stranger's shelves are. The file is the user's: $TIDYPLAN_GOOGLE_TAXONOMY, or
`shared/data/google-taxonomy-with-ids.en-US.txt` beside the checkout (Google publishes it; it is not
shipped).
"""

from __future__ import annotations

import random
from pathlib import Path

from tidyplan.errors import InputError
from tidyplan.experiments.housekeep import OURS, Case, most_filled, random_accuracy, score
from tidyplan.experiments.report import PAPER_RUN_HERE, Plot, Progress, Result, Table

ENV = "TIDYPLAN_GOOGLE_TAXONOMY"  # the variable `tidyplan evaluate household` reads too
FILE = "google-taxonomy-with-ids.en-US.txt"
NOTE = ("SYNTHETIC homes (seeded) from a REAL category tree: containers = one category's children, placed objects "
        "and new objects = leaf categories below them; right = the new object's own category. Not tuned on: a check "
        "of strangers' category systems")
HOMES_PER_NODE = 3          # seeded samples of each category with enough children
MIN_CONTAINERS, MAX_CONTAINERS = 3, 5
PLACED, NEW = (2, 4), 2     # placed objects per container (a range), new objects per container (at most)
MIN_LEAVES = 3              # a child holds at least this many leaf categories to be a container


def default_path() -> Path | None:
    """$TIDYPLAN_GOOGLE_TAXONOMY, else the taxonomy file in `shared/data` beside the source checkout;
    None when neither exists."""
    from tidyplan.devdata import dev_file

    return dev_file(ENV, FILE)


def load_tree(path=None):
    """The category tree (a Hierarchy) of the taxonomy file at `path` (default: `default_path()`).
    InputError when no file is found or it is malformed (named, with the line)."""
    from tidyplan.preferences.experts.google_taxonomy import load_google_taxonomy

    path = path or default_path()
    if path is None:
        raise InputError(f"no category tree found: set ${ENV} to a taxonomy file ('ID - A > B > C' lines; "
                         "Google publishes its Product Taxonomy in that format)")
    return load_google_taxonomy(path)


def top_categories(tree) -> list[str]:
    """The tree's top categories (the children of the file's root)."""
    return [tree.labels[k] for k in tree.children()[0]]


def taxonomy_cases(path=None, seed: int = 0, homes_per_node: int = HOMES_PER_NODE, tree=None) -> list[Case]:
    """Homes from the taxonomy file at `path` (see the module docstring), `homes_per_node` per category
    that has at least MIN_CONTAINERS children of MIN_LEAVES leaves each; the same seed gives the same
    homes. A leaf's name is its label in lower case; a name met under two containers of a home is
    left out of the second. Raises InputError when no file is found or it is malformed (named, with
    the line), and when it yields no home. `tree` (from `load_tree`) saves reading the file again."""
    from tidyplan.preferences.experts.embedding import has_word

    tree = tree or load_tree(path)
    kids = tree.children()
    below = _leaves_below(tree, kids, keep=has_word)  # a label with nothing to embed is no object
    rng, cases = random.Random(seed), []
    for node in range(1, len(tree)):  # 0 is the file's root
        usable = [k for k in kids[node] if kids[k] and len(below[k]) >= MIN_LEAVES]
        if len(usable) < MIN_CONTAINERS:
            continue
        for rep in range(homes_per_node):
            chosen = rng.sample(usable, min(len(usable), rng.randint(MIN_CONTAINERS, MAX_CONTAINERS)))
            arrangement, truth, used = {}, {}, set()
            for k in chosen:
                names = [n for n in below[k] if n not in used]
                rng.shuffle(names)
                m = rng.randint(*PLACED)
                container = tree.labels[k].lower()
                if len(names) <= m or container in arrangement:
                    continue
                arrangement[container] = names[:m]
                truth.update({n: {container} for n in names[m:m + NEW]})
                used.update(names)
            if len(arrangement) >= MIN_CONTAINERS and truth:
                cases.append(Case(f"{' > '.join(_path_labels(tree, node))}#{seed}.{rep}", arrangement, truth))
    if not cases:
        raise InputError(f"no category has {MIN_CONTAINERS} children of {MIN_LEAVES} leaf categories each: "
                         "no home to build", path=tree.source or None)
    return cases


def _leaves_below(tree, kids, keep) -> list[list[str]]:
    """Per node, the sorted lower-case labels of the leaves below it (a leaf: its own) that `keep`
    accepts; iterative, so that a tree of any depth is read."""
    below: list[list[str] | None] = [None] * len(tree)
    for start in range(len(tree)):
        stack = [(start, False)]
        while stack:
            node, expanded = stack.pop()
            if below[node] is not None:
                continue
            if not kids[node]:
                label = tree.labels[node].lower()
                below[node] = [label] if keep(label) else []
            elif expanded:
                below[node] = sorted({name for k in kids[node] for name in below[k]})
            else:
                stack.append((node, True))
                stack.extend((k, False) for k in kids[node] if below[k] is None)
    return below


def _path_labels(tree, node: int) -> list[str]:
    """The labels from the top category down to `node` (through first parents; the file's root left out)."""
    out = []
    while tree.parents[node]:
        out.append(tree.labels[node])
        node = tree.parents[node][0]
    return out[::-1]


def split_of(top_categories) -> dict[str, str]:
    """{top category: "dev" or "test"}: alternately in alphabetical order over all the tree's top
    categories (`top_categories`), however the homes are sampled, so that settings can be tuned on one
    half of the store's categories and reported on the other."""
    return {t: ("dev", "test")[i % 2] for i, t in enumerate(sorted(top_categories))}


def run(scenario=None, *, runs: int | None = None, seed: int = 0, quiet: bool = False, path=None,
        protocol: str = "paper") -> Result:
    """Accuracy per method on the taxonomy's homes (`runs` seeded samplings from `seed`, 1 by default),
    overall and per top category: ours, ours without our household tree, the embedding alone (learned
    and with the paper's equation, also on its raw cosine), the paper's mixture, the two baselines.
    `scenario` and `protocol` are not used. Raises InputError when the taxonomy file is not found (see
    `taxonomy_cases`)."""
    from tidyplan.experiments.housekeep import ABDO, RAW_COSINE, default_experts, default_voters, raw_cosine
    from tidyplan.preferences.experts.placement import place_objects

    runs = runs or 1
    tree = load_tree(path)
    cases = [c for r in range(runs) for c in taxonomy_cases(seed=seed + r, tree=tree)]
    experts = default_experts()
    everyone, voters = list(experts.values()), default_voters()

    def placer(exps, method="learned", with_voters=True):
        return lambda c: place_objects(c.arrangement, list(c.truth), exps, method=method,
                                       container_voters=voters if with_voters else ()).assignment

    ours = placer(everyone)
    table = {OURS: ours,
             "learned, without our household tree (shipped prior)": placer(
                 [e for n, e in experts.items() if n != "household"])}
    raw = raw_cosine(experts.get("embedding"))
    if "embedding" in experts:
        table["learned, embedding alone"] = placer([experts["embedding"]], with_voters=False)
        table[f"{ABDO}, embedding alone"] = placer([experts["embedding"]], "paper")
        if raw is not None:
            table[RAW_COSINE] = placer([raw], "paper")
    table[f"{ABDO}, all experts"] = placer(everyone, "paper")
    if "wordnet" in experts:
        table[f"{ABDO}, wordnet alone"] = placer([experts["wordnet"]], "paper")
    table[RENAMED] = neutral_names(ours)
    crowd_names = receptacle_names(voters)
    if len(crowd_names) >= MAX_CONTAINERS:
        table[CROWD_NAMED] = under_names(ours, lambda c: crowd_named(c, crowd_names))
    if "embedding" in experts:
        table[f"{ABDO}, embedding alone, containers so named"] = neutral_names(placer([experts["embedding"]], "paper"))
    table[FEWER] = lambda c: ours(fewer_placed(c))
    table[FEWER_RENAMED] = lambda c: table[RENAMED](fewer_placed(c))
    if raw is not None:
        table[f"{RAW_COSINE}, {FEWER_PLACED}"] = lambda c: table[RAW_COSINE](fewer_placed(c))
    table[EMPTIED] = lambda c: ours(one_emptied(c))
    table["most-filled container"] = most_filled
    progress = Progress("taxonomy-homes", len(table), quiet)
    results = {}
    for name, method in table.items():
        results[name] = score(cases, method)
        progress.step(name)
    results["uniform random container (expected)"] = random_accuracy(cases)
    tops = sorted({top_category(c) for c in cases})
    split = split_of(top_categories(tree))
    halves = {h: [c for c in cases if split[top_category(c)] == h] for h in ("dev", "test")}
    halves = {h: hc for h, hc in halves.items() if hc}  # a tree of one top category has no test half
    shown = [OURS, RENAMED, f"{ABDO}, embedding alone", "most-filled container"]
    shown = [m for m in shown if m in results]
    by_top = {t: {m: _pooled(results[m], [c for c in cases if top_category(c) == t]) for m in shown} for t in tops}
    n_new = sum(len(c.truth) for c in cases)
    tables = [
        Table(f"Homes sorted by a store's categories: new objects in their own category's container "
              f"({len(cases)} homes, {n_new} new objects)",
              ["method"] + [f"{h} ({sum(len(c.truth) for c in halves[h])})" for h in halves] + ["all"],
              [[k] + [_pooled(v, halves[h]) for h in halves] + [v["accuracy"]] for k, v in results.items()],
              note=NOTE + "; dev / test: alternate top categories (tune on dev only)"),
        Table("Per top category", ["top category", "half", "homes"] + shown,
              [[t, split[t], sum(top_category(c) == t for c in cases)] + [by_top[t][m] for m in shown]
               for t in tops]),
    ]
    short = {OURS: "tidyplan place", RENAMED: "same, containers renamed", f"{ABDO}, embedding alone":
             "paper's equation, embedding", "most-filled container": "most-filled container"}
    plots = [Plot("categories", "Accuracy per top category (store's categories)", "top category",
                  "accuracy", tops, {short[m]: [by_top[t][m] for t in tops] for m in shown}, kind="bar",
                  ylim=(0, 1.02))]
    config = {"data": "homes generated from a category tree (SYNTHETIC homes, real categories)",
              "taxonomy": tree.source, "runs": runs, "seed": seed, "homes": len(cases),
              "placements": n_new, "experts": list(experts), "container voters": [v.name for v in voters]}
    data = {k: {kk: vv for kk, vv in v.items() if kk != "seconds"} for k, v in results.items()}
    data["per_top_category"] = by_top
    data["halves"] = {h: {k: _pooled(v, halves[h]) for k, v in results.items()} for h in halves}
    data["split"] = split
    return Result("taxonomy-homes", config, data, tables, plots, synthetic=True, paper_rows=PAPER_RUN_HERE)


# Names that say nothing of what a container holds ("left drawer", "bin 2" in a person's home): the same
# homes with them show how much a method leans on the store's category names.
NEUTRAL = "box {}"
RENAMED = f"{OURS}, containers named {NEUTRAL.format('a')!r}, {NEUTRAL.format('b')!r}, ..."


def renamed(case: Case) -> Case:
    """The case with its containers renamed NEUTRAL.format(a, b, ...), in order."""
    names = {c: NEUTRAL.format(_letters(k)) for k, c in enumerate(case.arrangement)}
    return Case(case.name, {names[c]: objs for c, objs in case.arrangement.items()},
                {o: {names[r] for r in rs} for o, rs in case.truth.items()})


def neutral_names(method):
    """`method` (case -> {object: container}) run on the `renamed` case, its answers mapped back to the
    original names."""
    return under_names(method, renamed)


# A person who shows a robot a few of their things, one or two a container (the size of published
# tidy-up scenarios): a container of one object gives no leave-one-out example, one of two gives two.
FEWER_PLACED = "one or two placed objects a container"
FEWER = f"{OURS}, {FEWER_PLACED}"
FEWER_RENAMED = f"{RENAMED}, {FEWER_PLACED}"


def fewer_placed(case: Case) -> Case:
    """The case with its placed objects thinned, seeded by its name: one a container (none for an
    empty one), and a second in as many containers, drawn at random among those that hold two or more,
    as bring the total to a random count from the number of containers to twice it; the new objects
    are as they were."""
    rng = random.Random(f"fewer placed:{case.name}")
    keep = {c: min(1, len(objs)) for c, objs in case.arrangement.items()}
    pairs = [c for c, objs in case.arrangement.items() if len(objs) >= 2]
    extra = rng.randint(len(keep), 2 * len(keep)) - sum(keep.values())
    for c in rng.sample(pairs, max(0, min(len(pairs), extra))):
        keep[c] = 2
    return Case(case.name, {c: rng.sample(objs, keep[c]) for c, objs in case.arrangement.items()}, case.truth)


# A new, empty box among the others: only its name says what goes in it.
EMPTIED = f"{OURS}, one container emptied of its placed objects"


def one_emptied(case: Case) -> Case:
    """The case with one container, drawn by its name's seed, emptied of its placed objects (its new
    objects are as they were)."""
    empty = random.Random(f"one emptied:{case.name}").choice(list(case.arrangement))
    return Case(case.name, {c: [] if c == empty else objs for c, objs in case.arrangement.items()}, case.truth)


# A person's own system under names a crowd model knows ("shelf", "table", "basket"): such a home is not
# one of the crowd's rooms, however its containers are called.
CROWD_NAMED = f"{OURS}, containers given crowd receptacle names"


def receptacle_names(voters) -> list[str]:
    """Every receptacle name the container voters (crowd models) know, sorted."""
    return sorted({r for v in voters for r in getattr(v, "receptacles", {})})


def crowd_named(case: Case, names) -> Case:
    """The case with its containers given distinct names drawn from `names` (a crowd model's
    receptacle names, at least as many as the containers), seeded by the case's name."""
    picked = random.Random(f"crowd names:{case.name}").sample(sorted(names), len(case.arrangement))
    to = dict(zip(case.arrangement, picked))
    return Case(case.name, {to[c]: objs for c, objs in case.arrangement.items()},
                {o: {to[r] for r in rs} for o, rs in case.truth.items()})


def under_names(method, rename):
    """`method` (case -> {object: container}) run on `rename(case)` (same containers in the same order,
    other names), its answers mapped back to the original names."""
    def run_renamed(case: Case) -> dict:
        other = rename(case)
        back = dict(zip(other.arrangement, case.arrangement))
        return {o: back.get(c, c) for o, c in method(other).items()}
    return run_renamed


def _letters(k: int) -> str:
    """0 -> "a", 25 -> "z", 26 -> "aa": a label for the k-th container."""
    out = ""
    k += 1
    while k:
        k, r = divmod(k - 1, 26)
        out = chr(97 + r) + out
    return out


def top_category(case: Case) -> str:
    """The top category of a home's name ("Home > Kitchen#0.1" -> "Home")."""
    return case.name.rsplit("#", 1)[0].split(" > ")[0]


def _pooled(result: dict, cases: list[Case]) -> float:
    right = sum(result["per_case"][c.name][0] for c in cases)
    n = sum(result["per_case"][c.name][1] for c in cases)
    return right / n if n else float("nan")
