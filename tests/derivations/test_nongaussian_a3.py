"""The third cumulants a3, a3_0 (derivations/nongaussian_a3.py, issue 17) against independent routes.

* zeta0*, C40*, C60* of the tracer with all four cumulants: the product-Gauss quadrature of
  their defining weak forms (``validation.quadrature``, exact for these polynomials: rounding
  only), coefficient by coefficient of 1, a2, a3, a2_0, a3_0.
* A tracer equal to the grains has the grains' rates (the host's are that limit's).
* a3 = a3_0 = 0 gives step 1's rates; S3 is orthogonal to 1, c^2, c^4 under the Maxwellian.
"""

import math

import pytest
import sympy as sp

from derivations import collision
from derivations import nongaussian as ng
from derivations import nongaussian_a3 as n3
from sonine_gen.engine.moments import d, maxwell_moment, v2
from sonine_gen.validation.quadrature import Species, _dot, maxwellian_moment


def _S2(c2):
    return c2**2 / 2 - 5 * c2 / 2 + 15 / 8


def _S3(c2):
    return -c2**3 / 6 + 7 * c2**2 / 4 - 35 * c2 / 8 + 105 / 48


def test_s3_is_the_third_sonine_polynomial():
    for p in range(3):
        assert sp.simplify(maxwell_moment(n3.S3(v2 / 2) * (v2 / 2) ** p, sp.Rational(1, 2))) == 0
    six = maxwell_moment((v2 / 2) ** 3, sp.Rational(1, 2))
    assert sp.simplify(maxwell_moment(n3.S3(v2 / 2) * (v2 / 2) ** 3, sp.Rational(1, 2)) / six) == -1
    assert sp.expand(n3.S3(v2).subs(d, 3) - _S3(v2)) == 0


@pytest.mark.parametrize("mu,omega,tau0,alpha0", [(0.2, 0.6, 1.4, 0.4)])
def test_tracer_sixth_moments_against_quadrature(mu, omega, tau0, alpha0):
    spc = Species(mu=mu, omega=omega, tau0=tau0, alpha0=alpha0)
    c0 = lambda V1: mu * _dot(V1, V1) / (2 * tau0)  # noqa: E731
    weights = {1: lambda V1, V2: 1.0, n3.a2_0: lambda V1, V2: _S2(c0(V1)), n3.a3_0: lambda V1, V2: _S3(c0(V1)),
               n3.a2: lambda V1, V2: _S2(_dot(V2, V2) / 2), n3.a3: lambda V1, V2: _S3(_dot(V2, V2) / 2)}
    v = tau0 / mu
    tests = {"zeta0": (lambda V1, V1p: mu * (_dot(V1p, V1p) - _dot(V1, V1)), -1 / (3 * tau0)),
             "C40": (lambda V1, V1p: _dot(V1p, V1p) ** 2 - _dot(V1, V1) ** 2, 1 / (15 * v**2)),
             "C60": (lambda V1, V1p: _dot(V1p, V1p) ** 3 - _dot(V1, V1) ** 3, 1 / (105 * v**3))}
    rates = n3.tracer_rates(*(sp.Rational(str(x)) for x in (mu, tau0, alpha0)))
    sbar2 = ((1 + omega) / 2) ** 2  # the quadrature carries chi0 sbar^2 (chi0 = 1)
    for key, (psi, scale) in tests.items():
        for w, weight in weights.items():
            quad = scale * maxwellian_moment(lambda V1, V2, V1p, s: weight(V1, V2) * psi(V1, V1p), spc,
                                             n_rad=48) / math.sqrt(2)
            assert float(rates[key][w]) * sbar2 == pytest.approx(quad, rel=1e-11, abs=1e-13), (key, w)


def test_rates_limits():
    """A tracer equal to the grains has the grains' rates; a3 = 0 gives step 1's."""
    half = sp.Rational(1, 2)
    h = n3.host_rates(half)
    t = n3.tracer_rates(sp.Integer(1), sp.Integer(1), half)
    for k0, k in (("zeta0", "zeta"), ("C40", "C4"), ("C60", "C6")):
        r, e = t[k0], sp.expand(h[k])
        assert float(r[1]) == pytest.approx(float(e.subs({n3.a2: 0, n3.a3: 0})), rel=1e-13), k
        assert float(r[n3.a2] + r[n3.a2_0]) == pytest.approx(float(e.coeff(n3.a2)), rel=1e-13), k
        assert float(r[n3.a3] + r[n3.a3_0]) == pytest.approx(float(e.coeff(n3.a3)), rel=1e-13), k
    for k in ("zeta", "C4"):
        step1 = sp.expand(ng.host_rates()[k].subs({d: 3, ng.alpha: half}))
        ours = sp.expand(h[k]).subs(n3.a3, 0)
        assert float(ours.coeff(n3.a2)) == pytest.approx(float(step1.coeff(n3.a2)), rel=1e-13), k
        assert float(ours.subs(n3.a2, 0)) == pytest.approx(float(step1.subs(n3.a2, 0)), rel=1e-13), k
    sub = {collision.M: sp.Rational(1, 4), collision.beta: sp.Rational(3, 1) / sp.Rational(4, 5),
           collision.alpha0: sp.Rational(7, 10), collision.chi0: 1, collision.sbar: 1, d: 3}
    t = n3.tracer_rates(sp.Integer(3), sp.Rational(4, 5), sp.Rational(7, 10))
    for k in ("zeta0", "C40"):
        e = sp.expand(ng.tracer_rates()[k].subs(sub))
        for w in (1, n3.a2, n3.a2_0):
            want = e.subs({n3.a2: 0, n3.a2_0: 0}) if w == 1 else e.coeff(w)
            assert float(t[k][w]) == pytest.approx(float(want), rel=1e-13), (k, w)
