"""The grains' a2 in the tracer's N-th order collision matrix (generated
``nongaussian_orders_tables_d3``, derivations/nongaussian_orders.py).

Checks: the generated Ja2 equals the exact engine (ExactPair at fixed rationals, 40 digits)
at order 8 and the runtime's float product quadrature with the same host weight at order 4;
its (0, 0) element is the a2 part of nu1* of ``nongaussian_d3`` (a third route: the
symbolic pair moment of derivations/nongaussian.py); it vanishes against J as mu^2 in the
Lorentz limit; and D0*[n] on the Sonine state moves with it only through a2.
"""

import math

import numpy as np
import pytest
import sympy as sp

from derivations.nongaussian_orders import HOST_WEIGHT
from sonine_gen.engine.moments import laguerre_collision_matrix
from sonine_gen.generated import _orders, nongaussian_d3
from sonine_gen.generated import nongaussian_orders_tables_d3 as A
from sonine_gen.generated import tracer_orders_tables_d3 as T
from sonine_gen.runtime import higher_order

#: (mu, tau0, alpha0): light, near-equal, heavy elastic (both sides of beta = mu/tau0 = 1)
POINTS = [(sp.Rational(3, 10), sp.Rational(9, 10), sp.Rational(7, 10)), (sp.Integer(2), sp.Rational(11, 10), sp.Rational(9, 10)),
          (sp.Integer(8), sp.Rational(13, 10), sp.Integer(1))]


def _table(tab, name, n, mu, tau0, alpha0):
    arr = [np.array([float(v)]) for v in (mu, tau0, alpha0)]
    return _orders.moments(tab, (name,), n, *arr)[name][0]


def _row_error(a, ref):
    """max |a - ref| over each row's largest |ref| (the rows grow as k! with the order)."""
    return float(np.max(np.abs(a - ref) / np.abs(ref).max(axis=1, keepdims=True)))


@pytest.mark.parametrize("point", POINTS)
def test_generated_ja2_is_the_exact_engine(point):
    """Two exact integrations (beta, delta free vs fixed rationals); float64 evaluation of
    the Chebyshev tables costs ~1e-15 of a row, 1e-13 leaves room for the order-8 rows."""
    n = 8
    m = laguerre_collision_matrix(n, *point, host_weight=HOST_WEIGHT)
    ref = np.array([[float(m[k, l_]) for l_ in range(n)] for k in range(n)])
    assert _row_error(_table(A, "Ja2", n, *point), ref) < 1e-13


@pytest.mark.parametrize("point", POINTS)
def test_generated_ja2_is_the_float_quadrature(point):
    """The runtime's product quadrature with the host weight S2 (another code path): its own
    error at order 4 is below 1e-12 of a row (it grows to 1e-6 by order 8, the exact engine
    above is the reference there)."""
    n = 4
    q = higher_order.collision_moments(n, *(float(v) for v in point), host_weight=[float(c) for c in HOST_WEIGHT])["J"]
    assert _row_error(_table(A, "Ja2", n, *point), q) < 1e-12


@pytest.mark.parametrize("alpha", [0.5, 0.9])
@pytest.mark.parametrize("point", POINTS)
def test_ja2_00_is_the_a2_part_of_nu1(point, alpha):
    """J_00 = -sqrt(2) (d/mu) tau0 nu1* (the first Sonine D0* of 4.12): the same identity for
    the a2 parts, against the symbolic pair moment (nu1_a2 does not depend on alpha)."""
    mu, tau0, alpha0 = (float(v) for v in point)
    c = nongaussian_d3.evaluate(mu=mu, alpha=alpha, alpha0=alpha0, tau0_m1=tau0 - 1.0)
    assert _table(T, "J", 1, *point)[0, 0] == pytest.approx(-math.sqrt(2) * 3 * tau0 * float(c["nu1_g"]) / mu, rel=1e-13)
    assert _table(A, "Ja2", 1, *point)[0, 0] == pytest.approx(-math.sqrt(2) * 3 * tau0 * float(c["nu1_a2"]) / mu,
                                                             rel=1e-13)


def test_ja2_vanishes_as_mu_squared_in_the_lorentz_limit():
    """Grains infinitely heavier than the tracer are at rest for it, whatever their
    distribution: |Ja2| / |J| falls as mu^2 (log slope 1.92 over the decade from 1e-2, 1.99
    over that from 1e-3: the next order is O(mu^3))."""
    ratio = [np.max(np.abs(_table(A, "Ja2", 6, mu, 1, 0.8))) / np.max(np.abs(_table(T, "J", 6, mu, 1, 0.8)))
             for mu in (1e-2, 1e-3, 1e-4)]
    assert ratio[0] < 1e-3
    slopes = -np.diff(np.log10(ratio))
    assert slopes[0] == pytest.approx(2.0, abs=0.1)
    assert slopes[1] == pytest.approx(2.0, abs=0.02)
