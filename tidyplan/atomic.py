"""Writes that never leave a half-written file behind: write to a temporary sibling, then rename."""

from __future__ import annotations

import contextlib
import errno
import os
import signal
import stat
import tempfile
from pathlib import Path
from typing import IO, Iterator

from tidyplan.errors import OutputError, printable
from tidyplan.signals import check as check_signals

# (device, inode) of every file this process was handed as an input: an output must not replace one.
_INPUTS: set[tuple[int, int]] = set()

# Write errors that mean "this output cannot be written here" rather than a bug of ours.
_WRITE_ERRNOS = {errno.ENOSPC, errno.EDQUOT, errno.EFBIG, errno.EROFS, errno.EIO, errno.EISDIR, errno.ENOTDIR}
_TMP_SUFFIX = ".tmp"
_HELD = {signal.SIGINT, signal.SIGTERM, signal.SIGHUP}
_TMP_RANDOM = 8  # characters mkstemp adds


def note_input(path: str | os.PathLike) -> None:
    """Record `path` as one of this command's inputs, so that no atomic write may replace it."""
    with contextlib.suppress(OSError, ValueError):
        st = os.stat(path)
        if stat.S_ISREG(st.st_mode):
            _INPUTS.add((st.st_dev, st.st_ino))


def forget_input(path: str | os.PathLike) -> None:
    """Allow outputs to replace `path` again (an input the command updates in place on purpose)."""
    with contextlib.suppress(OSError, ValueError):
        st = os.stat(path)
        _INPUTS.discard((st.st_dev, st.st_ino))


def forget_inputs() -> None:
    """Forget every recorded input (a new command starts)."""
    _INPUTS.clear()


def _kind(mode: int) -> str | None:
    """What a non-regular file is, in words (None for a regular file)."""
    for test, what in ((stat.S_ISDIR, "a folder"), (stat.S_ISCHR, "a character device"),
                       (stat.S_ISBLK, "a block device"), (stat.S_ISFIFO, "a FIFO (named pipe)"),
                       (stat.S_ISSOCK, "a socket")):
        if test(mode):
            return what
    return None if stat.S_ISREG(mode) else "not a regular file"


def _name_max(folder: Path) -> int:
    with contextlib.suppress(OSError, ValueError):
        return os.pathconf(folder if folder.is_dir() else ".", "PC_NAME_MAX")
    return 255


def ensure_folder(path: str | os.PathLike, label: str | None = None) -> Path:
    """Create the output folder `path` (and its parents) if needed; returns it. Raises OutputError
    (naming the path, after `label` such as "--out" if given) if it is a file, lies under a file, or
    cannot be created."""
    folder = Path(path)
    shown = f"{label} {folder}" if label else str(folder)
    try:
        folder.mkdir(parents=True, exist_ok=True)
    except (FileExistsError, NotADirectoryError):
        blocker = next((p for p in [folder, *folder.parents] if p.exists() and not p.is_dir()), folder)
        what = "is a file, not a folder" if blocker == folder else f"{printable(blocker)} is a file, not a folder"
        raise OutputError(what, path=shown) from None
    except OSError as exc:
        raise OutputError(f"cannot create the folder: {exc.strerror}", path=shown) from None
    return folder


def output_target(path: str | os.PathLike) -> tuple[Path, os.stat_result | None]:
    """The file an atomic write of `path` replaces (a symbolic link is followed, so the link stays) and
    its current status (None if it does not exist yet). Raises OutputError, naming `path`, if it is a
    folder, a device, a FIFO or a socket, one of this command's inputs, or a name too long to write."""
    target = Path(path)
    shown = str(path)
    if target.name in ("", ".", ".."):
        raise OutputError("not a file name", path=shown)
    limit = _name_max(target.parent)
    if len(os.fsencode(target.name)) > limit:
        raise OutputError(f"cannot write here: the file name is {len(os.fsencode(target.name))} bytes, longer "
                          f"than the {limit} this file system allows", path=shown)
    try:
        st = os.stat(target)
    except FileNotFoundError:
        st = None
    except NotADirectoryError:
        blocker = next((p for p in target.parents if p.exists() and not p.is_dir()), target.parent)
        raise OutputError(f"cannot write here: {printable(blocker)} is a file, not a folder", path=shown) from None
    except OSError as exc:
        raise OutputError(f"cannot write here: {exc.strerror}", path=shown) from None
    if st is not None:
        what = _kind(st.st_mode)
        if what is not None:
            raise OutputError(f"cannot write here: it is {what}, not a regular file", path=shown)
        if (st.st_dev, st.st_ino) in _INPUTS:
            raise OutputError("cannot write here: it is one of this command's inputs (it would be replaced); "
                              "write the output elsewhere", path=shown)
        target = Path(os.path.realpath(target))
    return target, st


def _tmp_prefix(name: str, limit: int) -> str:
    """`.NAME.` with NAME cut so that the temporary sibling's whole name fits in `limit` bytes."""
    room = limit - 2 - _TMP_RANDOM - len(_TMP_SUFFIX)
    raw = os.fsencode(name)
    if len(raw) > room:
        name = raw[:room].decode("utf-8", "ignore")
    return f".{name}."


@contextlib.contextmanager
def atomic_open(path: str | os.PathLike, mode: str = "w", encoding: str | None = "utf-8") -> Iterator[IO]:
    """Open a temporary file beside `path`; on clean exit it replaces `path`, on error it is removed.
    An existing file keeps its mode (and, for root, its owner); a new one gets 0666 less the umask.
    Raises OutputError (naming `path`, one line) when the output cannot be written: see
    output_target, plus a parent that is a file, a read-only or full file system."""
    if mode not in ("w", "wb"):
        raise ValueError(f"atomic_open supports 'w' and 'wb', not {mode!r}")
    check_signals()
    shown = str(path)
    target, old = output_target(path)
    ensure_folder(target.parent)
    limit = _name_max(target.parent)
    # Signals are held from creating the temporary file until we are inside the block that removes it:
    # a SIGTERM landing just after mkstemp would otherwise leave the sibling behind.
    held = signal.pthread_sigmask(signal.SIG_BLOCK, _HELD) if hasattr(signal, "pthread_sigmask") else None
    try:
        fd, tmp = tempfile.mkstemp(dir=target.parent, prefix=_tmp_prefix(target.name, limit), suffix=_TMP_SUFFIX)
    except OSError as exc:
        if held is not None:
            signal.pthread_sigmask(signal.SIG_SETMASK, held)
        raise OutputError(f"cannot write in {printable(target.parent)}: {exc.strerror}", path=shown) from None
    try:
        if held is not None:
            signal.pthread_sigmask(signal.SIG_SETMASK, held)  # a signal that came meanwhile raises here
        try:
            with os.fdopen(fd, mode, encoding=None if "b" in mode else encoding,
                           newline=None if "b" in mode else "") as fh:
                yield fh
                fh.flush()
                os.fsync(fh.fileno())
            _copy_mode(tmp, old)
            os.replace(tmp, target)
        except OSError as exc:
            if exc.errno not in _WRITE_ERRNOS:
                raise
            raise OutputError(f"cannot write: {exc.strerror}" + (" (the old file is unchanged)" if old else ""),
                              path=shown) from None
    except BaseException:
        with contextlib.suppress(FileNotFoundError):
            os.unlink(tmp)
        raise


def _copy_mode(tmp: str, old: os.stat_result | None) -> None:
    """Give the temporary file the old file's mode and owner, or the mode open() would give a new one."""
    if old is None:  # mkstemp creates 0600; an ordinary open() gives 0666 less the umask
        os.chmod(tmp, 0o666 & ~_umask())
        return
    os.chmod(tmp, stat.S_IMODE(old.st_mode))
    if hasattr(os, "geteuid") and os.geteuid() == 0 and (old.st_uid, old.st_gid) != (0, 0):
        with contextlib.suppress(OSError):
            os.chown(tmp, old.st_uid, old.st_gid)
            os.chmod(tmp, stat.S_IMODE(old.st_mode))  # chown clears set-id bits


def _umask() -> int:
    """The process umask (reading it means setting it, so set it straight back)."""
    mask = os.umask(0o022)
    os.umask(mask)
    return mask


def atomic_write_text(path: str | os.PathLike, text: str) -> None:
    """Write `text` to `path` atomically."""
    with atomic_open(path, "w") as fh:
        fh.write(text)


def atomic_write_bytes(path: str | os.PathLike, data: bytes) -> None:
    """Write `data` to `path` atomically."""
    with atomic_open(path, "wb") as fh:
        fh.write(data)
