"""The non-Gaussian steady state (derivations/nongaussian.py, issue 17) against independent routes.

* The host's a2: van Noije & Ernst's closed forms (Granular Matter 1, 57 (1998), eqs. for the
  homogeneous cooling state and the white-noise thermostat), exact rational identities in
  alpha at d = 2, 3, 4; zeta* = zeta*_G (1 + 3 a2/16) in every d (their eq. for zeta).
* The tracer's zeta0* and C40*: a product-Gauss quadrature of the defining weak forms with
  the Sonine weights (``validation.quadrature``, exact for these degree-12 polynomials, so
  rounding only: 1e-11 as in test_collision_integrals), coefficient by coefficient of 1, a2,
  a2_0; the Gaussian part equals the engine's zeta0* of 2.25; a mechanically equivalent
  tracer with a2_0 = a2 is a grain (its rates are the host's).
* The steady state of the four equations: a2 = a2_0 = 0 and theta = tau0 = 1 exactly for
  elastic collisions, tau0 = 1 and a2_0 = a2 for a tracer equal to the grains.
"""

import math

import mpmath as mp
import pytest
import sympy as sp

from derivations import collision
from derivations import nongaussian as ng
from reports.nongaussian import reference
from sonine_gen.engine.moments import d
from sonine_gen.validation.quadrature import Species, _dot, maxwellian_moment
from conftest import NONGAUSSIAN_MODEL

pytestmark = pytest.mark.xdist_group(NONGAUSSIAN_MODEL)  # one worker derives it (tests/conftest.py)

al = ng.alpha


@pytest.mark.parametrize("dim", [2, 3, 4])
def test_host_a2_is_van_noije_ernst(dim):
    hcs = 16 * (1 - al) * (1 - 2 * al**2) / (9 + 24 * dim + (8 * dim - 41) * al + 30 * al**2 * (1 - al))
    wn = 16 * (1 - al) * (1 - 2 * al**2) / (73 + 56 * dim - 3 * al * (35 + 8 * dim) + 30 * (1 - al) * al**2)
    assert sp.simplify(ng.hcs_a2(dim) - hcs) == 0
    assert sp.simplify(ng.white_noise_a2(dim) - wn) == 0
    zeta = ng.host_rates()["zeta"].subs(d, dim)
    zeta_g = sp.sqrt(2) * sp.pi ** sp.Rational(dim - 1, 2) / (dim * sp.gamma(sp.Rational(dim, 2))) * (1 - al**2)
    assert sp.simplify(zeta - zeta_g * (1 + sp.Rational(3, 16) * ng.a2)) == 0


POINTS = [(3.0, 1.5, 0.8, 0.7), (0.2, 0.6, 1.4, 0.4)]  # (mu, omega, tau0, alpha0)


def _S2(c2):
    return c2**2 / 2 - 5 * c2 / 2 + 15 / 8


@pytest.mark.parametrize("mu,omega,tau0,alpha0", POINTS)
def test_tracer_rates_against_quadrature(mu, omega, tau0, alpha0):
    spc = Species(mu=mu, omega=omega, tau0=tau0, alpha0=alpha0)
    weights = {1: lambda V1, V2: 1.0, ng.a2_0: lambda V1, V2: _S2(mu * _dot(V1, V1) / (2 * tau0)),
               ng.a2: lambda V1, V2: _S2(_dot(V2, V2) / 2)}
    tests = {"zeta0": (lambda V1, V1p: mu * (_dot(V1p, V1p) - _dot(V1, V1)), -1 / (3 * tau0)),
             "C40": (lambda V1, V1p: _dot(V1p, V1p) ** 2 - _dot(V1, V1) ** 2, 1 / (15 * (tau0 / mu) ** 2))}
    sub = {collision.M: 1 / (1 + sp.Float(mu)), collision.beta: mu / tau0, collision.alpha0: alpha0,
           collision.chi0: 1, collision.sbar: (1 + omega) / 2, d: 3}
    for key, (psi, scale) in tests.items():
        closed = sp.expand(ng.tracer_rates()[key].subs(sub))
        for w, weight in weights.items():
            quad = scale * maxwellian_moment(lambda V1, V2, V1p, s: weight(V1, V2) * psi(V1, V1p), spc,
                                             n_rad=48) / math.sqrt(2)
            coeff = closed.subs({ng.a2: 0, ng.a2_0: 0}) if w == 1 else closed.coeff(w)
            assert float(coeff) == pytest.approx(quad, rel=1e-11, abs=1e-13), (key, w)


def test_tracer_rates_limits():
    t, h = ng.tracer_rates(), ng.host_rates()
    gauss = t["zeta0"].subs({ng.a2: 0, ng.a2_0: 0})
    assert sp.simplify((gauss - collision.frequencies()["zeta0"]).subs(d, 3)) == 0
    same = {collision.M: sp.Rational(1, 2), collision.beta: 1, collision.alpha0: al, ng.a2_0: ng.a2,
            collision.chi0: 1, collision.sbar: 1}
    for dim in (2, 3):
        assert sp.simplify((t["zeta0"].subs(same) - h["zeta"]).subs(d, dim)) == 0
        assert sp.simplify((t["C40"].subs(same) - h["C4"]).subs(d, dim)) == 0


def test_steady_state_limits():
    base = dict(phi=0.2, tex=1.0)
    elastic = reference(dict(mu=8.0, omega=2.0, alpha=1.0, alpha0=1.0, **base))["sonine"]
    for k, v in (("theta", 1), ("tau0", 1), ("a2", 0), ("a2_0", 0)):
        assert abs(elastic[k] - v) < mp.mpf("1e-25"), k
    equal = reference(dict(mu=1.0, omega=1.0, alpha=0.5, alpha0=0.5, **base))
    s = equal["sonine"]
    assert abs(s["tau0"] - 1) < mp.mpf("1e-25") and abs(s["a2_0"] - s["a2"]) < mp.mpf("1e-25")
    # the bath's drag adds 4 gamma* to the a2 equation's rate: a2 between 0 and its
    # white-noise value (the same sign, 1 - 2 alpha^2 > 0 at alpha = 0.5)
    assert 0 < s["a2"] < float(ng.white_noise_a2(3).subs(al, sp.Rational(1, 2)))


@pytest.mark.parametrize("mu,omega,tau0,alpha0", POINTS)
def test_nu1_with_a2_against_quadrature(mu, omega, tau0, alpha0):
    spc = Species(mu=mu, omega=omega, tau0=tau0, alpha0=alpha0)
    sub = {collision.M: 1 / (1 + sp.Float(mu)), collision.beta: mu / tau0, collision.alpha0: alpha0,
           collision.chi0: 1, collision.sbar: (1 + omega) / 2, d: 3}
    closed = sp.expand(ng.nu1_rate().subs(sub))
    psi = lambda V1, V1p: mu * _dot(V1, V1p - V1)  # noqa: E731  the V-moment of f0M V (b3)
    for w, weight in ((1, lambda V2: 1.0), (ng.a2, lambda V2: _S2(_dot(V2, V2) / 2))):
        quad = -maxwellian_moment(lambda V1, V2, V1p, s: weight(V2) * psi(V1, V1p), spc, n_rad=48) / (
            3 * tau0 * math.sqrt(2))
        coeff = closed.subs(ng.a2, 0) if w == 1 else closed.coeff(w)
        assert float(coeff) == pytest.approx(quad, rel=1e-11, abs=1e-13)
    assert sp.simplify((ng.nu1_rate().subs(ng.a2, 0) - collision.frequencies()["nu1"]).subs(d, 3)) == 0


def test_bilinear_cooling_rate_is_brilliantov_poeschel():
    """With the product a2^2 S2(c1) S2(c2) kept, the grains' cooling rate in d = 3 is
    zeta*(a2 = 0) (1 + 3 a2/16 + 9 a2^2/1024) (Brilliantov & Poeschel, Kinetic Theory of
    Granular Gases, 2004; the linear part is van Noije & Ernst's)."""
    z = ng.host_rates(bilinear=True, dim=3)["zeta"]
    z0 = z.coeff(ng.a2, 0)
    assert sp.simplify(z.coeff(ng.a2, 1) / z0 - sp.Rational(3, 16)) == 0
    assert sp.simplify(z.coeff(ng.a2, 2) / z0 - sp.Rational(9, 1024)) == 0


def test_the_time_dependent_balances_rest_on_the_steady_equations():
    """The derived relaxation balances (``steady_residuals(3)["rates"]``) against the steady
    residuals, exact identities: d theta/ds = -theta r_theta, d a2/ds = r_a2 + 2 a2 r_theta
    (the energy balance inside the cumulant's), and the tracer's alike, so their zeros are
    the four-equation state the runtime solves; checked at a rational point (the tracer's
    balance has 36000 operations expanded, too many for a symbolic simplify in the suite)."""
    m = ng.steady_residuals(3)
    th, a2, t0, b0 = m["unknowns"]
    r = m["rates"]
    point = dict(zip(m["unknowns"] + m["params"], [sp.Rational(4, 5), sp.Rational(3, 100), sp.Rational(11, 10),
                                                    sp.Rational(-1, 50), sp.Rational(7, 3), sp.Rational(3, 5),
                                                    sp.Rational(4, 5), sp.Rational(3, 2), sp.Rational(2, 3),
                                                    sp.Rational(5, 4), sp.Rational(6, 5), sp.Rational(3, 2)]))
    assert sp.simplify(r["theta"] + th * m["theta"]) == 0
    assert sp.simplify(r["a2"] - m["a2"] - 2 * a2 * m["theta"]) == 0
    for got, want in ((r["tau0"], t0 * (m["theta"] - m["tau0"] / t0)),
                      (r["a2_0"], m["a2_0"] + 2 * b0 * m["tau0"] / t0)):
        diff = (got - want).xreplace(point).evalf(40)
        assert abs(diff) < 1e-35 * (1 + abs(want.xreplace(point).evalf(40))), diff
    assert not any(e.has(sp.Symbol("T")) for e in r.values())
    # nothing but the unknowns and parameters: a stray symbol (the mass m, which cancels, was one)
    # stays a sympy Symbol when lambdified, and every call turns symbolic
    for k, e in r.items():
        assert e.free_symbols <= set(m["unknowns"] + m["params"]), (k, e.free_symbols)
