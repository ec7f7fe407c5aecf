"""Preference engine: ratings, biased matrix factorisation, new users, probing, grouping, experts."""

from tidyplan.preferences.model import ModelArrays, PreferenceModel, objective, rmse
from tidyplan.preferences.ratings import (
    Ratings,
    pair_key,
    parse_arrangement,
    probes_from_arrangement,
    read_arrangement,
    read_pairs_csv,
)

__all__ = [
    "ModelArrays",
    "PreferenceModel",
    "Ratings",
    "objective",
    "pair_key",
    "parse_arrangement",
    "probes_from_arrangement",
    "read_arrangement",
    "read_pairs_csv",
    "rmse",
]
