"""The one boundary every input file crosses: bounded reading, decoding, and CSV/YAML/JSON parsing.

Every reader of a file goes through `read_text` and one of the parsers below, so a bad file always
ends in an InputError naming the file (and, where there is one, the line), never in a traceback:

- reading: a missing file, a folder, a permission problem or any other OSError; more than
  `MAX_BYTES` (so `/dev/zero` is refused, not read for ever); text that is not UTF-8 or holds NUL;
- CSV (`csv_rows`): any line ending (LF, CRLF, CR alone), fields over the csv module's limit;
- YAML (`load_yaml`): at most `MAX_DEPTH` levels of nesting, no aliases (`*name`: none of our formats
  has a use for them, and they are how "billion laughs" and self-referencing documents are built),
  no key twice in one mapping, one document;
- JSON (`load_json`): no NaN/Infinity, integers of at most `MAX_INT_DIGITS` digits, no key twice in
  one object, nesting within Python's recursion limit.
"""

from __future__ import annotations

import csv
import io
import json
import os
import re
import stat
from dataclasses import dataclass
from typing import Any, Iterator

from tidyplan.errors import InputError, yaml_error

MAX_BYTES = 64 * 2**20     # no input of ours comes near this; the largest shipped file is ~100 kB
MAX_DEPTH = 64             # nesting of YAML/JSON collections; our hierarchies nest about 8 deep
MAX_INT_DIGITS = 30        # a JSON integer longer than this is not a count or an id of ours


def read_bytes(path: str | os.PathLike, *, what: str = "file", limit: int = MAX_BYTES) -> bytes:
    """The bytes of `path`, at most `limit`; InputError (naming `what` and the path) otherwise."""
    where = os.fspath(path)
    if not where:  # an option given as "" (it used to read ": no such file")
        raise InputError(f"an empty path names no {what}")
    try:
        # O_NONBLOCK: opening a FIFO nobody writes to returns at once (and reads as empty) instead of
        # waiting for ever; blocking reads are restored before reading, so a pipe being written works.
        fd = os.open(where, os.O_RDONLY | os.O_NONBLOCK)
        with open(fd, "rb", closefd=True) as fh:
            mode = os.fstat(fd).st_mode
            if stat.S_ISDIR(mode):
                raise IsADirectoryError(21, "Is a directory")
            os.set_blocking(fd, True)
            data = fh.read(limit + 1)
    except FileNotFoundError:
        raise InputError("no such file" if what == "file" else f"no such file ({what})", path=where) from None
    except IsADirectoryError:
        raise InputError(f"is a folder, not a {what}", path=where) from None
    except PermissionError:
        raise InputError(f"cannot read the {what}: permission denied", path=where) from None
    except OSError as exc:
        raise InputError(f"cannot read the {what}: {exc.strerror or exc}", path=where) from None
    if len(data) > limit:
        raise InputError(f"{what} larger than {limit} bytes; refused", path=where)
    return data


def decode_text(data: bytes, *, path: str, what: str = "file") -> str:
    """UTF-8 text of `data` (a leading byte-order mark dropped); InputError with the line of a bad byte."""
    try:
        text = data.decode("utf-8-sig")
    except UnicodeDecodeError as exc:
        line = data.count(b"\n", 0, exc.start) + 1
        raise InputError(f"{what} is not UTF-8 text (byte 0x{data[exc.start]:02x} cannot be decoded)",
                         path=path, line=line) from None
    nul = text.find("\0")
    if nul >= 0:
        raise InputError(f"{what} holds a NUL character (a binary file?)", path=path,
                         line=text.count("\n", 0, nul) + 1)
    return text


def read_text(path: str | os.PathLike, *, what: str = "file", limit: int = MAX_BYTES) -> str:
    """The UTF-8 text of `path` (see `read_bytes` and `decode_text` for how failure shows)."""
    return decode_text(read_bytes(path, what=what, limit=limit), path=os.fspath(path), what=what)


# -- CSV --------------------------------------------------------------------------------------------
def csv_rows(text: str, *, path: str) -> Iterator[tuple[int, list[str]]]:
    """(line, fields) of every CSV record in `text`, any line ending; malformed CSV is an InputError."""
    # newline=None: the StringIO translates CR and CRLF to LF, so a CR-only file reads as lines too
    reader = csv.reader(io.StringIO(text, newline=None), strict=True)  # strict: an unclosed quote is an error
    while True:
        try:
            row = next(reader)
        except StopIteration:
            return
        except csv.Error as exc:
            raise InputError(f"malformed CSV: {exc}", path=path, line=reader.line_num) from None
        yield reader.line_num, row


# -- YAML -------------------------------------------------------------------------------------------
@dataclass(frozen=True)
class YamlDocument:
    """A checked YAML document: `data` (plain Python), `root` (the node tree, None if empty) and
    `lines`, the 1-based line of every mapping key and scalar list item by its path of key texts, and
    of every list item by its index as `"#i"` (e.g. `("furniture", "#0")`)."""

    data: Any
    root: Any
    lines: dict[tuple[str, ...], int]


def _yaml_loader():
    import yaml

    # libyaml's loader when PyYAML has it (several times faster); the same nodes and marks otherwise
    return getattr(yaml, "CSafeLoader", yaml.SafeLoader)


def _check_events(text: str, path: str) -> None:
    """Refuse aliases and deep nesting from the event stream (iterative), before anything recursive runs."""
    import yaml

    loader = _yaml_loader()(text)
    depth = 0
    try:
        while loader.check_event():
            event = loader.get_event()
            if isinstance(event, yaml.AliasEvent):
                raise InputError(f"YAML alias *{event.anchor} refused (aliases are not used in tidyplan files)",
                                 path=path, line=event.start_mark.line + 1)
            if isinstance(event, (yaml.MappingStartEvent, yaml.SequenceStartEvent)):
                depth += 1
                if depth > MAX_DEPTH:
                    raise InputError(f"YAML nested deeper than {MAX_DEPTH} levels; refused",
                                     path=path, line=event.start_mark.line + 1)
            elif isinstance(event, (yaml.MappingEndEvent, yaml.SequenceEndEvent)):
                depth -= 1
    finally:
        loader.dispose()


def parse_yaml(text: str, *, path: str) -> YamlDocument:
    """Parse YAML text under the rules above; InputError names the file and line at fault."""
    import yaml

    try:
        _check_events(text, path)
        loader = _yaml_loader()(text)
        try:
            root = loader.get_single_node()
            lines = _check_tree(root, loader, path) if root is not None else {}
            data = loader.construct_document(root) if root is not None else None
        finally:
            loader.dispose()
    except yaml.YAMLError as exc:
        raise yaml_error(exc, path) from None
    except RecursionError:  # pragma: no cover - the event check bounds nesting first
        raise InputError(f"YAML nested deeper than {MAX_DEPTH} levels; refused", path=path) from None
    return YamlDocument(data, root, lines)


def _check_tree(root, loader, path: str) -> dict[tuple[str, ...], int]:
    """Key lines by path; InputError for a key given twice in one mapping (iterative walk)."""
    import yaml

    lines: dict[tuple[str, ...], int] = {}
    stack = [(root, ())]
    while stack:
        node, prefix = stack.pop()
        if isinstance(node, yaml.MappingNode):
            seen: dict[Any, int] = {}
            for key, value in node.value:
                line = key.start_mark.line + 1
                if isinstance(key, yaml.ScalarNode):
                    ident = ("merge", line) if key.tag.endswith(":merge") else loader.construct_object(key)
                    if ident in seen:
                        raise InputError(f"key {key.value!r} given twice in one mapping (first on line "
                                         f"{seen[ident]})", path=path, line=line)
                    seen[ident] = line
                    lines.setdefault(prefix + (key.value,), line)
                    stack.append((value, prefix + (key.value,)))
                else:
                    stack.append((value, prefix))
        elif isinstance(node, yaml.SequenceNode):
            for i, item in enumerate(node.value):
                if isinstance(item, yaml.ScalarNode):
                    lines.setdefault(prefix + (item.value,), item.start_mark.line + 1)
                lines.setdefault(prefix + (f"#{i}",), item.start_mark.line + 1)  # any item by its index
                stack.append((item, prefix))
    return lines


def load_yaml(path: str | os.PathLike, *, what: str = "YAML file", limit: int = MAX_BYTES) -> YamlDocument:
    """Read and parse a YAML file (see `read_text` and `parse_yaml`)."""
    return parse_yaml(read_text(path, what=what, limit=limit), path=os.fspath(path))


# -- JSON -------------------------------------------------------------------------------------------
class _Refused(Exception):
    pass


def _no_constant(name: str):
    raise _Refused(f"{name} is not a JSON number", name)


# Strings (skipped whole) or one of the constants JSON does not have, to find the line of a refused one.
_CONSTANT = re.compile(r'"(?:[^"\\]|\\.)*"|(-?Infinity|NaN)')


def _constant_line(text: str, name: str) -> int | None:
    """The line of the first `name` (NaN, Infinity, -Infinity) outside a string in JSON `text`."""
    for m in _CONSTANT.finditer(text):
        if m.group(1) == name:
            return text.count("\n", 0, m.start()) + 1
    return None


def _bounded_int(text: str) -> int:
    if len(text.lstrip("-")) > MAX_INT_DIGITS:
        raise _Refused(f"an integer of {len(text.lstrip('-'))} digits")
    return int(text)


def _unique_keys(pairs):
    out = {}
    for key, value in pairs:
        if key in out:
            raise _Refused(f"key {key!r} given twice in one object")
        out[key] = value
    return out


def parse_json(text: str, *, path: str, what: str = "JSON file") -> Any:
    """Parse JSON text under the rules above; InputError names the file (and line for syntax errors)."""
    try:
        return json.loads(text, parse_constant=_no_constant, parse_int=_bounded_int,
                          object_pairs_hook=_unique_keys)
    except json.JSONDecodeError as exc:
        raise InputError(f"{what} is not valid JSON: {exc.msg} (column {exc.colno})", path=path,
                         line=exc.lineno) from None
    except _Refused as exc:
        line = _constant_line(text, exc.args[1]) if len(exc.args) > 1 else None
        raise InputError(f"{what} refused: {exc.args[0]}", path=path, line=line) from None
    except RecursionError:
        raise InputError(f"{what} nested too deeply; refused", path=path) from None


def load_json(path: str | os.PathLike, *, what: str = "JSON file", limit: int = MAX_BYTES) -> Any:
    """Read and parse a JSON file (see `read_text` and `parse_json`)."""
    return parse_json(read_text(path, what=what, limit=limit), path=os.fspath(path), what=what)
