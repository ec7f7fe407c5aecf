"""Build glue pyproject.toml cannot express: the folders sim/ and domains/ install as tidyplan.sim and
tidyplan.domains (package-dir mapping next to the packages found under tidyplan/)."""

from setuptools import find_namespace_packages, setup

setup(
    packages=find_namespace_packages(include=["tidyplan", "tidyplan.*"]) + ["tidyplan.sim", "tidyplan.domains"],
    package_dir={"tidyplan.sim": "sim", "tidyplan.domains": "domains"},
)
