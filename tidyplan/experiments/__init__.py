"""The paper's experiments, re-run on our (synthetic or user-supplied) data: an explicit registry."""

from __future__ import annotations

from typing import Callable


def _lazy(module: str) -> Callable:
    """A registry entry that imports its experiment module only when run (keeps `--help` fast)."""

    def run(*args, **kwargs):
        import importlib

        from threadpoolctl import threadpool_limits

        # Thousands of tiny k-means and solves: BLAS/OpenMP thread pools only add overhead there,
        # and on a shared machine oversubscription makes them many times slower.
        with threadpool_limits(limits=1):
            return importlib.import_module(module).run(*args, **kwargs)

    run.__doc__ = f"Run {module}.run (see there)."
    run.module = module
    return run


# name -> callable(scenario=None, *, runs=None, seed=0, quiet=False, ...) -> report.Result.
# Each loads its default scenario when given none; `runs=None` means its (small) default run count.
EXPERIMENTS: dict[str, Callable] = {
    "groceries": _lazy("tidyplan.experiments.probing"),
    "toys": _lazy("tidyplan.experiments.toys"),
    "k-sweep": _lazy("tidyplan.experiments.latent"),
    "new-users": _lazy("tidyplan.experiments.new_users"),
    "shelving": _lazy("tidyplan.experiments.shelving"),
    # experts (issue 3): objects nobody rated
    "new-objects": _lazy("tidyplan.experiments.new_objects"),
    "new-toys": _lazy("tidyplan.experiments.new_toys"),
    "new-object-users": _lazy("tidyplan.experiments.new_object_users"),
    "household": _lazy("tidyplan.experiments.household"),
    "shelving-experts": _lazy("tidyplan.experiments.shelving_experts"),
    # issue 10: real people's rooms (Housekeep crowd annotations, train placed -> val new)
    "housekeep-dev": _lazy("tidyplan.experiments.housekeep"),
    # homes sorted by a store's category tree (a Google Product Taxonomy file of the user's)
    "taxonomy-homes": _lazy("tidyplan.experiments.taxonomy_homes"),
    # homes written independently of our trees (synthetic), in a dev and a held-out test half
    "written-homes": _lazy("tidyplan.experiments.written_homes"),
    # homes of the user's own (--homes PATH): their placed objects and where they put the new ones
    "homes": _lazy("tidyplan.experiments.homes"),
}
# Experiments that run only on data the user names (skipped by `evaluate all` without it).
NEEDS_HOMES = ("homes",)
# Experiments the paper did not run: one table whatever --protocol says.
NO_PROTOCOL = ("household", "housekeep-dev", "taxonomy-homes", "written-homes", "homes")
