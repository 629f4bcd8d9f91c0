"""Steady state of the grains and the tracer (2.17-2.29) and its derivatives (Appendix D).

theta = T/T_ex (2.18) and tau0 = T0/T (2.29) are roots; Delta_theta0 = d tau0/d theta (d4)
and phi Delta_phi0 (d5) come from d1-d2 by l'Hopital's rule (``sonine_gen.engine.steady``,
derived, not typed), with the linear relaxation rates of theta and tau0 (docs/resonance.md).

Stages: :func:`steady_state` (the roots) before ``tracer.collision_frequencies`` (which
defines zeta0* and beta d zeta0*/d beta at the root), :func:`derivatives` after it.  The
identities the rewrites rest on are proved in tests/derivations/test_derivations_identities.py.
"""

from __future__ import annotations

from typing import NamedTuple

import sympy as sp

from derivations import collision
from derivations.closures import Drag, pos, real
from sonine_gen.engine import steady
from sonine_gen.engine.scene import Root
from sonine_gen.engine.symbols import alpha, alpha0, mu

half = sp.Rational(1, 2)
pi = sp.pi


def zeta_steps(m):
    """zeta* (2.17) and zeta0*(beta) from the engine (2.25); returns (zeta, zeta0 of _beta, _beta)."""
    d = sp.Integer(m.dim)
    zeta = m.define("zeta", sp.sqrt(2) * pi ** ((d - 1) / 2) / (d * sp.gamma(d / 2)) * m.S["chi"]
                    * (1 - alpha**2), "2.17", latex=r"\zeta^*")
    # 1 - alpha is exact in floating point near 1 (Sterbenz), 1 - alpha**2 loses
    # eps/(1 - alpha^2) of zeta* (5e-9 at 1 - alpha = 1e-8)
    m.rewrite("one_minus_alpha_squared", "1 - alpha^2 as (1 - alpha)(1 + alpha) in zeta* (2.17)",
              lambda e: e.replace(lambda z: z == 1 - alpha**2, lambda z: (1 - alpha) * (1 + alpha)), ["zeta"])
    beta_ = pos("_beta")
    return zeta, m.engine(collision.frequencies()["zeta0"]).xreplace({pos("beta"): beta_}), beta_


def elastic_bracket(e, m, beta, x, t0):
    """Rewrite the bracket M (1 + beta)(1 + alpha0) - 2 of zeta0* (2.27), beta = mu/tau0, as
    -(1 - alpha0) - (1 + alpha0) M0 x/tau0 with x = tau0 - 1 (M (1 + beta) = 1 - M0 x/tau0):
    the same number, but for a nearly elastic tracer at tau0 near 1 a sum of two small terms
    instead of the difference of O(1) ones (relative error eps/zeta0*, 5e-4 at 1 - alpha =
    1e-12, before; docs/accuracy.md)."""
    if x is None:
        return e
    target = sp.expand(m.S["M"] * (1 + beta) * (1 + alpha0) - 2)
    # 1 - alpha0 as a named step: printed inside a flat sum, "... + alpha0 - 1" would be
    # evaluated left to right and lose the digits this rewrite is for
    repl = -m.S["one_m_alpha0"] - (1 + alpha0) * m.M0sym * x / t0

    def hit(z):
        return z.is_Add and (sp.expand(z - target) == 0 or sp.expand(z + target) == 0)

    out = e.replace(hit, lambda z: repl if sp.expand(z - target) == 0 else -repl)
    if out == e:
        raise ValueError("bracket M (1 + beta)(1 + alpha0) - 2 of 2.27 not found in zeta0*")
    return out


def theta_root(m, zeta, lam_):
    """theta of the grains (2.17, 2.18) as a root; returns (u_theta, theta, gamma*).  With
    theta = (1+u)^-2 the cubic 2.18 is u^3 + 3u^2 + 2u = eps, convex and increasing for
    u >= 0, no cancellation as alpha -> 1."""
    define = m.define
    eps = define("eps", zeta / (2 * lam_), "2.20.1", latex=r"\varepsilon")
    u = pos("u_theta")
    # guess: the closed form of v^3 - v = eps (v = 1 + u = theta^(-1/2)), trigonometric below
    # the discriminant's zero eps = 2/(3 sqrt 3), hyperbolic above (the printed Cardano form
    # 2.20.1 loses 1e-16/eps^2, docs/accuracy.md), and u = eps/(v (v + 1)) without cancellation
    z = define("z_theta", 3 * sp.sqrt(3) / 2 * eps, latex="z_\\theta", aid=True)
    # (both branches equal 1 at z = 1, so their sum minus 1 is each one on its side: no branch)
    v_closed = 2 / sp.sqrt(3) * (sp.cos(sp.acos(sp.Min(z, 1)) / 3) + sp.cosh(sp.acosh(sp.Max(z, 1)) / 3) - 1)
    v_theta = define("v_theta_guess", v_closed, latex=r"v_\theta", aid=True)
    m.steps.append(
        Root(
            u,
            u**3 + 3 * u**2 + 2 * u - eps,
            sp.Min(eps / 2, sp.cbrt(eps)),
            doc="theta = (1+u)^-2 solves 2.18",
            label="2.18",
            latex=r"u_\theta",
            guess=eps / (v_theta * (v_theta + 1)),
        )
    )
    th = define("theta", 1 / (1 + u) ** 2, "2.18", latex=r"\theta", kind=pos)
    gamma = define("gamma", lam_ / sp.sqrt(th), latex=r"\gamma^*", kind=pos)
    return u, th, gamma


class Tau0Residual(NamedTuple):
    """The tau0 residual in x = tau0 - 1 and its pieces (the tests check the identities)."""

    zeta0_x: sp.Expr  # zeta0* at tau0 = 1 + x, bracket of 2.27 rewritten (elastic_bracket)
    a_lin: sp.Expr  # (1 + x) zeta0* = P(x) [(1 - alpha0) + a_lin x]
    Kp: sp.Expr  # P = Kp sqrt(mu + 1 + x), Kp free of x
    P: sp.Expr
    residual: sp.Expr  # P [(1 - alpha0) + a_lin x] + 2 gamma0* (x - u(u + 2))


def tau0_residual(m, zeta0_of_beta, beta_, x, gamma0_, u) -> Tau0Residual:
    """tau0 zeta0*(tau0) + 2 gamma0* (tau0 - 1/theta) in x = tau0 - 1, with 1/theta - 1 =
    u (u + 2) and the bracket of 2.27 formed from x without cancellation (elastic_bracket)."""
    one_m_alpha0 = m.S["one_m_alpha0"]
    zeta0_x = elastic_bracket(zeta0_of_beta, m, beta_, x, 1 + x).subs(beta_, mu / (1 + x))
    # for the guess: the residual is P(x) [(1 - alpha0) + a x] + 2 gamma0* (x - u(u+2)) with P = K
    # sqrt(1 + (1 + x)/mu) slowly varying (2.27); with P frozen at the start it is linear in x
    a_lin = one_m_alpha0 + (1 + alpha0) * m.S["M0"]
    P_x = sp.factor((1 + x) * zeta0_x / (one_m_alpha0 + a_lin * x))
    if P_x.has(one_m_alpha0):
        raise ValueError(f"zeta0* is not P(x) [(1 - alpha0) + a x] (the residual's form assumed for the guess): {P_x}")
    # P = Kp sqrt(mu + 1 + x): the residual in this form has 4 operations on x instead of 10
    Kp = sp.factor(sp.powsimp(sp.powdenest(P_x / sp.sqrt(mu + 1 + x), force=True), force=True))
    if Kp.has(x):
        raise ValueError(f"P(x)/sqrt(mu + 1 + x) depends on x: {Kp}")
    P_x = Kp * sp.sqrt(mu + 1 + x)
    residual_x = P_x * (one_m_alpha0 + a_lin * x) + 2 * gamma0_ * (x - u * (u + 2))
    return Tau0Residual(zeta0_x, a_lin, Kp, P_x, residual_x)


def tau0_root(m, zeta0_of_beta, beta_, u, th, lam0):
    """tau0 of the tracer (2.27, 2.29) as a root, solved for x = tau0 - 1: zeta0* vanishes
    for an elastic tracer at tau0 = 1 and is formed from x without cancellation
    (elastic_bracket); 1/theta - 1 = u (u + 2) likewise.  Returns (tau0, x, gamma0*, the
    residual's pieces)."""
    S, define = m.S, m.define
    t0 = pos("tau0")
    x = real("tau0_m1")
    define("one_m_alpha0", 1 - alpha0, latex=r"1-\alpha_0")
    gamma0_ = lam0 / sp.sqrt(th)
    res = tau0_residual(m, zeta0_of_beta, beta_, x, gamma0_, u)
    # max(1/theta, c mu/(1 - c)) - 1, with c (1 + mu) = (1 + alpha0)/2 and 1 - c = M0 + M (1 - alpha0)/2
    start_x = sp.Max(u * (u + 2), -(1 - alpha0) / (2 * (S["M0"] + S["M"] * (1 - alpha0) / 2)))
    start_x = define("tau0_m1_start", start_x, latex=r"(\tau_0 - 1)_\mathrm{start}", aid=True)
    P_s = define("P_start", res.P.subs(x, start_x), latex=r"P_\mathrm{start}", aid=True)

    def linear_root(P):  # root of the residual with P frozen
        return (2 * gamma0_ * u * (u + 2) - P * S["one_m_alpha0"]) / (P * res.a_lin + 2 * gamma0_)

    # P taken at the first such root: its error is then of second order in the variation of P
    guess1 = define("tau0_m1_guess1", linear_root(P_s), latex=r"(\tau_0 - 1)_1", aid=True)
    guess_x = define("tau0_m1_guess", linear_root(res.P.subs(x, guess1)), latex=r"(\tau_0 - 1)_2", aid=True)
    # tau0 zeta0*(tau0) + 2 gamma0* (tau0 - 1/theta) as printed from 2.27, 2.29 in x (with
    # 1/theta - 1 = u (u + 2)); the rewrite elastic_bracket turns it into res.residual
    printed = (1 + x) * zeta0_of_beta.subs(beta_, mu / (1 + x)) + 2 * gamma0_ * (x - u * (u + 2))
    m.rewrite("elastic_bracket", "the bracket M (1 + beta)(1 + alpha0) - 2 of zeta0* (2.27) from x = tau0 - 1, "
              "and the tau0 residual as P(x) [(1 - alpha0) + a x] + 2 gamma0* (x - u (u + 2))",
              lambda e: res.residual if e == printed else e, ["tau0_m1"])
    m.steps.append(
        Root(
            x,
            # convex in tau0 on tau0 > 0 and increasing at the root (docs/steady_state.md);
            # its unique positive root is physical.
            printed,
            start_x,
            doc="tau0 - 1, tau0 = T0/T the temperature ratio",
            label="2.29",
            latex=r"\tau_0 - 1",
            guess=guess_x,
        )
    )
    define("tau0", 1 + x, "2.29", latex=r"\tau_0", kind=pos)
    gamma0 = define("gamma0", lam0 / sp.sqrt(th), latex=r"\gamma_0^*", kind=pos)
    return t0, x, gamma0, res


class SteadyState(NamedTuple):
    """The symbols of the steady state that later stages use."""

    zeta: sp.Symbol  # zeta* (2.17)
    zeta0_of_beta: sp.Expr  # zeta0* (2.25) as a function of the placeholder beta_
    beta_: sp.Symbol
    u: sp.Symbol  # theta = (1 + u)^-2
    theta: sp.Symbol  # T/T_ex (2.18)
    gamma: sp.Symbol  # gamma* = lambda theta^(-1/2)
    tau0: sp.Symbol  # T0/T (2.29)
    x: sp.Symbol  # tau0 - 1, the unknown of the tau0 root
    gamma0: sp.Symbol  # gamma0* = lambda0 theta^(-1/2)
    tau0_residual: Tau0Residual


def steady_state(m, drag: Drag) -> SteadyState:
    """zeta*, the theta root (2.18) and the tau0 root (2.29) of the suspension."""
    zeta, zeta0_of_beta, beta_ = zeta_steps(m)
    u, th, gamma = theta_root(m, zeta, drag.lam)
    t0, x, gamma0, res = tau0_root(m, zeta0_of_beta, beta_, u, th, drag.lam0)
    return SteadyState(zeta, zeta0_of_beta, beta_, u, th, gamma, t0, x, gamma0, res)


class Derivatives(NamedTuple):
    Delta_theta0: sp.Symbol  # d4
    phi_Delta_phi0: sp.Symbol  # phi times d5
    relax_ratio: sp.Symbol  # C/A of the linear relaxation rates


def derivatives(m, ss: SteadyState, drag: Drag) -> Derivatives:
    """Delta_theta0, phi Delta_phi0 from d1-d2 by l'Hopital (derived, not typed) and the
    relaxation rates; after tracer.collision_frequencies (zeta0*, beta d zeta0*/d beta)."""
    S, define = m.S, m.define
    th, t0 = ss.theta, ss.tau0
    zeta0, beta_dzeta0 = S["zeta0"], S["beta_dzeta0"]
    z, z0 = real("_zeta"), real("_zeta0")
    Z0 = sp.Function("Z0")
    L, L0 = pos("_lam"), pos("_lam0")
    Omega = 2 * L * th ** -half * (1 / th - 1) - z  # d2
    Omega0 = 2 * L0 * th ** -half * (1 / th - t0) - t0 * Z0(t0)  # d2
    back = {Z0(t0): zeta0, L: drag.lam, L0: drag.lam0, z: ss.zeta}
    dth = steady.delta_theta(Omega, Omega0, th, t0)
    # tau0 d zeta0/d tau0 = -beta d zeta0/d beta
    dth = dth.subs(sp.Derivative(Z0(t0), t0), -beta_dzeta0 / t0).xreplace(back)
    Dth = define("Delta_theta0", sp.factor(dth), "d4", latex=r"\Delta_{\theta,0}")
    # linear relaxation rates of theta and tau0 at the steady state (docs/resonance.md): the
    # denominator of d4 is C - A, so Delta_theta0 has a pole where relax_ratio = C/A = 1
    A_rate, C_rate = steady.relaxation_rates(Omega, Omega0, th, t0)
    relax_A = define("relax_A", sp.factor(A_rate.xreplace(back)), latex="A")
    relax_C = define("relax_C", sp.factor(C_rate.subs(sp.Derivative(Z0(t0), t0), -beta_dzeta0 / t0).xreplace(back)),
                     latex="C")
    relax_ratio = define("relax_ratio", relax_C / relax_A, latex=r"C/A")

    def dphi(e):  # phi d/dphi at fixed theta, tau0: phi enters through lambda, lambda0, chi, chi0
        e = e.subs(Z0(t0), z0)
        return (sp.diff(e, L) * L * drag.phi_dlnlam + sp.diff(e, L0) * L0 * drag.phi_dlnlam0
                + sp.diff(e, z) * z * S["phi_dlnchi"] + sp.diff(e, z0) * z0 * S["phi_dlnchi0"])

    dph = steady.delta_phi(Omega, Omega0, th, t0, dphi, Dth)
    dph = dph.subs(sp.Derivative(Z0(t0), t0), -beta_dzeta0 / t0).xreplace({**back, z0: zeta0})
    phiDph = define("phi_Delta_phi0", sp.factor(dph), "d5", latex=r"\phi\Delta_{\phi,0}")
    return Derivatives(Dth, phiDph, relax_ratio)
