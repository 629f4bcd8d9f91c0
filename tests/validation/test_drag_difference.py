"""D_U* near mechanically equivalent particles (issue 14's new rewrite): gamma0* - gamma* is
formed from exact differences of the inputs, so D_U* is accurate relative to itself, not only
to its terms.  Before the rewrite: 2.5e-10 at 1 - alpha = 1e-10, mu = 1 + 1e-6, omega = 1."""

import mpmath as mp
import numpy as np
import pytest

import sonine_gen
from sonine_gen.validation.reference import reference

POINTS = [dict(mu=1 + 1e-6, omega=1.0, alpha=1 - 1e-10, alpha0=1 - 1e-10, phi=0.1, tex=1.0),
          dict(mu=1.0, omega=1 + 1e-7, alpha=0.9, alpha0=0.9, phi=0.3, tex=0.5),
          dict(mu=1 - 1e-9, omega=1 + 1e-9, alpha=0.8, alpha0=0.7, phi=0.05, tex=2.0),
          dict(mu=1 + 1e-12, omega=1.0, alpha=0.95, alpha0=0.95, phi=0.2, tex=0.1)]


@pytest.mark.parametrize("p", POINTS, ids=lambda p: f"mu-1={p['mu'] - 1:.0e},omega-1={p['omega'] - 1:.0e}")
def test_du_relative_to_itself_near_equivalence(p):
    got = sonine_gen.evaluate(**p)
    ref = reference(**p, dps=50)
    for k in ("DU_1", "DU_2"):
        # a few roundings of O(1) factors times an exactly formed small difference
        assert abs(mp.mpf(float(got[k])) / ref[k] - 1) < 2e-15, k


def test_higher_orders_take_the_same_ratio():
    p = POINTS[0]
    got = sonine_gen.evaluate(**p, order=3)
    np.testing.assert_allclose(got["DU_3"] / got["D0_3"], got["DU_1"] / got["D0_1"], rtol=4e-16)
