"""Homes to measure placement on: each one's placed objects and where its person put the new ones."""

from __future__ import annotations

import os
from dataclasses import dataclass
from pathlib import Path

from tidyplan.errors import InputError
from tidyplan.inputs import parse_yaml, read_text
from tidyplan.naming import case_key, object_name

HOME_KEYS = ("arrangement", "new")
SUFFIXES = (".yaml", ".yml")


@dataclass(frozen=True)
class Case:
    """One home to place objects in: `arrangement` {container: [objects]}, `truth` {new object: the
    containers that count as right for it}."""

    name: str
    arrangement: dict
    truth: dict


def read_homes(path: str | os.PathLike) -> list[Case]:
    """The homes in `path`: a YAML file of one home ({arrangement: {container: [objects]}, new:
    {object: container or [containers]}}, named by the file's stem) or of several ({homes: {name:
    home}}), or a directory of such files (*.yaml, *.yml; read in name order). InputError names the
    file (and line) of the first fault: an unknown key, containers or objects whose names differ only
    in case, a new object already placed or listed twice, a right container the arrangement lacks, a
    home with nothing to place, two homes of one name (with the other's file)."""
    path = Path(path)
    if path.is_dir():
        files = sorted(p for p in path.iterdir() if p.suffix.lower() in SUFFIXES and p.is_file())
        if not files:
            raise InputError(f"no home files ({', '.join('*' + s for s in SUFFIXES)}) in this directory",
                             path=str(path))
    else:
        files = [path]
    homes: list[Case] = []
    where: dict[str, str] = {}
    for f in files:
        for home in parse_homes(read_text(f, what="homes file"), path=str(f), name=f.stem):
            if home.name in where:
                raise InputError(f"home {home.name!r} is given twice (also in {where[home.name]})", path=str(f))
            where[home.name] = str(f)
            homes.append(home)
    return homes


def parse_homes(text: str, *, path: str = "<homes>", name: str = "home") -> list[Case]:
    """The homes of one file's YAML text (see `read_homes`); a single home is called `name`."""
    import yaml

    root = parse_yaml(text, path=path).root
    if root is None:
        raise InputError("empty homes file (expected arrangement: and new:, or homes: {name: home})", path=path)
    if not isinstance(root, yaml.MappingNode):
        raise InputError("expected a mapping (arrangement: and new:, or homes: {name: home})", path=path,
                         line=_line(root))
    keys = {k.value: (k, v) for k, v in root.value if isinstance(k, yaml.ScalarNode)}
    if "homes" in keys:
        _only(root, ("homes",), path, "a file of several homes")
        node = keys["homes"][1]
        if not isinstance(node, yaml.MappingNode) or not node.value:
            raise InputError("homes: expected a mapping {name: {arrangement: ..., new: ...}}", path=path,
                             line=_line(node))
        out = []
        for k, v in node.value:
            try:
                home_name = object_name(k.value if isinstance(k, yaml.ScalarNode) else None, what="home name")
            except InputError as exc:
                raise InputError(exc.message, path=path, line=_line(k)) from None
            out.append(home_from_node(v, name=home_name, path=path))
        return out
    if not any(k in keys for k in HOME_KEYS):  # {alice: {...}, bob: {...}} without the homes: above them
        first = next(iter(root.value))[0]
        shown = repr(first.value) if isinstance(first, yaml.ScalarNode) else "that is not a name"
        raise InputError(f"unknown key {shown}: a home file gives arrangement: and new:, a file of several homes "
                         "gives homes: {name: {arrangement: ..., new: ...}}", path=path, line=_line(first))
    return [home_from_node(root, name=name, path=path)]


def home_from_node(node, *, name: str, path: str) -> Case:
    """One home from its parsed YAML mapping {arrangement: ..., new: ...} (see `read_homes`)."""
    import yaml

    from tidyplan.preferences.ratings import arrangement_from_node

    where = f"home {name!r}"
    if not isinstance(node, yaml.MappingNode):
        raise InputError(f"{where}: expected a mapping with arrangement: and new:", path=path, line=_line(node))
    _only(node, HOME_KEYS, path, where)
    parts = {k.value: v for k, v in node.value}
    missing = [k for k in HOME_KEYS if k not in parts]
    if missing:
        raise InputError(f"{where}: no {' and no '.join(missing)}: (a home gives both)", path=path,
                         line=_line(node))
    try:
        arrangement = arrangement_from_node(parts["arrangement"], path=path)
    except InputError as exc:
        raise InputError(f"{where}: {exc.message}", path=path, line=exc.line) from None
    if not arrangement:
        raise InputError(f"{where}: the arrangement has no containers", path=path, line=_line(parts["arrangement"]))
    placed = {case_key(o): (o, c) for c, objs in arrangement.items() for o in objs}
    containers = {case_key(c): c for c in arrangement}
    new = parts["new"]
    if not isinstance(new, yaml.MappingNode) or not new.value:
        raise InputError(f"{where}: new: expected a mapping {{object: container or [containers]}} with at least "
                         "one object", path=path, line=_line(new))
    truth: dict[str, set[str]] = {}
    listed: set[str] = set()  # the new objects' case keys
    for k, v in new.value:
        line = _line(k)
        try:
            obj = object_name(k.value if isinstance(k, yaml.ScalarNode) else None)
        except InputError as exc:
            raise InputError(f"{where}: {exc.message}", path=path, line=line) from None
        if case_key(obj) in placed:
            other, container = placed[case_key(obj)]
            raise InputError(f"{where}: new object {obj!r} is already placed (as {other!r} in {container!r}); "
                             "a new object is one the arrangement does not hold", path=path, line=line)
        if case_key(obj) in listed:
            raise InputError(f"{where}: new object {obj!r} listed twice", path=path, line=line)
        listed.add(case_key(obj))
        items = v.value if isinstance(v, yaml.SequenceNode) else [v]
        # scalars are read as text, as the arrangement's are (a container called "no" or "null" stays one)
        if not items or not all(isinstance(i, yaml.ScalarNode) and str(i.value).strip() for i in items):
            raise InputError(f"{where}: new object {obj!r}: expected a container's name or a list of them",
                             path=path, line=_line(v))
        right = set()
        for item in items:
            try:
                label = object_name(str(item.value), what="container name")
            except InputError as exc:
                raise InputError(f"{where}: new object {obj!r}: {exc.message}", path=path, line=_line(item)) from None
            c = containers.get(case_key(label))
            if c is None:
                raise InputError(f"{where}: new object {obj!r}: no container {label!r} in the arrangement (it has "
                                 f"{', '.join(map(repr, arrangement))})", path=path, line=_line(item))
            right.add(c)
        truth[obj] = right
    return Case(name, arrangement, truth)


def home_yaml(case: Case) -> str:
    """YAML text of one home, as `read_homes` reads it (a single right container as a name, several as a
    list)."""
    import yaml

    def dump(part: dict, flow) -> str:
        return yaml.safe_dump(part, sort_keys=False, allow_unicode=True, default_flow_style=flow, width=10**6)

    new = {o: (sorted(rs)[0] if len(rs) == 1 else sorted(rs)) for o, rs in case.truth.items()}
    arrangement = {c: list(objs) for c, objs in case.arrangement.items()}
    return dump({"arrangement": arrangement}, None) + dump({"new": new}, False)


def write_homes(cases, out_dir: str | os.PathLike) -> list[Path]:
    """Write each case as `<out_dir>/<name>.yaml` (each file atomic), as `read_homes` reads them back;
    returns the paths. Before anything is written, InputError for a name that cannot be a file name,
    two names that differ only in case (or not at all), or a case `read_homes` would refuse."""
    from tidyplan.atomic import atomic_write_text

    texts, keys = {}, set()
    for case in cases:
        if not case.name or "/" in case.name or os.sep in case.name or case.name.startswith("."):
            raise InputError(f"home name {case.name!r} cannot be a file name")
        if case_key(case.name) in keys:  # a set, not a scan of the names so far
            raise InputError(f"two homes called {case.name!r} (names that differ only in case share a file "
                             "on some systems)")
        keys.add(case_key(case.name))
        text = home_yaml(case)
        parse_homes(text, path=f"<home {case.name!r}>", name=case.name)  # what read_homes would refuse
        texts[case.name] = text
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    paths = []
    for name, text in texts.items():
        paths.append(out / f"{name}.yaml")
        atomic_write_text(paths[-1], text)
    return paths


def _only(node, allowed, path: str, where: str) -> None:
    import yaml

    for k, _ in node.value:
        if not isinstance(k, yaml.ScalarNode) or k.value not in allowed:
            shown = repr(k.value) if isinstance(k, yaml.ScalarNode) else "that is not a name"
            raise InputError(f"{where}: unknown key {shown} (expected {', '.join(allowed)})", path=path, line=_line(k))


def _line(node) -> int:
    return node.start_mark.line + 1
