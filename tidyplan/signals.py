"""SIGTERM and SIGHUP raised as exceptions, so that every cleanup that runs on Ctrl-C runs for them too;
every one of the three remembered, so that a library that swallows the exception cannot swallow the signal."""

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


def _interrupt(signum, frame):
    _PENDING.append(signum)
    raise KeyboardInterrupt


def check() -> None:
    """Raise again (KeyboardInterrupt for Ctrl-C, else Terminated) if a signal arrived and the exception
    it raised was swallowed: some libraries catch everything around imports, and an exception raised in
    a ctypes callback (threadpoolctl finds BLAS through one) is printed and dropped. Called before
    starting a planner and while waiting for one, after limiting BLAS, and before each atomic write."""
    if _PENDING:
        if _PENDING[0] == signal.SIGINT:
            raise KeyboardInterrupt
        raise Terminated(_PENDING[0])


@contextlib.contextmanager
def termination_raises() -> Iterator[None]:
    """Inside, SIGTERM and SIGHUP raise Terminated in the main thread, and SIGINT KeyboardInterrupt as
    Python's own handler does, each remembered for `check`; the old handlers return after. Outside the
    main thread (where handlers cannot be set) it does nothing. A SIGINT that Python ignores (SIG_IGN,
    as for a background job) stays ignored."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    previous = {s: signal.signal(s, _raise) for s in SIGNALS}
    if signal.getsignal(signal.SIGINT) is signal.default_int_handler:
        previous[signal.SIGINT] = signal.signal(signal.SIGINT, _interrupt)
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
