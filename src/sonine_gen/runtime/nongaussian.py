"""The non-Gaussian reference state (issue 17): theta, tau0 and the fourth cumulants a2, a2_0
solved together, from the generated rates of ``generated/nongaussian_d3.py`` (numpy only).

The four equations are those of :mod:`derivations.nongaussian` (d = 3; rates per nu):

    grains:  zeta*(a2) = 2 gamma* (1/theta - 1),   -4 gamma* a2 + 2 zeta*(a2) + C4*(a2) = 0
    tracer:  tau0 zeta0*(a2, a2_0) + 2 gamma0* (tau0 - 1/theta) = 0,
             -4 gamma0* a2_0 + 2 zeta0*(a2, a2_0) + C40*(a2, a2_0) = 0

with gamma* = lambda/sqrt(theta), gamma0* = lambda0/sqrt(theta) (2.20, 3.10b).  The a2 and
a2_0 equations are linear in a2 and a2_0, so each cumulant is eliminated and one scalar
equation per species is left: in u = theta^(-1/2) - 1 for the grains (the variable of the
Gaussian cubic of 2.18) and in x = tau0 - 1 for the tracer.  Both are solved by Newton's
method from the Gaussian state of ``state_d3``; the correction is first order in the
cumulants (|a2| < 0.1 on the admitted box), so a few steps reach rounding.  Elastic grains
give a2 = 0 and elastic tracers at tau0 = 1 give a2_0 = 0 exactly: the generated rates vanish
there without cancellation (derivations.nongaussian.recast).
"""

from __future__ import annotations

import numpy as np

from sonine_gen.generated import _orders, nongaussian_d3, sonine_tables_d3, state_d3
from sonine_gen.generated import nongaussian_orders_tables_d3 as _a2_tables
from sonine_gen.generated import tracer_orders_tables_d3 as _tables

#: what :func:`state` returns (meanings: the ``OUTPUTS`` of tracer_d3 and :data:`CUMULANTS`)
STATE_KEYS = ("theta", "tau0", "a2", "a2_0", "gamma", "gamma0", "zeta", "zeta0", "nu1", "chi0", "D0_1")
#: the two new outputs of ``evaluate(reference_state="sonine")``
CUMULANTS = {
    "a2": "a2, the grains' fourth cumulant: <c^4> = (d(d+2)/4)(1 + a2), c^2 = m V^2/2T (first Sonine correction; "
          "docs/non_gaussian_state.md)",
    "a2_0": "a2_0, the tracer's fourth cumulant: <c0^4> = (d(d+2)/4)(1 + a2_0), c0^2 = m0 V^2/2T0",
}
_EPS = np.finfo(float).eps
_MAXITER = 60


def _newton(residual, x):
    """x with residual(x) = (f, f') driven to rounding, element by element.  An element stops
    once its step is below 4 ulp of max(|x|, 1) (x is u or tau0 - 1, whose outputs theta and
    tau0 need it to that absolute level), or once a step already below 1e-10 of that fails to
    halve (Newton converges quadratically, so the residual's rounding noise has been reached
    and further steps would cycle); RuntimeError if one has not stopped after _MAXITER steps."""
    done = np.zeros(x.shape, dtype=bool)
    prev = np.full(x.shape, np.inf)
    for _ in range(_MAXITER):
        f, fp = residual(x)
        step = np.where(done, 0.0, f / np.where(done, 1.0, fp))
        x = x - step
        size, scale = np.abs(step), np.maximum(np.abs(x), 1.0)
        done |= (size <= 4.0 * _EPS * scale) | ((size <= 1e-10 * scale) & (size > 0.5 * prev))
        prev = size
        if done.all():
            return x
    raise RuntimeError("non-Gaussian steady state: Newton's method did not converge")  # pragma: no cover


def _host(c, chi, lam, u0):
    """(u, a2) of the grains: a2 eliminated through its linear equation, Newton in u."""
    num, slope = chi * c["a2eq_g"], chi * c["a2eq_a2"]  # slope < 0 on (0, 1]: the denominator stays positive

    def a2_of(u):
        den = 4.0 * lam * (1.0 + u) - slope
        return num / den, -4.0 * lam * num / den**2

    def residual(u):
        a2, da2 = a2_of(u)
        f = u * (u + 1.0) * (u + 2.0) - chi * (c["zeta_g"] + c["zeta_a2"] * a2) / (2.0 * lam)
        return f, 3.0 * u * u + 6.0 * u + 2.0 - chi * c["zeta_a2"] * da2 / (2.0 * lam)

    u = _newton(residual, u0)
    return u, a2_of(u)[0]


def _tracer(mu, alpha, alpha0, cs, u, a2, gamma0, x0):
    """(x = tau0 - 1, a2_0, the rates at the root) of the tracer: a2_0 eliminated, Newton in x."""
    def parts(x):
        c = nongaussian_d3.evaluate(mu=mu, alpha=alpha, alpha0=alpha0, tau0_m1=x)
        num = cs * (c["a20eq_g"] + c["a20eq_a2"] * a2)
        dnum = cs * (c["a20eq_g_x"] + c["a20eq_a2_x"] * a2)
        den = 4.0 * gamma0 - cs * c["a20eq_a20"]
        dden = -cs * c["a20eq_a20_x"]
        a20 = num / den
        da20 = (dnum * den - num * dden) / den**2
        zeta0 = cs * (c["zeta0_g"] + c["zeta0_a2"] * a2 + c["zeta0_a20"] * a20)
        dzeta0 = cs * (c["zeta0_g_x"] + c["zeta0_a2_x"] * a2 + c["zeta0_a20_x"] * a20 + c["zeta0_a20"] * da20)
        return c, a20, zeta0, dzeta0

    def residual(x):
        _, _, zeta0, dzeta0 = parts(x)
        f = (1.0 + x) * zeta0 + 2.0 * gamma0 * (x - u * (u + 2.0))
        return f, zeta0 + (1.0 + x) * dzeta0 + 2.0 * gamma0

    x = _newton(residual, x0)
    c, a20, zeta0, _ = parts(x)
    return x, a20, zeta0, c


def state(mu, omega, alpha, alpha0, phi, tex) -> dict[str, np.ndarray]:
    """The first-order Sonine steady state (:data:`STATE_KEYS`) at the inputs of ``state_d3``
    (validated there; numpy broadcasting); ``D0_1`` = tau0/(nu1* + gamma0*) (4.12) with nu1*
    corrected by the grains' a2."""
    out, _ = solve_flat(mu, omega, alpha, alpha0, phi, tex)
    shape = out.pop("shape")
    return {k: out[k].reshape(shape) for k in STATE_KEYS}


def solve_flat(mu, omega, alpha, alpha0, phi, tex) -> tuple[dict, dict]:
    """(the state of :func:`state` as 1-d arrays, with "shape" the inputs' broadcast shape;
    the parts it was solved from: "gaussian", the ``state_d3`` outputs (1-d), "host" and
    "tracer", the generated rates of ``nongaussian_d3`` at alpha and at the root tau0, "cs" =
    chi0 sbar^2 and the 1-d inputs) for :mod:`sonine_gen.runtime.normal_solution`."""
    g = state_d3.evaluate(mu=mu, omega=omega, alpha=alpha, alpha0=alpha0, phi=phi, tex=tex)
    shape = g["theta"].shape
    b = {k: np.broadcast_to(np.asarray(v, dtype=float), shape).ravel()
         for k, v in dict(mu=mu, omega=omega, alpha=alpha, alpha0=alpha0, phi=phi).items()}
    gs = {k: v.ravel() for k, v in g.items()}
    sqrt_theta = np.sqrt(gs["theta"])
    lam, lam0 = gs["gamma"] * sqrt_theta, gs["gamma0"] * sqrt_theta  # gamma* = lambda theta^(-1/2) (2.20)
    host_c = nongaussian_d3.evaluate(mu=1.0, alpha=b["alpha"], alpha0=1.0, tau0_m1=0.0)  # the host part only
    u, a2 = _host(host_c, gs["chi"], lam, 1.0 / sqrt_theta - 1.0)
    gamma0 = lam0 * (1.0 + u)
    cs = gs["chi0"] * (0.5 * (1.0 + b["omega"])) ** 2  # chi0 sbar^(d-1)
    x, a20, zeta0, c = _tracer(b["mu"], b["alpha"], b["alpha0"], cs, u, a2, gamma0, gs["tau0"] - 1.0)
    tau0 = 1.0 + x
    nu1 = cs * (c["nu1_g"] + c["nu1_a2"] * a2)
    out = {"theta": 1.0 / (1.0 + u) ** 2, "tau0": tau0, "a2": a2, "a2_0": a20, "gamma": lam * (1.0 + u),
           "gamma0": gamma0, "zeta": gs["chi"] * (host_c["zeta_g"] + host_c["zeta_a2"] * a2), "zeta0": zeta0,
           "nu1": nu1, "chi0": gs["chi0"], "D0_1": tau0 / (nu1 + gamma0), "shape": shape}
    return out, {"gaussian": gs, "host": host_c, "tracer": c, "cs": cs, **b}


def d0_orders(st: dict, mu, omega, alpha0, order: int) -> tuple[list[np.ndarray], list[np.ndarray]]:
    """(D0*[n], D_U*[n]), n = 1..order, on the Sonine state ``st`` (:func:`state`; 1-d inputs
    of its size).  The operator is the generated N-th order collision matrix
    (``generated/_orders.py``) at the corrected theta, tau0, gamma0*, with the grains' a2 in
    every element: J + a2 Ja2 (``nongaussian_orders_tables_d3``, exact to first order; its
    (0, 0) element is the a2 part of nu1*).  The sources of 3.7 and 3.9 carry the tracer's own
    a2_0 (``sonine_tables_d3.SOURCE_D0_A2_0``, ``SOURCE_DU_A2_0``, exact), so at n >= 2 D_U* is
    no longer (gamma0* - gamma*)/tau0 D0*.  Exact to first order in the cumulants at n = 1 (4.12)."""
    _orders.check_order(order, min(_tables.N_ORDERS, _a2_tables.N_ORDERS))
    tau0, a2_0 = st["tau0"], st["a2_0"][:, None]
    J = _orders.moments(_tables, ("J",), order, mu, tau0, alpha0)["J"]
    J = J + st["a2"][:, None, None] * _orders.moments(_a2_tables, ("Ja2",), order, mu, tau0, alpha0)["Ja2"]
    R = _orders.tracer_matrix(sonine_tables_d3, J, mu=mu, omega=omega, tau0=tau0, theta=st["theta"],
                              gamma0=st["gamma0"], chi0=st["chi0"])
    # columns: the sources of D0* and D_U*, e_0 + a2_0 (their a2_0 parts)
    src = np.eye(order)[0][None, :, None] + a2_0[..., None] * np.stack(
        [sonine_tables_d3.SOURCE_D0_A2_0[0, :order], sonine_tables_d3.SOURCE_DU_A2_0[0, :order]], axis=-1)
    scale, ratio = 3.0 * tau0**2 / mu, (st["gamma0"] - st["gamma"]) / tau0
    x = [_orders.solve(R[:, :n, :n], src[:, :n])[:, 0] for n in range(1, order + 1)]
    return [scale * v[:, 0] for v in x], [ratio * scale * v[:, 1] for v in x]
