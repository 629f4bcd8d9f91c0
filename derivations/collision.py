"""Collision frequencies, cooling rate, K0 and Fokker-Planck moments, derived in general d.

Everything here comes out of the moment engine ``sonine_gen.engine.moments`` from the defining
integrals of the paper (b3-b5, b11-b13, 2.25, 3.16 with b7b, b14, and the Fokker-Planck
operator of 3.7); Appendix C is not used.  Units: m = T = sigma = 1, so m0 = mu = M0/M,
T0 = tau0 = mu/beta, a0 = m0/2T0 = beta/2, and the reduced frequencies are per
nu = n sigma^(d-1) sqrt(2T/m) = sqrt(2) n.  Each J-moment carries chi0 sbar^(d-1) with
sbar = sigma-bar/sigma; K-moments carry chi0 sbar^d and one power of n, written through phi
(2.9): n sigma^d = 2^(d-1) d Gamma(d/2) phi / pi^(d/2).

Results are SymPy expressions in (d, M, beta, alpha0) times the explicit prefactors;
``reduced(expr, dim)`` specialises d and simplifies.
"""

from __future__ import annotations

from functools import lru_cache

import sympy as sp

from sonine_gen.engine.moments import Pair, Vec, d, maxwell_moment, pair_moment, v2

M, beta, alpha0 = sp.symbols("M beta alpha0", positive=True)
chi0, sbar, phi = sp.symbols("chi0 sbar phi", positive=True)
mu_ = (1 - M) / M  # m0/m
T0_ = mu_ / beta  # T0/T
PAIR = Pair(m0=mu_, T0=T0_, m=sp.Integer(1), T=sp.Integer(1), alpha0=alpha0)
NU = sp.sqrt(2)  # collision frequency per unit host density
N_SIGMA_D = 2 ** (d - 1) * d * sp.gamma(d / 2) * phi / sp.pi ** (d / 2)  # n sigma^d (2.9)


m0s, T0s = sp.symbols("_m0 _T0", positive=True)  # placeholders while expanding
BACK = {m0s: mu_, T0s: T0_}


def S0(V: Vec) -> Vec:
    """S0(V) = (m0 V^2/2 - (d+2) T0/2) V (4.4)."""
    return V * (m0s * V.sq() / 2 - (d + 2) * T0s / 2)


def S(V: Vec) -> Vec:
    """S(V) = (m V^2/2 - (d+2) T/2) V (a3)."""
    return V * (V.sq() / 2 - (d + 2) / sp.Integer(2))


def _J(f):
    return chi0 * sbar ** (d - 1) * pair_moment(f, PAIR).xreplace(BACK) / NU


@lru_cache(maxsize=None)
def frequencies() -> dict[str, sp.Expr]:
    """nu1*..nu6* (b3-b5, b11-b13) and zeta0* (2.25), reduced by nu."""
    m0, T0 = mu_, T0_
    c45 = 2 * m0 / (d * (d + 2))
    return {
        "nu1": -_J(lambda V1, V2, V1p, s: m0 * V1.dot(V1p - V1)) / (d * T0),
        "nu2": -_J(lambda V1, V2, V1p, s: m0 * S0(V1).dot(V1p - V1)) / (d * T0**2),
        "nu3": -_J(lambda V1, V2, V1p, s: m0 * S(V2).dot(V1p - V1)) / (d * T0**2),
        "nu4": -c45 * _J(lambda V1, V2, V1p, s: S0(V1).dot(S0(V1p) - S0(V1))) / T0**3,
        "nu5": -c45 * _J(lambda V1, V2, V1p, s: V1.dot(S0(V1p) - S0(V1))) / T0**2,
        "nu6": -c45 * _J(lambda V1, V2, V1p, s: S(V2).dot(S0(V1p) - S0(V1))) / T0**3,
        "zeta0": -_J(lambda V1, V2, V1p, s: m0 * (V1p.sq() - V1.sq())) / (d * T0),
    }


@lru_cache(maxsize=None)
def k0_terms() -> dict[str, sp.Expr]:
    """Reduced K0 contributions to the right-hand sides of the Sonine systems.

    ``X1_K``, ``X2_K``: from -K0[T df/dT] in A0 (3.11), rows V and S0 (b16, b17 with b7b, b14);
    ``Y1_mu0``, ``Y2_mu0``: from -(1+omega)^-d/(chi0 T) (dmu0/dphi) K0[f] in C0 (3.13), per
    unit phi d(mu0/T)/dphi (b21/b22.1, b22.2)."""
    m0, T0 = mu_, T0_
    pref = chi0 * sbar**d * N_SIGMA_D

    def K(f):
        return pref * pair_moment(f, PAIR).xreplace(BACK)

    TdT = lambda V2: V2.sq() / 2 - d / sp.Integer(2)  # noqa: E731  T d ln fM / dT
    KV_T = K(lambda V1, V2, V1p, s: TdT(V2) * m0 * s.dot(V1 - V1p))
    KS_T = K(lambda V1, V2, V1p, s: TdT(V2) * s.dot(S0(V1) - S0(V1p)))
    KV_f = K(lambda V1, V2, V1p, s: m0 * s.dot(V1 - V1p))
    KS_f = K(lambda V1, V2, V1p, s: s.dot(S0(V1) - S0(V1p)))
    c2 = 2 * m0 / (d * (d + 2) * T0**3)
    omega_d = (2 * sbar) ** (-d) / chi0  # (1+omega)^-d / chi0
    return {
        "X1_K": KV_T / d,
        "X2_K": c2 * KS_T,
        "Y1_mu0": omega_d * KV_f / d / phi,
        "Y2_mu0": omega_d * c2 * KS_f / phi,
    }


def fokker_planck(h_test, p_unknown) -> tuple[sp.Expr, sp.Expr]:
    """int psi . L_FP[f0M phi] dV / (gamma0 n0) for psi = h(V^2) V, phi = p(V^2) V, as
    (coefficient of 1, coefficient of T_ex): the weak form
    int f0M phi . [V.d psi - (T_ex/m0) Laplacian psi] with
    V.d(hV) = (2 V^2 h' + h) V and Laplacian(hV) = (2(d+2) h' + 4 V^2 h'') V."""
    h, p = h_test, p_unknown
    hp, hpp = sp.diff(h, v2), sp.diff(h, v2, 2)
    a0 = PAIR.a0
    drift = maxwell_moment(p * (2 * v2 * hp + h) * v2, a0)
    diffusion = -maxwell_moment(p * (2 * (d + 2) * hp + 4 * v2 * hpp) * v2, a0) / mu_
    return sp.simplify(drift), sp.simplify(diffusion)


def reduced(expr: sp.Expr, dim: int | None = None) -> sp.Expr:
    """Specialise the dimension (None keeps d symbolic) and simplify."""
    e = expr if dim is None else expr.subs(d, dim)
    return sp.simplify(sp.gammasimp(e))


def source_rows(Dth_term, Dph_term) -> dict[str, sp.Expr]:
    """Reduced V-row (row 1) and S0-row (row 2) projections of the tracer parts of the
    source terms 3.11 and 3.13, from f0 = f0M(T0 = tau0 T) (T = 1 here):

    * -V T df0/dT with T d ln f0/dT = (1 + theta Delta_theta0/tau0)(m0 V^2/2T0 - d/2);
    * -V n df0/dn with n d ln f0/dn = (phi Delta_phi0/tau0)(m0 V^2/2T0 - d/2).

    ``Dth_term`` = theta Delta_theta0 and ``Dph_term`` = phi Delta_phi0 are symbols of the
    caller.  Row 1 = -1/(d n0 T) int m0 V . src, row 2 = -T 2 m0/(d(d+2) n0 T0^3) int S0 . src."""
    m0, T0 = mu_, T0_
    a0 = PAIR.a0
    xarg = a0 * v2  # m0 V^2 / (2 T0)
    s0 = m0 * v2 / 2 - (d + 2) * T0 / 2  # S0 = s0 V

    def rows(dlnf):
        src = -dlnf  # src = -V f0M dlnf: its dot with V is -V^2 f0M dlnf
        r1 = -m0 * maxwell_moment(src * v2, a0) / d
        r2 = -2 * m0 / (d * (d + 2) * T0**3) * maxwell_moment(s0 * src * v2, a0)
        return sp.simplify(r1), sp.simplify(r2)

    tauv = T0  # tau0 = T0/T with T = 1
    xT1, xT2 = rows((1 + Dth_term / tauv) * (xarg - d / 2))
    yN1, yN2 = rows((Dph_term / tauv) * (xarg - d / 2))
    return {"X1_src": xT1, "X2_src": xT2, "Y1_src": yN1, "Y2_src": yN2}


def fokker_planck_rows(theta_tau0) -> dict[str, sp.Expr]:
    """Reduced Fokker-Planck entries of the 2x2 matrix in the basis (V, S0) (b15), per
    gamma0*: ``theta_tau0`` is the symbol for theta*tau0 = T0/T_ex."""
    T0 = T0_
    Tex = T0 / theta_tau0
    s0 = mu_ * v2 / 2 - (d + 2) * T0 / 2
    out = {}
    c45 = 2 * mu_ / (d * (d + 2))
    for name, h, p, norm in (  # normalisations of nu1, tau0^2 nu2, nu5/tau0^2, nu4 (b3-b4, b11-b12, b15)
        ("11", sp.Integer(1), sp.Integer(1), mu_ / (d * T0)),
        ("12", sp.Integer(1), s0, mu_ / d),
        ("21", s0, sp.Integer(1), c45 / T0**4),
        ("22", s0, s0, c45 / T0**3),
    ):
        drift, diff = fokker_planck(h, p)
        out[name] = sp.simplify((drift + diff * Tex) * norm)
    return out
