"""engine.parametric: the Laguerre collision matrices with beta = mu/tau0 and q = M(1 + alpha0)
free, against the exact engine at numeric parameters (laguerre_collision_matrix, which
integrates at fixed rationals), at 40 digits, and in float64 from beta = 1e-4 to 1e4."""

import mpmath as mp
import numpy as np
import pytest
import sympy as sp

from sonine_gen.engine import parametric
from sonine_gen.engine.moments import laguerre_collision_matrix

N = 8  # the highest order of the generated tables issue 16 asks for
POINTS = [(sp.Rational(3, 7), sp.Rational(5, 4)), (sp.Rational(1, 10**4), sp.Integer(1)), (sp.Integer(10**4), sp.Integer(1))]


@pytest.fixture(scope="module", params=["tracer", "host"])
def tables(request):
    return request.param, parametric.collision_tables(N, perturbed=request.param)


def _exact(entry, beta):
    """{p: mpf} of one element at a rational beta, from the exact coefficients."""
    b = mp.mpf(beta.p) / beta.q
    k2, K = b / (1 + b), 1 / (1 + b)
    return {p: mp.sqrt(mp.pi / 2) * k2 ** (mp.mpf(3) / 2 - a) * K ** (-bb)
            * sum(mp.mpf(c.numerator) / c.denominator * k2**i for i, c in enumerate(cs))
            for p, (cs, _, a, bb) in entry.items()}


def test_closed_forms_are_the_exact_engine(tables):
    perturbed, tab = tables
    with mp.workdps(40):
        for mu, tau0 in POINTS:
            ref = laguerre_collision_matrix(N, mu, tau0, None, perturbed=perturbed)
            for (k, l_), entry in tab.items():
                got = _exact(entry, mu / tau0)
                assert set(got) <= set(ref[k][l_]) | {p for p, v in got.items() if v == 0}
                scale = max(abs(v) for v in ref[k][l_].values())
                for p, v in ref[k][l_].items():
                    assert abs(got.get(p, 0) - v) < mp.mpf(10) ** -30 * scale, (perturbed, k, l_, p, mu)


def test_float64_keeps_the_digits_at_extreme_mass_ratios(tables):
    """With the roots at k2 = 0, 1 divided out, K = 1/(1 + beta) computed directly and P
    expanded in the smaller of k2, K, the float64 elements from beta = 1e-4 to 1e4 (and on
    both sides of the switch at 1) are within 2e-15 (about 10 rounding units; 6.6e-16 seen)
    of the 40-digit values, relative to the sum of the absolute q-power terms."""
    perturbed, tab = tables
    for beta in (sp.Rational(1, 10**4), sp.Rational(9, 10), sp.Integer(1), sp.Rational(11, 10), sp.Integer(10**4)):
        q = 1.7 / (1 + float(beta))  # alpha0 = 0.7 at tau0 = 1
        with mp.workdps(40):
            for entry in tab.values():
                ex = _exact(entry, beta)
                qm = mp.mpf(q)
                val = sum(qm**p * v for p, v in ex.items())
                scale = sum(abs(qm**p * v) for p, v in ex.items())
                if scale:
                    assert abs(parametric.evaluate(entry, float(beta), q) - val) <= 2e-15 * scale, (perturbed, beta)


def test_bad_perturbation_is_refused():
    with pytest.raises(ValueError, match="perturbed"):
        parametric.collision_tables(2, perturbed="both")
