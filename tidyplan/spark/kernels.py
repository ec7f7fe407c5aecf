"""The per-key ridge solve that Spark runs in its Python workers (numpy and pandas only, no tidyplan)."""

from __future__ import annotations

from typing import Iterator

import numpy as np


def stat_names(k: int) -> tuple[list[tuple[int, int, str]], list[tuple[int, str]]]:
    """Column names of the normal-equation sums for K factors: (a, b, name) for x_a x_b, (a, name) for x_a y."""
    d = k + 1
    xx = [(a, b, f"xx_{a}_{b}") for a in range(d) for b in range(a, d)]
    xy = [(a, f"xy_{a}") for a in range(d)]
    return xx, xy


def ridge_solve_batches(batches: Iterator, k: int, lam_half: float, key: str) -> Iterator:
    """For each key row of sums, the exact minimiser w = [bias, factors] of
    sum (y - x.w)^2 + lam/2 * n * |w|^2, i.e. (sum x x^T + lam/2 n I) w = sum x y, with x = [1, factors].

    Also returns the data loss sum (y - x.w)^2 at w (from the same sums) and the penalty lam/2 n |w|^2,
    so the driver can add up the objective without another pass over the ratings; `opp` (the fixed
    side's penalty summed over this key's ratings) is passed through for the same reason.
    """
    import pandas as pd

    xx, xy = stat_names(k)
    d = k + 1
    for pdf in batches:
        m = len(pdf)
        n = pdf["n"].to_numpy(dtype=np.float64)
        a = np.empty((m, d, d))
        for i, j, name in xx:
            col = pdf[name].to_numpy(dtype=np.float64)
            a[:, i, j] = col
            a[:, j, i] = col
        c = np.stack([pdf[name].to_numpy(dtype=np.float64) for _, name in xy], axis=1)
        gram = a.copy()
        a[:, np.arange(d), np.arange(d)] += lam_half * n[:, None]
        w = np.linalg.solve(a, c[:, :, None])[:, :, 0]
        yy = pdf["yy"].to_numpy(dtype=np.float64)
        loss = yy - 2.0 * np.einsum("md,md->m", w, c) + np.einsum("md,mde,me->m", w, gram, w)
        out = {key: pdf[key].to_numpy(), "b": w[:, 0]}
        for q in range(k):
            out[f"f{q}"] = w[:, q + 1]
        out["loss"] = np.maximum(loss, 0.0)
        out["penalty"] = lam_half * n * np.einsum("md,md->m", w, w)
        out["opp"] = pdf["opp"].to_numpy(dtype=np.float64)
        yield pd.DataFrame(out)
