"""The grains' steady state to Sonine order K (validation/host_cumulants.py, issue 17).

* The Sonine polynomials are orthogonal under the Maxwellian and S2, S3 are the derivations'.
* K = 2 is step 1 (derivations.nongaussian, solved at 30 digits by validation.nongaussian_mp)
  and K = 3 is step 3 (derivations.nongaussian_a3.host_residuals, by mpmath.findroot): two
  routes through the symbolic engine, against this module's product-Gauss quadrature.
* Elastic grains are Maxwellian at theta = 1 at any K.
* The series converges where the first-order a2 disagreed with the DSMC (alpha = 0.5).
"""

from fractions import Fraction

import mpmath as mp
import pytest
import sympy as sp

from derivations import nongaussian as ng
from derivations import nongaussian_a3 as n3
from reports.host_cumulants import bath
from reports.nongaussian import reference
from sonine_gen.validation import host_cumulants as hc
from conftest import NONGAUSSIAN_MODEL

pytestmark = pytest.mark.xdist_group(NONGAUSSIAN_MODEL)  # one worker derives it (tests/conftest.py)

POINTS = [dict(mu=8.0, omega=2.0, alpha=0.5, alpha0=0.5, phi=0.3, tex=10.0),
          dict(mu=0.5, omega=0.5, alpha=0.9, alpha0=0.9, phi=0.2, tex=1.0)]


def test_sonine_polynomials_are_orthogonal():
    x = sp.symbols("x")
    for j in range(2, 7):
        pj = hc.sonine(j)
        for k in range(j):
            assert hc._mean(hc._mul(pj, hc.sonine(k))) == 0
    as_expr = [sum(sp.Rational(c.numerator, c.denominator) * x**i for i, c in enumerate(hc.sonine(k))) for k in (2, 3)]
    assert sp.expand(as_expr[0] - ng.S2(x).subs(ng.d, 3)) == 0
    assert sp.expand(as_expr[1] - n3.S3(x).subs(ng.d, 3)) == 0
    assert hc.sonine(1) == [Fraction(3, 2), Fraction(-1)]


@pytest.mark.parametrize("p", POINTS)
def test_second_order_is_step_one(p):
    lam, chi = bath(p)
    want = reference(p)["sonine"]
    got = hc.steady_state(p["alpha"], lam, chi, 2)
    assert got["theta"] == pytest.approx(float(want["theta"]), rel=1e-13)
    assert got["a2"] == pytest.approx(float(want["a2"]), rel=1e-11)


@pytest.mark.parametrize("p", POINTS)
def test_third_order_is_step_three(p):
    lam, chi = bath(p)
    m = n3.host_residuals(sp.nsimplify(p["alpha"]))  # the engine at the exact alpha: seconds
    f = [sp.lambdify(tuple(m["unknowns"]) + tuple(m["params"]), m[k], modules="mpmath") for k in ("theta", "a2", "a3")]
    with mp.workdps(30):
        al = mp.mpf(p["alpha"])
        th, a2, a3 = mp.findroot(lambda *u: [g(*u, al, mp.mpf(lam), mp.mpf(chi)) for g in f], [0.7, 0.01, 0.0])
    got = hc.steady_state(p["alpha"], lam, chi, 3)
    assert got["theta"] == pytest.approx(float(th), rel=1e-13)
    assert got["a2"] == pytest.approx(float(a2), rel=1e-11)
    assert got["a3"] == pytest.approx(float(a3), rel=1e-9, abs=1e-14)


def test_elastic_grains_are_maxwellian():
    got = hc.steady_state(1.0, 0.3, 1.5, 5)
    assert got["theta"] == pytest.approx(1.0, abs=1e-14)
    assert max(abs(got[f"a{k}"]) for k in range(2, 6)) < 1e-14


def test_series_converges_at_strong_inelasticity():
    """At alpha = 0.5, phi = 0.3, T_ex* = 10 (where the DSMC disagreed with K = 2) a2 moves by
    6e-5 from K = 2 to 3 (K = 7: 0.014106) and by less than 1e-6 from K = 5 to 7, and a5, a7
    are smaller than a4."""
    lam, chi = bath(POINTS[0])
    s = {K: hc.steady_state(0.5, lam, chi, K) for K in (2, 3, 5, 7)}
    assert abs(s[3]["a2"] - s[2]["a2"]) > 3e-5
    assert abs(s[7]["a2"] - s[5]["a2"]) < 1e-6
    assert abs(s[7]["a7"]) < abs(s[7]["a5"]) < abs(s[7]["a4"])
