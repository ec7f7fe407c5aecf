"""Run a planner under a time limit in a session of its own, below a subreaper; on time-out kill every descendant."""

from __future__ import annotations

import errno
import io
import os
import signal
import sys
import tempfile
import time
import traceback
from dataclasses import dataclass
from typing import Callable

from tidyplan.planning.errors import PlannerNotInstalledError, PlannerTimeoutError
from tidyplan.signals import check as check_signals

CRASH = 70  # exit code of a forked planner function that raised an unexpected exception


@dataclass(frozen=True)
class Finished:
    """How a planner process ended: its exit code (negative: killed by that signal), output, wall time."""

    returncode: int
    stdout: str
    stderr: str
    seconds: float

    def tail(self, n: int = 15) -> str:
        """The last `n` lines of stderr (or stdout if stderr is empty), for error messages."""
        text = self.stderr.strip() or self.stdout.strip()
        return "\n".join(text.splitlines()[-n:])


def _proc_table() -> dict[int, tuple[int, int, str]]:
    """pid -> (ppid, pgid, state) for every process we can see in /proc."""
    table = {}
    for entry in os.listdir("/proc"):
        if not entry.isdigit():
            continue
        try:
            with open(f"/proc/{entry}/stat", "rb") as fh:
                stat = fh.read().decode("ascii", "replace")
        except OSError:
            continue
        # Fields after the command name, which is in parentheses and may itself contain spaces.
        rest = stat[stat.rfind(")") + 2:].split()
        table[int(entry)] = (int(rest[1]), int(rest[2]), rest[0])
    return table


def _descendants(pid: int, table: dict[int, tuple[int, int, str]] | None = None) -> list[int]:
    """Every process below `pid` in the parent tree (zombies included)."""
    table = table if table is not None else (_proc_table() if os.path.isdir("/proc") else {})
    children: dict[int, list[int]] = {}
    for p, (pp, _, _) in table.items():
        children.setdefault(pp, []).append(p)
    out, todo = [], [pid]
    while todo:
        for c in children.get(todo.pop(), []):
            out.append(c)
            todo.append(c)
    return out


# ----- the shepherd ------------------------------------------------------------------------------
# Every planner runs under a shepherd: a forked child that starts a session of its own and makes
# itself a "child subreaper" (prctl PR_SET_CHILD_SUBREAPER), so that a process anywhere below it whose
# parent exits is re-parented to the shepherd, not to init. A double-forked daemon, a process that
# starts its own session or process group: all stay in the shepherd's parent tree, which is what we
# kill (descendant by descendant, while the shepherd lives), so nothing escapes. The shepherd asks to
# be sent SIGTERM when its parent dies (PR_SET_PDEATHSIG), and then kills its tree itself: even a
# SIGKILLed tidyplan leaves no planner behind.

_PR_SET_PDEATHSIG = 1
_PR_SET_CHILD_SUBREAPER = 36


_PRCTL: list = []  # libc's prctl, looked up in the parent: loading a library after fork() may deadlock


def _load_prctl() -> None:
    if not _PRCTL:
        try:
            import ctypes

            _PRCTL.append(ctypes.CDLL(None, use_errno=True).prctl)
        except (OSError, AttributeError):  # not Linux: the session and the parent tree alone
            _PRCTL.append(None)


def _prctl(option: int, value: int) -> bool:
    prctl = _PRCTL[0] if _PRCTL else None
    return prctl is not None and prctl(option, value, 0, 0, 0) == 0


def kill_descendants(root: int, deadline: float = 2.0) -> None:
    """SIGKILL every living descendant of `root` (their process groups first), again and again until
    none is left or `deadline` seconds passed. Below a subreaper nothing can escape the tree, and a
    process forked while we kill is found on the next pass."""
    own_group = os.getpgrp()
    end = time.monotonic() + deadline
    while True:
        table = _proc_table() if os.path.isdir("/proc") else {}
        alive = [p for p in _descendants(root, table) if table.get(p, (0, 0, "X"))[2] not in ("Z", "X")]
        if not alive:
            return
        for g in {table[p][1] for p in alive} - {own_group, os.getpgid(0), root}:
            try:
                os.killpg(g, signal.SIGKILL)
            except (ProcessLookupError, PermissionError):
                pass
        for p in alive:
            try:
                os.kill(p, signal.SIGKILL)
            except (ProcessLookupError, PermissionError):
                pass
        if time.monotonic() > end:
            return
        time.sleep(0.002)


def _shepherd(parent: int, start_worker: Callable[[], None], report: int) -> None:
    """The body of the shepherd process (never returns): start the worker, reap everything below,
    kill what the worker leaves behind, then write the worker's wait status to `report`."""
    status = None
    try:
        me = os.getpid()
        stopping = []

        def stop(signum, frame):  # our parent died (PDEATHSIG) or was told to stop: end the whole tree
            stopping.append(signum)
            kill_descendants(me)

        for s in (signal.SIGTERM, signal.SIGHUP):
            signal.signal(s, stop)
        signal.signal(signal.SIGINT, signal.SIG_IGN)
        os.setsid()
        _prctl(_PR_SET_CHILD_SUBREAPER, 1)
        _prctl(_PR_SET_PDEATHSIG, signal.SIGTERM)
        if os.getppid() != parent:  # the parent died before PDEATHSIG was armed
            os._exit(1)
        worker = os.fork()
        if worker == 0:
            os.close(report)
            os.setpgid(0, 0)
            start_worker()  # never returns
            os._exit(CRASH)
        while True:
            try:
                pid, st = os.waitpid(-1, 0)
            except ChildProcessError:
                break
            if pid == worker:
                status = st
                kill_descendants(me)  # leftovers: daemons, children it did not wait for
        os.write(report, f"S {status}\n".encode())
    finally:
        os._exit(0)


def _start(start_worker: Callable[[], None]) -> tuple[int, int]:
    """Fork a shepherd running `start_worker` in its worker; returns (shepherd pid, read end of its report)."""
    _load_prctl()
    read_end, write_end = os.pipe()
    sys.stdout.flush()
    sys.stderr.flush()
    parent = os.getpid()
    pid = os.fork()
    if pid == 0:  # never returns into the caller's code
        try:
            os.close(read_end)
            _shepherd(parent, start_worker, write_end)
        finally:
            os._exit(CRASH)
    os.close(write_end)
    return pid, read_end


def _stop(shepherd: int) -> None:
    """Kill everything below the shepherd, then let it (or make it) exit, and reap it."""
    kill_descendants(shepherd)
    deadline = time.monotonic() + 2.0
    while not _exited(shepherd) and time.monotonic() < deadline:
        time.sleep(0.002)
    if not _exited(shepherd):
        kill_descendants(shepherd)
        os.kill(shepherd, signal.SIGKILL)
    os.waitpid(shepherd, 0)


def _messages(read_end: int) -> list[str]:
    chunks = []
    while True:
        try:
            chunk = os.read(read_end, 4096)
        except OSError:
            break
        if not chunk:
            break
        chunks.append(chunk)
    os.close(read_end)
    return b"".join(chunks).decode("ascii", "replace").splitlines()


def _supervise(start_worker: Callable[[], None], timeout: float | None, label: str,
               out, err) -> tuple[int, list[str], float]:
    """Run `start_worker` under a shepherd; returns (exit code, messages, seconds), raises
    PlannerTimeoutError after killing the whole tree on time-out. Any exception here (Ctrl-C,
    SIGTERM raised as Terminated) kills the tree too before it propagates."""
    check_signals()
    t0 = time.monotonic()
    pid, read_end = _start(start_worker)
    try:
        done = _wait(pid, timeout, t0)
    finally:
        _stop(pid)  # leftovers after a clean exit, everything after a time-out or an interrupt
    seconds = time.monotonic() - t0
    messages = _messages(read_end)
    if not done:
        raise PlannerTimeoutError(f"{label} exceeded the time limit of {timeout:g} s; killed its process tree "
                                  f"(session {pid})", pgid=pid)
    status = next((int(m[2:]) for m in messages if m.startswith("S ") and m[2:].lstrip("-").isdigit()), None)
    code = os.waitstatus_to_exitcode(status) if status is not None else -signal.SIGKILL
    return code, messages, seconds


def _exited(pid: int) -> bool:
    # WNOWAIT leaves the child a zombie, so its pid and process group id cannot be reused while we
    # clean up after it.
    info = os.waitid(os.P_PID, pid, os.WEXITED | os.WNOHANG | os.WNOWAIT)
    return info is not None and info.si_pid == pid


def _wait(pid: int, timeout: float | None, t0: float) -> bool:
    """True once `pid` has exited, False if `timeout` seconds passed first."""
    delay = 0.0005
    while not _exited(pid):
        check_signals()
        left = None if timeout is None else timeout - (time.monotonic() - t0)
        if left is not None and left <= 0:
            return False
        time.sleep(delay if left is None else min(delay, left))
        delay = min(delay * 2, 0.02)
    return True


def _read(fh) -> str:
    fh.seek(0)
    return fh.read().decode("utf-8", "replace")


def run_command(argv: list[str], *, timeout: float | None, cwd: str | None = None, label: str = "planner",
                env: dict[str, str] | None = None) -> Finished:
    """Run `argv` (no shell) under a shepherd in a new session; raises PlannerTimeoutError after killing
    its whole tree on time-out, PlannerNotInstalledError if the executable does not exist."""
    environ = {**os.environ, **env} if env else dict(os.environ)
    with tempfile.TemporaryFile() as out, tempfile.TemporaryFile() as err:
        errors_r, errors_w = os.pipe()  # close-on-exec: the worker reports an exec failure here

        def start() -> None:
            os.close(errors_r)
            try:
                devnull = os.open(os.devnull, os.O_RDONLY)
                os.dup2(devnull, 0)
                os.dup2(out.fileno(), 1)
                os.dup2(err.fileno(), 2)
                for s in (signal.SIGINT, signal.SIGTERM, signal.SIGHUP, signal.SIGPIPE, signal.SIGXFSZ):
                    signal.signal(s, signal.SIG_DFL)  # as subprocess restores them
                if cwd is not None:
                    os.chdir(cwd)
                os.execvpe(argv[0], argv, environ)
            except OSError as exc:
                os.write(errors_w, f"E {exc.errno}\n".encode())
            os._exit(127)

        try:
            code, _, seconds = _supervise(start, timeout, label, out, err)
        finally:
            os.close(errors_w)
            failure = _messages(errors_r)
        if failure and failure[0].startswith("E "):
            number = int(failure[0][2:])
            if number == errno.ENOENT:
                raise PlannerNotInstalledError(f"{label}: executable {argv[0]!r} not found")
            raise PlannerNotInstalledError(f"{label}: {argv[0]!r} is not executable ({os.strerror(number)})")
        return Finished(code, _read(out), _read(err), seconds)


def run_function(fn: Callable[[], int | None], *, timeout: float | None, label: str = "planner") -> Finished:
    """Run `fn()` in a forked worker under a shepherd; its return value is the exit code (an exception
    prints a traceback and exits with CRASH). Time-outs as in run_command."""
    with tempfile.TemporaryFile() as out, tempfile.TemporaryFile() as err:

        def start() -> None:
            code = CRASH
            try:
                os.dup2(out.fileno(), 1)
                os.dup2(err.fileno(), 2)
                sys.stdout = io.TextIOWrapper(os.fdopen(1, "wb", closefd=False), write_through=True)
                sys.stderr = io.TextIOWrapper(os.fdopen(2, "wb", closefd=False), write_through=True)
                for s in (signal.SIGINT, signal.SIGTERM, signal.SIGHUP):
                    signal.signal(s, signal.SIG_DFL)
                result = fn()
                code = 0 if result is None else int(result)
            except SystemExit as exc:
                code = exc.code if isinstance(exc.code, int) else CRASH
            except BaseException:  # noqa: BLE001 - report anything, then exit
                try:
                    traceback.print_exc()
                    sys.stderr.flush()
                except BaseException:  # noqa: BLE001
                    pass
            finally:
                os._exit(code)

        code, _, seconds = _supervise(start, timeout, label, out, err)
        return Finished(code, _read(out), _read(err), seconds)
