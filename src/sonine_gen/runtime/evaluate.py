"""``evaluate`` at every Sonine order and the other scenes' entry points (numpy only).

Orders 1 and 2 are the generated modules; order N > 2 adds the N-th Sonine D0* and D_U* of
:mod:`sonine_gen.runtime.higher_order`, at the steady state and contact value chi0 of the
generated ``state_d3`` scene (never the validation's reference).
"""

from __future__ import annotations

import numpy as np

from sonine_gen.generated import sonine_tables_d3, state_d3
from sonine_gen.generated import tracer_d2 as _disks
from sonine_gen.generated import tracer_d3 as _general
from sonine_gen.generated import tracer_dilute_d3 as _dilute
from sonine_gen.generated import tracer_dry_d3 as _dry
from sonine_gen.runtime import higher_order

OUTPUT_KEYS = _general.OUTPUT_KEYS
#: highest Sonine order of ``evaluate(order=N)``: the size of the generated exact tables
#: (derivations/sonine_tables.N_MAX, written there once)
MAX_ORDER = sonine_tables_d3.LAGUERRE.shape[0]


def _check_order(order) -> None:
    if not (isinstance(order, (int, np.integer)) and not isinstance(order, bool) and 1 <= order <= MAX_ORDER):
        raise ValueError(f"order must be an integer in [1, {MAX_ORDER}], got {order!r}")


def evaluate(mu, omega, alpha, alpha0, phi, tex, order=2):
    """All outputs of the general d = 3 scene (see :mod:`sonine_gen.generated.tracer_d3`).

    Parameters broadcast like numpy arrays: ``mu`` = m0/m, ``omega`` = sigma0/sigma,
    ``alpha``, ``alpha0`` coefficients of restitution in (0, 1], ``phi`` volume fraction in
    (0, 0.6), ``tex`` = T_ex* > 0.  Returns a dict of float64 arrays with the keys
    ``OUTPUT_KEYS``; raises ValueError naming the parameter for invalid input.

    ``relax_ratio`` flags the Delta_theta0 resonance: D^T*, D* and Lambda have a pole where it
    is 1; :func:`validity` gives the masks, :func:`mask_affected` NaNs them out
    (docs/resonance.md).  ``Lambda_k + g* Lambda_g_k`` is the segregation factor 8.3.

    ``order`` = N > 2 adds ``D0_3 .. D0_N`` and ``DU_3 .. DU_N``, the higher Sonine
    approximations of :mod:`sonine_gen.runtime.higher_order` (quadrature of the matrix
    elements, per point; D^T and D stop at N = 2 because the host's distribution is known
    only to second Sonine order).  ``order`` = 1 drops the second-Sonine keys.
    """
    _check_order(order)
    out = _general.evaluate(mu=mu, omega=omega, alpha=alpha, alpha0=alpha0, phi=phi, tex=tex)
    if order == 2:
        return out
    if order < 2:
        return {k: v for k, v in out.items() if not k.endswith("_2")}
    state = state_d3.evaluate(mu=mu, omega=omega, alpha=alpha, alpha0=alpha0, phi=phi, tex=tex)
    shape = out["tau0"].shape
    inputs = {k: np.broadcast_to(np.asarray(v, dtype=float), shape) for k, v in
              dict(mu=mu, omega=omega, alpha0=alpha0).items()}
    extra = np.zeros((order - 2,) + shape)
    for idx in np.ndindex(shape):
        p = {k: float(a[idx]) for k, a in inputs.items()}
        vals = higher_order.d0_orders(order, **p, **{k: float(state[k][idx]) for k in ("tau0", "theta", "gamma0", "chi0")})
        extra[(slice(None),) + idx] = vals[2:]
    # D_U*[N] = (gamma0* - gamma*)/tau0 D0*[N] at every order (higher_order's docstring); the
    # ratio from the first order, whose gamma0* - gamma* the model forms without cancellation
    ratio = out["DU_1"] / out["D0_1"]
    for n in range(3, order + 1):
        out[f"D0_{n}"] = extra[n - 3]
        out[f"DU_{n}"] = ratio * extra[n - 3]
    return out


def describe(key: str) -> str:
    """What an output key of :func:`evaluate` means (the generated ``OUTPUTS``; the N-th
    order keys ``D0_N``, ``DU_N`` take the meaning of their second-order key)."""
    if key in _general.OUTPUTS:
        return _general.OUTPUTS[key]
    base, _, n = key.rpartition("_")
    second = _general.OUTPUTS.get(f"{base}_2", "")
    return second.replace(", 2nd Sonine", f", Sonine order {n}") if n.isdigit() and second else ""


def evaluate_dilute(mu, omega, alpha, alpha0, lam):
    """All outputs of the dilute scene (phi -> 0 at fixed lambda of 2.20); same keys."""
    return _dilute.evaluate(mu=mu, omega=omega, alpha=alpha, alpha0=alpha0, lam=lam)


def evaluate_disks(mu, omega, alpha, alpha0, phi, lam, lam0):
    """Hard disks (d = 2), see :mod:`sonine_gen.generated.tracer_d2`: inputs as the d = 3
    scene but the reduced drags ``lam``, ``lam0`` instead of T_ex* (R(phi) is not known for
    disks), ``phi`` in (0, 0.8); all keys except ``D_1``, ``D_2``."""
    return _disks.evaluate(mu=mu, omega=omega, alpha=alpha, alpha0=alpha0, phi=phi, lam=lam, lam0=lam0)


def evaluate_dry(mu, omega, alpha, alpha0, phi):
    """The dry granular mixture (no gas phase; homogeneous cooling state), first Sonine:
    ``tau0, zeta, zeta0, nu1, D0_1, D_1, DT_1, Phi, detT_1, pstar, xi, Lambda_1, Lambda_g_1``
    (:mod:`sonine_gen.generated.tracer_dry_d3`, docs/dry_reference.md)."""
    return _dry.evaluate(mu=mu, omega=omega, alpha=alpha, alpha0=alpha0, phi=phi)
