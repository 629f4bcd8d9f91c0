"""The generated tracer collision tables against the classical bracket integrals of Chapman &
Cowling written as exact finite sums (Lindenfeld-Shizgal type, validation.bracket_sums), an
independent route to every element of J and Jh at elastic collisions and equal temperatures;
and the float64 behaviour of those sums that docs/nth_order_scenes.md reports."""

from fractions import Fraction

import numpy as np
import pytest

from sonine_gen.generated import _orders
from sonine_gen.generated import tracer_orders_tables_d3 as tables
from sonine_gen.validation import bracket_sums as bs

N = 8


def test_lowest_brackets_are_chapman_cowlings():
    """[C1, C1]'_12 = 8 M2 Omega(1,1) and [C1, C2]''_12 = -8 (M1 M2)^(1/2) Omega(1,1)
    (Chapman & Cowling 9.81), and [S1 C1, S1 C1]' of the same book's 9.82 at M1 = 1/4."""
    M1, M2 = Fraction(1, 4), Fraction(3, 4)
    O = bs.omega_hs
    assert bs.partial(0, 0, M1, M2) == 8 * M2 * O(1, 1)
    s, mono = bs.cross(0, 0, M1, M2)
    assert s * mono == -8 * O(1, 1)  # times (M1 M2)^(1/2)
    # 9.82: [S1 C1, S1 C1]' = 8 M2 [(5/4)(6 M1^2 + 5 M2^2) O11 - 5 M2^2 O12 + M2^2 O13 + 2 M1 M2 O22]
    want = 8 * M2 * (Fraction(5, 4) * (6 * M1**2 + 5 * M2**2) * O(1, 1) - 5 * M2**2 * O(1, 2) + M2**2 * O(1, 3)
                     + 2 * M1 * M2 * O(2, 2))
    assert bs.partial(1, 1, M1, M2) == want


@pytest.mark.parametrize("mu", [Fraction(1, 10**4), Fraction(1, 3), Fraction(1), Fraction(4), Fraction(10**4)])
def test_tables_are_the_bracket_sums(mu):
    """Every element of J and Jh at order 8 (tables at alpha0 = 1, tau0 = 1) is the exact sum in
    the tables' units, within 1e-14 of the scales of docs/nth_order_scenes.md: sqrt|J_kk J_ll|
    for J, the row maximum for Jh (the tables' float64 error; <= 1e-15 seen for J at 11 mass
    ratios, python -m benchmarks.bracket_sums)."""
    M1, M2 = mu / (1 + mu), 1 / (1 + mu)
    m = np.array([float(mu)])
    mom = _orders.moments(tables, ("J", "Jh"), N, m, np.ones(1), np.ones(1))
    u, uh = bs.in_table_units(float(mu))
    exact = np.array([[float(bs.partial(p, q, M1, M2)) for q in range(N)] for p in range(N)])
    cross = np.array([[bs.cross(p, q, float(M1), float(M2), as_float=True) for q in range(N)] for p in range(N)])
    diag_scale = np.sqrt(np.abs(np.outer(np.diag(exact), np.diag(exact))))
    row_scale = np.abs(cross).max(axis=1, keepdims=True)
    assert np.max(np.abs(mom["J"][0] / u - exact) / diag_scale) < 1e-14
    assert np.max(np.abs(mom["Jh"][0] / uh - cross) / row_scale) < 1e-14


def test_float64_sums_lose_digits_the_merged_polynomial_does_not():
    """At m0/m = 1e-3, order 8: the sums run term by term in float64 are off by more than 1e-10
    of the diagonal scale (1.8e-8 measured), the same sums merged exactly into one polynomial
    per element by less than 1e-14 (1.3e-15)."""
    mu = Fraction(1, 1000)
    M1, M2 = mu / (1 + mu), 1 / (1 + mu)
    exact = [[bs.partial(p, q, M1, M2) for q in range(N)] for p in range(N)]
    diag = np.array([float(exact[k][k]) for k in range(N)])
    scale = np.sqrt(np.abs(np.outer(diag, diag)))
    raw = np.array([[bs.partial(p, q, float(M1), float(M2), as_float=True) for q in range(N)] for p in range(N)])
    from benchmarks.bracket_sums import merged, merged_eval

    monos, C = merged(N)
    poly = merged_eval(monos, C, np.array([float(mu)]))[0].reshape(N, N)

    def err(M):
        return max(float(abs(Fraction(float(M[p, q])) - exact[p][q])) / scale[p, q] for p in range(N) for q in range(N))

    assert err(raw) > 1e-10
    assert err(poly) < 1e-14
