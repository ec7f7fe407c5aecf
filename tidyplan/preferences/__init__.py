"""Preference engine: ratings, biased matrix factorisation, new users, probing, grouping, experts."""
