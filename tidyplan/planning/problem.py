"""Scene + assignment → a unified-planning problem for a tidy domain, written and read as PDDL."""

from __future__ import annotations

import os
import re
import stat
from dataclasses import dataclass
from pathlib import Path
from typing import Mapping

from tidyplan.atomic import atomic_write_text
from tidyplan.errors import InputError, UnknownObjectError
from tidyplan.inputs import decode_text, read_bytes, read_text
from tidyplan.planning.domains import domain_path
from tidyplan.planning.errors import MalformedPDDLError
from tidyplan.planning.names import NameMap
from tidyplan.planning.scene import Scene


@dataclass(frozen=True, eq=False)
class TidyProblem:
    """A planning problem: the unified-planning `problem`, the `names` map, and the domain file it uses."""

    problem: object  # unified_planning.model.Problem
    names: NameMap
    domain_path: Path
    problem_path: Path | None = None

    def pddl(self) -> str:
        """The problem as PDDL text, headed by comment lines that record renamed names."""
        from unified_planning.io import PDDLWriter

        text = PDDLWriter(self.problem).get_problem()
        # PDDLWriter names the problem "<name>-problem" of domain "<name>-domain"; we keep the hand-written
        # domain, so point the problem at it and keep the name, which makes the round trip exact.
        text = re.sub(r"^\(define \(problem .*?\)\n \(:domain .*?\)\n",
                      f"(define (problem {self.problem.name})\n (:domain {_domain_name(self.domain_path)})\n",
                      text, count=1)
        return self.names.header() + text

    def write(self, path: str | Path, domain_out: str | Path | None = None) -> Path:
        """Write the problem (and, if asked, a copy of the domain) atomically; returns the problem path."""
        atomic_write_text(path, self.pddl())
        if domain_out is not None:
            atomic_write_text(domain_out, self.domain_path.read_text(encoding="utf-8"))
        return Path(path)

    @property
    def goal_atoms(self) -> list[tuple[str, tuple[str, ...]]]:
        """The goal as (predicate, PDDL args) atoms."""
        atoms = []
        for g in self.problem.goals:
            parts = g.args if g.is_and() else [g]
            for a in parts:
                atoms.append((a.fluent().name, tuple(str(x) for x in a.args)))
        return atoms


def _domain_name(path: Path) -> str:
    return _read_domain(path).name


_DOMAIN_CACHE: dict[tuple, object] = {}


def _read_domain(path: Path):
    """The domain alone as a unified-planning problem (cached by path and modification time)."""
    st = path.stat()
    key = (str(path.resolve()), st.st_mtime_ns, st.st_size)
    if key not in _DOMAIN_CACHE:
        from unified_planning.io import PDDLReader

        _DOMAIN_CACHE[key] = _parse(lambda: PDDLReader().parse_problem(str(path)), path)
    return _DOMAIN_CACHE[key]


_LINE = re.compile(r"line:? (\d+)")


def _parse(fn, path: Path):
    # unified-planning reports syntax errors as pyparsing exceptions (with .lineno) or as SyntaxError /
    # its own exceptions whose message says "line: N"; turn all of them into one error naming file+line.
    try:
        return fn()
    except FileNotFoundError as exc:
        raise InputError(f"cannot read: {exc.strerror}", path=str(path)) from None
    except Exception as exc:  # noqa: BLE001 - any parser failure is a malformed file
        line = getattr(exc, "lineno", None)
        if line is None:
            m = _LINE.search(str(exc))
            line = int(m.group(1)) if m else None
        msg = getattr(exc, "msg", None) or str(exc) or type(exc).__name__
        raise MalformedPDDLError(f"malformed PDDL: {msg}", path=str(path), line=line) from None


def read_problem(domain: str | Path, problem_path: str | Path) -> TidyProblem:
    """Parse a domain and problem file; raises MalformedPDDLError naming the file and line at fault."""
    dpath = domain_path(domain)
    ppath = Path(problem_path)
    from unified_planning.io import PDDLReader

    # Both files are read once, bounded, through the input boundary; the parser gets the text, so a
    # device or a pipe given as the problem is never read again (the planner is given our own copy).
    dtext = read_text(dpath, what="PDDL domain")
    raw = read_bytes(ppath, what="PDDL problem")
    text = decode_text(raw, path=str(ppath), what="PDDL problem")
    for where, source in ((dpath, dtext), (ppath, text)):
        _check_ascii(source, where)
    _check_domain_name(dtext, text, dpath, ppath)
    try:
        problem = PDDLReader().parse_problem_string(dtext, text)
    except Exception:  # noqa: BLE001 - find out which file is at fault, then report it with its line
        _parse(lambda: PDDLReader().parse_problem_string(dtext), dpath)  # raises if the domain is at fault
        problem = _parse(lambda: PDDLReader().parse_problem_string(dtext, text), ppath)
    # The file records only renamed names; items and locations that kept theirs map to themselves.
    renamed = NameMap.from_header(text, path=str(ppath))
    known = set(renamed.from_pddl)
    pairs = list(renamed.pairs) + [(o.name, o.name) for o in problem.all_objects
                                   if o.type.name in ("item", "location") and o.name not in known]
    # The planners re-read the file: give them our own copy (see solve) unless it is a plain file as we read it.
    as_read = stat.S_ISREG(os.stat(ppath).st_mode) and not raw.startswith(b"\xef\xbb\xbf")
    return TidyProblem(problem, NameMap(tuple(sorted(pairs))), dpath, ppath if as_read else None)


def _check_ascii(text: str, path: Path) -> None:
    """MalformedPDDLError at the first non-ASCII character outside a `;` comment (PDDL is ASCII; our own
    non-ASCII names live in the header comments; Fast Downward refuses them with a crash)."""
    if text.isascii():
        return
    for lineno, line in enumerate(text.splitlines(), start=1):
        code = line.split(";", 1)[0]
        if not code.isascii():
            bad = next(c for c in code if not c.isascii())
            raise MalformedPDDLError(f"non-ASCII character {bad!r} outside a comment (PDDL names are ASCII)",
                                     path=str(path), line=lineno)


_DEFINE = re.compile(r"\(\s*define\s*\(\s*domain\s+([^\s()]+)\s*\)", re.IGNORECASE)
_USES = re.compile(r"\(\s*:domain\s+([^\s()]+)\s*\)", re.IGNORECASE)


def _without_comments(text: str) -> str:
    return re.sub(r";[^\n]*", "", text)


def _check_domain_name(dtext: str, ptext: str, dpath: Path, ppath: Path) -> None:
    """MalformedPDDLError when the problem's (:domain NAME) is not the domain file's name (planners differ
    in what they do then; Fast Downward crashes)."""
    defined = _DEFINE.search(_without_comments(dtext))
    clean = _without_comments(ptext)
    uses = _USES.search(clean)
    if defined and uses and defined.group(1).lower() != uses.group(1).lower():
        line = clean.count("\n", 0, uses.start()) + 1
        raise MalformedPDDLError(f"the problem is for domain {uses.group(1)!r} but {dpath.name} defines "
                                 f"{defined.group(1)!r}", path=str(ppath), line=line)


def check_assignment(scene: Scene, assignment: Mapping[str, str]) -> None:
    """Raise UnknownObjectError for an assigned object or container the scene does not have."""
    objects = set(scene.all_objects)
    locations = set(scene.locations)
    for obj, container in assignment.items():
        if obj not in objects:
            raise UnknownObjectError(f"assigned object {obj!r} is not in the scene")
        if container not in locations:
            raise UnknownObjectError(f"{obj!r} is assigned to {container!r}, which is not a location in the scene")


def build_problem(scene: Scene, assignment: Mapping[str, str], *, domain: str | Path = "tidy",
                  name: str = "tidy") -> TidyProblem:
    """The problem of bringing every assigned object onto its container (goal atoms `on(obj, container)`)
    from `scene`, in `domain` ("tidy", "tidy-capacity" or a domain file with the same predicates)."""
    from unified_planning.model import Object
    from unified_planning.shortcuts import And

    check_assignment(scene, assignment)
    dpath = domain_path(domain)
    base = _read_domain(dpath)
    counted = base.has_fluent("free")
    caps = scene.capacities if counted else {}
    occupancy: dict[str, int] = {}
    for _, loc in scene.objects:
        occupancy[loc] = occupancy.get(loc, 0) + 1
    top = max(caps.values(), default=0)
    # A location can never receive more objects than the scene has, so a larger capacity is the same as
    # that many free slots: counting beyond it would only make the problem huge (a capacity of 10^5 hung).
    total = len(scene.all_objects)
    if counted:
        caps = {loc: min(cap, total) for loc, cap in caps.items()}
        top = max(caps.values(), default=0)
    count_names = [f"n{k}" for k in range(top + 1)] if counted else []
    names = NameMap.build(list(scene.all_objects) + list(scene.locations), reserved=count_names)

    problem = base.clone()
    problem.name = NameMap.build([name]).pddl(name)
    item_t, loc_t = problem.user_type("item"), problem.user_type("location")
    items = {o: Object(names.pddl(o), item_t) for o in scene.all_objects}
    locs = {l: Object(names.pddl(l), loc_t) for l in scene.locations}
    problem.add_objects(list(items.values()) + list(locs.values()))

    robot_at, on, path = problem.fluent("robot-at"), problem.fluent("on"), problem.fluent("path")
    init = problem.set_initial_value
    init(robot_at(locs[scene.robot]), True)
    if scene.holding is None:
        init(problem.fluent("hand-empty")(), True)
    else:
        init(problem.fluent("holding")(items[scene.holding]), True)
    for obj, loc in scene.objects:
        init(on(items[obj], locs[loc]), True)
    for a in scene.locations:
        for b in scene.locations:
            if a != b:
                init(path(locs[a], locs[b]), True)

    if counted:
        count_t = problem.user_type("count")
        counts = [Object(n, count_t) for n in count_names]
        problem.add_objects(counts)
        succ, free, unlimited = problem.fluent("succ"), problem.fluent("free"), problem.fluent("unlimited")
        for k in range(top):
            init(succ(counts[k], counts[k + 1]), True)
        for loc in scene.locations:
            if loc in caps:
                left = caps[loc] - occupancy.get(loc, 0)
                if left < 0:
                    raise InputError(f"location {loc!r} holds {occupancy[loc]} objects but its capacity is {caps[loc]}")
                init(free(locs[loc], counts[left]), True)
            else:
                init(unlimited(locs[loc]), True)

    goals = [on(items[o], locs[c]) for o, c in assignment.items()]
    # PDDLReader reads `(:goal (and a b))` back as one conjunction, so we build it as one.
    if len(goals) > 1:
        problem.add_goal(And(*goals))
    elif goals:
        problem.add_goal(goals[0])
    return TidyProblem(problem, names, dpath)
