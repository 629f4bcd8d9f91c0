"""sonine_gen: Sonine-approximation tracer diffusion coefficients of a granular suspension.

The fast path is generated code: ``sonine_gen.generated.tracer_d3`` (general scene, inputs
mu, omega, alpha, alpha0, phi, tex) and ``sonine_gen.generated.tracer_dilute_d3`` (dilute
scene, inputs mu, omega, alpha, alpha0, lam).  Both import only numpy.
:mod:`sonine_gen.validation.reference` is the independent mpmath evaluator.
"""

import numpy as np

from sonine_gen.generated import tracer_d3 as _general
from sonine_gen.generated import tracer_d2 as _disks
from sonine_gen.generated import tracer_dilute_d3 as _dilute
from sonine_gen.runtime.resonance import mask_affected, validity
from sonine_gen.runtime.segregate import marginal_curve, segregation

__version__ = "0.1.0"
OUTPUT_KEYS = _general.OUTPUT_KEYS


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
    approximations of :mod:`sonine_gen.runtime.higher_order` (quadrature of the matrix elements,
    about 0.5 s per point at N = 4 and 6 s at N = 8; D^T and D stop at N = 2 because the
    host's distribution is known only to second Sonine order).
    """
    out = _general.evaluate(mu=mu, omega=omega, alpha=alpha, alpha0=alpha0, phi=phi, tex=tex)
    if order == 2:
        return out
    if not (isinstance(order, int) and 1 <= order <= 12):
        raise ValueError(f"order must be an integer in [1, 12], got {order!r}")
    if order < 2:
        return {k: v for k, v in out.items() if not k.endswith("_2")}
    from sonine_gen.runtime import higher_order
    from sonine_gen.validation.reference import chi0 as chi0_of

    shape = out["tau0"].shape
    arrays = {k: np.broadcast_to(np.asarray(v, dtype=float), shape) for k, v in
              dict(mu=mu, omega=omega, alpha0=alpha0, phi=phi).items()}
    extra = np.zeros((order - 2,) + shape)
    for idx in np.ndindex(shape):
        p = {k: float(a[idx]) for k, a in arrays.items()}
        vals = higher_order.d0_orders(
            order, mu=p["mu"], omega=p["omega"], alpha0=p["alpha0"], tau0=float(out["tau0"][idx]),
            theta=float(out["theta"][idx]), gamma0=float(out["gamma0"][idx]),
            chi0=float(chi0_of(p["phi"], p["omega"])))
        extra[(slice(None),) + idx] = vals[2:]
    ratio = (out["gamma0"] - out["gamma"]) / out["tau0"]
    for n in range(3, order + 1):
        out[f"D0_{n}"] = extra[n - 3]
        out[f"DU_{n}"] = ratio * extra[n - 3]
    return out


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
    from sonine_gen.generated import tracer_dry_d3

    return tracer_dry_d3.evaluate(mu=mu, omega=omega, alpha=alpha, alpha0=alpha0, phi=phi)


__all__ = ["evaluate", "evaluate_dilute", "evaluate_disks", "evaluate_dry", "validity", "mask_affected",
           "segregation", "marginal_curve", "OUTPUT_KEYS", "__version__"]
