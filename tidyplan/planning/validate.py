"""Plans in and out of the IPC text format, and their validation with unified-planning's validator."""

from __future__ import annotations

import re

from tidyplan.planning.errors import InvalidPlanError

Action = tuple[str, tuple[str, ...]]

_STEP = re.compile(r"^\(\s*([^\s()]+)((?:\s+[^\s()]+)*)\s*\)$")


def parse_plan_text(text: str, source: str = "plan") -> list[Action]:
    """Actions from IPC plan text: one `(action arg ...)` per line, `;` comments; an optional
    `N:` time prefix is dropped. Raises InvalidPlanError naming the line it cannot read."""
    actions = []
    for n, raw in enumerate(text.splitlines(), 1):
        line = raw.split(";", 1)[0].strip()
        if not line:
            continue
        line = re.sub(r"^\d+(\.\d+)?\s*:\s*", "", line)
        line = re.sub(r"\s*\[\d+(\.\d+)?\]$", "", line)  # durations some planners append
        m = _STEP.match(line)
        if not m:
            raise InvalidPlanError(f"{source}:{n}: cannot read plan step {raw.strip()!r}")
        actions.append((m.group(1).lower(), tuple(a.lower() for a in m.group(2).split())))
    return actions


def plan_text(actions) -> str:
    """IPC plan text for `actions` (PDDL names)."""
    return "".join(f"({' '.join((name,) + tuple(args))})\n" for name, args in actions)


def to_up_plan(problem, actions):
    """A unified-planning SequentialPlan for `actions`; raises InvalidPlanError for an unknown action
    or object or a wrong number of arguments."""
    from unified_planning.plans import ActionInstance, SequentialPlan

    steps = []
    for i, (name, args) in enumerate(actions, 1):
        if not problem.has_action(name):
            raise InvalidPlanError(f"step {i}: no action {name!r} in the domain")
        action = problem.action(name)
        if len(args) != len(action.parameters):
            raise InvalidPlanError(f"step {i}: {name} takes {len(action.parameters)} arguments, got {len(args)}")
        objs = []
        for a, param in zip(args, action.parameters):
            if not problem.has_object(a):
                raise InvalidPlanError(f"step {i}: ({name} {' '.join(args)}): no object {a!r} in the problem")
            obj = problem.object(a)
            if not obj.type.is_compatible(param.type):
                raise InvalidPlanError(f"step {i}: ({name} {' '.join(args)}): {a!r} is of type {obj.type}, "
                                       f"where {name} wants {param.type}")
            objs.append(obj)
        steps.append(ActionInstance(action, tuple(objs)))
    return SequentialPlan(steps)


def validate_plan(problem, actions) -> None:
    """Check with unified-planning's sequential plan validator that `actions` (PDDL names) lead from the
    initial state to the goal; raises InvalidPlanError saying which step fails and why."""
    from unified_planning.engines import ValidationResultStatus
    from unified_planning.engines.plan_validator import SequentialPlanValidator

    plan = to_up_plan(problem, actions)
    validator = SequentialPlanValidator()
    result = validator.validate(problem, plan)
    if result.status != ValidationResultStatus.VALID:
        reason = result.reason.name if getattr(result, "reason", None) is not None else "invalid"
        detail = "; ".join(str(m.message) for m in (result.log_messages or []))
        raise InvalidPlanError(f"plan rejected by unified-planning's validator ({reason}): {detail}".rstrip(": "))
