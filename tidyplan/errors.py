"""Error types shared by every stage; each carries the exit code the CLI returns for it."""

from __future__ import annotations

import contextlib


class TidyplanError(Exception):
    """Base of all errors tidyplan raises on purpose; `exit_code` is what the CLI exits with."""

    exit_code = 1


class InputError(TidyplanError, ValueError):
    """A file or value handed to us is malformed; the message names the file, line and value (`message`
    is the text without the file and line)."""

    exit_code = 3

    def __init__(self, message: str, *, path: str | None = None, line: int | None = None):
        where = ""
        if path is not None:
            where = f"{path}:{line}: " if line is not None else f"{path}: "
        super().__init__(where + message)
        self.message = message
        self.path = path
        self.line = line


class UnknownObjectError(InputError, KeyError):
    """An object (or pair, or user) the model has never seen, where one it knows is required."""

    exit_code = 4

    def __str__(self) -> str:  # KeyError would quote the message
        return Exception.__str__(self)


def yaml_error(exc: Exception, path: str) -> InputError:
    """The InputError for a YAML parse failure in `path`, naming the line PyYAML points at (1-based)."""
    mark = getattr(exc, "problem_mark", None) or getattr(exc, "context_mark", None)
    return InputError(f"not valid YAML: {getattr(exc, 'problem', None) or exc}", path=path,
                      line=None if mark is None else mark.line + 1)


@contextlib.contextmanager
def input_errors_from(*kinds: type[BaseException]):
    """Re-raise any of `kinds` (e.g. `sim.errors.SceneError`, whose message already names file and line)
    raised inside the block as an InputError with the same message and file/line fields."""
    try:
        yield
    except kinds as exc:
        err = InputError(str(exc))
        err.path, err.line = getattr(exc, "path", None), getattr(exc, "line", None)
        raise err from None


class OutputError(TidyplanError):
    """An output cannot be written where it was asked for (a folder, a device, one of the inputs, a
    read-only or full file system); the message names the path. Exit code 5."""

    exit_code = 5

    def __init__(self, message: str, *, path: str | None = None):
        super().__init__(f"{printable(path)}: {message}" if path is not None else message)
        self.path = path


def printable(text: str) -> str:
    """`text` with control and other unprintable characters escaped (a file name may hold a newline
    or a terminal escape; an error message stays one honest line)."""
    text = str(text)
    return text if text.isprintable() else repr(text)[1:-1]
