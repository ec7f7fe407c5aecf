"""Planning errors, one class per way planning fails, each with its own exit code in 10-19."""

from __future__ import annotations

from tidyplan.errors import InputError, TidyplanError


class PlanningError(TidyplanError):
    """Base of planning failures."""

    exit_code = 10


class UnknownPlannerError(PlanningError):
    """No planner of that name is registered (and it is not a `cmd:` template)."""

    exit_code = 11


class PlannerNotInstalledError(PlanningError):
    """The planner is registered but what it needs (a package, a binary) is missing here."""

    exit_code = 12


class MalformedPDDLError(InputError):
    """A domain or problem file does not parse; the message names the file and line."""

    exit_code = 13


class UnsolvableError(PlanningError):
    """The planner reports that no plan reaches the goal (proven, or its search space is exhausted)."""

    exit_code = 14


class PlannerTimeoutError(PlanningError):
    """The planner ran past its time limit; its whole process group has been killed (`pgid` names it)."""

    exit_code = 15

    def __init__(self, message: str, *, pgid: int | None = None):
        super().__init__(message)
        self.pgid = pgid


class PlannerCrashError(PlanningError):
    """The planner exited abnormally without a plan; the message carries the tail of its output."""

    exit_code = 16


class InvalidPlanError(PlanningError):
    """A plan the planner returned does not reach the goal from the initial state (or cannot be read)."""

    exit_code = 17


EXIT_CODES = {
    cls.__name__: cls.exit_code
    for cls in (
        PlanningError,
        UnknownPlannerError,
        PlannerNotInstalledError,
        MalformedPDDLError,
        UnsolvableError,
        PlannerTimeoutError,
        PlannerCrashError,
        InvalidPlanError,
    )
}
