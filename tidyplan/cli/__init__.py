"""The `tidyplan` command: one explicit registry of verbs, each implemented in its own module."""

from __future__ import annotations

import argparse
import importlib
import sys

from tidyplan.atomic import forget_inputs, note_input
from tidyplan.errors import TidyplanError
from tidyplan.signals import interrupt_of, reset_in_child, termination_raises

# verb -> (module, one-line help). A verb module defines `configure(parser)` and `run(args) -> int`
# and imports its heavy dependencies inside `run`, so that `tidyplan --help` stays fast and the
# planning and preference verbs never import pybullet.
VERBS: dict[str, tuple[str, str]] = {
    # prefs-core
    "fit": ("tidyplan.cli.fit", "fit the preference model (biased matrix factorisation) to a survey CSV"),
    "predict": ("tidyplan.cli.predict", "predict a new user's pair ratings from her probe ratings"),
    "arrange": ("tidyplan.cli.arrange", "a whole new arrangement for the user an arrangement reveals"),
    "place": ("tidyplan.cli.place", "put objects into an arrangement's containers, which stay as they are"),
    "probe": ("tidyplan.cli.probe", "ask a new user the most informative pairs, then predict her ratings and arrangement"),
    # prefs-exp
    "scenario": ("tidyplan.cli.scenario", "write a synthetic scenario's survey CSV and arrangement YAMLs"),
    "evaluate": ("tidyplan.cli.evaluate", "run one of the paper's experiments: tables, JSON and PNG plots"),
    # planning (pddl)
    "problem": ("tidyplan.cli.problem", "write the PDDL problem for a scene and an assignment"),
    "plan": ("tidyplan.cli.plan", "solve a PDDL problem with a chosen planner and print the validated plan"),
    "planners": ("tidyplan.cli.planners", "list the planners tidyplan can call here"),
    # sim
    "perceive": ("tidyplan.cli.perceive", "render a simulated scene and print the arrangement perception observes"),
    # episode
    "episode": ("tidyplan.cli.episode", "run one simulated tidy-up episode end to end and score it"),
    "report": ("tidyplan.cli.report", "HTML pages for episode directories and an index page across them"),
    # experts
    "extend": ("tidyplan.cli.extend", "add expert-generated ratings for pairs nobody rated (the paper's R')"),
}


# Argument destinations that name outputs; every other argument naming an existing file is an input,
# which no output of the same command may replace (`fit s.csv -o s.csv`).
OUTPUT_DESTS = frozenset({"out", "output", "domain_out", "save_images", "cache", "learn_to", "video"})


def build_parser(verbs: list[str] | None = None) -> argparse.ArgumentParser:
    """The argument parser with one sub-parser per registered verb (or only for `verbs`: each verb
    module is imported to configure its sub-parser, and `main` builds only the one it runs)."""
    from tidyplan import __version__

    parser = argparse.ArgumentParser(
        prog="tidyplan",
        description="Predict how a person organises their things, plan the tidy-up, and execute it.",
    )
    parser.add_argument("--version", action="version", version=f"tidyplan {__version__}")
    parser.add_argument("--plugin", action="append", default=[], metavar="MODULE", dest="plugins_top",
                        help=PLUGIN_HELP)
    sub = parser.add_subparsers(dest="verb", metavar="VERB")
    for verb, (module_name, help_text) in VERBS.items():
        if verbs is not None and verb not in verbs:
            continue
        module = importlib.import_module(module_name)
        p = sub.add_parser(verb, help=help_text, description=getattr(module, "__doc__", help_text))
        module.configure(p)
        p.add_argument("--plugin", action="append", default=[], metavar="MODULE", dest="plugins", help=PLUGIN_HELP)
        p.set_defaults(_run=module.run, _outputs=getattr(module, "OUTPUTS", OUTPUT_DESTS))
    return parser


PLUGIN_HELP = ("import MODULE (a dotted path) first, so the planners and experts it registers can be named "
               "(repeatable); installed packages' entry points (groups tidyplan.planners, tidyplan.experts) "
               "load by themselves")


def verb_of(argv: list[str]) -> str | None:
    """The registered verb `argv` runs, or None when it asks for top-level help or the version,
    names no verb, or names an unknown one (the full parser then prints what it prints)."""
    i = 0
    while i < len(argv):
        arg = argv[i]
        if arg == "--plugin":
            i += 2
        elif arg.startswith("--plugin="):
            i += 1
        else:
            return arg if arg in VERBS else None
    return None


def _shortened(message: str, limit: int = 2000) -> str:
    """`message` with its middle cut out when longer than `limit` (a hostile file can hold a huge name)."""
    if len(message) <= limit:
        return message
    return f"{message[:limit // 2]}[... {len(message) - limit} characters cut ...]{message[-limit // 2:]}"


def note_inputs(args: argparse.Namespace) -> None:
    """Record every argument that names an existing file (outputs aside) as an input of this command;
    a verb module's OUTPUTS (argument destinations) replaces the default OUTPUT_DESTS."""
    forget_inputs()
    outputs = getattr(args, "_outputs", OUTPUT_DESTS)
    for dest, value in vars(args).items():
        if dest in outputs or dest.startswith("_"):
            continue
        for v in value if isinstance(value, (list, tuple)) else [value]:
            if isinstance(v, str) and v:
                note_input(v)


def main(argv: list[str] | None = None) -> int:
    """Run the CLI; returns the process exit code (TidyplanError subclasses choose their own; an
    interrupt 130, SIGTERM 143, SIGHUP 129, after the same cleanup)."""
    verb = verb_of(sys.argv[1:] if argv is None else list(argv))
    # one verb's sub-parser, not all fourteen: `tidyplan place` then imports no planning code
    parser = build_parser(None if verb is None else [verb])
    args = parser.parse_args(argv)
    if not getattr(args, "verb", None):
        parser.print_help()
        return 0
    note_inputs(args)
    try:
        with termination_raises():
            from tidyplan.plugins import load_entry_points, load_plugin

            for module in args.plugins_top + getattr(args, "plugins", []):
                load_plugin(module)
            load_entry_points()
            return int(args._run(args) or 0)
    except TidyplanError as exc:
        print(f"tidyplan {args.verb}: error: {_shortened(str(exc))}", file=sys.stderr)
        return exc.exit_code
    except (KeyboardInterrupt, SystemError) as exc:
        stop = interrupt_of(exc)
        if stop is None:
            raise
        code = getattr(stop, "exit_code", 130)
        print(f"tidyplan {args.verb}: " + (f"terminated by {stop}" if code != 130 else "interrupted"), file=sys.stderr)
        return code
    except OSError as exc:  # the environment failed us (a full disk, a vanished file): one line, no traceback
        where = f"{exc.filename}: " if exc.filename else ""
        print(f"tidyplan {args.verb}: error: {_shortened(where + str(exc.strerror or exc))}", file=sys.stderr)
        return 1
    finally:
        forget_inputs()
        if argv is None:  # the real command: a signal from here on meets a process whose outputs are
            reset_in_child()  # complete; let it end the process quietly (no KeyboardInterrupt traceback)


if __name__ == "__main__":
    sys.exit(main())
