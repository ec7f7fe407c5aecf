"""Placing new household objects named in free text: our dev and held-out test scenarios."""

from __future__ import annotations

import os
import time

import numpy as np

from tidyplan.experiments.report import PAPER_RUN_HERE, Plot, Progress, Result, Table

PAPER_NOTE = ("anchors (another, real benchmark of the same kind, not ours): the paper's method with WordNet "
              "alone places about 71% of new objects in the person's receptacle, LLM-based systems about 91%; "
              "issue 3 aims past 85% with no language model and no network")
SHORT = {"paper method, WordNet only": "paper WN", "paper method, household experts": "paper ours",
         "tidyplan place (defaults: learned)": "learned", "learned, without the crowd model": "no crowd",
         "learned, without the embedding": "no emb",
         "earlier default (tuned mixture)": "mixture", "tuned mixture without container names": "no names",
         "tuned mixture without WordNet": "no WN", "defaults, new objects' names removed from our tree": "OOV",
         "  same, without the WordNet backoff": "OOV no WN", "defaults, Google taxonomy for household tree": "Google",
         "defaults, containers given crowd receptacle names": "crowd names"}
# 0.6: floor on an expert's confidence w = exp(-error); its WUP floor stays 0.4 (depths in edges, root 0).
PAPER_SETTINGS = dict(confidence_threshold=0.6, receptacle_weight=0.0, pair_fallback=False, keep_best=False)


def configurations():
    """name -> (experts, placement keyword arguments). WordNet-based ones are left out without it;
    with $TIDYPLAN_GOOGLE_TAXONOMY naming a taxonomy file, one more uses it instead of our tree."""
    from tidyplan.preferences.experts.expert import Expert
    from tidyplan.preferences.experts.registry import make_expert, resolve_container_voters, resolve_experts
    from tidyplan.preferences.experts.wordnet import load_wordnet, wordnet_available

    household = resolve_experts(["household"])
    learned = {"method": "learned", "container_voters": resolve_container_voters(["household"])}
    no_wordnet = [Expert(e.name, e.hierarchy, e.grounding, e.default, e.modifiers, e.things_only, None)
                  for e in (make_expert(n) for n in ("household", "colour", "condition"))]
    configs = {}
    if wordnet_available():
        configs["paper method, WordNet only"] = ([Expert("wordnet", load_wordnet())], PAPER_SETTINGS)
    configs["paper method, household experts"] = (household, PAPER_SETTINGS)
    configs["tidyplan place (defaults: learned)"] = (household, learned)
    configs["learned, without the crowd model"] = (household, {"method": "learned"})
    configs["learned, without the embedding"] = ([e for e in household if e.name != "embedding"], learned)
    configs["earlier default (tuned mixture)"] = (household, {})
    configs["tuned mixture without container names"] = (household, {"receptacle_weight": 0.0})
    configs["tuned mixture without WordNet"] = (no_wordnet, {})
    taxonomy = os.environ.get("TIDYPLAN_GOOGLE_TAXONOMY")
    if taxonomy:
        # a store hierarchy we did not write: a check on how much our own household tree helps
        google = make_expert(f"google:{taxonomy}")
        others = [make_expert(n) for n in ("colour", "condition")]
        configs["defaults, Google taxonomy for household tree"] = (
            ([make_expert("wordnet")] if wordnet_available() else []) + [google] + others, {})
    return configs


def without_names(experts, names):
    """The experts with `names` (and their singular forms) taken out of every YAML tree's name index,
    so that those objects must be found some other way (head noun, WordNet backoff, WordNet)."""
    from dataclasses import replace as dc_replace

    from tidyplan.preferences.experts.expert import Expert
    from tidyplan.preferences.experts.grounding import singular_forms
    from tidyplan.preferences.experts.hierarchy import normalize

    drop = set()
    for n in names:
        key = normalize(n)
        drop.add(key)
        words = key.split()
        drop.update(" ".join(words[:-1] + [w]) for w in singular_forms(words[-1]))
    out = []
    for e in experts:
        if e.name in ("household",) and e.grounding == "object":
            h = e.hierarchy
            reduced = dc_replace(h, names={k: v for k, v in h.names.items() if k not in drop}, _paths={})
            out.append(Expert(e.name, reduced, e.grounding, e.default, e.modifiers, e.things_only, e.backoff))
        else:
            out.append(e)
    return out


def alone_and_baselines(splits: dict, experts, voters=()) -> dict[str, dict[str, float]]:
    """{row: {split: accuracy}}: each expert alone (learned, and the paper's equation; the embedding's
    also on its raw cosine, `housekeep.raw_cosine`), the learned
    method without our household tree (what a stranger's new objects get when our tree does not know
    them), the container holding most objects and a uniformly random container (expected)."""
    from tidyplan.experiments.housekeep import raw_cosine
    from tidyplan.preferences.experts.household import evaluate_household

    rows: dict[str, dict[str, float]] = {}
    for e in experts:
        for label, kwargs in (("learned", {"method": "learned"}), ("paper method", PAPER_SETTINGS)):
            rows[f"{label}, {e.name} alone"] = {s: evaluate_household(scs, [e], **kwargs)["accuracy"]
                                                for s, scs in splits.items()}
        raw = raw_cosine(e)
        if raw is not None:
            rows[f"paper method, {e.name} alone, raw cosine"] = {
                s: evaluate_household(scs, [raw], **PAPER_SETTINGS)["accuracy"] for s, scs in splits.items()}
    for v in voters:
        rows[f"learned, {v.name} model alone (and container sizes)"] = {
            s: evaluate_household(scs, [], method="learned", container_voters=[v])["accuracy"]
            for s, scs in splits.items()}
    rows["learned, without our household tree (shipped prior)"] = {
        s: evaluate_household(scs, [e for e in experts if e.name != "household"], method="learned",
                              container_voters=voters)["accuracy"]
        for s, scs in splits.items()}

    def baseline(score):
        return {s: sum(score(sc.arrangement(), r) for sc in scs for r in sc.new.values())
                / max(sum(len(sc.new) for sc in scs), 1) for s, scs in splits.items()}

    rows["most-filled container"] = baseline(lambda arr, r: max(arr, key=lambda c: (len(arr[c]), c)) == r)
    rows["uniform random container (expected)"] = baseline(lambda arr, r: (r in arr) / len(arr))
    return rows


def evaluate_out_of_vocabulary(scenarios, experts, **kwargs) -> float:
    """Accuracy when each scenario's new objects are missing from our household tree."""
    from tidyplan.preferences.experts.household import evaluate_household

    hits = total = 0
    for sc in scenarios:
        res = evaluate_household([sc], without_names(experts, list(sc.new)), **kwargs)
        hits += sum(r["correct"] for r in res["rows"])
        total += res["n"]
    return hits / total if total else float("nan")


def run(scenario=None, *, runs: int | None = None, seed: int = 0, quiet: bool = False,
        protocol: str = "paper") -> Result:
    """Accuracy (share of new objects in the person's receptacle) per configuration on the dev
    scenarios (used for tuning) and the held-out test scenarios (never tuned on), and the time to
    place one scenario's new objects (median over `runs` repeats, after start-up). `scenario` is
    ignored: these are our own household scenarios. Not an experiment of the paper, so both
    protocols run the same table, whose "paper method" rows are the paper's placement method."""
    from tidyplan.preferences.experts.expert import Expert
    from tidyplan.preferences.experts.household import evaluate_household, load_household
    from tidyplan.experiments.protocol import check_protocol
    from tidyplan.preferences.experts.placement import place_objects

    check_protocol(protocol)
    runs = 3 if runs is None else int(runs)
    splits = {s: load_household(s) for s in ("dev", "test")}
    configs = configurations()
    progress = Progress("household", len(configs) * 2 + 4, quiet)
    acc: dict[str, dict[str, float]] = {}
    rows_out: dict[str, list] = {}
    for name, (experts, kwargs) in configs.items():
        acc[name] = {}
        for split, scenarios in splits.items():
            res = evaluate_household(scenarios, experts, **kwargs)
            acc[name][split] = res["accuracy"]
            rows_out[f"{name} / {split}"] = [r for r in res["rows"] if not r["correct"]]
            progress.step(f"{name} {split}")
    household, defaults = configs["tidyplan place (defaults: learned)"]
    no_backoff = [Expert(e.name, e.hierarchy, e.grounding, e.default, e.modifiers, e.things_only, None)
                  if isinstance(e, Expert) else e for e in household]
    for name, exps in (("defaults, new objects' names removed from our tree", household),
                       ("  same, without the WordNet backoff", no_backoff)):
        acc[name] = {split: evaluate_out_of_vocabulary(scs, exps, **defaults) for split, scs in splits.items()}
        progress.step(name)
    from tidyplan.experiments.housekeep import household_cases, score
    from tidyplan.experiments.taxonomy_homes import CROWD_NAMED, crowd_named, receptacle_names, under_names

    crowd_names = receptacle_names(defaults["container_voters"])
    if crowd_names:

        def placer(case):
            return place_objects(case.arrangement, list(case.truth), household, **defaults).assignment
        acc[CROWD_NAMED.replace("tidyplan place", "defaults")] = {
            split: score([c for c in household_cases(split) if len(c.arrangement) <= len(crowd_names)],
                         under_names(placer, lambda c: crowd_named(c, crowd_names)))["accuracy"]
            for split in splits}
        progress.step("crowd names")
    alone = alone_and_baselines(splits, household, defaults["container_voters"])
    progress.step("each expert alone, baselines")
    times = []
    for sc in splits["dev"] + splits["test"]:
        arrangement = sc.arrangement()
        reps = []
        for _ in range(runs):
            t = time.perf_counter()
            place_objects(arrangement, list(sc.new), household, **defaults)
            reps.append(time.perf_counter() - t)
        times.append(float(np.median(reps)))
    n = {s: sum(len(sc.new) for sc in v) for s, v in splits.items()}
    tables = [Table("Household scenarios (SYNTHETIC, written by us): new objects put in the person's receptacle",
                    ["configuration", f"dev ({n['dev']} objects, tuned on)", f"test ({n['test']} objects, held out)"],
                    [[k, v["dev"], v["test"]] for k, v in acc.items()], note=PAPER_NOTE),
              Table("Each expert alone, without our tree, and the two baselines (SYNTHETIC)",
                    ["configuration", "dev (tuned on)", "test (held out)"],
                    [[k, v["dev"], v["test"]] for k, v in alone.items()],
                    note="our household tree knows every object of these scenarios: it was written with them; "
                         "'without our household tree' is closer to a stranger's home, whose new objects it does not know"),
              Table("Time to place one scenario's new objects (after start-up)",
                    ["scenarios", "median ms", "max ms"],
                    [[len(times), 1000 * float(np.median(times)), 1000 * float(np.max(times))]])]
    plots = [Plot("accuracy", "Household: new objects placed correctly", "configuration", "accuracy",
                  [SHORT.get(k, k[:10]) for k in acc],
                  {"dev (tuned on)": [v["dev"] for v in acc.values()],
                   "test (held out)": [v["test"] for v in acc.values()]},
                  kind="bar", ylim=(0, 1.02))]
    config = {"splits": {s: len(v) for s, v in splits.items()}, "objects": n, "runs": runs,
              "configurations": {k: {kk: [x.name for x in vv] if kk == "container_voters" else vv
                                     for kk, vv in v[1].items()} for k, v in configs.items()}}
    data = {"accuracy": acc, "alone_and_baselines": alone, "errors": rows_out, "seconds_per_scenario": times, "paper": PAPER_NOTE}
    return Result("household", config, data, tables, plots, synthetic=True, paper_rows=PAPER_RUN_HERE)
