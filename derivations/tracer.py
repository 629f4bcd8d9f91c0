"""The tracer's transport (Secs. III-IV, VIII, Appendix B): collision frequencies at the
steady state, the moments of the source terms, the Sonine systems of D0*, D*, D^T*, D_U*
(4.8-4.14, b15-b25), their determinants, the decay rates 6.7 and the segregation factor 8.3.

Stages: :func:`collision_frequencies` (right after the tau0 root: zeta0* and
beta d zeta0*/d beta are also what ``steady_state.derivatives`` needs), then
:func:`transport` once the derivatives of the steady state and the host's coefficients
(``host``) are steps.
"""

from __future__ import annotations

from typing import NamedTuple

import sympy as sp

from derivations import collision
from derivations.closures import pos, real
from sonine_gen.engine.sonine import SonineSystem
from sonine_gen.engine.symbols import alpha0, mu

FREQUENCY_LABELS = {"nu1": "b3", "nu2": "b4", "nu3": "b5", "nu4": "b11", "nu5": "b12", "nu6": "b13"}


def in_s0(e, m, beta, s0):
    """Every sum in ``e`` that contains M, rewritten as a polynomial in beta and s0 = 2 -
    M (1 + beta)(1 + alpha0) (M eliminated; the same function:
    tests/derivations/test_derivations_identities.py).  In these variables the collision
    frequencies of Appendix C lose their cancellations: e.g. the bracket of nu5* is
    4 s0^2 - 2 s0 + 1 + 5 beta s0 (> 0), whereas in M and beta it is a difference of O(beta)
    terms for a heavy tracer (relative error eps beta, 5e-11 at mu = 1e4, before;
    docs/accuracy.md)."""
    M = m.S["M"]
    M_of_s = (2 - s0) / ((1 + alpha0) * (1 + beta))

    def rewrite(z):
        num, den = sp.fraction(sp.together(z.xreplace({M: M_of_s})))
        return sp.factor(sp.expand(num)) / sp.factor(den)

    return e.replace(lambda z: z.is_Add and z.has(M), rewrite)


class Frequencies(NamedTuple):
    """beta (2.28), s0 (None without x) and the collision frequencies as steps; ``raw`` maps
    each step's name to its expression in M and beta before the s0 rewrite."""

    beta: sp.Symbol
    s0: sp.Symbol | None
    raw: dict


def collision_frequencies(m, t0, zeta0_of_beta, beta_, x=None) -> Frequencies:
    """beta (2.28), zeta0* and beta d zeta0*/d beta at the root tau0, and nu1*..nu6* (b3-b5,
    b11-b13) from the moment engine (Appendix C is a check).  With ``x`` = tau0 - 1 (a
    symbol defined before) they are written in s0 = 2 - M (1 + beta)(1 + alpha0), formed
    without cancellation from x (``steady_state.elastic_bracket``, :func:`in_s0`)."""
    m.define("beta", mu / t0, "2.28", latex=r"\beta", kind=pos)
    beta = m.S["beta"]
    s0 = None
    if x is not None:
        s0 = m.define("s0", m.S["one_m_alpha0"] + (1 + alpha0) * m.M0sym * x / t0,
                      latex="s_0", doc="2 - M (1 + beta)(1 + alpha0), the bracket of 2.27 (elastic_bracket)")
        m.rewrite("s0_polynomials", "zeta0*, beta d zeta0*/d beta and nu1*..nu6* as polynomials in beta and s0",
                  lambda e: in_s0(e, m, beta, s0), ["zeta0", "beta_dzeta0", *FREQUENCY_LABELS])
    raw = {"zeta0": zeta0_of_beta.subs(beta_, beta),
           "beta_dzeta0": (beta_ * sp.diff(zeta0_of_beta, beta_)).subs(beta_, beta)}
    m.define("zeta0", raw["zeta0"], "2.25", latex=r"\zeta_0^*")
    m.define("beta_dzeta0", raw["beta_dzeta0"], latex=r"\beta\partial_\beta\zeta_0^*")
    fr = collision.frequencies()
    for k in FREQUENCY_LABELS:
        raw[k] = m.engine(fr[k])
        m.define(k, raw[k], FREQUENCY_LABELS[k], latex=rf"\nu_{k[-1]}^*")
    return Frequencies(beta, s0, raw)


def source_terms(m, th_Dth, phiDph):
    """Moments of the source terms 3.11 and 3.13 (derivations/collision.py) for given
    theta*Delta_theta0 and phi*Delta_phi0: returns (tracer rows, K0 rows)."""
    Dt, Dp = real("_theta_Dtheta"), real("_phi_Dphi")
    src = {k: m.engine(v).xreplace({Dt: th_Dth, Dp: phiDph}) for k, v in collision.source_rows(Dt, Dp).items()}
    return src, {k: m.engine(v) for k, v in collision.k0_terms().items()}


def segregation(m, out: dict, k: int, DT_, D0_, D_) -> None:
    """Segregation factor 8.3 in the k-th Sonine approximation, Lambda = Lambda_k + g* Lambda_g_k."""
    pstar, dpstar = m.S["pstar"], m.S["dpstar"]
    out.update(pstar=pstar, xi=dpstar)
    out[f"Lambda_{k}"] = m.define(f"Lambda_{k}", (dpstar * DT_ - (D0_ + D_) * pstar) / (dpstar * D0_), "8.3",
                                  latex=rf"\Lambda[{k}]")
    out[f"Lambda_g_{k}"] = m.define(f"Lambda_g_{k}", -(D0_ + D_) / (dpstar * D0_), "8.3",
                                    latex=rf"\partial_{{g^*}}\Lambda[{k}]")


def sonine_matrices(m, ss):
    """The 2x2 Sonine matrices (b15, b18.1, b23; the D system shares the D0 matrix):
    collision frequencies plus the Fokker-Planck moments derived from the operator of 3.7.
    Returns (tracer matrix, thermal matrix of D^T*)."""
    S, define, t0, gamma0 = m.S, m.define, ss.tau0, ss.gamma0
    th_t0 = sp.Symbol("_theta_tau0", positive=True)
    fp = {k: v.xreplace({th_t0: ss.theta * t0}) for k, v in collision.fokker_planck_rows(th_t0).items()}
    fp = {k: m.engine(v) for k, v in fp.items()}
    L11 = define("L11", S["nu1"] + gamma0 * fp["11"], latex=r"\Lambda_{11}")
    L12 = define("L12", t0**2 * S["nu2"] + gamma0 * fp["12"], latex=r"\Lambda_{12}")
    L21 = define("L21", S["nu5"] / t0**2 + gamma0 * fp["21"], "b15", latex=r"\Lambda_{21}")
    L22 = define("L22", S["nu4"] + gamma0 * fp["22"], latex=r"\Lambda_{22}")
    # -(2 gamma/theta + zeta/2) A0 of 3.6
    shiftT = define("shift_T", 2 * ss.gamma / ss.theta + ss.zeta / 2, latex=r"s_T")
    tracer = sp.Matrix([[L11, L12], [L21, L22]])
    return tracer, tracer - shiftT * sp.eye(2)


class Transport(NamedTuple):
    outputs: dict  # key -> symbol, in the order of the generated OUTPUTS
    systems: dict  # "DT", "D0", "DU" -> SonineSystem


def transport(m, ss, der, hc) -> Transport:
    """D^T*, D0*, D_U*, D* in the first and second Sonine approximations (4.11-4.14, b18,
    b20, b22, b25) for the steady state ``ss``, its derivatives ``der`` and the host's
    coefficients ``hc`` (``host.Host``)."""
    S, define, t0, nu3, nu6 = m.S, m.define, ss.tau0, m.S["nu3"], m.S["nu6"]
    tracer, thermal = sonine_matrices(m, ss)
    # --- source terms: moments of 3.11 and 3.13 (derivations/collision.py), the pressure
    # terms -(p/rho) df0/dV and -(dp/dn)/m df0/dV, whose V-moments are -mu p* and
    # -mu (p* + phi dp*/dphi) and whose S0-moments vanish
    src, k0 = source_terms(m, ss.theta * der.Delta_theta0, der.phi_Delta_phi0)
    X1 = define("X1", src["X1_src"] - mu * S["pstar"] + k0["X1_K"], "b16", latex="X_1^*")
    X2 = define("X2", src["X2_src"] + k0["X2_K"], "b17", latex="X_2^*")

    host = {hc.a_star: 2, hc.c_star: 2}
    sysT = SonineSystem(thermal, sp.Matrix([X1 - t0**2 * nu3 * hc.a_star, X2 - nu6 * hc.a_star]), host)
    sys0 = SonineSystem(tracer, sp.Matrix([t0, 0]), host)
    # the source of D_U* (3.9): gamma0* - gamma* = gamma* (lambda0/lambda - 1), formed from
    # exact differences of the inputs (closure key lam0_over_lam_m1) by the rewrite below
    dU = define("gamma0_m_gamma", ss.gamma0 - ss.gamma, "3.9", latex=r"\gamma_0^*-\gamma^*")
    m.rewrite("drag_difference", "gamma0* - gamma* as gamma* (lambda0/lambda - 1) with lambda0/lambda - 1 "
              "from exact differences of the inputs (closures: lam0_over_lam_m1)",
              lambda e: e.replace(lambda z: z == ss.gamma0 - ss.gamma,
                                  lambda z: ss.gamma * m.closure["lam0_over_lam_m1"]), ["gamma0_m_gamma"])
    sysU = SonineSystem(tracer, sp.Matrix([dU, 0]), host)

    DT1 = define("DT_1", sysT.truncation(1)[0], "4.11", latex=r"D^{T*}[1]")
    DT2, a02 = sysT.truncation(2)
    DT2 = define("DT_2", DT2, "b18", latex=r"D^{T*}[2]")
    a02 = define("a0_2", a02, "b22.3", latex=r"a_0^*[2]")
    D01 = define("D0_1", sys0.truncation(1)[0], "4.12", latex=r"D_0^*[1]")
    D02 = define("D0_2", sys0.truncation(2)[0], "b20", latex=r"D_0^*[2]")
    DU1 = define("DU_1", sysU.truncation(1)[0], "4.14", latex=r"D_U^*[1]")
    DU2 = define("DU_2", sysU.truncation(2)[0], "b25", latex=r"D_U^*[2]")

    def Y1(DT):  # b22.1 (b21 at first order)
        return hc.Phi * DT + src["Y1_src"] - mu * S["dpstar"] + k0["Y1_mu0"] * S["phi_dmu0"]

    Y1_1 = define("Y1_1", Y1(DT1), "b21", latex=r"Y_1^*[1]")
    Y1_2 = define("Y1_2", Y1(DT2), "b22.1", latex=r"Y_1^*[2]")
    Y2_2 = define("Y2_2", hc.Phi * a02 + src["Y2_src"] + k0["Y2_mu0"] * S["phi_dmu0"], "b22.2", latex=r"Y_2^*[2]")
    sysD1 = SonineSystem(tracer, sp.Matrix([Y1_1 - t0**2 * nu3 * hc.c_star, 0]), host)
    sysD2 = SonineSystem(tracer, sp.Matrix([Y1_2 - t0**2 * nu3 * hc.c_star, Y2_2 - nu6 * hc.c_star]), host)
    D1 = define("D_1", sysD1.truncation(1)[0], "4.13", latex=r"D^*[1]")
    D2 = define("D_2", sysD2.truncation(2)[0], "b22", latex=r"D^*[2]")
    systems = {"DT": sysT, "D0": sys0, "DU": sysU}
    coeffs = {"D0_1": D01, "D0_2": D02, "D_1": D1, "D_2": D2, "DT_1": DT1, "DT_2": DT2, "DU_1": DU1, "DU_2": DU2}
    return Transport(_outputs(m, ss, der, hc, coeffs, systems), systems)


def _outputs(m, ss, der, hc, coeffs: dict, systems: dict) -> dict:
    """The outputs of the model, with the determinants, decay rates and segregation factors
    (steps defined here, after the coefficients)."""
    S, define = m.S, m.define
    out = {}
    for k in ("theta", "tau0", "gamma", "gamma0", "zeta", "zeta0"):
        out[k] = {"tau0": ss.tau0}.get(k, S.get(k))
    for i in range(1, 7):
        out[f"nu{i}"] = S[f"nu{i}"]
    out.update(coeffs)
    out["relax_ratio"] = der.relax_ratio
    out["Phi"] = hc.Phi  # couples D* to D^T* (b21): D* is free of D^T* where it is 0 (elastic)
    # where the Sonine systems themselves fail (stability scan): the D^T* denominator of
    # first Sonine and the 2x2 determinants of the D^T* and D0*/D*/D_U* systems
    sysT, sys0 = systems["DT"], systems["D0"]
    out["detT_1"] = define("detT_1", sysT.determinant(1), latex=r"\det{}_T[1]")
    out["detT_2"] = define("detT_2", sysT.determinant(2), latex=r"\det{}_T[2]")
    out["det0_2"] = define("det0_2", sys0.determinant(2), latex=r"\det{}_0[2]")
    # tracer-mode decay rate per k^2 in the units t', r' of 6.5: d rho0_k/dt' = -s k^2 rho0_k (6.7)
    for k in (1, 2):
        out[f"decay_{k}"] = define(f"decay_{k}", coeffs[f"D0_{k}"] / (2 * sp.sqrt(2) * mu), "6.7", latex=rf"s[{k}]")
    for k in (1, 2):
        segregation(m, out, k, coeffs[f"DT_{k}"], coeffs[f"D0_{k}"], coeffs[f"D_{k}"])
    return out
