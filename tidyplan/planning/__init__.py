"""PDDL planning: problem generation, the planner registry, plan validation."""

from tidyplan.planning.bound import lower_bound
from tidyplan.planning.domains import DOMAINS, domain_path
from tidyplan.planning.errors import (InvalidPlanError, MalformedPDDLError, PlannerCrashError, PlannerNotInstalledError,
                                      PlannerTimeoutError, PlanningError, UnknownPlannerError, UnsolvableError)
from tidyplan.planning.names import NameMap
from tidyplan.planning.planners import (DEFAULT_PLANNER, PLANNERS, Planner, Task, get_planner, installed_planners,
                                        register_planner)
from tidyplan.planning.problem import TidyProblem, build_problem, read_problem
from tidyplan.planning.scene import Scene, load_assignment
from tidyplan.planning.solve import DEFAULT_TIMEOUT, Plan, plan_scene, solve
from tidyplan.planning.validate import parse_plan_text, validate_plan

__all__ = [
    "DEFAULT_PLANNER", "DEFAULT_TIMEOUT", "DOMAINS", "PLANNERS", "InvalidPlanError", "MalformedPDDLError", "NameMap",
    "Plan", "Planner", "PlannerCrashError", "PlannerNotInstalledError", "PlannerTimeoutError", "PlanningError", "Scene",
    "Task", "TidyProblem", "UnknownPlannerError", "UnsolvableError", "build_problem", "domain_path", "get_planner",
    "installed_planners", "load_assignment", "lower_bound", "parse_plan_text", "plan_scene", "read_problem",
    "register_planner", "solve", "validate_plan",
]
