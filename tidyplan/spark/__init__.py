"""Fit the preference model on Apache Spark (optional extra `tidyplan[spark]`); the result is a PreferenceModel."""
