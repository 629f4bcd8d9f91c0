"""Collision frequencies, zeta0 and K0 moments against quadratures of their definitions.

``sonine_gen.validation.quadrature`` evaluates the defining integrals b3-b5, b11-b13, 2.25 and the
K0 moments of b7b, b14 (and of K0[f] in b21, b22.2) with product Gauss rules that are
exact for the polynomial test functions, so its error is rounding only (about 1e-14);
the tolerance 1e-11 is far below any misprint (the one found, c10, is an O(1) change).
Parameter points are strongly unequal in mass, size, temperature and restitution.
"""

import math

import pytest

from sonine_gen.validation.quadrature import Species, _dot, collision_frequencies, maxwellian_moment

import _printed as _p
from _model import general, numeric_chain

POINTS = [  # (mu, omega, tau0, alpha0)
    (0.05, 0.3, 0.4, 0.35),
    (20.0, 4.0, 3.0, 0.5),
    (4.0, 2.0, 1.3, 0.7),
    (0.5, 2.5, 0.8, 0.95),
]
RTOL = 1e-11
RULE = dict(n_rad=48)


@pytest.fixture(scope="module", params=POINTS, ids=lambda p: "mu=%g,omega=%g,tau0=%g,alpha0=%g" % p)
def point(request):
    mu, omega, tau0, alpha0 = request.param
    quad = collision_frequencies(Species(mu, omega, tau0, alpha0), n_density=1.0, **RULE)
    return request.param, quad


def _model_values(mu, omega, tau0, alpha0, extra=None):
    values = {"mu": mu, "omega": omega, "tau0": tau0, "tau0_m1": tau0 - 1, "alpha0": alpha0, "chi0": 1.0}
    values |= extra or {}
    keys = ["nu1", "nu2", "nu3", "nu4", "nu5", "nu6", "zeta0"]
    return numeric_chain(general(), values, keys)


@pytest.mark.parametrize("key", ["nu1", "nu2", "nu3", "nu4", "nu5", "nu6", "zeta0"])
def test_model_against_quadrature(point, key):
    (mu, omega, tau0, alpha0), quad = point
    model = _model_values(mu, omega, tau0, alpha0)
    assert model[key] == pytest.approx(quad[key], rel=RTOL, abs=1e-13)


def test_c10_as_printed_fails(point):
    """c10 prints lambda (the drag parameter of 2.20) where xi = M0 (1 - 1/tau0) belongs.
    A collision integral cannot depend on the bath, and indeed with lambda != xi the nu6 of
    c6 misses the quadrature of b13 by far more than its error (erratum E1); with xi it
    agrees."""
    (mu, omega, tau0, alpha0), quad = point
    sub = {_p.M: 1 / (1 + mu), _p.beta: mu / tau0, _p.alpha0: alpha0, _p.chi0: 1, _p.sbar: (1 + omega) / 2, _p.d: 3}
    assert float(_p.appendix_c()["nu6"].subs(sub)) == pytest.approx(quad["nu6"], rel=RTOL)
    for lam in (0.1, 1.0, 10.0):
        printed = float(_p.appendix_c(_p.lam_c10)["nu6"].subs(sub | {_p.lam_c10: lam}))
        assert abs(printed - quad["nu6"]) > 1e-4 * abs(quad["nu6"])


def test_k0_moments_b7b_b14(point):
    (mu, omega, tau0, alpha0), quad = point
    d = 3
    M, M0 = 1 / (1 + mu), mu / (1 + mu)
    phi = math.pi / 6  # n sigma^3 = 1 in 2.9
    # b7b, with the factor T (= 1 here) that the print drops
    b7b = 2 ** (d - 1) * d * ((1 + omega) / 2) ** d * phi * M0 * (1 + alpha0)
    b14 = d / 4 * M0 * (1 + omega) ** d * phi * (1 + alpha0) * (
        M * tau0 / M0 * ((d + 2) * (M0**2 - 1) + (2 * d - 5 - 9 * alpha0) * M0 * M
                         + (d - 1 + 3 * alpha0 + 6 * alpha0**2) * M**2) + 6 * M**2 * (1 + alpha0) ** 2)
    assert quad["K_V"] == pytest.approx(b7b, rel=RTOL)
    assert quad["K_S0"] == pytest.approx(b14, rel=RTOL)


def test_k0_moments_of_chemical_potential_terms(point):
    """The K0[f] moments behind the mu0 terms of b21/b22.1 and b22.2."""
    (mu, omega, tau0, alpha0), _ = point
    d, m0, T0 = 3, mu, tau0
    sp_ = Species(mu, omega, tau0, alpha0)
    phi = math.pi / 6
    M, M0 = 1 / (1 + mu), mu / (1 + mu)
    b = mu / tau0
    S0 = lambda V: (0.5 * m0 * _dot(V, V) - 0.5 * (d + 2) * T0)[:, None] * V  # noqa: E731
    KV = maxwellian_moment(lambda V1, V2, V1p, s: m0 * _dot(s, V1 - V1p), sp_, kind="K", **RULE)
    KS = maxwellian_moment(lambda V1, V2, V1p, s: _dot(s, S0(V1) - S0(V1p)), sp_, kind="K", **RULE)
    # reduced first-row (V) and second-row (S0) moments of -(1+omega)^-d/chi0 K0[f]
    y1 = (1 + omega) ** -d * KV / d
    y2 = 2 / (d * (d + 2)) * m0 / T0**3 * (1 + omega) ** -d * KS
    y1_printed = 0.5 * M0 * phi * (1 + alpha0) * (1 + b) / b
    y2_printed = 1 / (2 * (d + 2)) * M**2 / M0 * phi * (1 + alpha0) * (
        ((d + 8) * M0**2 + (7 + 2 * d - 9 * alpha0) * M0 * M + (2 + d + 3 * alpha0**2 - 3 * alpha0) * M**2) * b
        + 3 * M**2 * (1 + alpha0) ** 2 * b**3
        + ((d + 2) * M0**2 + (2 * d - 5 - 9 * alpha0) * M0 * M + (d - 1 + 3 * alpha0 + 6 * alpha0**2) * M**2) * b**2
        - (d + 2) * b * (1 + b))
    assert y1 == pytest.approx(y1_printed, rel=RTOL)
    assert y2 == pytest.approx(y2_printed, rel=RTOL, abs=1e-13)


def test_quadrature_normalisation():
    """Sanity of the rule itself: with unit integrand it gives the collision rate per unit
    densities, int dsigma Theta(s.g)(s.g) = pi |g| (d = 3, sbar = 1), so pi <|g|> with the
    mean relative speed <|g|> = sqrt(8 T/(pi m_red)), m_red = 1/2 for equal unit masses."""
    sp_ = Species(1.0, 1.0, 1.0, 1.0)
    val = maxwellian_moment(lambda V1, V2, V1p, s: 1.0 + 0 * V1[:, 0], sp_, **RULE)
    mean_g = math.sqrt(8 * 1.0 / (math.pi * 0.5))
    assert val == pytest.approx(math.pi * mean_g, rel=1e-13)


def test_quadrature_error_bar():
    """The stated error bar of the quadrature: refining every rule (Hermite 7 -> 9 nodes,
    radial 48 -> 64, polar 12 -> 16, azimuth 16 -> 24) changes no moment by more than
    1e-13 relative, so the rule is converged to rounding and RTOL = 1e-11 is conservative."""
    sp_ = Species(0.05, 0.3, 0.4, 0.35)
    coarse = collision_frequencies(sp_, n_density=1.0, **RULE)
    fine = collision_frequencies(sp_, n_density=1.0, n_herm=9, n_rad=64, n_cos=16, n_az=24)
    for k in coarse:
        assert coarse[k] == pytest.approx(fine[k], rel=1e-13, abs=1e-15), k
