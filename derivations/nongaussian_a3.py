"""The third Sonine cumulants a3 of the grains and a3_0 of the tracer (issue 17, step 3).

Step 1 (:mod:`derivations.nongaussian`) keeps f = fM (1 + a2 S2), f0 = f0M (1 + a2_0 S2).
Where a2 exceeds about 0.012 (alpha = 0.5 with a weak bath) its a2 and a2_0 sit 2-3 sigma off
the DSMC (docs/non_gaussian_state.md), and the products a2^2, a2 a2_0 were shown not to be the
cause.  Here each distribution gets its next Sonine term,

    f = fM (1 + a2 S2 + a3 S3),   f0 = f0M (1 + a2_0 S2 + a3_0 S3),

S3 = L_3^(d/2-1)(c^2) (:func:`S3`; <c^6> = <c^6>_M (1 + 3 a2 - a3)), and the sixth moments
join the fourth.  Every collision moment comes from the engine (``pair_moment``), linear in
all four cumulants, in d = 3: the grains' in closed form in alpha, the tracer's at given
numbers (mu, tau0, alpha0) (:func:`tracer_rates`).  With
the bath of 2.7, d<V^6>/dt = -6 gamma <V^6> + 6 (d + 4) gamma (T_ex/m) <V^4> + C6, and the
moments of the truncated distributions are exact: <V^4> = d(d+2)(T/m)^2 (1 + a2),
<V^6> = d(d+2)(d+4)(T/m)^3 (1 + 3 a2 - a3).  So

    host:   zeta* = 2 gamma* (1/theta - 1)
            0 = -4 gamma* a2 + 2 zeta* + C4*                      (step 1's form)
            0 = -6 gamma* (1 + 3 a2 - a3) + 6 gamma* (1 + a2)/theta + C6*
    tracer: tau0 zeta0* + 2 gamma0* (tau0 - 1/theta) = 0
            0 = -4 gamma0* a2_0 + 2 zeta0* + C40*
            0 = -6 gamma0* (1 + 3 a2_0 - a3_0) + 6 gamma0* (1 + a2_0)/(theta tau0) + C60*

(C6* = C6 / (d (d + 2) (d + 4) (T/m)^3 nu), C60* with T0/m0; T_ex/T0 = 1/(theta tau0)).  The
only approximation is that of step 1: the collision moments are linear in the cumulants (the
products of two are dropped).  Checked in tests/derivations/test_nongaussian_a3.py: the
tracer's sixth moments against the product-Gauss quadrature of their defining weak forms,
coefficient by coefficient; a tracer equal to the grains has the grains' rates; a3 = 0 gives
step 1's rates.  Solved, and compared with the DSMC, by reports/nongaussian_a3.py.
"""

from __future__ import annotations

from functools import lru_cache

import sympy as sp

from derivations import collision
from derivations import nongaussian as ng
from sonine_gen.engine.moments import Pair, d, pair_moment

a3, a3_0 = sp.symbols("a3 a3_0", real=True)
a2, a2_0 = ng.a2, ng.a2_0
#: the four cumulants every rate is linear in
CUMULANTS = (a2, a3, a2_0, a3_0)
DIM = 3


def S3(c2):
    """L_3^(d/2-1)(c2), orthogonal to 1, c2, c2^2 under the Maxwellian."""
    return -c2**3 / 6 + (d + 4) * c2**2 / 4 - (d + 2) * (d + 4) * c2 / 8 + d * (d + 2) * (d + 4) / sp.Integer(48)


def _tidy(e):
    return sp.collect(sp.expand(sp.gammasimp(sp.expand(e.subs(d, DIM)))), CUMULANTS)


def _host_J(psi, alpha=None):
    pair = ng.HOST_PAIR if alpha is None else Pair(m0=sp.Integer(1), T0=sp.Integer(1), m=sp.Integer(1),
                                                    T=sp.Integer(1), alpha0=alpha)

    def integrand(V1, V2, V1p, s):
        w = sum(a * S(V.sq() / 2) for a, S in ((a2, ng.S2), (a3, S3)) for V in (V1, V2))
        return sp.expand((1 + w) * (psi(V1p) - psi(V1)))
    return pair_moment(integrand, pair, numeric=alpha is not None) / collision.NU


@lru_cache(maxsize=None)
def host_rates(alpha=None) -> dict[str, sp.Expr]:
    """zeta*, C4* and C6* of the grains per chi in d = 3, linear in a2 and a3, in alpha (or at
    the exact number ``alpha``, in seconds instead of 20)."""
    n = {2: DIM, 4: DIM * (DIM + 2), 6: DIM * (DIM + 2) * (DIM + 4)}
    return {"zeta": _tidy(-_host_J(lambda V: V.sq(), alpha) / n[2]),
            "C4": _tidy(_host_J(lambda V: V.sq() ** 2, alpha) / n[4]),
            "C6": _tidy(_host_J(lambda V: V.sq() ** 3, alpha) / n[6])}


def tracer_rates(mu, tau0, alpha0) -> dict[str, dict]:
    """zeta0*, C40* and C60* of the tracer per chi0 sbar^2, d = 3, at the exact numbers ``mu``
    (m0/m), ``tau0`` and ``alpha0``, as {rate: {1 | cumulant: coefficient}} (linear in a2, a3,
    a2_0, a3_0).  Numbers, not symbols: the sixth moments with both species' S3 in symbolic
    (M, beta) did not finish expanding in minutes (in tau0 alone they take 90 s and print
    megabytes); with every pair parameter a number the engine takes seconds."""
    pair = Pair(m0=mu, T0=tau0, m=sp.Integer(1), T=sp.Integer(1), alpha0=alpha0)

    def J(psi):
        def integrand(V1, V2, V1p, s):
            c0, c = mu * V1.sq() / (2 * tau0), V2.sq() / 2
            w = a2_0 * ng.S2(c0) + a3_0 * S3(c0) + a2 * ng.S2(c) + a3 * S3(c)
            return sp.expand(((1 + w) * (psi(V1p) - psi(V1))).subs(d, DIM))
        return sp.expand(pair_moment(integrand, pair, numeric=True).subs(d, DIM)) / collision.NU

    v = tau0 / mu  # <V^2>/d of the tracer's Maxwellian
    rates = {"zeta0": -J(lambda V: mu * V.sq()) / (DIM * tau0), "C40": J(lambda V: V.sq() ** 2) / (15 * v**2),
             "C60": J(lambda V: V.sq() ** 3) / (105 * v**3)}
    zero = {c: 0 for c in CUMULANTS}
    rates = {k: sp.expand(e) for k, e in rates.items()}  # a Mul's coeff() would be 0
    return {k: {1: sp.N(e.subs(zero), 40), **{c: sp.N(e.coeff(c), 40) for c in CUMULANTS}} for k, e in rates.items()}



def host_residuals(alpha=None) -> dict:
    """The grains' three equations of the module docstring (keys "theta", "a2", "a3") in
    (theta, a2, a3) and the parameters (alpha, lam, chi); at the exact number ``alpha`` if given
    (then alpha is absent from the expressions)."""
    theta, lam, chi = sp.symbols("theta lam chi", positive=True)
    h = {k: v * chi for k, v in host_rates(alpha).items()}
    g = lam / sp.sqrt(theta)
    return {"theta": h["zeta"] - 2 * g * (1 / theta - 1),
            "a2": -4 * g * a2 + 2 * h["zeta"] + h["C4"],
            "a3": -6 * g * (1 + 3 * a2 - a3) + 6 * g * (1 + a2) / theta + h["C6"],
            "unknowns": (theta, a2, a3), "params": (ng.alpha, lam, chi)}
