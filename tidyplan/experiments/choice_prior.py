"""Fit the container-choice prior shipped in tidyplan/preferences/experts/data/choice_prior.json.

python -m tidyplan.experiments.choice_prior [--out PATH] [--annotations CSV]

Development data only: the Housekeep rooms' *train* objects (each left out in turn, every receptacle
the annotators call right counting as right), our synthetic household *dev* scenarios' example
placements, and the synthetic groceries participants (seed 0) with a model fitted on that survey (so
that the collaborative model's votes and the grocery experts have prior weights too). Housekeep's val objects, our household test scenarios and every held-out benchmark stay
out, so the figures of `tidyplan evaluate housekeep-dev` and `household` on them are not tuned on.
"""

from __future__ import annotations

import argparse
import dataclasses
import sys

RIDGE = 1.0      # pull of the pooled weights towards zero
# Attribute trees no development home gives evidence on (nobody there keeps things by material or size;
# the dirty things are alone in their baskets, so leave-one-out has no example of them) start with the
# colour tree's weights: the same kind of evidence, a word naming the sorting attribute.
BORROW = {"material": "colour", "size-words": "colour", "condition": "colour", "lightness": "colour"}
# Chosen by cross-validation over Housekeep's train objects (tidyplan.experiments.housekeep.fold_cases:
# whole rooms and small homes) and on our synthetic household dev scenarios, never on val:
# - a real room weighs 10 times a synthetic home: ours flatter our own trees;
# - a home's own leave-one-out examples barely move single weights (penalty STRENGTH + PER_EXAMPLE * n;
#   at 1 + 0 they overfit: the learned choice fell below the most-filled container on the real rooms),
# - but scale each voter's votes as a whole freely (SCALE_STRENGTH): a home that sorts by colour needs
#   one number for it.
SOURCES = {"housekeep": 10.0, "household": 1.0, "groceries": 1.0}  # weight of each home of each source
# Each voter's votes are divided by their spread over the real rooms and our household homes, relative
# to WordNet's (choice.vote_spreads): a ridge on raw votes held MiniLM's narrow cosines back. Measured
# (cross-validation over Housekeep's train objects, our household dev homes without our tree): see the
# docs/placement.md, "one scale for every voter".
SPREAD_SOURCES = ("housekeep", "household")
SPREAD_REFERENCE = "wordnet"
PER_EXAMPLE = 2.0
STRENGTH = 30.0
SCALE_STRENGTH = 1.0


def fit(annotations=None, rooms=None, sources=None, per_example=None, without=()):
    """The Prior fitted on the development homes (see the module docstring); `rooms` (RoomScenarios)
    replace the Housekeep rooms read from `annotations` (cross-validation folds); the experts named in
    `without` are left out of the Housekeep and household homes (an ablation)."""
    from tidyplan.experiments.housekeep import default_experts
    from tidyplan.preferences import PreferenceModel
    from tidyplan.preferences.experts.choice import fit_prior, vote_spreads
    from tidyplan.preferences.experts.collaborative import CollaborativeVoter
    from tidyplan.preferences.experts.household import load_household
    from tidyplan.preferences.experts.placement import arrangement_probes
    from tidyplan.preferences.experts.registry import resolve_experts
    from tidyplan.scenarios import load_scenario
    from tidyplan.scenarios.housekeep import load_rooms

    rooms = load_rooms(annotations) if rooms is None else rooms
    experts = [e for name, e in default_experts().items() if name not in without]
    share = {**SOURCES, **(sources or {})}
    per_example = PER_EXAMPLE if per_example is None else per_example
    by_source = {"housekeep": [(sc.arrangement(), sc.right_for_seen(), experts, share["housekeep"]) for sc in rooms],
                 "household": [(sc.arrangement(), None, experts, share["household"]) for sc in load_household("dev")]}
    spreads = vote_spreads([by_source[s] for s in SPREAD_SOURCES], SPREAD_REFERENCE)
    for expert, donor in BORROW.items():  # no development home varies them: they are scaled as their donor
        if expert not in spreads and donor in spreads:
            spreads[expert] = spreads[donor]
    homes = by_source["housekeep"] + by_source["household"]
    groceries = load_scenario("groceries", seed=0)
    model = PreferenceModel(seed=0).fit(groceries.ratings)
    grocers = resolve_experts(["groceries"])
    homes += [(arr, None, grocers + [CollaborativeVoter(model, arrangement_probes(arr))], share["groceries"])
              for arr in groceries.arrangements]
    note = (f"fitted by tidyplan.experiments.choice_prior on {len(rooms)} Housekeep rooms (train objects "
            f"only), our synthetic household dev scenarios and {len(groceries.arrangements)} synthetic grocery "
            f"participants (seed 0); a home of each weighs {share}; ridge {RIDGE}"
            + (f"; without {', '.join(without)}" if without else "")
            + f"; votes divided by their spread relative to {SPREAD_REFERENCE}'s over {' and '.join(SPREAD_SOURCES)}")
    prior = fit_prior(homes, ridge=RIDGE, strength=STRENGTH, note=note, per_example=per_example,
                      scale_strength=SCALE_STRENGTH, spreads=spreads)
    weights = dict(prior.weights)
    for expert, donor in BORROW.items():
        for key, w in prior.weights.items():
            if key.startswith(donor + "."):
                weights[expert + key[len(donor):]] = w
    note += "; " + ", ".join(f"{e} starts with {d}'s weights" for e, d in BORROW.items())
    return dataclasses.replace(prior, weights=weights, note=note)


def main(argv=None) -> int:
    from tidyplan.errors import TidyplanError
    from tidyplan.preferences.experts.choice import PRIOR_FILE

    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default=str(PRIOR_FILE), help="where to write the prior (default: the shipped file)")
    parser.add_argument("--annotations", help="Housekeep annotations CSV (default: $TIDYPLAN_HOUSEKEEP or shared/data)")
    args = parser.parse_args(argv)
    try:
        prior = fit(args.annotations)
    except TidyplanError as exc:
        print(f"choice_prior: error: {exc}", file=sys.stderr)
        return exc.exit_code
    prior.save(args.out)
    for k, v in sorted(prior.weights.items()):
        print(f"{k:24s} {v:+.3f}")
    print(f"wrote {args.out}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
