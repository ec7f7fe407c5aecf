"""Hard CPU-time budgets for the robot's skills: an overrun stops the running skill with `BudgetExceeded`."""

from __future__ import annotations

import math
import time
from contextlib import contextmanager
from dataclasses import dataclass


class BudgetExceeded(RuntimeError):
    """A skill ran past its budget; the message says which budget and how long it was."""


def cpu_now() -> float:
    """CPU seconds this process has used: what a runaway loop burns, whatever the machine's load."""
    return time.process_time()


@dataclass
class Budget:
    """A CPU-time allowance for one step of the robot (a navigate, grasp or place with its planning and
    settling). Measured in this process's CPU time, so a loaded machine does not trip it; the robot's
    physics stepping, IK and arm motion planning ask `check()` as they go. Not running: never trips."""

    _deadline: float | None = None
    _seconds: float = 0.0
    _label: str = ""

    @contextmanager
    def running(self, seconds: float | None, label: str = "step"):
        """Within the block, `check()` raises `BudgetExceeded` once `seconds` of CPU are used (None: no
        limit). Nested use keeps the outer, earlier deadline when it comes first."""
        saved = (self._deadline, self._seconds, self._label)
        if seconds is not None:
            deadline = cpu_now() + seconds
            if self._deadline is None or deadline < self._deadline:
                self._deadline, self._seconds, self._label = deadline, float(seconds), label
        try:
            yield self
        finally:
            self._deadline, self._seconds, self._label = saved

    def remaining(self) -> float:
        """CPU seconds left (inf when no budget runs)."""
        return math.inf if self._deadline is None else self._deadline - cpu_now()

    def expired(self) -> bool:
        return self.remaining() <= 0.0

    def check(self) -> None:
        """Raise `BudgetExceeded` if the running budget is used up."""
        if self._deadline is not None and cpu_now() >= self._deadline:
            raise BudgetExceeded(f"the {self._label} ran past its budget of {self._seconds:g} CPU s")
