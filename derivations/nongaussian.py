"""The non-Gaussian steady state (issue 17, step 1): the fourth cumulants a2 of the grains
and a2_0 of the tracer, with their first-order corrections to zeta* and zeta0*.

The paper takes both species Maxwellian (end of Appendix A).  Here each gets its leading
Sonine correction, f = fM (1 + a2 S2(c^2)), f0 = f0M (1 + a2_0 S2(c0^2)), with
c^2 = m V^2/2T, c0^2 = m0 V^2/2T0 and S2 the scalar second Sonine polynomial
L_2^(d/2-1) (:func:`S2`).  Every collision moment below comes out of the engine
(``engine.moments.pair_moment``, general d) to first order in a2 and a2_0: the products
a2 a2_0 and a2^2 are dropped, as in van Noije & Ernst (Granular Matter 1, 57 (1998)).

Moment equations (units m = T = sigma = 1 as in ``derivations.collision``, rates per
nu = n sigma^(d-1) sqrt(2T/m), = sqrt(2) n in these units).  With the Fokker-Planck bath of 2.7 (drag gamma,
noise gamma T_ex/m), d<V^4>/dt = -4 gamma <V^4> + 4 (d+2) gamma (T_ex/m) <V^2> + C4 and
<V^4> = d(d+2) (T/m)^2 (1 + a2), so that, with the energy balance substituted,

    host:   zeta*(a2) = 2 gamma* (1/theta - 1)                        (2.18 with a2)
            0 = -4 gamma* a2 + 2 zeta*(a2) + C4*(a2)                   (the a2 equation)
    tracer: tau0 zeta0*(a2, a2_0) + 2 gamma0* (tau0 - 1/theta) = 0     (2.29 with a2, a2_0)
            0 = -4 gamma0* a2_0 + 2 zeta0*(a2, a2_0) + C40*(a2, a2_0)

with C4* = C4/(d(d+2)(T/m)^2 nu) (and T0/m0 for the tracer), gamma* = lam/sqrt(theta),
gamma0* = lam0/sqrt(theta) (2.20).  Two limits of the host's a2 are van Noije & Ernst's
(tests/derivations/test_nongaussian.py): the homogeneous cooling state (:func:`hcs_a2`: no
bath, T decays, so 2 zeta*(1 + a2) in place of 2 zeta*) and the white-noise thermostat
(:func:`white_noise_a2`: the a2 equation as gamma* -> 0 at fixed gamma*/theta).
"""

from __future__ import annotations

from functools import lru_cache

import sympy as sp

from derivations import collision
from sonine_gen.engine.moments import Pair, d, pair_moment
from sonine_gen.engine.symbols import alpha

a2, a2_0 = sp.symbols("a2 a2_0", real=True)
M, beta, alpha0, chi0, sbar = collision.M, collision.beta, collision.alpha0, collision.chi0, collision.sbar
#: the grains colliding with each other: m0 = m, T0 = T, restitution alpha
HOST_PAIR = Pair(m0=sp.Integer(1), T0=sp.Integer(1), m=sp.Integer(1), T=sp.Integer(1), alpha0=alpha)


def S2(c2):
    """The scalar second Sonine polynomial L_2^(d/2-1)(c2) = c2^2/2 - (d+2) c2/2 + d(d+2)/8,
    orthogonal to 1 and c2 under the Maxwellian: <c^4> = d(d+2)/4 (1 + a2)."""
    return c2**2 / 2 - (d + 2) * c2 / 2 + d * (d + 2) / sp.Integer(8)


def _host_J(psi, bilinear=False):
    """int f f [psi(V1') - psi(V1)] per nu, with chi = 1, to first order in a2 (``bilinear``:
    the whole product (1 + a2 S2)(1 + a2 S2), a2^2 kept)."""
    def integrand(V1, V2, V1p, s):
        w1, w2 = a2 * S2(V1.sq() / 2), a2 * S2(V2.sq() / 2)
        return sp.expand((1 + w1 + w2 + (w1 * w2 if bilinear else 0)) * (psi(V1p) - psi(V1)))
    return pair_moment(integrand, HOST_PAIR) / collision.NU


def _tracer_J(psi, bilinear=False):
    """The tracer's int f0 f [psi(V1') - psi(V1)] per nu with chi0 sbar^(d-1), to first order
    in a2 and a2_0 (``collision._J``; ``bilinear``: a2 a2_0 kept)."""
    m0, T0 = collision.m0s, collision.T0s

    def integrand(V1, V2, V1p, s):
        w0, w = a2_0 * S2(m0 * V1.sq() / (2 * T0)), a2 * S2(V2.sq() / 2)
        return sp.expand((1 + w0 + w + (w0 * w if bilinear else 0)) * (psi(V1p) - psi(V1)))
    return collision._J(integrand)


def _tidy(e):
    return sp.collect(sp.expand(sp.gammasimp(e)), [a2, a2_0])


@lru_cache(maxsize=None)
def host_rates(bilinear: bool = False, dim: int | None = None) -> dict[str, sp.Expr]:
    """zeta* (2.17 with a2) and C4* of the grains per chi, in general d (``dim``: in that
    dimension, substituted before the gamma functions are simplified: the bilinear rates in
    general d cost SymPy's multivariate factorisation minutes, at random), linear in a2
    (``bilinear``: with the a2^2 of the product of the two grains' corrections)."""
    at = (lambda e: e) if dim is None else (lambda e: e.subs(d, dim))
    zeta = -at(_host_J(lambda V: V.sq(), bilinear)) / at(d)
    C4 = at(_host_J(lambda V: V.sq() ** 2, bilinear)) / at(d * (d + 2))
    return {"zeta": _tidy(zeta), "C4": _tidy(C4)}


@lru_cache(maxsize=None)
def tracer_rates(bilinear: bool = False) -> dict[str, sp.Expr]:
    """zeta0* (2.25 with a2, a2_0) and C40* of the tracer in (d, M, beta, alpha0), with its
    factor chi0 sbar^(d-1), linear in a2 and a2_0 (m0 = mu = (1 - M)/M, T0 = mu/beta;
    ``bilinear``: with a2 a2_0, about 2 minutes)."""
    m0, T0 = collision.mu_, collision.T0_
    zeta0 = -_tracer_J(lambda V: collision.m0s * V.sq(), bilinear) / (d * T0)
    C40 = _tracer_J(lambda V: V.sq() ** 2, bilinear) / (d * (d + 2) * (T0 / m0) ** 2)
    return {"zeta0": _tidy(zeta0), "C40": _tidy(C40)}


@lru_cache(maxsize=None)
def nu1_rate() -> sp.Expr:
    """nu1* (b3) of D0*[1] with the grains' cumulant: the tracer's first-Sonine perturbation
    f0M V (the trial function of 4.12) colliding with grains fM (1 + a2 S2), first order in a2;
    in (d, M, beta, alpha0) with chi0 sbar^(d-1).  The tracer's own a2_0 does not enter: the
    V-moment of the Chapman-Enskog source V.grad f0 is grad(n0 T0) for any isotropic f0, and
    the Fokker-Planck drift on f0M V gives gamma0* as before; a2_0 acts through tau0."""
    m0s = collision.m0s

    def integrand(V1, V2, V1p, s):
        return sp.expand((1 + a2 * S2(V2.sq() / 2)) * m0s * V1.dot(V1p - V1))
    return _tidy(-collision._J(integrand) / (d * collision.T0_))


def _a2_root(eq, dim):
    eq = sp.expand(eq if dim is None else eq.subs(d, dim))
    return sp.factor(sp.gammasimp(-eq.subs(a2, 0) / eq.coeff(a2)))


def hcs_a2(dim: int | None = None) -> sp.Expr:
    """a2 of the homogeneous cooling state (no bath, T decaying: d<V^4>/dt = -2 zeta <V^4>,
    so 2 zeta*(1 + a2) + C4* = 0), linear in a2, in dimension ``dim`` (None: general d)."""
    r = host_rates()
    return _a2_root(2 * r["zeta"] * (1 + a2) + r["C4"], dim)


def white_noise_a2(dim: int | None = None) -> sp.Expr:
    """a2 of the steady state heated by noise alone: the a2 equation at gamma* -> 0 with
    gamma*/theta finite (the bath's noise stays, its drag goes), 2 zeta* + C4* = 0."""
    r = host_rates()
    return _a2_root(2 * r["zeta"] + r["C4"], dim)


def steady_residuals(dim: int = 3, bilinear: bool = False) -> dict:
    """The four steady-state equations of the module docstring in dimension ``dim``, as
    expressions in the unknowns (theta, a2, tau0, a2_0) and the parameters (mu, alpha,
    alpha0, lam, lam0, chi, chi0, sbar); keys "theta", "a2", "tau0", "a2_0"; and "nu1", nu1*
    with a2 (:func:`nu1_rate`) in the symbols "nu1_args".  What the mpmath reference
    (``sonine_gen.validation.nongaussian_mp``) is given to solve.  ``bilinear``: the rates with
    the products a2^2 and a2 a2_0 of the truncated distributions kept (reports.nongaussian_bilinear)."""
    theta, tau0, lam, lam0, chi, mu = sp.symbols("theta tau0 lam lam0 chi mu", positive=True)
    h = {k: v.subs(d, dim) * chi for k, v in host_rates(bilinear, dim if bilinear else None).items()}
    back = {M: 1 / (1 + mu), beta: mu / tau0, d: dim}
    t = {k: v.subs(back) for k, v in tracer_rates(bilinear).items()}
    g, g0 = lam / sp.sqrt(theta), lam0 / sp.sqrt(theta)
    # the time-dependent balances (s = nu t): theta relaxes by the grains' energy balance, tau0 =
    # T0/T by both, a2 and a2_0 by their fourth moments
    dth, da2 = _relaxation(g, 1 / theta, h["zeta"], h["C4"], a2)
    dT0, da20 = _relaxation(g0, 1 / (theta * tau0), t["zeta0"], t["C40"], a2_0)
    return {"theta": h["zeta"] - 2 * g * (1 / theta - 1),
            "a2": -4 * g * a2 + 2 * h["zeta"] + h["C4"],
            "tau0": tau0 * t["zeta0"] + 2 * g0 * (tau0 - 1 / theta),
            "a2_0": -4 * g0 * a2_0 + 2 * t["zeta0"] + t["C40"],
            "unknowns": (theta, a2, tau0, a2_0), "params": (mu, alpha, alpha0, lam, lam0, chi, chi0, sbar),
            "nu1": nu1_rate().subs(back), "nu1_args": (mu, tau0, alpha0, a2, chi0, sbar),
            "rates": {"theta": theta * dth, "a2": da2, "tau0": tau0 * (dT0 - dth), "a2_0": da20},
            "zeta": h["zeta"] / chi}


def _relaxation(g, tex_over_T, zeta, C4, cumulant):
    """(d ln T/ds, d a/ds) of one species away from its steady state, s = nu t, with the
    Fokker-Planck bath of 2.7 (drag g per nu, noise at T_ex): dT/ds = -zeta T + 2 g (T_ex - T),
    d<V^4>/ds = -4 g <V^4> + 4 (d+2) g (T_ex/m) <V^2> + C4, <V^2> = d T/m and
    <V^4> = d(d+2)(T/m)^2 (1 + a) (C4 in units of d(d+2)(T/m)^2 per nu).  Derived here, with T
    free, and returned in the ratio T_ex/T (then free of T, set to 1; tests/derivations/
    test_nongaussian.py checks they vanish with the residuals above)."""
    T, Tex, m, V4 = sp.symbols("T T_ex m V4", positive=True)
    dT = -zeta * T + 2 * g * (Tex - T)
    dV4 = -4 * g * V4 + 4 * (d + 2) * g * (Tex / m) * (d * T / m) + C4 * d * (d + 2) * (T / m) ** 2
    y = V4 / (d * (d + 2) * (T / m) ** 2)  # 1 + a, as a function of <V^4> and T
    da = (sp.diff(y, V4) * dV4 + sp.diff(y, T) * dT).subs(V4, d * (d + 2) * (T / m) ** 2 * (1 + cumulant))
    # free of T; m cancels from both (a is dimensionless), but only once simplified: set to 1 so
    # that no symbol outside the model's unknowns and parameters is left (a lambdified m would
    # be a sympy Symbol, and every call symbolic)
    return tuple(e.xreplace({Tex: tex_over_T * T}).subs({d: 3, T: 1, m: 1}) for e in (dT / T, da))


# ----------------------------------------------------------------- the generated coefficients
#: the symbols of the recast tracer coefficients: the names of the model's steps (closures.py,
#: steady_state.py), so that the scene's definitions of M, M0, 1 - alpha0 feed them
M_s, M0_s = sp.Symbol("M", positive=True), sp.Symbol("M0", positive=True)
tau0_m1, one_m_alpha0 = sp.Symbol("tau0_m1", real=True), sp.Symbol("one_m_alpha0", real=True)

#: key -> meaning of the generated coefficients (scene nongaussian_d3): the d = 3 rates as
#: coefficients of 1, a2 and a2_0, host ones per chi, tracer ones per chi0 sbar^2.  The
#: cumulant equations enter as their collisional parts 2 zeta* + C4* and 2 zeta0* + C40*,
#: each printed as one expression: 2 zeta* + C4* ~ (1 - alpha^2)(1 - 2 alpha^2) changes sign at
#: alpha = 2^(-1/2), where the two terms apart would cancel to 3 digits
COEFFICIENTS = {
    "zeta_g": "zeta* per chi at a2 = 0 (2.17)",
    "zeta_a2": "d zeta*/d a2 per chi",
    "a2eq_g": "2 zeta* + C4* per chi at a2 = 0: the collisional part of the grains' a2 equation",
    "a2eq_a2": "d(2 zeta* + C4*)/d a2 per chi",
    "zeta0_g": "zeta0* per chi0 sbar^2 at a2 = a2_0 = 0 (2.25)",
    "zeta0_a2": "d zeta0*/d a2 per chi0 sbar^2",
    "zeta0_a20": "d zeta0*/d a2_0 per chi0 sbar^2",
    "a20eq_g": "2 zeta0* + C40* per chi0 sbar^2 at a2 = a2_0 = 0: the collisional part of the tracer's a2_0 "
               "equation",
    "a20eq_a2": "d(2 zeta0* + C40*)/d a2 per chi0 sbar^2",
    "a20eq_a20": "d(2 zeta0* + C40*)/d a2_0 per chi0 sbar^2",
    "nu1_g": "nu1* per chi0 sbar^2 at a2 = 0 (b3)",
    "nu1_a2": "d nu1*/d a2 per chi0 sbar^2",
}
#: the tracer coefficients that depend on tau0 and enter the tau0 equation: their derivatives
#: d/d tau0 are generated too (keys "<key>_x"), for Newton's method in tau0 - 1
TAU0_DEPENDENT = ("zeta0_g", "zeta0_a2", "zeta0_a20", "a20eq_g", "a20eq_a2", "a20eq_a20")


def _half_powers(e: sp.Expr) -> sp.Expr:
    """sqrt(beta)^k -> s^k, sqrt(1 + beta)^k -> t^k for odd k (integer powers stay)."""
    s, t = sp.symbols("s t", positive=True)
    for base, sym in ((beta, s), (beta + 1, t)):
        e = e.replace(lambda z, b=base: z.is_Pow and z.base == b and not z.exp.is_integer,
                      lambda z, y=sym: y ** (2 * z.exp))
    return sp.factor(e), s, t


def recast(e: sp.Expr) -> sp.Expr:
    """A tracer coefficient E(M, beta, alpha0) as the same function of M, M0, x = tau0 - 1 and
    e0 = 1 - alpha0, with beta = M0/(M tau0), 1 + beta = (1 + M x)/(M tau0), and its polynomial
    factor expanded in (e0, x) with each coefficient factored, M - 1 written -M0.  Why: the
    elastic equilibrium (e0 = x = 0) is then an exact zero of zeta0* and C40* in floating
    point, so a2_0 = 0 exactly there, and no 1 - M or M (1 + beta) - 1 cancels."""
    e, s, t = _half_powers(sp.factor(sp.gammasimp(e)))
    pref, polys = [], []
    for f in sp.Mul.make_args(e):
        (polys if (f.base if f.is_Pow else f).has(beta) else pref).append(f)
    P = sp.Poly(sp.expand(sp.Mul(*polys)), beta)
    deg = P.degree()
    mt = M_s * (1 + tau0_m1)
    poly = sum(c * M0_s**k * mt ** (deg - k) for (k,), c in P.terms())
    poly = sp.expand(poly.xreplace({alpha0: 1 - one_m_alpha0}).xreplace({M0_s: 1 - M_s}))
    terms = []
    for (i, j), c in sp.Poly(poly, one_m_alpha0, tau0_m1).terms():
        c = sp.factor(c).replace(lambda z: z.is_Add and sp.expand(z - (M_s - 1)) == 0, lambda z: -M0_s)
        terms.append(c * one_m_alpha0**i * tau0_m1**j)
    roots = {s: sp.sqrt(M0_s) / sp.sqrt(mt), t: sp.sqrt(1 + M_s * tau0_m1) / sp.sqrt(mt)}
    pre = sp.Mul(*pref).xreplace(roots).xreplace({alpha0: 1 - one_m_alpha0, M: M_s})
    return pre * sp.Add(*terms) / mt**deg


def _split(e: sp.Expr, dim: int, per: sp.Expr) -> dict[str, sp.Expr]:
    e = sp.expand(e.subs(d, dim) / per)
    return {"g": e.coeff(a2, 0).coeff(a2_0, 0), "a2": e.coeff(a2, 1).coeff(a2_0, 0), "a20": e.coeff(a2_0, 1)}


@lru_cache(maxsize=None)
def coefficients_d3() -> dict[str, sp.Expr]:
    """The expressions behind :data:`COEFFICIENTS` and the tau0-derivatives of
    :data:`TAU0_DEPENDENT`: host ones in alpha, tracer ones in (M, M0, tau0_m1, one_m_alpha0)
    (:func:`recast`)."""
    h, t = host_rates(), tracer_rates()
    rates = {"zeta": h["zeta"], "a2eq": 2 * h["zeta"] + h["C4"]}
    out = {}
    for k, v in rates.items():
        parts = _split(v, 3, 1)
        out[f"{k}_g"], out[f"{k}_a2"] = (sp.factor(sp.gammasimp(parts[p])) for p in ("g", "a2"))
    rates = {"zeta0": t["zeta0"], "a20eq": 2 * t["zeta0"] + t["C40"], "nu1": nu1_rate()}
    for k, v in rates.items():
        for p, e in _split(v, 3, chi0 * sbar**2).items():
            if f"{k}_{p}" in COEFFICIENTS:
                out[f"{k}_{p}"] = recast(e)
    for k in TAU0_DEPENDENT:
        out[f"{k}_x"] = sp.diff(out[k], tau0_m1)
    return out
