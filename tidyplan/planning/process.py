"""Run a planner in its own process group under a time limit; on time-out kill the group and its offspring."""

from __future__ import annotations

import io
import os
import signal
import subprocess
import sys
import tempfile
import time
import traceback
from dataclasses import dataclass
from typing import Callable

from tidyplan.planning.errors import PlannerNotInstalledError, PlannerTimeoutError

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


def _descendants(pid: int) -> list[int]:
    table = _proc_table() if os.path.isdir("/proc") else {}
    children: dict[int, list[int]] = {}
    for p, (pp, _, _) in table.items():
        children.setdefault(pp, []).append(p)
    out, todo = [], [pid]
    while todo:
        for c in children.get(todo.pop(), []):
            out.append(c)
            todo.append(c)
    return out


def kill_tree(leader: int) -> None:
    """SIGKILL the process group `leader` leads and every descendant of `leader`, including those that
    started sessions of their own (unified-planning runs Fast Downward with start_new_session)."""
    own_group = os.getpgrp()
    victims: set[int] = set()
    for _ in range(3):  # a second pass catches processes forked while we were killing
        found = _descendants(leader)
        victims.update(found)
        groups = {leader}
        for p in found:
            try:
                groups.add(os.getpgid(p))
            except ProcessLookupError:
                pass
        for g in groups - {own_group}:
            try:
                os.killpg(g, signal.SIGKILL)
            except (ProcessLookupError, PermissionError):
                pass
        for p in found:
            try:
                os.kill(p, signal.SIGKILL)
            except (ProcessLookupError, PermissionError):
                pass
        if not found:
            break
    # SIGKILL is delivered asynchronously: wait (briefly) until everything we killed is dead, so that
    # no planner process is still running when the caller hears of the time-out.
    deadline = time.monotonic() + 2.0
    while time.monotonic() < deadline:
        table = _proc_table() if os.path.isdir("/proc") else {}
        if not any(table.get(p, ("", "", "Z"))[2] not in ("Z", "X") for p in victims):
            break
        time.sleep(0.005)


def _exited(pid: int) -> bool:
    # WNOWAIT leaves the child a zombie, so its pid and process group id cannot be reused while we
    # clean up after it.
    info = os.waitid(os.P_PID, pid, os.WEXITED | os.WNOHANG | os.WNOWAIT)
    return info is not None and info.si_pid == pid


def _wait(pid: int, timeout: float | None, t0: float) -> bool:
    """True once `pid` has exited, False if `timeout` seconds passed first."""
    delay = 0.0005
    while not _exited(pid):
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
    """Run `argv` (no shell) in a new session; raises PlannerTimeoutError after killing it on time-out,
    PlannerNotInstalledError if the executable does not exist."""
    with tempfile.TemporaryFile() as out, tempfile.TemporaryFile() as err:
        t0 = time.monotonic()
        try:
            proc = subprocess.Popen(argv, stdin=subprocess.DEVNULL, stdout=out, stderr=err, cwd=cwd,
                                    start_new_session=True, env={**os.environ, **env} if env else None)
        except FileNotFoundError:
            raise PlannerNotInstalledError(f"{label}: executable {argv[0]!r} not found") from None
        except PermissionError:
            raise PlannerNotInstalledError(f"{label}: {argv[0]!r} is not executable") from None
        try:
            done = _wait(proc.pid, timeout, t0)
        finally:
            kill_tree(proc.pid)  # leftovers after a clean exit, everything after a time-out
            proc.wait()
        seconds = time.monotonic() - t0
        if not done:
            raise PlannerTimeoutError(f"{label} exceeded the time limit of {timeout:g} s; killed process group "
                                      f"{proc.pid}", pgid=proc.pid)
        return Finished(proc.returncode, _read(out), _read(err), seconds)


def run_function(fn: Callable[[], int | None], *, timeout: float | None, label: str = "planner") -> Finished:
    """Run `fn()` in a forked child that leads its own process group; its return value is the exit code
    (an exception prints a traceback and exits with CRASH). Time-outs as in run_command."""
    with tempfile.TemporaryFile() as out, tempfile.TemporaryFile() as err:
        sys.stdout.flush()
        sys.stderr.flush()
        t0 = time.monotonic()
        pid = os.fork()
        if pid == 0:  # child: never return into the caller's code
            code = CRASH
            try:
                os.setpgid(0, 0)
                os.dup2(out.fileno(), 1)
                os.dup2(err.fileno(), 2)
                sys.stdout = io.TextIOWrapper(os.fdopen(1, "wb", closefd=False), write_through=True)
                sys.stderr = io.TextIOWrapper(os.fdopen(2, "wb", closefd=False), write_through=True)
                signal.signal(signal.SIGINT, signal.SIG_DFL)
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
        try:
            os.setpgid(pid, pid)  # also here, so the group exists before we might need to kill it
        except (ProcessLookupError, PermissionError):
            pass
        try:
            done = _wait(pid, timeout, t0)
        finally:
            kill_tree(pid)
            _, status = os.waitpid(pid, 0)
        seconds = time.monotonic() - t0
        if not done:
            raise PlannerTimeoutError(f"{label} exceeded the time limit of {timeout:g} s; killed process group "
                                      f"{pid}", pgid=pid)
        return Finished(os.waitstatus_to_exitcode(status), _read(out), _read(err), seconds)
