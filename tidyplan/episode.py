"""One tidy-up episode end to end: look, infer the person, assign, plan, execute in physics, score."""

from __future__ import annotations

import hashlib
import json
import math
import os
import sys
import time
from dataclasses import asdict, dataclass, field, replace
from pathlib import Path
from typing import Callable, Mapping

import numpy as np

from tidyplan.atomic import atomic_write_bytes, atomic_write_text, ensure_folder
from tidyplan.errors import InputError, TidyplanError

HOME_POSE = (1.8, -0.4, math.pi)  # out of every default room camera's view


class EpisodeError(TidyplanError):
    """An episode could not be run to its end (a stage it needs failed); exit code 30."""

    exit_code = 30


class DependencyMissingError(EpisodeError):
    """A stage of the episode needs a part of tidyplan that is not installed here; exit code 31."""

    exit_code = 31


@dataclass(frozen=True)
class EpisodeConfig:
    """What to run: participant `user` of `scenario` with `n_table` of their objects moved to the
    table (chosen with `seed`), planned with `planner`. `faults` injects failures (("tea", "slip"),);
    `learn_to` is the only place lifelong learning writes; `ratings_path` / `model_path` replace the
    scenario's survey as the crowd's data."""

    scenario: str = "groceries"
    user: int = 0
    seed: int = 0
    planner: str = "fd"
    n_table: int = 5
    scenario_seed: int = 0
    k: int = 3
    reg: float = 0.01
    max_replans: int = 3
    plan_timeout: float = 30.0
    step_budget: float = 60.0      # CPU s one navigate / pick / place may use; an overrun fails that step
    learn_to: str | None = None    # grow the ratings with this episode's final arrangement, written here only
    ratings_path: str | None = None  # the crowd survey CSV to fit (default: the scenario's own survey)
    model_path: str | None = None    # a fitted model JSON to use as it is (`tidyplan fit -o`)
    scene_path: str | None = None    # the user's own room (ROOM.yaml) instead of a scenario participant
    experts: str | None = None       # experts for what the model never saw, as `place --experts` (None: the scenario's set)
    arrangement_path: str | None = None  # the person's own arrangement elsewhere (ARR.yaml): more probes
    faults: tuple[tuple[str, str], ...] = ()
    cache_dir: str | None = None
    images: bool = True
    video: str | None = None  # an MP4 path: frames from the room camera at video_fps of simulated time
    video_fps: int = 10
    video_speed: float = 8.0  # the video plays at this many times simulated time
    gui: bool = False  # pybullet's GUI (needs a display), paced to real time

    def __post_init__(self):
        for key, low in (("user", 0), ("seed", 0), ("n_table", 1), ("scenario_seed", 0), ("k", 1),
                         ("max_replans", 0)):
            value = getattr(self, key)
            if isinstance(value, bool) or not isinstance(value, int) or value < low:
                raise InputError(f"episode {key} must be a whole number >= {low}, not {value!r}")
        if not (isinstance(self.reg, (int, float)) and 0 <= self.reg < math.inf):
            raise InputError(f"episode reg must be a finite number >= 0, not {self.reg!r}")
        if not (isinstance(self.plan_timeout, (int, float)) and 0 < self.plan_timeout < math.inf):
            raise InputError(f"episode plan_timeout must be a finite number of seconds > 0, not {self.plan_timeout!r}")
        for key in ("ratings_path", "model_path", "scene_path", "arrangement_path", "learn_to", "cache_dir", "video"):
            value = getattr(self, key)
            if value is not None and not str(value):  # "" would read as "not given" below
                raise InputError(f"episode {key} names no file (an empty path)")
        if self.experts is not None and not isinstance(self.experts, str):
            raise InputError(f"episode experts must be names in one string, comma-separated (as `tidyplan place "
                             f"--experts` takes them), not {self.experts!r}")
        if isinstance(self.step_budget, bool) or not (isinstance(self.step_budget, (int, float))
                                                       and 0 < self.step_budget < math.inf):
            raise InputError(f"episode step_budget must be a finite number of CPU seconds > 0, not {self.step_budget!r}")


@dataclass(frozen=True)
class Prediction:
    """Predicted pair ratings for the table objects and how each was obtained."""

    ratings: Mapping[tuple[str, str], float]
    source: Mapping[tuple[str, str], str]   # "probe", "cf", "experts" or "none"


@dataclass(frozen=True)
class EpisodeResult:
    """The outcome: the table objects, the assignment, the execution report and the scores."""

    config: EpisodeConfig
    table_objects: tuple[str, ...]
    truth: Mapping[str, str]                 # participant's shelf of every object
    observed: Mapping[str, tuple[str, ...]]  # what perception saw on the shelves before acting
    assignment: Mapping[str, str]
    final: Mapping[str, str | None]          # physics: where each table object ended
    execution: dict
    scores: dict
    timings: dict
    files: dict = field(default_factory=dict)
    preferences: dict = field(default_factory=dict)  # which model and data the episode used

    @property
    def verdict(self) -> str:
        s = self.scores
        aside = self.execution.get("set_aside") or {}
        ok = "OK" if self.execution["ok"] else ("PARTIAL" if aside and s["achieved"] else "FAILED")
        extra = f", set aside: {', '.join(sorted(aside))}" if aside else ""
        person = "" if s["d"] is None else (f", {s['on_participant_shelf']}/{s['n']} on the participant's shelf "
                                            f"(d = {s['d']:.2f})")
        return (f"episode {ok}: {s['achieved']}/{s['n']} placed as planned{person}, "
                f"{self.execution['replans']} re-plans{extra}, {self.timings['total']:.1f} s")


def _progress_default(msg: str) -> None:
    print(msg, file=sys.stderr, flush=True)


# ----- stage: the person's model ---------------------------------------------------------------

def cache_dir(config: EpisodeConfig) -> Path:
    if config.cache_dir:
        return Path(config.cache_dir)
    base = os.environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache")
    return Path(base) / "tidyplan"


def _ratings_digest(ratings) -> str:
    """16 hex digits of SHA-256 over the ratings as a set of (user, object_a, object_b, rating): the same
    for the same ratings however they are stored (every listed user and pair has a rating, so the sorted
    names and each rating's ranks among them say it all). Array-wise: 58,500 ratings in ~10 ms."""
    import numpy as np

    def ranks(names) -> np.ndarray:  # each name's place among them sorted
        out = np.empty(len(names), np.int64)
        out[sorted(range(len(names)), key=names.__getitem__)] = np.arange(len(names))
        return out

    users, pairs = sorted(ratings.users), sorted(ratings.pairs)
    u, pr = ranks(ratings.users)[ratings.cols], ranks(ratings.pairs)[ratings.rows]
    order = np.lexsort((ratings.values, pr, u))
    h = hashlib.sha256(b"tidyplan ratings v2\n")
    h.update(repr((users, pairs)).encode())
    for column in (u[order], pr[order], ratings.values[order].astype("<f8")):
        h.update(np.ascontiguousarray(column).astype(column.dtype.newbyteorder("<")).tobytes())
    return h.hexdigest()[:16]


def learned_column(scenario_name: str, user: int, seed: int) -> str:
    """The ratings column `--learn-to` adds for one episode (participant `user`, `seed`)."""
    return f"episode_{scenario_name}_u{user}_s{seed}"


def survey_ratings(config: EpisodeConfig, scenario, held_out_prefix: str | None = "scenario"):
    """(ratings to fit, what they are): the scenario's survey, or `config.ratings_path`. Columns an
    earlier episode learned from the participant being scored are held out (no training on the
    person the episode then scores); `what` names the data and the held-out columns."""
    from tidyplan.preferences import Ratings

    if config.ratings_path:
        ratings, what = Ratings.from_csv(config.ratings_path), {"ratings": str(config.ratings_path)}
    else:
        ratings = scenario.ratings
        what = {"ratings": f"synthetic {scenario.name} survey (scenario seed {config.scenario_seed})"}
    if held_out_prefix == "scenario":  # learned_column() of any seed of this participant
        held_out_prefix = f"episode_{scenario.name}_u{config.user}_s"
    held_out = sorted(u for u in ratings.users if held_out_prefix and str(u).startswith(held_out_prefix))
    if held_out:
        ratings = ratings.subset_users([u for u in ratings.users if u not in held_out])
    what.update(users=len(ratings.users), pairs=len(ratings.pairs), ratings_sha=_ratings_digest(ratings),
                held_out_users=held_out)
    return ratings, what


def fitted_model(config: EpisodeConfig, ratings, progress=_progress_default):
    """The pair model fitted on `ratings`, loaded from the cache when the same fit was done before
    (keyed by the ratings' content, K, lambda and seed); the cache file is written atomically."""
    from tidyplan.preferences import PreferenceModel

    key = f"{_ratings_digest(ratings)}-k{config.k}-r{config.reg:g}-s{config.scenario_seed}"
    path = cache_dir(config) / f"model-{key}.json"
    if path.exists():
        try:
            cached = PreferenceModel.load(path)  # checks every field: NaN/Inf, shapes, duplicate keys
            if set(cached.pairs_) != set(ratings.pairs) or set(cached.users_) != set(ratings.users):
                raise InputError("its pairs or users are not those of the ratings", path=str(path))
            return cached, path, True
        except InputError as exc:  # a damaged cache is refitted, not trusted
            progress(f"  cached model unusable ({exc}); refitting")
    model = PreferenceModel(k=config.k, reg=config.reg, seed=config.scenario_seed).fit(ratings)
    model.save(path)  # atomic; creates the cache folder
    return model, path, False


def predict_pairs(model, experts, observed: Mapping[str, list[str]], table_objects: list[str],
                  arrangement: Mapping[str, list[str]] | None = None) -> Prediction:
    """Ratings of every pair touching a table object: the fixed pair model with the user inferred from
    the observed arrangement's probes where it knows the pair, the mixture of experts where nobody
    rated it (e.g. 'cake mix'), and nothing (0: apart) if the experts abstain too. `arrangement` (the
    person's own shelves elsewhere) adds probes for pairs the room does not show; a probe, the
    person's own evidence, stands for its pair instead of any prediction."""
    from tidyplan.preferences import pair_key, probes_from_arrangement

    probes = probes_from_arrangement({c: v for c, v in observed.items() if v})
    if arrangement:
        for q, v in probes_from_arrangement({c: v for c, v in arrangement.items() if v}).items():
            probes.setdefault(q, v)
    known, _ = model.split_known(probes)
    shelf_objects = sorted({o for v in observed.values() for o in v})
    pairs = sorted({pair_key(t, o) for t in table_objects for o in shelf_objects + table_objects if t != o})
    ratings: dict[tuple[str, str], float] = {}
    source: dict[tuple[str, str], str] = {}
    cf_pairs = [q for q in pairs if model.knows(q)]
    if cf_pairs and known:
        for q, v in zip(cf_pairs, model.predict_new_user(known, cf_pairs)):
            ratings[q], source[q] = float(v), "cf"
    rest = [q for q in pairs if q not in ratings]
    if rest and experts:
        from tidyplan.preferences.experts import MixtureOfExperts

        objects = sorted({o for q in rest for o in q})
        mixture = MixtureOfExperts(experts).fit(probes, objects)
        # Where the mixture abstains, the confident experts' similarity stands in (the experts'
        # own pair fallback, as `tidyplan place` does it).
        for q, v, sim in zip(rest, mixture.predict(rest), mixture.similarity(rest)):
            v = sim if np.isnan(v) else v
            if not np.isnan(v):
                ratings[q], source[q] = float(v), "experts"
    for q in pairs:
        if q not in ratings:
            ratings[q], source[q] = 0.0, "none"
    for q, v in probes.items():
        ratings[q], source[q] = float(v), "probe"
    return Prediction(ratings, source)


def load_experts(scenario_name: str, spec: str | None = None):
    """(experts, container voters, note): those `spec` names (comma-separated, as `tidyplan place
    --experts` takes them), or with no `spec` the scenario's expert set; the note says why there are
    none (no set for the scenario, the experts package not here). InputError for a `spec` naming an
    unknown expert."""
    try:
        from tidyplan.preferences.experts import EXPERT_SETS, resolve_experts
        from tidyplan.preferences.experts.registry import resolve_voters, split_specs
    except ImportError as exc:
        return None, [], f"experts unavailable ({exc})"
    if spec is not None:
        specs = split_specs(spec)
        if specs == ["none"]:
            return [], [], "no experts (--experts none): the pair model alone"
        experts, voters = resolve_voters(specs, named=f"episode experts {spec!r}")
        return experts, voters, ""
    if scenario_name not in EXPERT_SETS:
        return [], [], f"no expert set for {scenario_name!r}"
    return resolve_experts([scenario_name]), [], ""


def assign(table_objects: list[str], observed: Mapping[str, list[str]], shelves: list[str],
           prediction: Prediction) -> dict[str, str]:
    """Each table object's shelf, by the paper's grouping with the shelves fixed as observed."""
    try:
        from tidyplan.preferences.grouping import place
    except ImportError as exc:
        raise DependencyMissingError(f"tidyplan.preferences.grouping is not available: {exc}") from None
    from tidyplan.preferences import pair_key

    fixed = {s: list(observed.get(s, [])) for s in shelves}

    def rating(a: str, b: str) -> float:
        return prediction.ratings.get(pair_key(a, b), 0.0)

    return dict(place(table_objects, fixed, rating))


def place_unrated(model, experts, observed: Mapping[str, list[str]], shelves: list[str],
                  table_objects: list[str], container_voters=()):
    """The table objects nobody rated (the model never saw them), placed as `tidyplan place` does:
    the learned choice over the experts' votes, the model's, the `container_voters`' and the shelves'
    sizes, fitted on the observed shelves. A `Placement` (with each object's source and confidence),
    or None when there is no such object or no expert."""
    unrated = [o for o in table_objects if o not in set(model.objects_)]
    if not unrated or not (experts or container_voters):
        return None
    from tidyplan.preferences.experts.placement import place_objects

    return place_objects({s: list(observed.get(s, [])) for s in shelves}, unrated, experts, model,
                         container_voters=container_voters)


def provenance(assignment: Mapping[str, str], unrated, known=None) -> dict[str, dict]:
    """{object: {"source", "confidence", "how"}} of an episode's assignment: `unrated`'s (the learned
    choice's Placement) for the objects it placed, else the pair model's grouping, or, for an object
    not in `known` (the model's objects; None: every object), "none": nothing placed it but the
    grouping with every pair of it unrated."""
    out = {}
    for o in assignment:
        if unrated is not None and o in unrated.assignment:
            conf = unrated.confidence.get(o)
            out[o] = {"source": unrated.source[o], "confidence": None if conf is None else round(conf, 4),
                      "how": unrated.how[o]}
        elif known is None or o in known:
            out[o] = {"source": "collaborative model", "confidence": None,
                      "how": "the paper's grouping with the shelves fixed (predicted pair ratings)"}
        else:
            out[o] = {"source": "none", "confidence": None,
                      "how": "nobody rated it and no expert placed it: the paper's grouping, every pair of it at 0"}
    return out


# ----- stage: planning -------------------------------------------------------------------------

def make_planner(config: EpisodeConfig, out: Path | None, counter: list[int]):
    """A function state -> plan (object-name actions) using `config.planner`; writes each problem and
    plan into `out` (problem.pddl / plan.txt, then problem-replan-N.pddl ...)."""
    try:
        from tidyplan.planning import Scene, build_problem, solve
    except ImportError as exc:
        raise DependencyMissingError(f"the planning layer (tidyplan.planning) is not available: {exc}") from None

    def plan(state: dict, assignment: Mapping[str, str]):
        scene = Scene.from_dict(state)
        problem = build_problem(scene, dict(assignment), domain="tidy", name="tidyup")
        n = counter[0]
        counter[0] += 1
        suffix = "" if n == 0 else f"-replan-{n}"
        if out is not None:
            problem.write(out / f"problem{suffix}.pddl", domain_out=out / "domain.pddl" if n == 0 else None)
        result = solve(problem, planner=config.planner, timeout=config.plan_timeout)
        # the robot's primitives in object names (the capacity domain's counted variants folded in)
        actions = result.primitives() if hasattr(result, "primitives") else result.steps()
        if out is not None:
            atomic_write_text(out / f"plan{suffix}.txt", result.pddl())
        return actions

    return plan


# ----- stage: scoring --------------------------------------------------------------------------

def score(table_objects: list[str], assignment: Mapping[str, str], final: Mapping[str, str | None],
          truth: Mapping[str, str] | None, final_all: Mapping[str, str | None],
          verdicts: Mapping[str, dict] | None = None) -> dict:
    """Placements achieved in physics and, when the person's own places are known (`truth`), shelf
    choices matching them and the paper's d; without `truth` those are None. With the final physics
    `verdicts` (`judge_final`), an object in its assigned place that fell over or is not at rest there
    is not achieved either (status "fell over" / "failed its check")."""
    from tidyplan.experiments.metrics import min_moves

    def status(o: str) -> str:
        if final.get(o) != assignment.get(o):
            return "not placed"
        check = (verdicts or {}).get(o, {}).get("physics")
        if check is None or check["ok"]:
            return "placed"
        return "fell over" if not check["upright"] else "failed its check"

    n = len(table_objects)
    per_object = {o: {"assigned": assignment.get(o), "final": final.get(o),
                      "participant": truth[o] if truth else None, "status": status(o)}
                  for o in table_objects}
    achieved = sum(row["status"] == "placed" for row in per_object.values())
    if not truth:
        return {"n": n, "achieved": int(achieved), "chose_participant_shelf": None, "on_participant_shelf": None,
                "d": None, "per_object": per_object}
    chose_right = sum(assignment.get(o) == truth[o] for o in table_objects)
    on_shelf = sum(final.get(o) == truth[o] for o in table_objects)
    computed = {o: (final_all.get(o) or "nowhere") for o in truth}
    d = min_moves(computed, dict(truth)) / n if n else 0.0
    return {"n": n, "achieved": int(achieved), "chose_participant_shelf": int(chose_right),
            "on_participant_shelf": int(on_shelf), "d": float(d), "per_object": per_object}


def lying_in(locations: Mapping, position, height: float) -> str | None:
    """The location an object seen in none lies over in: its seen centre (placed half its height below
    a top marker) is over the location's floor and below it by less than half its height. None if none."""
    x, y, z = (float(v) for v in position)
    for name, loc in locations.items():
        lo, hi = loc.volume_lo, loc.volume_hi
        if lo[0] <= x <= hi[0] and lo[1] <= y <= hi[1] and lo[2] - height / 2 - 0.02 <= z < lo[2]:
            return name
    return None


def judge_final(objects, assignment: Mapping[str, str], world, seen: Mapping, believed) -> dict:
    """Each placed object's final verdicts: from the physics state, and from perception where it saw
    the object; where it did not, the robot's belief (its checked placement) is reported apart."""
    from tidyplan.execution.effects import judge_physics, judge_seen

    out = {}
    for o in objects:
        goal = assignment[o]
        row = {"physics": judge_physics(world.rest_state(o), goal).as_dict()}
        if o in seen:
            loc = seen[o].location
            surface_z = world.locations[loc].surface_z if loc in world.locations else None
            row["perception"] = judge_seen(seen[o], goal, surface_z, world.catalog[o].size[2]).as_dict()
        else:
            row["perception"] = None
            row["belief"] = "placed and checked by the robot, not seen" if o in believed else "unknown"
        out[o] = row
    return out


def verdict_scores(verdicts: Mapping[str, dict]) -> dict:
    """Counts of placements achieved (inside, upright, at rest) by each judge; unseen ones apart."""
    phys = sum(1 for v in verdicts.values() if v["physics"]["ok"])
    seen = [v["perception"] for v in verdicts.values() if v["perception"] is not None]
    return {"achieved_physics": phys, "toppled_physics": sum(1 for v in verdicts.values() if not v["physics"]["upright"]),
            "seen": len(seen), "achieved_seen": sum(1 for v in seen if v["ok"]),
            "toppled_seen": sum(1 for v in seen if not v["upright"]),
            "unseen": len(verdicts) - len(seen)}


# ----- images ------------------------------------------------------------------------------------

OVERVIEW = dict(eye=(1.4, -2.9, 2.2), target=(-0.2, 1.2, 0.7), fov=60.0, width=800, height=600)


def snapshot(world, path: Path, title: str, robot=None) -> None:
    """A PNG of the room from above the corner, the shelf and table cameras and (given `robot`) what
    its pan-tilt head camera sees of the shelf unit, with a title."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from tidyplan.sim.camera import render
    from tidyplan.sim.scene import CameraSpec

    shots = [("room", CameraSpec(**OVERVIEW))]
    shots += [(name, cam) for name, cam in world.views.items() if not name.startswith(("boxes", "closeup"))]
    if robot is not None:
        shelves = [l for l in world.locations.values() if l.kind == "shelf"]
        if shelves:
            lo = np.min([l.volume_lo for l in shelves], axis=0)
            hi = np.max([l.volume_hi for l in shelves], axis=0)
            eye, target = robot.head_camera((lo + hi) / 2)
            shots.append(("robot head camera", CameraSpec(eye=tuple(eye), target=tuple(target), fov=45.0)))
    fig, axes = plt.subplots(1, len(shots), figsize=(4.2 * len(shots), 3.6), dpi=110)
    for ax, (name, cam) in zip(np.atleast_1d(axes), shots):
        ax.imshow(render(world.client, cam, name).view.rgb)
        ax.set_title(name, fontsize=10)
        ax.axis("off")
    fig.suptitle(title, fontsize=11)
    fig.tight_layout()
    import io

    buf = io.BytesIO()
    fig.savefig(buf, format="png")
    plt.close(fig)
    atomic_write_bytes(path, buf.getvalue())


# ----- the episode -------------------------------------------------------------------------------

@dataclass(frozen=True)
class Setting:
    """Where an episode starts: the scene to build, what `tables` hold (the objects to tidy away), the
    `containers` they may go to, and the person's own container of every object when known (`truth`,
    a scenario participant's; None in a user's own room)."""

    title: str
    scene: object                          # sim.scene.SceneSpec
    table_objects: tuple[str, ...]
    containers: tuple[str, ...]
    tables: tuple[str, ...]
    truth: Mapping[str, str] | None
    learned_column: str
    held_out_prefix: str | None            # learned columns of the scored participant (never trained on)


def scenario_setting(config: EpisodeConfig, scenario) -> Setting:
    """Participant `config.user` of `scenario`, `config.n_table` of their objects moved to the table."""
    from tidyplan.sim.scene import scene_from_arrangement

    if not 0 <= config.user < len(scenario.arrangements):
        raise InputError(f"--user must be between 0 and {len(scenario.arrangements) - 1}, got {config.user}")
    arrangement = scenario.arrangements[config.user]
    truth = {o: c for c, objs in arrangement.items() for o in objs}
    table_objects = choose_table_objects(arrangement, config.n_table, config.seed)
    shelves = sorted(set(scenario.containers) | set(arrangement))
    start = {c: [o for o in objs if o not in table_objects] for c, objs in arrangement.items()}
    # every container of the scenario stands in the room, also one whose objects are all on the table
    start = {**{c: [] for c in shelves}, **{c: v for c, v in start.items() if v}}
    start["table"] = list(table_objects)
    scene = scene_from_arrangement(start, seed=config.seed, shelves=max(6, len(shelves)))
    return Setting(f"{scenario.name} participant {config.user}, seed {config.seed}", scene, tuple(table_objects),
                   tuple(shelves), ("table",), truth, learned_column(scenario.name, config.user, config.seed),
                   f"episode_{scenario.name}_u{config.user}_s")


def room_setting(config: EpisodeConfig) -> Setting:
    """The user's own room: ROOM.yaml's furniture and objects; whatever stands on a table is tidied."""
    from tidyplan.execution.files import load_scene

    scene = load_scene(config.scene_path)  # InputError naming file and line when malformed
    if config.seed:
        scene = replace(scene, seed=config.seed)
    tables = tuple(l for l in scene.locations if scene.kind_of(l) == "table")
    containers = tuple(l for l in scene.locations if scene.kind_of(l) != "table")
    table_objects = tuple(sorted(o for o, loc in scene.objects.items() if loc in tables))
    if not tables or not table_objects:
        raise InputError("nothing to tidy: no object stands on a table in this room", path=config.scene_path)
    if not containers:
        raise InputError("the room has no shelf or box to tidy into", path=config.scene_path)
    stem = Path(config.scene_path).stem
    return Setting(f"room {config.scene_path}, seed {scene.seed}", scene, table_objects, containers, tables,
                   None, f"episode_{stem}_s{scene.seed}", None)


FAULTS = ("slip", "slip-always", "topple")


def check_faults(faults, table_objects) -> None:
    """InputError naming the option, the object and the objects that are on the table, for a fault
    injected into an object that is not on the table (it would silently do nothing)."""
    for obj, kind in faults:
        if kind not in FAULTS:
            raise InputError(f"unknown fault {kind!r} for {obj!r} (known: {', '.join(FAULTS)})")
        if obj not in table_objects:
            raise InputError(f"--{kind} {obj!r}: not on the table; the objects on the table are "
                             f"{', '.join(sorted(table_objects))}")


# Files an episode writes into --out (glob patterns); `--force` clears these and nothing else.
# Stages that add outputs add their patterns here (and list the files in report.json "files").
OUTPUT_PATTERNS = ["INCOMPLETE", "report.json", "summary.txt", "domain.pddl", "problem.pddl", "problem-replan-*.pddl",
                   "plan.txt", "plan-replan-*.txt", "before.png", "after.png", "report.html", "before-*.png",
                   "after-*.png"]
VIEWS_DIR = "views"  # the camera views with decoded markers (PNGs only; anything else there is the user's)


# Present in --out from the start of an episode until its last file is written: a folder holding it
# (interrupted, killed, or a stage that failed) is not a result, and a rerun into it clears it.
INCOMPLETE = "INCOMPLETE"


def prepare_out(out: Path, force: bool) -> None:
    """Make `out` ready: created if missing; a non-empty folder is refused (InputError) unless `force`,
    which removes an earlier episode's files (OUTPUT_PATTERNS and what its report.json lists) and
    refuses if anything else is there, so nothing of the user's is ever deleted."""
    import shutil

    if out.exists() and not out.is_dir():
        raise InputError(f"--out {out}: exists and is not a folder")
    present = sorted(out.iterdir()) if out.exists() else []
    if not present:
        out.mkdir(parents=True, exist_ok=True)
        return
    if (out / INCOMPLETE).exists():
        force = True  # an episode that did not finish: its files are cleared as with --force
    if not force:
        names = ", ".join(p.name for p in present[:6]) + (", ..." if len(present) > 6 else "")
        raise InputError(f"--out {out} is not empty ({names}); pick a new folder, or pass --force to clear "
                         "what an earlier episode left there")
    listed: set[str] = set()
    try:
        listed = {str(v) for v in json.loads((out / "report.json").read_text(encoding="utf-8")).get("files", {}).values()}
    except (OSError, ValueError, AttributeError):
        pass
    ours = [p for p in present if p.name in listed or any(p.match(pat) for pat in OUTPUT_PATTERNS)
            or (p.name == VIEWS_DIR and p.is_dir() and not p.is_symlink()
                and all(q.is_file() and q.suffix == ".png" for q in p.iterdir()))]
    others = [p.name for p in present if p not in ours]
    if others:
        raise InputError(f"--out {out} holds files no episode wrote ({', '.join(others[:6])}); --force clears "
                         "only an earlier episode's files: pick a new folder")
    for p in ours:
        if p.is_dir() and not p.is_symlink():
            shutil.rmtree(p)
        else:
            p.unlink()

def choose_table_objects(arrangement: Mapping[str, list[str]], n: int, seed: int) -> list[str]:
    """`n` of the participant's objects, chosen with `seed`, that start on the table."""
    objects = sorted(o for v in arrangement.values() for o in v)
    if not 1 <= n < len(objects):
        raise InputError(f"--objects must be between 1 and {len(objects) - 1}, got {n}")
    rng = np.random.default_rng(seed)
    return sorted(objects[i] for i in rng.choice(len(objects), size=n, replace=False))


def run_episode(config: EpisodeConfig, out: str | Path | None = None,
                progress: Callable[[str], None] = _progress_default, *, force: bool = False) -> EpisodeResult:
    """Run one episode; writes report.json, the problem(s), plan(s), before/after PNGs and summary.txt
    into `out` when given (an empty or new folder; `force` clears an earlier episode's files first).
    Raises InputError for bad options, EpisodeError subclasses when a stage cannot run at all; a
    failed action is not an error (the report says what happened)."""
    from tidyplan.sim.primitives import Scene as PrimScene
    from tidyplan.sim.primitives import SeenObject
    from tidyplan.sim.robot import BasePose, MobileManipulator
    from tidyplan.sim.world import build_world, physics_client
    from tidyplan.execution.effects import judge_seen
    from tidyplan.execution.executor import (Executor, Observation, lying_shape, planning_locations,
                                             surfaces_from_locations)
    from tidyplan.execution.observe import perceive_world
    from tidyplan.scenarios import load_scenario

    t_start = time.perf_counter()
    timings: dict[str, float] = {}
    out = Path(out) if out is not None else None
    if config.gui:
        from tidyplan.report.video import require_display

        if config.video:
            raise InputError("--gui and --video together are not supported: record the video headless")
        require_display()
    # an unknown expert fails now, before --out is touched or a model is fitted
    experts, voters, experts_note = load_experts(config.scenario, config.experts)
    if out is not None:
        prepare_out(out, force)
        atomic_write_text(out / INCOMPLETE, "this episode has not finished (it is running, or was interrupted or "
                          "failed); the files here are not a result. Rerunning into this folder clears them.\n")

    def lap(name: str, t0: float) -> float:
        now = time.perf_counter()
        timings[name] = round(now - t0, 3)
        return now

    try:
        from tidyplan.planning import get_planner
    except ImportError as exc:
        raise DependencyMissingError(f"the planning layer (tidyplan.planning) is not available: {exc}") from None
    get_planner(config.planner)  # an unknown planner fails now, not after the world is built
    scenario = load_scenario(config.scenario, config.scenario_seed)
    setting = room_setting(config) if config.scene_path else scenario_setting(config, scenario)
    table_objects = list(setting.table_objects)
    check_faults(config.faults, table_objects)
    shelves = list(setting.containers)
    extra = None
    if config.arrangement_path:
        from tidyplan.preferences.ratings import read_arrangement

        extra = read_arrangement(config.arrangement_path)
    progress(f"episode: {setting.title}: {len(setting.scene.objects) - len(table_objects)} objects in "
             f"containers, {len(table_objects)} on the table ({', '.join(table_objects)})")

    t = time.perf_counter()
    ratings, preferences = survey_ratings(config, scenario, setting.held_out_prefix)
    if config.arrangement_path:
        preferences["arrangement"] = str(config.arrangement_path)
    if config.model_path:
        from tidyplan.preferences import PreferenceModel

        model, model_path = PreferenceModel.load(config.model_path), Path(config.model_path)
        preferences = {"ratings": f"the data {model_path} was fitted on (given with --model)",
                       **({"arrangement": str(config.arrangement_path)} if config.arrangement_path else {})}
        progress(f"  pair model given: {model_path}")
    else:
        model, model_path, cached = fitted_model(config, ratings, progress)
        progress(f"  pair model {'loaded from' if cached else 'fitted and cached in'} {model_path}")
        preferences["how"] = "loaded from the cache" if cached else "fitted now (and cached)"
        if preferences["held_out_users"]:
            progress(f"  held out {preferences['held_out_users']}: learned from the participant being scored")
    preferences = {"model": str(model_path), **preferences, "k": int(model.k), "reg": float(model.reg),
                   "engine_kind": model.engine_kind}  # "tuned" for a `fit --tuned` model: its user ridge solves the person
    preferences["experts"] = experts_note or (config.experts or f"{scenario.name} expert set")
    t = lap("model", t)
    if experts_note:
        progress(f"  note: {experts_note}")

    import contextlib

    import pybullet

    media: dict = {}
    with physics_client(pybullet.GUI if config.gui else None) as client, contextlib.ExitStack() as stack:
        world = build_world(client, setting.scene)
        hx, hy, hyaw = setting.scene.world.home or HOME_POSE
        robot = MobileManipulator(client, pose=BasePose(hx, hy, hyaw))
        recorder = None
        if config.video:
            from tidyplan.report.video import VideoRecorder

            recorder = stack.enter_context(VideoRecorder(client, config.video, fps=config.video_fps,
                                                           speed=config.video_speed))
            robot.clock = recorder.tick
        elif config.gui:
            from tidyplan.report.video import GuiPacer

            robot.clock = GuiPacer()
        surfaces = surfaces_from_locations(world.locations)
        obstacles = tuple(b for k, b in world.furniture.items() if k != "floor")
        prim = PrimScene(client, robot, dict(world.bodies), obstacles, floor=world.furniture.get("floor"),
                         bounds=(-2.9, -2.9, 2.9, 2.9)).plan_arm_motion(seed=config.seed)
        t = lap("world", t)

        last_seen: dict = {}  # perception's own objects from the latest look (the final judge)

        def perceive() -> Observation:
            seen, renders = perceive_world(world)
            if out is not None and config.images and "camera_views" not in media:
                from tidyplan.report.renders import camera_views

                media["camera_views"] = camera_views(world, seen, renders, out)
            if seen.unseen:
                # Small markers on far boards decode at twice the resolution: look again, zoomed in.
                closer, _ = perceive_world(world, scale=2.0)
                if len(closer.unseen) < len(seen.unseen):
                    progress(f"  looked again at 2x resolution: found {sorted(set(seen.unseen) - set(closer.unseen))}")
                    seen = closer
            objs, toppled, located = {}, [], {}
            for name, o in seen.objects.items():
                w, dpt, h = world.catalog[name].size  # sizes the catalog prints the object with
                objs[name] = SeenObject(name, tuple(float(v) for v in o.position), (w / 2, dpt / 2, h / 2),
                                        float(o.yaw))
                located[name] = o.location or lying_in(world.locations, o.position, h)
                if located[name] is not None and not judge_seen(
                        replace(o, location=located[name]), located[name],
                        world.locations[located[name]].surface_z, h).upright:
                    toppled.append(name)
                    objs[name] = lying_shape(objs[name], world.locations[located[name]].surface_z, o.tilt_deg)
            last_seen.clear()
            last_seen.update(seen.objects)
            return Observation(located, objs, tuple(seen.unseen), tuple(sorted(toppled)))

        if out is not None and config.images:
            snapshot(world, out / "before.png", "before: the person's shelves, objects on the table", robot)
            from tidyplan.report.renders import labelled_renders

            media.setdefault("renders", {})["before"] = labelled_renders(
                world, out, "before", "the person's shelves, the objects on the table")
            t = lap("images_before", t)
        counter = [0]
        planner = make_planner(config, out, counter)
        goals: dict[str, str] = {}
        executor = Executor(prim, surfaces, perceive, planner,
                            world.container_of, BasePose(hx, hy, hyaw), max_replans=config.max_replans,
                            faults=dict(config.faults), progress=progress, rest_state=world.rest_state,
                            step_budget=float(config.step_budget))
        first = executor.look()
        t = lap("perceive", t)
        observed = {c: sorted(o for o, loc in first.located.items() if loc == c) for c in shelves}
        on_table = sorted(o for o, loc in first.located.items() if loc in setting.tables)
        progress(f"  perceived: {sum(len(v) for v in observed.values())} in containers, table: {on_table}, "
                 f"unseen: {list(first.unseen)}")
        missing = sorted(set(table_objects) - set(on_table))
        if missing:
            raise EpisodeError(f"perception does not see {missing} on the table; cannot tidy them")

        prediction = predict_pairs(model, experts, observed, on_table, extra)
        assignment = assign(on_table, observed, shelves, prediction)
        unrated = place_unrated(model, experts, observed, shelves, on_table, voters)
        if unrated is not None:
            assignment.update({o: c for o, c in unrated.assignment.items() if c is not None})
        sources = provenance(assignment, unrated, set(model.objects_))
        goals.update(assignment)
        t = lap("predict_assign", t)
        progress("  assignment: " + ", ".join(f"{o} -> {c}" for o, c in sorted(assignment.items())))

        actions = planner(executor.state(planning_locations(surfaces)), goals)
        t = lap("plan", t)
        progress(f"  plan: {len(actions)} actions with {config.planner}")
        if recorder is not None:
            recorder.hold(1.0)
        report = executor.run(actions, goals)
        if recorder is not None:
            recorder.hold(1.0)
        if report.unseen_kept:
            progress(f"  note: perception missed {list(report.unseen_kept)} at the end; the robot's own "
                     f"checked placements stand for them")
        t = lap("execute", t)
        final = {o: world.container_of(o) for o in on_table}
        verdicts = judge_final(on_table, assignment, world, last_seen, report.unseen_kept)
        motion = prim.motion.summary() if prim.motion is not None else None
        final_all = {o: world.container_of(o) for o in world.bodies}
        if out is not None and config.images:
            snapshot(world, out / "after.png", "after: the robot's placements", robot)
            media.setdefault("renders", {})["after"] = labelled_renders(world, out, "after", "where the robot put them")
            t = lap("images_after", t)

    truth = setting.truth
    scores = score(on_table, assignment, final, truth, final_all, verdicts)
    scores.update(verdict_scores(verdicts))
    for o, v in verdicts.items():
        scores["per_object"][o]["checks"] = v
    for o, why in sources.items():
        scores["per_object"][o].update(why)
    scores["sources"] = {s: sum(1 for v in prediction.source.values() if v == s) for s in ("probe", "cf", "experts", "none")}
    timings["total"] = round(time.perf_counter() - t_start, 3)
    for o, why in report.set_aside.items():
        scores["per_object"][o].update(status="set aside", reason=why)
    learned = None
    if config.learn_to:
        learned = learn(config, setting.learned_column, ratings, final_all, setting.tables)
        preferences["learned_to"] = str(learned)
        progress(f"  learned: the ratings plus this episode's final arrangement written to {learned}")
    execution = {**report.as_dict(), "motion": motion}
    result = EpisodeResult(config, tuple(on_table), truth or {}, {k: tuple(v) for k, v in observed.items()},
                           assignment, final, execution, scores, timings, preferences=preferences)
    if recorder is not None:
        media["video"] = {"path": str(config.video), "frames": recorder.frames, "fps": recorder.fps,
                          "speed": recorder.speed,
                          "simulated_s": round(recorder.simulated_seconds, 2),
                          "render_s": round(recorder.render_seconds, 2)}
        progress(f"  video: {recorder.frames} frames ({recorder.simulated_seconds:.1f} s simulated) in {config.video}")
    if out is not None:
        files = write_outputs(result, out, learned, media)
        result = replace(result, files=files)
    return result


def learn(config: EpisodeConfig, column: str, ratings, final_all: Mapping[str, str | None],
          tables: tuple[str, ...] = ("table",)) -> Path:
    """Lifelong learning: the ratings the episode used plus the arrangement it ended with as a new
    column, written (atomically) to `config.learn_to` and nowhere else; returns that path."""
    from tidyplan.preferences import probes_from_arrangement

    if not config.learn_to:
        raise InputError("learning needs --learn-to PATH (it never writes into the shared cache)")
    arrangement: dict[str, list[str]] = {}
    for o, c in final_all.items():
        if c is not None and c not in tables:
            arrangement.setdefault(c, []).append(o)
    grown = ratings.with_user(column, probes_from_arrangement(arrangement))
    path = Path(config.learn_to)
    grown.to_csv(path)
    return path


def write_outputs(result: EpisodeResult, out: Path, learned: Path | None, media: dict | None = None) -> dict:
    """Write report.json, summary.txt and report.html (the page a person opens) into `out`; the files."""
    media = media or {}
    files = {"report": "report.json", "summary": "summary.txt", "html": "report.html"}
    for name in ("before.png", "after.png", "domain.pddl", "problem.pddl", "plan.txt"):
        if (out / name).exists():
            files[name.split(".")[0] if name.endswith(".png") else name] = name
    video = media.get("video")
    if video:
        vpath = Path(video["path"]).resolve()
        files["video"] = os.path.relpath(vpath, out.resolve())
    for path in sorted(out.glob("problem-replan-*.pddl")) + sorted(out.glob("plan-replan-*.txt")):
        files[path.name] = path.name
    doc = {
        "config": asdict(result.config),
        "synthetic": result.config.scene_path is None,
        "note": ("synthetic scenario generated by tidyplan; not the paper's data" if result.config.scene_path is None
                 else f"the user's own room {result.config.scene_path}, simulated"),
        "table_objects": list(result.table_objects),
        "observed_shelves": {k: list(v) for k, v in result.observed.items()},
        "assignment": dict(result.assignment),
        "final": dict(result.final),
        "participant": {o: result.truth[o] for o in result.table_objects} if result.truth else {},
        "scene": result.config.scene_path,
        "scores": result.scores,
        "execution": result.execution,
        "timings_s": result.timings,
        "preferences": result.preferences,
        "learned_ratings": str(learned) if learned else None,
        "verdict": result.verdict,
        "files": files,
        "renders": media.get("renders", {}),
        "camera_views": media.get("camera_views", []),
        "video": video,
        "complete": True,  # written last; until INCOMPLETE is removed the folder is not a result
    }
    atomic_write_text(out / "report.json", json.dumps(doc, indent=2, default=str) + "\n")
    lines = [result.verdict, ""]
    for o, row in result.scores["per_object"].items():
        mark = "ok" if row["final"] == row["participant"] else "differs"
        aside = f"; set aside: {row['reason']}" if row.get("status") == "set aside" else ""
        person = f", participant {row['participant']} ({mark})" if row["participant"] is not None else ""
        lines.append(f"{o}: assigned {row['assigned']}, ended on {row['final']}{person}{aside}")
    lines += ["", f"re-plans: {result.execution['replans']}",
              "failures: " + ("; ".join(f"({s['action']} {' '.join(s['args'])}): {s['reason']}"
                                        for s in result.execution["steps"] if not s["ok"]) or "none"),
              "timings (s): " + ", ".join(f"{k} {v}" for k, v in result.timings.items()),
              f"model: {result.preferences.get('model')}; data: {result.preferences.get('ratings')}",
              "synthetic scenario generated by tidyplan; not the paper's data" if result.config.scene_path is None
              else f"the user's own room {result.config.scene_path}, simulated (no participant to score against)"]
    atomic_write_text(out / "summary.txt", "\n".join(lines) + "\n")
    from tidyplan.report import write_episode_report

    write_episode_report(out)
    (out / INCOMPLETE).unlink(missing_ok=True)  # the last step: the folder is now a complete result
    return files
