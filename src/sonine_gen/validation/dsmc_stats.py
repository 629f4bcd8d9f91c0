"""Theory against DSMC, and what DSMC costs (docs/sonine_reliability.md, ``make reliability``).

z = (theory - DSMC)/err with the campaign's Einstein D0* and its standard error over blocks;
chi^2 = sum z^2 over the campaign.  The statistical error of a run falls as 1/sqrt(N0 x
blocks) and its cost grows as (N + N0) x blocks (blocks of 20 velocity relaxation times are
nearly independent), so at fixed N, N0 the wall time for a relative error eps is
wall_s (err/eps)^2.
"""

from __future__ import annotations

import math
import time

import numpy as np
from tqdm import tqdm

from sonine_gen.simulation import dsmc


def chi2_sf(x: float, k: int) -> float:
    """P(chi^2_k > x)."""
    import mpmath as mp

    return float(mp.gammainc(k / 2, x / 2, mp.inf, regularized=True))


def chi2n_null(n_points: int, n_blocks: int, *, samples: int = 100_000, seed: int = 0) -> dict:
    """chi^2/n of ``n_points`` z = (DSMC - exact)/err when the theory is exact and err is the
    standard error over ``n_blocks`` independent Gaussian blocks.  Each z is then Student t with
    n_blocks - 1 degrees of freedom, so E[z^2] = (n_blocks - 1)/(n_blocks - 3), 1.118 for 20
    blocks, not 1.  Returns that mean, the central 95 % range and the sorted chi^2/n values of a
    seeded Monte Carlo (for ``p_above``)."""
    if n_blocks < 4:
        raise ValueError(f"n_blocks = {n_blocks}: must be at least 4 (E[t^2] is finite for more than 2 dof)")
    nu = n_blocks - 1
    x = np.sort((np.random.default_rng(seed).standard_t(nu, size=(samples, n_points)) ** 2).mean(1))
    return dict(mean=nu / (nu - 2), lo=float(x[int(0.025 * samples)]), hi=float(x[int(0.975 * samples)]), samples=x)


def p_above(null: dict, value: float) -> float:
    """P(chi^2/n >= ``value``) under ``null`` (from ``chi2n_null``)."""
    x = null["samples"]
    return float(1 - np.searchsorted(x, value) / len(x))


def same_state(values, errs, groups) -> tuple[float, int]:
    """chi^2 of ``values`` +- ``errs`` about their inverse-variance means within each group
    (runs of one physical state), and its degrees of freedom (runs minus groups): a test of the
    errors that needs no theory."""
    v, e, g = np.asarray(values, float), np.asarray(errs, float), list(groups)
    chi2, dof = 0.0, 0
    for key in dict.fromkeys(g):
        sel = np.array([x == key for x in g])
        w = 1 / e[sel] ** 2
        chi2 += float(np.sum(w * (v[sel] - np.sum(w * v[sel]) / np.sum(w)) ** 2))
        dof += int(sel.sum()) - 1
    return chi2, dof


def pooled_errors(errs, block_lengths, n_blocks, groups) -> np.ndarray:
    """Per run, the standard error from the block variance pooled over the runs of its group (one
    physical state): the variance of a block mean times its length is a property of the state,
    so s^2 L is averaged within the group and each run gets sqrt(<s^2 L>/(L n)).  A run's own
    error from n blocks scatters by 1/sqrt(2(n - 1)) (16 % at n = 20) for Gaussian block means,
    and by more when they have tails; the pooled one by that over the square root of the runs."""
    e, L, n = (np.asarray(x, float) for x in (errs, block_lengths, n_blocks))
    g = list(groups)
    s2L = e**2 * n * L
    out = np.empty_like(e)
    for key in dict.fromkeys(g):
        sel = np.array([x == key for x in g])
        out[sel] = np.sqrt(s2L[sel].mean() / (L[sel] * n[sel]))
    return out


def z_stats(theory, d0, err) -> dict:
    """z of ``theory`` against DSMC values ``d0`` +- ``err`` (arrays over the campaign), chi^2,
    its p-value and the counts of |z| above 2 and 3."""
    z = (np.asarray(theory) - np.asarray(d0)) / np.asarray(err)
    chi2 = float(np.sum(z**2))
    return dict(z=z, chi2=chi2, dof=len(z), p=chi2_sf(chi2, len(z)), max=float(np.max(np.abs(z))),
                gt2=int(np.sum(np.abs(z) > 2)), gt3=int(np.sum(np.abs(z) > 3)), mean=float(np.mean(z)))


def campaign_cost(walls, rel, targets=(1e-2, 3e-3, 1e-3, 1e-4)) -> dict:
    """Wall times ``walls`` and relative errors ``rel`` of the campaign's runs: their medians and
    ranges, the median wall x rel^2 and the median wall time for each target relative error."""
    walls, rel = np.asarray(walls), np.asarray(rel)
    return dict(wall_median=np.median(walls), wall_min=walls.min(), wall_max=walls.max(),
                rel_median=np.median(rel), rel_min=rel.min(), rel_max=rel.max(),
                wall_rel2=np.median(walls * rel**2),
                wall_for={eps: np.median(walls * (rel / eps) ** 2) for eps in targets})


def scaled_error(anchor: dict, n_tracers: int, n_blocks: int) -> float:
    """The standard error of a run with ``n_tracers`` tracers and ``n_blocks`` blocks predicted
    from the record ``anchor`` of another run at the same point (err ~ 1/sqrt(N0 blocks))."""
    return anchor["D0_err"] * math.sqrt(anchor["N0"] * anchor["n_blocks"] / (n_tracers * n_blocks))


def run_length(point: dict, *, n_grains: int, n_tracers: int, n_blocks: int, seed: int = 700) -> dict:
    """One DSMC point run with its blocks timed: D0* and its standard error after a quarter,
    half and all of the ``n_blocks`` blocks, with the wall time up to each."""
    p = dsmc.Params(**point)
    c = dsmc.Config(n_grains=n_grains, n_tracers=n_tracers, n_blocks=n_blocks, seed=seed)
    t0 = time.perf_counter()
    sim = dsmc.Simulation(p, c)
    sim.burn_in()
    burn = time.perf_counter() - t0
    nb = dsmc._block_steps(sim)
    blocks, walls = [], []
    for _ in tqdm(range(c.n_blocks), desc="dsmc rerun", unit="block"):
        blocks.append(sim.block(nb))
        walls.append(time.perf_counter() - t0)
    ks = sorted({max(2, c.n_blocks // 4), max(2, c.n_blocks // 2), c.n_blocks})
    rows = []
    for k in ks:
        s = dsmc.summarize(p, c, blocks[:k])
        rows.append(dict(n_blocks=k, wall_s=walls[k - 1], D0=s["D0"], D0_err=s["D0_err"]))
    return dict(params=point, N=c.n_grains, N0=c.n_tracers, burn_in_s=burn, steps_per_block=nb, rows=rows)
