"""Truncation error of the N-th Sonine D0* (docs/sonine_reliability.md, ``make reliability``).

D0*[1..N] come from the leading blocks of one N x N system (``higher_order.tracer_matrix``)
with a lean product rule: n_herm = 2N (exact in G for the degree 4N - 2 integrand), n_cos =
N + 2 (exact in cos), n_rad = 48 (the only inexact rule; its error bar is the change when
n_rad = 48 -> 40, an over-estimate of the 48-node error).

The converged value is the highest order; its uncertainty is K times the larger of the last
two steps s_n = D0*[n]/D0*[n-1] - 1, with K = (exact - D0*[N])/(D0*[N] - D0*[N-1]) measured on
the elastic Lorentz gas without bath, whose exact D0/D0[1] = 32/(9 pi) is known and whose
series converges most slowly (an algebraic tail).
"""

from __future__ import annotations

import math

import numpy as np

from sonine_gen.runtime import higher_order
from sonine_gen.validation.reference import chi0 as chi0_of

LORENTZ_EXACT = 32 / (9 * math.pi)  # D0/D0[1] of the elastic Lorentz gas (mu -> 0), no bath
#: the elastic Lorentz gas without bath as a tracer state (mu -> 0, gamma0* = 0)
LORENTZ = dict(mu=1e-6, omega=1.0, alpha0=1.0, tau0=1.0, theta=1.0, gamma0=0.0, chi0=1.0)
#: the reference D0*[N_MAX] must be good to this (relative) to classify errors at 0.1 % with a 10x margin
CONV_TOL = 1e-4
ERR_LEVELS = (1e-2, 1e-3)  # the 1 % and 0.1 % levels of the brief


def lean_rule(N: int, n_rad: int = 48) -> dict:
    """The runtime's lean rule (``higher_order.lean_rule``, written there once)."""
    return higher_order.lean_rule(N, n_rad)


def solve_orders(R, *, mu, tau0, **_):
    """D0*[1..N] from the leading blocks of R, and the sign of each leading minor det R_n."""
    signs = [np.linalg.slogdet(R[:n, :n])[0] for n in range(1, R.shape[0] + 1)]
    return higher_order.d0_from_matrix(R, mu=mu, tau0=tau0), np.array(signs)


def orders(N, st, n_rad=48):
    """(D0*[1..N], signs of the leading minors) at the tracer state ``st`` with the lean rule."""
    return solve_orders(higher_order.tracer_matrix(N, **st, **lean_rule(N, n_rad)), **st)


def quadrature_bar(N, st, vals):
    """The change of D0*[1..N] when n_rad = 48 -> 40 (absolute)."""
    return vals - orders(N, st, n_rad=40)[0]


def state_of(p: dict, g: dict, i) -> dict:
    """The tracer state of ``higher_order.tracer_matrix`` at point ``i`` of the generated
    outputs ``g`` (evaluated at the parameters ``p``)."""
    return dict(mu=p["mu"], omega=p["omega"], alpha0=p["alpha0"], tau0=float(g["tau0"][i]),
                theta=float(g["theta"][i]), gamma0=float(g["gamma0"][i]), chi0=float(chi0_of(p["phi"], p["omega"])))


def tail_factor(vals: np.ndarray) -> float:
    """K = (exact - D0[N]) / (D0[N] - D0[N-1]) of the Lorentz gas: the remaining error of the
    highest order in units of its last step, where the exact answer is known and the series
    converges most slowly."""
    exact = LORENTZ_EXACT * vals[0]
    return float((exact - vals[-1]) / (vals[-1] - vals[-2]))


def convergence(vals, quad, K):
    """Reference D0*[N_MAX] and its relative uncertainty K max(|s_N|, |s_(N-1)|) + quadrature, with
    s_n = D0*[n]/D0*[n-1] - 1: the larger of the last two steps, because the step sizes need not
    decrease monotonically (at some points odd and even orders converge at different rates)."""
    ref = vals[-1]
    step = vals[-1] / vals[-2] - 1
    prev = vals[-2] / vals[-3] - 1 if len(vals) >= 3 else np.nan
    quad_rel = abs(quad[-1] / ref)
    unc = K * np.nanmax([abs(step), abs(prev)]) + quad_rel
    return dict(ref=ref, step=step, prev_step=prev, quad_rel=quad_rel, ref_unc=unc, not_converged=bool(unc > CONV_TOL))


def flags_of(*, value, det_ok, rel, ref_unc, not_converged, z=None) -> list[str]:
    """The flags of one method at one point (the ``flags`` column of sonine_reliability.csv)."""
    f = []
    if not det_ok:
        f.append("det_nonpositive")
    if not value > 0:
        f.append("D0_nonpositive")
    if not_converged:
        f.append("ref_not_converged")
    if rel is not None and np.isfinite(rel):
        if abs(rel) > ERR_LEVELS[0]:
            f.append("err_gt_1pct")
        if abs(rel) > ERR_LEVELS[1]:
            f.append("err_gt_0.1pct")
        if abs(rel) < 3 * ref_unc and rel != 0:
            f.append("err_unresolved")
    if z is not None and np.isfinite(z):
        if abs(z) > 2:
            f.append("dsmc_z_gt2")
        if abs(z) > 3:
            f.append("dsmc_z_gt3")
    return f
