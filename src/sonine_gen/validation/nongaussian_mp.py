"""The mpmath reference of the non-Gaussian steady state (issue 17): theta, a2, tau0, a2_0
as the simultaneous root of the four defining moment equations, at 30+ digits.

The equations are given, not imported (validation stays independent of the model it checks,
docs/architecture.md): the caller passes ``derivations.nongaussian.steady_residuals(3)``, the
engine's collision moments, which tests/derivations/test_nongaussian.py checks against the
quadrature of the defining integrals.  Here they are evaluated in mpmath and solved together
by ``mpmath.findroot`` from the Gaussian state of :mod:`sonine_gen.validation.reference`, whose
closures (chi, chi0, R, R0, lambda) are used.  Independent of the fast path
(``sonine_gen.runtime.nongaussian``): no elimination of the cumulants, no generated code, no
Newton in u or tau0 - 1.
"""

from __future__ import annotations

from dataclasses import dataclass

import mpmath as mp
import sympy as sp

from sonine_gen.validation import reference as ref

#: the unknowns, in the order of the residuals
KEYS = ("theta", "a2", "tau0", "a2_0")


@dataclass(frozen=True)
class Model:
    """The residuals of :data:`KEYS` and nu1*, as mpmath functions (:func:`compile_model`)."""

    residuals: tuple
    nu1: object


def compile_model(model: dict) -> Model:
    """``model``: the dict of ``steady_residuals`` (residuals by key, "unknowns", "params",
    "nu1", "nu1_args")."""
    args = tuple(model["unknowns"]) + tuple(model["params"])
    return Model(tuple(sp.lambdify(args, model[k], modules="mpmath") for k in KEYS),
                 sp.lambdify(model["nu1_args"], model["nu1"], modules="mpmath"))


def solve(point: dict, model: Model, dps: int = 30, n_grains: int | None = None) -> dict:
    """{"gaussian": {...}, "sonine": {...}} of theta, a2, tau0, a2_0 (mpf) at ``point`` (keys mu,
    omega, alpha, alpha0, phi, tex), and in both also nu1* (with a2) and D0_1 = tau0/(nu1* + gamma0*).

    ``n_grains``: the tracer's quantities as a DSMC of that many grains with their drift removed
    measures them (``simulation.dsmc``).  theta and a2 stay the infinite system's (the internal
    degrees of freedom obey its balance), but a tracer meets one grain at a time, whose <v^2>/d is
    (N - 1)/N of that T: tau0, a2_0 and D0_1 are the tracer's steady state in a host at
    theta (N - 1)/N with the same bath, each against that host temperature."""
    with mp.workdps(dps):
        mu, om, al, al0, phi, tex = (mp.mpf(point[k]) for k in ("mu", "omega", "alpha", "alpha0", "phi", "tex"))
        st = ref._State(mu, om, al, al0, phi, tex)
        th = st.theta()
        shrink = 1 if n_grains is None else 1 - mp.mpf(1) / n_grains
        gauss = {"theta": th, "a2": mp.mpf(0), "tau0": st.tau0(th), "a2_0": mp.mpf(0)}
        c0, sbar = ref.chi0(phi, om), (1 + om) / 2
        params = (mu, al, al0, st.lam(), st.lam0(), ref.chi(phi), c0, sbar)
        x = mp.findroot(lambda *u: [f(*u, *params) for f in model.residuals], [gauss[k] for k in KEYS])
        son = dict(zip(KEYS, (x[i] for i in range(4))))
        if n_grains is not None:
            gauss["tau0"] = st.tau0(th * shrink)
            t = mp.findroot(lambda t0, b0: [f(son["theta"] * shrink, son["a2"], t0, b0, *params)
                                            for f in model.residuals[2:]], [son["tau0"], son["a2_0"]])
            son["tau0"], son["a2_0"] = t[0], t[1]
        for s in (gauss, son):
            s["nu1"] = model.nu1(mu, s["tau0"], al0, s["a2"], c0, sbar)
            s["D0_1"] = s["tau0"] / (s["nu1"] + st.lam0() / mp.sqrt(s["theta"] * shrink))  # 4.12
        return {"gaussian": gauss, "sonine": son}
