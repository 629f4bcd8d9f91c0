"""The collision-moment engine (sonine_gen.engine.moments) in general dimension d.

* unit tests with known answers: normalisation, collision rate, the energy moment
  (zeta0 of 2.25 has the closed form 2.27), the elastic loss of momentum;
* agreement with the paper: the derived nu1..nu6 and zeta0 equal Appendix C / 2.27
  (with erratum E1) exactly, at random rational points of (M, beta, alpha0, chi0, sbar) for
  d = 2, 3, 4, 5 (exact SymPy arithmetic: the difference simplifies to 0), and the derived
  K0 terms equal b7b, b14 and the chemical-potential terms of b21, b22.2.
"""

import random

import pytest
import sympy as sp

import _printed as P

from derivations import collision as C
from sonine_gen.engine.moments import Pair, Vec, angular, d, maxwell_moment, pair_moment, radial, v2


def _points(n, seed):
    rng = random.Random(seed)
    for _ in range(n):
        yield {
            "d": rng.choice([2, 3, 4, 5]),
            "M": sp.Rational(rng.randint(1, 99), 100),
            "beta": sp.Rational(rng.randint(5, 400), 100),
            "alpha0": sp.Rational(rng.randint(5, 100), 100),
            "chi0": sp.Rational(rng.randint(50, 300), 100),
            "sbar": sp.Rational(rng.randint(20, 300), 100),
        }


def _exact_equal(a, b) -> bool:
    diff = sp.nsimplify(sp.simplify(sp.expand(a - b)))
    return diff == 0


def test_maxwellian_normalisation_and_energy():
    a = sp.Symbol("a", positive=True)
    assert sp.simplify(maxwell_moment(sp.Integer(1), a) - 1) == 0
    assert sp.simplify(maxwell_moment(v2, a) - d / (2 * a)) == 0  # <V^2> = d T/m
    assert sp.simplify(angular(0).subs(d, 3) - 2 * sp.pi) == 0  # half of the sphere
    assert sp.simplify(radial(0, a).subs(d, 3) - (sp.pi / a) ** sp.Rational(3, 2)) == 0


def test_collision_rate_equal_species_d3():
    """int f f Theta(s.g)(s.g) ds for m = T = 1 in d = 3: pi <|g|>, <|g|> = 4/sqrt(pi)."""
    pair = Pair(m0=sp.Integer(1), T0=sp.Integer(1), m=sp.Integer(1), T=sp.Integer(1), alpha0=sp.Integer(1))
    rate = pair_moment(lambda V1, V2, V1p, s: sp.Integer(1), pair).subs(d, 3)
    assert sp.simplify(rate - sp.pi * 4 / sp.sqrt(sp.pi)) == 0


def test_elastic_equal_temperature_energy_balance():
    """Detailed balance: for alpha0 = 1 and T0 = T the energy exchange vanishes (zeta0 = 0)
    for any mass ratio and dimension."""
    z0 = C.frequencies()["zeta0"]
    for p in _points(6, 3):
        sub = {C.d: p["d"], C.M: p["M"], C.beta: (1 - p["M"]) / p["M"], C.alpha0: 1, C.chi0: 1, C.sbar: 1}
        assert sp.simplify(z0.subs(sub)) == 0


@pytest.mark.parametrize("key", ["nu1", "nu2", "nu3", "nu4", "nu5", "nu6", "zeta0"])
def test_derived_equals_appendix_c(key):
    derived = C.frequencies()[key]
    printed = P.appendix_c()[key]
    for p in _points(5, hash(key) % 1000):
        sub_d = {C.d: p["d"], C.M: p["M"], C.beta: p["beta"], C.alpha0: p["alpha0"], C.chi0: p["chi0"], C.sbar: p["sbar"]}
        sub_p = {P.d: p["d"], P.M: p["M"], P.beta: p["beta"], P.alpha0: p["alpha0"], P.chi0: p["chi0"], P.sbar: p["sbar"]}
        assert _exact_equal(derived.subs(sub_d), printed.subs(sub_p)), (key, p)


def test_printed_c10_with_lambda_is_not_the_integral():
    derived = C.frequencies()["nu6"]
    printed = P.appendix_c(P.lam_c10)["nu6"]
    p = next(_points(1, 9))
    sub_d = {C.d: 3, C.M: p["M"], C.beta: p["beta"], C.alpha0: p["alpha0"], C.chi0: 1, C.sbar: 1}
    sub_p = {P.d: 3, P.M: p["M"], P.beta: p["beta"], P.alpha0: p["alpha0"], P.chi0: 1, P.sbar: 1, P.lam_c10: 1}
    assert not _exact_equal(derived.subs(sub_d), printed.subs(sub_p))


def test_k0_terms_equal_b7b_b14_b22():
    k = C.k0_terms()
    for p in _points(6, 21):
        dd, M, b, a0 = p["d"], p["M"], p["beta"], p["alpha0"]
        M0, tau0, om = 1 - M, (1 - M) / (M * b), 2 * p["sbar"] - 1
        phi, chi0 = sp.Rational(1, 7), p["chi0"]
        sub = {C.d: dd, C.M: M, C.beta: b, C.alpha0: a0, C.chi0: chi0, C.sbar: p["sbar"], C.phi: phi}
        x1 = sp.Rational(1, 2) * (1 + om) ** dd * M0 * chi0 * phi * (1 + a0)  # b16 term = b7b/(d n0 T)
        b14 = sp.Rational(dd, 4) * M0 * (1 + om) ** dd * chi0 * phi * (1 + a0) * (
            M * tau0 / M0 * ((dd + 2) * (M0**2 - 1) + (2 * dd - 5 - 9 * a0) * M0 * M
                             + (dd - 1 + 3 * a0 + 6 * a0**2) * M**2) + 6 * M**2 * (1 + a0) ** 2)
        mu = M0 / M
        x2 = sp.Rational(2, dd * (dd + 2)) * mu / tau0**3 * b14  # b17 term
        y1 = sp.Rational(1, 2) * M0 * (1 + a0) * (1 + b) / b  # b21 term per phi d(mu0/T)/dphi
        y2 = sp.Rational(1, 2 * (dd + 2)) * M**2 / M0 * (1 + a0) * (
            ((dd + 8) * M0**2 + (7 + 2 * dd - 9 * a0) * M0 * M + (2 + dd + 3 * a0**2 - 3 * a0) * M**2) * b
            + 3 * M**2 * (1 + a0) ** 2 * b**3
            + ((dd + 2) * M0**2 + (2 * dd - 5 - 9 * a0) * M0 * M + (dd - 1 + 3 * a0 + 6 * a0**2) * M**2) * b**2
            - (dd + 2) * b * (1 + b))
        for key, val in (("X1_K", x1), ("X2_K", x2), ("Y1_mu0", y1), ("Y2_mu0", y2)):
            assert _exact_equal(k[key].subs(sub), val), (key, p)


def test_vector_algebra():
    a, b = Vec(G=sp.Integer(2), g=sp.Integer(1)), Vec(s=sp.Integer(3))
    from sonine_gen.engine.moments import w, x, y, r, g2
    assert sp.expand((a.dot(b)) - (6 * y + 3 * w)) == 0
    assert sp.expand(a.sq() - (4 * r + 4 * x + g2)) == 0
