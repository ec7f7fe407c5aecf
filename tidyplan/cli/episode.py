"""Run one tidy-up episode in simulation: look at a participant's shelves, infer their taste, put the
table's objects where they would, plan, execute with the robot, and score the result.

Exit codes: 0 every goal met; 32 the robot gave up (report.json says why); 30 a stage could not run;
31 a part of tidyplan the episode needs is missing; 3 bad input."""

from __future__ import annotations

import argparse
import sys

from tidyplan.cli.options import seed, whole


def configure(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--scenario", default="groceries",
                        help="synthetic scenario (default: groceries); with --scene, its survey and experts are the "
                             "crowd's data unless --ratings/--model and --experts say otherwise")
    parser.add_argument("--scene", metavar="ROOM.yaml", default=None,
                        help="your own room: furniture, objects, what stands on the table gets tidied (README: "
                             "'Your own room'; example sim/scenes/my_room.yaml)")
    parser.add_argument("--arrangement", metavar="ARR.yaml", default=None,
                        help="the person's own arrangement elsewhere ({container: [objects]}): more evidence of "
                             "their taste")
    parser.add_argument("--user", type=whole(0), default=None, help="participant index (default: 0; not with --scene)")
    parser.add_argument("--seed", type=seed, default=None,
                        help="chooses the table objects and the jitter (default: 0; with --scene: the file's seed)")
    parser.add_argument("--objects", type=whole(1), default=None,
                        help="objects moved to the table, O (default: 5; not with --scene)")
    parser.add_argument("--experts", metavar="E[,E...]", default=None,
                        help="experts for the objects and pairs the model never saw, as `tidyplan place --experts` "
                             "takes them (household: the sentence embedding, WordNet, our trees and the crowd "
                             "model; none: the pair model alone; default: the scenario's own set, e.g. groceries' "
                             "three store trees)")
    parser.add_argument("--planner", default="fd", help="planner name (see `tidyplan planners`; default: fd)")
    parser.add_argument("--out", default=None, help="directory for report.json, PDDL, plan, images, summary "
                        "(new or empty)")
    parser.add_argument("--force", action="store_true",
                        help="reuse a non-empty --out: first clear the files an earlier episode left there")
    parser.add_argument("--ratings", metavar="SURVEY.csv", default=None,
                        help="the crowd's pair ratings to fit (default: the scenario's synthetic survey)")
    parser.add_argument("--model", metavar="MODEL.json", default=None,
                        help="a fitted pair model (`tidyplan fit -o`), used as it is")
    parser.add_argument("--learn", action="store_true",
                        help="lifelong learning: add the final arrangement to the ratings (needs --learn-to)")
    parser.add_argument("--learn-to", metavar="PATH", default=None,
                        help="learn, writing the grown ratings CSV here (the only file learning writes; "
                             "use it later with --ratings PATH)")
    parser.add_argument("--max-replans", type=whole(0, 100), default=3,
                        help="re-plans before giving up, 0..100 (default: 3)")
    parser.add_argument("--slip", action="append", default=[], metavar="OBJECT",
                        help="inject a failure: the first grasp of OBJECT slips (repeatable)")
    parser.add_argument("--slip-always", action="append", default=[], metavar="OBJECT",
                        help="inject a failure: every grasp of OBJECT slips (the episode must give up)")
    parser.add_argument("--cache", default=None, help="model cache directory (default: ~/.cache/tidyplan)")
    parser.add_argument("--no-images", action="store_true", help="skip the before/after renders")
    parser.add_argument("--video", metavar="RUN.mp4", default=None,
                        help="record the room camera to this MP4 (a time-lapse, see --video-speed)")
    parser.add_argument("--video-fps", type=int, default=10, help="video frame rate (default: 10)")
    parser.add_argument("--video-speed", type=float, default=8.0,
                        help="the video plays at this many times simulated time (default: 8; each frame "
                             "costs a render, see bench/bench_episode.py)")
    parser.add_argument("--gui", action="store_true",
                        help="show the episode in pybullet's GUI, paced to real time (needs a display)")
    parser.add_argument("--json", action="store_true", help="print the result as JSON (report.json's content)")


def run(args: argparse.Namespace) -> int:
    from tidyplan.atomic import ensure_folder, forget_input
    from tidyplan.sim.errors import SceneError
    from tidyplan.episode import EpisodeConfig, run_episode
    from tidyplan.errors import InputError, input_errors_from

    if args.learn and not args.learn_to:
        raise InputError("--learn needs --learn-to PATH: learning writes only where you say, never into the "
                         "shared cache")
    if args.ratings and args.model:
        raise InputError("give --ratings SURVEY.csv or --model MODEL.json, not both")
    if args.scene and (args.user is not None or args.objects is not None):
        raise InputError("--user and --objects choose a scenario participant's episode; with --scene the room "
                         "file says what is on the table")
    if args.learn_to and args.ratings:  # growing the ratings in place (--ratings F --learn-to F) is allowed
        forget_input(args.ratings)
    for label, folder in (("--out", args.out), ("--cache", args.cache)):
        if folder:  # a folder that cannot be made fails now, not after the world is built
            ensure_folder(folder, label)
    config = EpisodeConfig(
        scenario=args.scenario, user=args.user or 0, seed=args.seed or 0, planner=args.planner,
        n_table=5 if args.objects is None else args.objects, scene_path=args.scene, experts=args.experts,
        arrangement_path=args.arrangement,
        max_replans=args.max_replans, learn_to=args.learn_to, ratings_path=args.ratings, model_path=args.model,
        faults=tuple((o, "slip") for o in args.slip) + tuple((o, "slip-always") for o in args.slip_always),
        cache_dir=args.cache, images=not args.no_images, video=args.video, video_fps=args.video_fps,
        video_speed=args.video_speed, gui=args.gui)
    with input_errors_from(SceneError):  # the world's file errors are input errors here (exit 3)
        result = run_episode(config, out=args.out, force=args.force)
    if args.out:
        print(f"wrote {args.out}/report.json and {args.out}/report.html", file=sys.stderr)
    if args.json:
        import json
        from dataclasses import asdict

        print(json.dumps({"verdict": result.verdict, "config": asdict(result.config),
                          "assignment": dict(result.assignment), "final": dict(result.final),
                          "scores": result.scores, "execution": result.execution, "timings_s": result.timings,
                          "files": result.files}, indent=2, default=str))
    else:
        print(result.verdict)
    return 0 if result.execution["ok"] else 32
