"""The simulator's own error for files and values it cannot build a world from (no tidyplan import)."""

from __future__ import annotations


class SceneError(ValueError):
    """A scene, catalog or arrangement (file or value) the world cannot be built from; the message names
    the file and line when there is one. The brain's callers turn it into tidyplan's InputError."""

    def __init__(self, message: str, *, path: str | None = None, line: int | None = None):
        where = ""
        if path is not None:
            where = f"{path}:{line}: " if line is not None else f"{path}: "
        super().__init__(where + message)
        self.path = path
        self.line = line


def yaml_error(exc: Exception, path: str) -> SceneError:
    """The SceneError for a YAML parse failure in `path`, naming the line PyYAML points at (1-based)."""
    mark = getattr(exc, "problem_mark", None)
    return SceneError(f"not valid YAML: {getattr(exc, 'problem', None) or exc}", path=path,
                      line=None if mark is None else mark.line + 1)

