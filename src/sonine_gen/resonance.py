"""Where the normal solution fails: the Delta_theta0 resonance (docs/resonance.md).

``relax_ratio`` = C/A is the ratio of the linear relaxation rates of tau0 (C = dOmega0*/dtau0)
and theta (A = theta dOmega*/dtheta) at the steady state (both negative; derived in
``sonine_gen.steady.relaxation_rates``).  Delta_theta0 = B/(A - C) (d4) has a pole at
relax_ratio = 1, and with it Delta_phi0, X1*, X2*, Y1*, Y2*, hence D^T*, D* and Lambda (8.3)
in both Sonine approximations.  For relax_ratio < 1 the tracer temperature relaxes more
slowly than the grains' and the normal solution's tau0(theta) follows the fast direction:
its premise (tau0 slaved to theta) is in doubt.  D0* and D_U* do not involve Delta_theta0.
"""

from __future__ import annotations

import numpy as np

#: |relax_ratio - 1| below this: D^T*, D*, Lambda are dominated by the resonance (CLI warning)
NEAR_POLE = 0.1
#: outputs that carry the pole (through Delta_theta0)
AFFECTED = ("DT_1", "DT_2", "D_1", "D_2", "Lambda_1", "Lambda_2", "Lambda_g_1", "Lambda_g_2")


def validity(out: dict, near: float = NEAR_POLE) -> dict[str, np.ndarray]:
    """Masks from the ``relax_ratio`` of ``out`` (a result of ``sonine_gen.evaluate``):

    * ``near_pole``: |relax_ratio - 1| < ``near`` (D^T*, D*, Lambda dominated by the pole);
    * ``slow_tracer``: relax_ratio < 1 (tau0 relaxes more slowly than theta);
    * ``valid``: neither, and relax_ratio finite.  D0*, D_U* are meaningful everywhere.
    """
    r = np.asarray(out["relax_ratio"], dtype=float)
    near_pole = np.abs(r - 1) < near
    slow = r < 1
    return {"near_pole": near_pole, "slow_tracer": slow, "valid": np.isfinite(r) & ~near_pole & ~slow}


def warnings(out: dict, near: float = NEAR_POLE) -> list[str]:
    """Human-readable warnings for one parameter point (used by the CLI)."""
    r = float(np.asarray(out["relax_ratio"]).reshape(-1)[0])
    msgs = []
    if abs(r - 1) < near:
        msgs.append(f"relax_ratio = {r:.4g} is within {near} of the Delta_theta0 pole at 1: "
                    "D^T*, D* and Lambda are dominated by the resonance (docs/resonance.md)")
    if r < 1:
        msgs.append(f"relax_ratio = {r:.4g} < 1: tau0 relaxes more slowly than theta, the normal "
                    "solution's tau0(theta) is not the slow manifold; D^T*, D*, Lambda are in doubt")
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


def sign_changes(x, lam, ratio, f=None) -> list[tuple[str, float, float]]:
    """Sign changes of ``lam`` (Lambda, or any pole-carrying output) along a grid ``x``,
    each classified: ``"pole"`` where relax_ratio - 1 changes sign in the same interval (a
    breakdown of the normal solution, not a marginal curve), ``"zero"`` otherwise.  With
    ``f`` (the same quantity as a function of x), any other pole is caught too -- the D^T*
    determinant nu1* + gamma0* - 2 gamma*/theta - zeta*/2 = 0 -- because at a zero |f| at the
    bracket's midpoint lies below its ends and at a pole above.  Returns (kind, x_left,
    x_right) for each bracketing interval."""
    x, lam, ratio = (np.asarray(a, dtype=float) for a in (x, lam, ratio))
    out = []
    for i in range(len(x) - 1):
        if np.sign(lam[i]) != np.sign(lam[i + 1]):
            pole = np.sign(ratio[i] - 1) != np.sign(ratio[i + 1] - 1)
            if not pole and f is not None:
                pole = abs(f(0.5 * (x[i] + x[i + 1]))) > max(abs(lam[i]), abs(lam[i + 1]))
            out.append(("pole" if pole else "zero", float(x[i]), float(x[i + 1])))
    return out
