"""Where the normal solution fails: the Delta_theta0 resonance (docs/resonance.md).

``relax_ratio`` = C/A is the ratio of the linear relaxation rates of tau0 (C = dOmega0*/dtau0)
and theta (A = theta dOmega*/dtheta) at the steady state (both negative; derived in
``sonine_gen.engine.steady.relaxation_rates``).  Delta_theta0 = B/(A - C) (d4) has a pole at
relax_ratio = 1, and with it Delta_phi0, X1*, X2*, Y1*, Y2*, hence D^T*, D* and Lambda (8.3)
in both Sonine approximations.  For relax_ratio < 1 the tracer temperature relaxes more
slowly than the grains' and the normal solution's tau0(theta) follows the fast direction:
its premise (tau0 slaved to theta) is in doubt.  D0* and D_U* do not involve Delta_theta0.

The same premise fails in a second way, for the response to a temperature gradient: the
first-Sonine D^T* equation (b1, 4.11) has the rate ``detT_1`` = nu1* + gamma0* -
2 gamma*/theta - zeta*/2, the tracer's velocity relaxation (nu1* + gamma0*) minus the rate
at which grad ln T relaxes in the homogeneous dynamics (2 gamma*/theta + zeta*/2, from
d/dt of 2.13).  Where it is negative the temperature gradient relaxes faster than the
tracer's velocity distribution, the response A0 . grad ln T is not slaved to the gradient,
and at detT_1 = 0 D^T*[1] has a pole (the "determinant" poles of the marginal-curve tracer).

Zeros and poles of a pole-carrying output on a grid are told apart by :func:`classify`: a
sign change of the output times its :func:`denominators` is a zero, one of a denominator a
pole.  ``segregate.marginal_curve`` and :func:`sign_changes` (``make limits``) both use it.
"""

from __future__ import annotations

import numpy as np

#: |relax_ratio - 1| below this: D^T*, D*, Lambda are dominated by the resonance (CLI warning)
NEAR_POLE = 0.1
#: outputs that carry the pole (through Delta_theta0)
AFFECTED = ("DT_1", "DT_2", "D_1", "D_2", "Lambda_1", "Lambda_2", "Lambda_g_1", "Lambda_g_2")


def validity(out: dict, near: float = NEAR_POLE, order: int | None = None) -> dict[str, np.ndarray]:
    """Masks from the ``relax_ratio`` (and, when present, ``detT_1``, ``nu1``, ``gamma0``) of
    ``out`` (a result of ``sonine_gen.evaluate``):

    * ``near_resonance``: |relax_ratio - 1| < ``near`` (the Delta_theta0 pole dominates);
    * ``near_determinant``: |detT_1| < ``near`` (nu1* + gamma0*) (the D^T*[1] pole dominates);
    * ``near_pole``: either of the two;
    * ``slow_tracer``: relax_ratio < 1 (tau0 relaxes more slowly than theta);
    * ``fast_temperature``: detT_1 <= 0 (grad ln T relaxes faster than the tracer's velocity);
    * ``valid``: none of these, and relax_ratio finite.  D0*, D_U* are meaningful everywhere.

    ``order`` = N > 2 (``out`` from ``evaluate(order=N)``): the D^T* conditions of the N-th
    order, with ``rateT_N``, the slowest relaxation rate of its system, in place of detT_1
    (which it equals at N = 1; docs/transport_orders.md: the determinant's sign is no flag at
    N > 2, where several rates may be negative).
    """
    r = np.asarray(out["relax_ratio"], dtype=float)
    near_res = np.abs(r - 1) < near
    slow = r < 1
    if "detT_1" in out:
        near_det, fast_t = determinant_masks(out, near, order)
    else:
        near_det = fast_t = np.zeros(r.shape, dtype=bool)
    near_pole = near_res | near_det
    return {"near_resonance": near_res, "near_determinant": near_det, "near_pole": near_pole,
            "slow_tracer": slow, "fast_temperature": fast_t,
            "valid": np.isfinite(r) & ~near_pole & ~slow & ~fast_t}


def determinant_masks(out: dict, near: float = NEAR_POLE, order: int | None = None):
    """(near_determinant, fast_temperature) from ``detT_1`` (or ``rateT_N`` for ``order`` =
    N > 2) and the tracer's velocity relaxation nu1* + gamma0* (gamma0* = 0 without a bath,
    as for the dry mixture)."""
    key = f"rateT_{order}" if order is not None and order > 2 else "detT_1"
    if key not in out:
        raise ValueError(f"order {order}: {key} is not among the outputs (evaluate with order={order})")
    det = np.asarray(out[key], dtype=float)
    rate = np.asarray(out["nu1"]) + np.asarray(out.get("gamma0", 0.0))
    return np.abs(det) < near * rate, det <= 0


def warnings(out: dict, near: float = NEAR_POLE, order: int | None = None) -> list[str]:
    """Human-readable warnings for one parameter point (used by the CLI); ``order`` = N > 2
    adds the N-th order's D^T* rate ``rateT_N`` (:func:`validity`)."""
    r = float(np.asarray(out["relax_ratio"]).reshape(-1)[0])
    msgs = []
    if abs(r - 1) < near:
        msgs.append(f"relax_ratio = {r:.4g} is within {near} of the Delta_theta0 pole at 1: "
                    "D^T*, D* and Lambda are dominated by the resonance (docs/resonance.md)")
    if r < 1:
        msgs.append(f"relax_ratio = {r:.4g} < 1: tau0 relaxes more slowly than theta, the normal "
                    "solution's tau0(theta) is not the slow manifold; D^T*, D*, Lambda are in doubt")
    if "detT_1" in out and float(np.asarray(out["detT_1"]).reshape(-1)[0]) <= 0:
        msgs.append(f"nu1* + gamma0* - 2 gamma*/theta - zeta*/2 = {float(np.asarray(out['detT_1']).reshape(-1)[0]):.4g}"
                    " <= 0: grad T relaxes faster than the tracer's velocity, the D^T* response is not slaved "
                    "to the gradient; D^T*, D*, Lambda are in doubt (docs/resonance.md)")
    key = f"rateT_{order}"
    if order is not None and order > 2 and key in out and float(np.asarray(out[key]).reshape(-1)[0]) <= 0:
        msgs.append(f"{key} = {float(np.asarray(out[key]).reshape(-1)[0]):.4g} <= 0: the slowest rate of the "
                    f"order-{order} D^T* system is not positive; D^T*[{order}], D*[{order}], Lambda[{order}] are in "
                    "doubt (docs/transport_orders.md)")
    return msgs


def mask_affected(out: dict, near: float = NEAR_POLE) -> dict:
    """A copy of ``out`` with the pole-carrying outputs set to NaN where they are not
    ``valid`` (so that a sweep cannot plot the resonance as physics)."""
    ok = validity(out, near)["valid"]
    res = dict(out)
    for k in AFFECTED:
        if k in res:
            res[k] = np.where(ok, res[k], np.nan)
    return res


def bisect(f, lo: float, hi: float, tol: float = 1e-13, maxiter: int = 200) -> float:
    """A sign change of ``f`` in [lo, hi], by bisection; raises ValueError if there is none."""
    flo, fhi = f(lo), f(hi)
    if not flo * fhi < 0:
        raise ValueError(f"no sign change on [{lo}, {hi}] ({flo:.3g}, {fhi:.3g})")
    for _ in range(maxiter):
        mid = 0.5 * (lo + hi)
        fm = f(mid)
        if fm == 0 or hi - lo < tol * abs(mid):
            return mid
        if (fm < 0) == (flo < 0):
            lo, flo = mid, fm
        else:
            hi = mid
    return 0.5 * (lo + hi)


def find_pole(f, lo: float, hi: float, tol: float = 1e-13) -> float:
    """The parameter value in [lo, hi] where ``f(x)`` (relax_ratio along one parameter)
    crosses 1."""
    return bisect(lambda x: f(x) - 1, lo, hi, tol)


def denominators(out: dict, order: int = 1) -> dict:
    """The quantities whose zeros are the poles of the pole-carrying outputs of Sonine order
    ``order`` (D^T*, D*, Lambda): ``"determinant"``, the D^T* determinant ``detT_k``, and, where
    the scene has it, ``"resonance"``, relax_ratio - 1 (the Delta_theta0 pole)."""
    dens = {"determinant": out[f"detT_{order}"]}
    if "relax_ratio" in out:
        dens["resonance"] = out["relax_ratio"] - 1
    return dens


def regularised(lam, dens: dict):
    """``lam`` times the denominators ``dens`` that vanish at its poles: continuous, with the
    zeros of ``lam`` and no others, so a zero that hugs a pole is not lost in the pole's cell."""
    return lam * np.prod(list(dens.values()), axis=0)


def sign_change_cells(f):
    """Index arrays of the grid cells (k, k + 1) along the last axis where ``f`` changes sign."""
    s = np.sign(f)
    return np.nonzero(s[..., :-1] * s[..., 1:] < 0)


def classify(lam, dens: dict) -> dict:
    """The sign changes of ``lam`` (Lambda, or any pole-carrying output) on a grid, classified
    along its last axis: ``"zero"``, the cells where :func:`regularised` changes sign (zeros of
    ``lam``), and for each cause of ``dens`` the cells where that denominator changes sign
    (poles: breakdowns of the normal solution, not marginal curves).  Returns {kind: index
    arrays of the left ends of the cells, as ``np.nonzero``}."""
    cells = {"zero": sign_change_cells(regularised(lam, dens))}
    return cells | {cause: sign_change_cells(den) for cause, den in dens.items()}


def sign_changes(x, lam, dens: dict) -> list[tuple[str, float, float]]:
    """:func:`classify` along a 1-d grid ``x``: (kind, x_left, x_right) for each bracketing
    interval, in the order of x, with kind ``"zero"`` or the cause of a pole (``"resonance"``,
    ``"determinant"``); ``dens``: :func:`denominators` of the outputs on the grid."""
    x = np.asarray(x, dtype=float)
    cells = classify(np.asarray(lam, dtype=float), {c: np.asarray(d, dtype=float) for c, d in dens.items()})
    out = [(kind, float(x[j]), float(x[j + 1])) for kind, (idx,) in cells.items() for j in idx]
    return sorted(out, key=lambda t: t[1])
