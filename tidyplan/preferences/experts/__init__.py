"""Objects nobody rated: hierarchy experts (WUP), their mixture (paper sec. IV), and placing new objects."""

from tidyplan.preferences.experts.embedding import EmbeddingExpert, NameEmbeddings
from tidyplan.preferences.experts.expert import Expert, expert_predictions
from tidyplan.preferences.experts.grounding import Grounding, ground, ground_attributes
from tidyplan.preferences.experts.hierarchy import Hierarchy
from tidyplan.preferences.experts.mixture import MixtureOfExperts
from tidyplan.preferences.experts.placement import Placement, arrangement_probes, place_new_objects
from tidyplan.preferences.experts.registry import EXPERT_SETS, make_expert, register_expert, resolve_experts
from tidyplan.preferences.experts.wup import best_wup, wup

__all__ = ["EmbeddingExpert", "NameEmbeddings", "Expert", "expert_predictions", "Grounding", "ground", "ground_attributes", "Hierarchy",
           "MixtureOfExperts", "Placement", "arrangement_probes", "place_new_objects", "EXPERT_SETS",
           "make_expert", "register_expert", "resolve_experts", "best_wup", "wup"]
