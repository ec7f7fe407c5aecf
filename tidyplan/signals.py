"""SIGTERM and SIGHUP raised as exceptions, so that every cleanup that runs on Ctrl-C runs for them too."""

from __future__ import annotations

import contextlib
import signal
import threading
from typing import Iterator

SIGNALS = (signal.SIGTERM, signal.SIGHUP)


class Terminated(KeyboardInterrupt):
    """The process was asked to stop by `signum` (SIGTERM or SIGHUP). A KeyboardInterrupt, so that the
    code that cleans up after Ctrl-C (temporary files, planner processes) does the same for these."""

    def __init__(self, signum: int):
        super().__init__(signal.Signals(signum).name)
        self.signum = signum

    @property
    def exit_code(self) -> int:
        return 128 + self.signum


_PENDING: list[int] = []  # signals received; a library's bare `except:` may have swallowed the raise


def _raise(signum, frame):
    _PENDING.append(signum)
    raise Terminated(signum)


def check() -> None:
    """Raise Terminated again if a termination signal arrived and the exception it raised was swallowed
    (some libraries catch everything around imports); called before starting a planner and while waiting
    for one, and before each atomic write."""
    if _PENDING:
        raise Terminated(_PENDING[0])


@contextlib.contextmanager
def termination_raises() -> Iterator[None]:
    """Inside, SIGTERM and SIGHUP raise Terminated in the main thread; the old handlers return after.
    Outside the main thread (where handlers cannot be set) it does nothing."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    previous = {s: signal.signal(s, _raise) for s in SIGNALS}
    try:
        yield
    finally:
        for s, handler in previous.items():
            signal.signal(s, handler)
        _PENDING.clear()


def reset_in_child() -> None:
    """Default dispositions for SIGINT, SIGTERM and SIGHUP (a forked child, or a command that has
    finished its work, which a signal should simply end)."""
    for s in (signal.SIGINT, *SIGNALS):
        signal.signal(s, signal.SIG_DFL)


def interrupt_of(exc: BaseException) -> KeyboardInterrupt | None:
    """The KeyboardInterrupt (or Terminated) behind `exc`: itself, or the cause of the SystemError that
    compiled (numba) code turns a signal arriving inside it into; None if there is none."""
    while exc is not None:
        if isinstance(exc, KeyboardInterrupt):
            return exc
        if not isinstance(exc, SystemError):
            return None
        exc = exc.__cause__ or exc.__context__
    return None
