"""D^T*, D* and Lambda at the first Sonine order on the non-Gaussian state (issue 17): the
normal solution's derivatives of the four-equation state and the first-order systems of 4.11,
4.13 with them (numpy only).

The zeroth-order state (theta, tau0, a2, a2_0) relaxes by the balances of
``derivations.nongaussian.steady_residuals(3)["rates"]`` (s = nu t; gamma* = lambda/sqrt(theta)):

    d theta/ds = theta Omega,              Omega = 2 gamma* (1/theta - 1) - zeta*(a2)
    d a2/ds    = -4 gamma* a2/theta + 2 a2 zeta* + chi (2 zeta* + C4*)_rate
    d tau0/ds  = Omega0 - tau0 Omega,      Omega0 = 2 gamma0* (1/theta - tau0) - tau0 zeta0*
    d a2_0/ds  = -4 gamma0* a2_0/(theta tau0) + 2 a2_0 zeta0* + (2 zeta0* + C40*)_rate

In the Chapman-Enskog normal solution tau0, a2 and a2_0 follow T: they lie on the invariant
curve through the steady state, whose tangent is the eigenvector of the 4 x 4 Jacobian J with
the grains' temperature eigenvalue (the Gaussian Appendix D is its 2 x 2 case: d4 is the slope
B/(A - C) of ``engine.steady.relaxation_rates``).  J is block-triangular (the grains do not
see the tracer), so the grains' 2 x 2 block gives the eigenvalue and d a2/d theta, the tracer's
a 2 x 2 solve Delta_theta0 = d tau0/d theta.  Along phi at fixed theta the same invariance,
differentiated once, is a linear system for phi d(a2, tau0, a2_0)/d phi (d5's analogue).

What the non-Gaussian state changes at the first Sonine order (docs/non_gaussian_state.md):
Delta_theta0 and phi Delta_phi0; nu1* (J + a2 Ja2); the shift 2 gamma*/theta + zeta*/2 of
4.11, whose zeta*/2 is T d zeta*/dT at fixed n and gains chi d zeta*/d a2 theta da2/dtheta;
and Phi of 3.8, whose n d zeta/dn gains chi d zeta*/d a2 phi da2/dphi.  The sources' V-moments
(3.11, 3.13) and the K0 rows are second moments: p*, xi, phi d(mu0/T)/dphi and K^T, K^1 keep
their Gaussian values.  Higher Sonine orders need the grains' own first-order distribution on
this state (a*, c* with a2) and are not built.
"""

from __future__ import annotations

import numpy as np

from sonine_gen.generated import _orders, sonine_tables_d3, state_d3
from sonine_gen.generated import nongaussian_orders_tables_d3 as _a2_tables
from sonine_gen.generated import tracer_orders_tables_d3 as _tables
from sonine_gen.runtime import nongaussian

#: what :func:`first_order` returns: the first-order transport on the Sonine state and the
#: normal solution's derivatives (meanings: ``state_d3.OUTPUTS``, the tracer scene's, and these)
NEW_KEYS = {
    "theta_da2": "theta da2/dtheta along the normal solution (the grains' cumulant following T)",
    "theta_da2_0": "theta da2_0/dtheta along the normal solution",
    "phi_da2": "phi da2/dphi at fixed theta along the normal solution",
    "phi_da2_0": "phi da2_0/dphi at fixed theta along the normal solution",
    "rate_T": "the normal solution's relaxation rate per nu (the grains' temperature eigenvalue of the "
              "four-equation state; the Gaussian relax_A)",
    "relax_ratio": "the slowest other mode of the four-equation state (the grains' cumulant, the tracer's "
                   "temperature and cumulant; real parts) over rate_T: D^T*, D*, Lambda have a pole where a "
                   "tracer mode's is 1, and below 1 the normal solution is not the slow manifold (the Gaussian "
                   "C/A; docs/resonance.md)",
}
TRANSPORT_KEYS = ("DT_1", "D_1", "Lambda_1", "Lambda_g_1", "detT_1")
KEYS = TRANSPORT_KEYS + ("Delta_theta0", "phi_Delta_phi0", "Phi") + tuple(NEW_KEYS)


def _rates(st: dict, parts: dict) -> dict:
    """The rates at the steady state that J is made of (1-d arrays)."""
    hc, c, cs, chi = parts["host"], parts["tracer"], parts["cs"], parts["gaussian"]["chi"]
    a2, b0 = st["a2"], st["a2_0"]
    return {"chi": chi, "cs": cs, "za": chi * hc["zeta_a2"], "zg": chi * hc["zeta_g"],
            "Z0": st["zeta0"],  # cs (z0_g + z0_a2 a2 + z0_a20 a2_0)
            "Z0x": cs * (c["zeta0_g_x"] + c["zeta0_a2_x"] * a2 + c["zeta0_a20_x"] * b0),
            "Z0a": cs * c["zeta0_a2"], "Z0b": cs * c["zeta0_a20"],
            "Ea2": chi * (hc["a2eq_g"] + hc["a2eq_a2"] * a2), "Ea2_a": chi * hc["a2eq_a2"],
            "E": cs * (c["a20eq_g"] + c["a20eq_a2"] * a2 + c["a20eq_a20"] * b0),
            "Ex": cs * (c["a20eq_g_x"] + c["a20eq_a2_x"] * a2 + c["a20eq_a20_x"] * b0),
            "Ea": cs * c["a20eq_a2"], "Eb": cs * c["a20eq_a20"]}


def jacobian(st: dict, parts: dict, r: dict | None = None) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(H, B, T): the grains' block d(theta, a2), the coupling d(tau0, a2_0)/d(theta, a2) and the
    tracer's block d(tau0, a2_0) of J at the steady state, each (points, 2, 2) (module docstring;
    ``r``: the :func:`_rates`, if already formed)."""
    r = _rates(st, parts) if r is None else r
    th, t0, a2, b0, g, g0 = (st[k] for k in ("theta", "tau0", "a2", "a2_0", "gamma", "gamma0"))
    H = np.empty(th.shape + (2, 2))
    H[:, 0, 0] = g * (1.0 - 3.0 / th)  # theta d Omega/d theta (Omega = 0): the Gaussian relax_A
    H[:, 0, 1] = -th * r["za"]
    H[:, 1, 0] = 6.0 * g * a2 / th**2
    H[:, 1, 1] = -4.0 * g / th + 2.0 * (r["zg"] + 2.0 * r["za"] * a2) + r["Ea2_a"]
    B = np.empty_like(H)
    B[:, 0, 0] = (g0 * (t0 - 3.0 / th) - t0 * g * (1.0 - 3.0 / th)) / th
    B[:, 0, 1] = t0 * (r["za"] - r["Z0a"])
    B[:, 1, 0] = 6.0 * g0 * b0 / (th**2 * t0)
    B[:, 1, 1] = 2.0 * b0 * r["Z0a"] + r["Ea"]
    T = np.empty_like(H)
    T[:, 0, 0] = -2.0 * g0 - r["Z0"] - t0 * r["Z0x"]
    T[:, 0, 1] = -t0 * r["Z0b"]
    T[:, 1, 0] = 4.0 * g0 * b0 / (th * t0**2) + 2.0 * b0 * r["Z0x"] + r["Ex"]
    T[:, 1, 1] = -4.0 * g0 / (th * t0) + 2.0 * r["Z0"] + 2.0 * b0 * r["Z0b"] + r["Eb"]
    return H, B, T


def _phi_rates(st: dict, parts: dict, r: dict) -> np.ndarray:
    """phi d/dphi of the four balances at fixed (theta, a2, tau0, a2_0), (points, 4): phi enters
    through lambda, lambda0, chi and chi0 (their phi dln/dphi from ``state_d3``)."""
    gs = parts["gaussian"]
    th, t0, a2, b0, g, g0 = (st[k] for k in ("theta", "tau0", "a2", "a2_0", "gamma", "gamma0"))
    L, L0, Lc, Lc0 = gs["phi_dlnlam"], gs["phi_dlnlam0"], gs["phi_dlnchi"], gs["phi_dlnchi0"]
    p_th = th * (2.0 * g * (1.0 / th - 1.0) * L - st["zeta"] * Lc)
    p_a2 = -4.0 * g * a2 / th * L + Lc * (2.0 * a2 * st["zeta"] + r["Ea2"])
    p_t0 = 2.0 * g0 * (1.0 / th - t0) * L0 - t0 * r["Z0"] * Lc0 - t0 * p_th / th
    p_b0 = -4.0 * g0 * b0 / (th * t0) * L0 + Lc0 * (2.0 * b0 * r["Z0"] + r["E"])
    return np.stack([p_th, p_a2, p_t0, p_b0], axis=-1)


def _solve2(A, b):
    """x of the 2 x 2 systems A x = b (Cramer; A (points, 2, 2), b (points, 2))."""
    det = A[:, 0, 0] * A[:, 1, 1] - A[:, 0, 1] * A[:, 1, 0]
    return np.stack([(b[:, 0] * A[:, 1, 1] - A[:, 0, 1] * b[:, 1]) / det,
                     (A[:, 0, 0] * b[:, 1] - A[:, 1, 0] * b[:, 0]) / det], axis=-1)


def derivatives(st: dict, parts: dict) -> dict:
    """The normal solution's tangent at the steady state (1-d arrays): Delta_theta0,
    phi_Delta_phi0 and :data:`NEW_KEYS`."""
    r = _rates(st, parts)
    H, B, T = jacobian(st, parts, r)
    half = 0.5 * (H[:, 0, 0] - H[:, 1, 1])
    disc = half**2 + H[:, 0, 1] * H[:, 1, 0]
    if np.any(disc < 0):
        raise ValueError("non-Gaussian normal solution: the grains' temperature and cumulant modes are complex "
                         "here (no real invariant curve through the steady state)")
    root = np.copysign(np.sqrt(disc), half)
    rate = H[:, 1, 1] + half + root  # the eigenvalue continued from theta's own rate H[0, 0]
    s = H[:, 1, 0] / (half + root)  # da2/dtheta = H10/(rate - H11)
    shifted = T - rate[:, None, None] * np.eye(2)
    w = _solve2(shifted, -(B[:, :, 0] + B[:, :, 1] * s[:, None]))  # d(tau0, a2_0)/d theta
    p = _phi_rates(st, parts, r)
    g_a = (s * p[:, 0] - p[:, 1]) / (H[:, 1, 1] - s * H[:, 0, 1])  # phi da2/dphi
    rhs = w * p[:, :1] - p[:, 2:] - (B[:, :, 1] - w * H[:, 0, 1][:, None]) * g_a[:, None]
    g_t = _solve2(T, rhs)  # phi d(tau0, a2_0)/d phi
    th = st["theta"]
    # the other modes: the grains' cumulant and the tracer's two (complex pairs: their real part)
    half_t, mean_t = 0.5 * (T[:, 0, 0] - T[:, 1, 1]), 0.5 * (T[:, 0, 0] + T[:, 1, 1])
    disc_t = half_t**2 + T[:, 0, 1] * T[:, 1, 0]
    spread = np.sqrt(np.maximum(disc_t, 0.0))
    others = np.stack([H[:, 1, 1] + half - root, mean_t + spread, mean_t - spread], axis=-1)
    return {"Delta_theta0": w[:, 0], "theta_da2": th * s, "theta_da2_0": th * w[:, 1], "phi_Delta_phi0": g_t[:, 0],
            "phi_da2": g_a, "phi_da2_0": g_t[:, 1], "rate_T": rate, "relax_ratio": np.min(others / rate[:, None], axis=-1)}


def first_order(mu, omega, alpha, alpha0, phi, tex) -> dict[str, np.ndarray]:
    """:data:`KEYS` on the Sonine state at the inputs of ``state_d3`` (validated there; numpy
    broadcasting); :func:`transport` of :func:`sonine_gen.runtime.nongaussian.solve_flat`."""
    st, parts = nongaussian.solve_flat(mu, omega, alpha, alpha0, phi, tex)
    shape = st.pop("shape")
    return {k: v.reshape(shape) for k, v in transport(st, parts).items()}


def transport(st: dict, parts: dict) -> dict[str, np.ndarray]:
    """:data:`KEYS` (1-d) at the flat Sonine state ``st`` and its ``parts`` (``solve_flat``):
    D^T*[1], D*[1] and Lambda (8.3) from the first-order systems of 4.11 and 4.13
    (``_orders.transport_orders``, the Gaussian assembly) with the non-Gaussian state's theta,
    tau0, gamma0*, nu1*(a2), Delta_theta0, phi Delta_phi0, shift and Phi (module docstring);
    exact to first order in the cumulants."""
    der = derivatives(st, parts)
    gs = parts["gaussian"]
    za = gs["chi"] * parts["host"]["zeta_a2"]  # chi dzeta*/da2
    # the shift's zeta*/2 is T dzeta*/dT at fixed n: zeta*/2 + chi dzeta*/da2 theta da2/dtheta
    zeta_T = st["zeta"] + 2.0 * za * der["theta_da2"]
    Phi = st["zeta"] * (1.0 + gs["phi_dlnchi"] - gs["phi_dlnR"]) + za * der["phi_da2"]
    mu_, tau0 = parts["mu"], st["tau0"]
    mom = _orders.moments(_tables, ("J", "KT", "K1"), 1, mu_, tau0, parts["alpha0"])
    mom["J"] = mom["J"] + st["a2"][:, None, None] * _orders.moments(_a2_tables, ("Ja2",), 1, mu_, tau0,
                                                                    parts["alpha0"])["Ja2"]
    R = _orders.tracer_matrix(sonine_tables_d3, mom["J"], mu=mu_, omega=parts["omega"], tau0=tau0,
                              theta=st["theta"], gamma0=st["gamma0"], chi0=st["chi0"])
    a = dict(mu=mu_, omega=parts["omega"], phi=parts["phi"], tau0=tau0, theta=st["theta"], gamma=st["gamma"],
             chi0=st["chi0"], zeta=zeta_T, Phi=Phi, Delta_theta0=der["Delta_theta0"],
             phi_Delta_phi0=der["phi_Delta_phi0"], **{k: gs[k] for k in ("pstar", "xi", "phi_dmu0")})
    res = _orders.transport_orders(sonine_tables_d3, mom, R, a, {}, [1], want_rates=[1])
    D0, DT, D = res["D0"][1], res["DT"][1], res["D"][1]
    out = {"DT_1": DT, "D_1": D, "detT_1": res["detT"][1], "Phi": Phi, **der,
           "Lambda_1": (gs["xi"] * DT - (D0 + D) * gs["pstar"]) / (gs["xi"] * D0),  # 8.3 at g* = 0
           "Lambda_g_1": -(D0 + D) / (gs["xi"] * D0)}
    return {k: out[k] for k in KEYS}


#: meaning of every key of :func:`first_order`
OUTPUTS = {**{k: state_d3.OUTPUTS[k] for k in ("Delta_theta0", "phi_Delta_phi0", "Phi")}, **NEW_KEYS}
