"""segregation(order=N) and marginal_curve(order=N): the N-th order Lambda of evaluate(order=N),
its zeros located at that order; orders 1, 2 unchanged."""

import numpy as np
import pytest

import sonine_gen

P = dict(alpha=0.9, alpha0=0.9, phi=0.1, tex=1.0)


def test_segregation_at_order_n_is_evaluate_at_order_n():
    g = -1.5
    r = sonine_gen.segregation(mu=[8.0, 0.5], omega=2.0, g=g, order=4, **P)
    e = sonine_gen.evaluate(mu=np.array([8.0, 0.5]), omega=2.0, order=4, **P)
    for n in (1, 2, 3, 4):
        lam = e[f"Lambda_{n}"] + g * e[f"Lambda_g_{n}"]
        assert np.allclose(r[f"Lambda_{n}"], lam, rtol=1e-14, atol=0)
        assert list(r[f"regime_{n}"]) == ["BNE" if v > 0 else "RBNE" for v in lam]
    two = sonine_gen.segregation(mu=[8.0, 0.5], omega=2.0, g=g, **P)
    assert set(two) == {"Lambda_1", "Lambda_2", "regime_1", "regime_2", "relax_ratio", "detT_1", "valid"}


def test_marginal_curve_at_order_3_finds_the_zero_of_lambda_3():
    """At sigma0/sigma = 2 Lambda[2] = 0 near m0/m = 4.383 (the fast path, full grid); the
    third order moves it, and what it finds is a zero of Lambda_3 of evaluate(order=3)."""
    two = sonine_gen.marginal_curve([2.0], g=0, order=2, mu_range=(4.1, 4.5), n_mu=4, iterations=52, **P)
    three = sonine_gen.marginal_curve([2.0], g=0, order=3, mu_range=(4.1, 4.5), n_mu=4, iterations=52, **P)
    (z2,), (z3,) = two.zeros, three.zeros
    assert z2[2] == pytest.approx(4.383, rel=1e-3) and z3[3] < 1e-10
    assert z3[2] != z2[2] and abs(z3[2] / z2[2] - 1) < 0.05
    e = sonine_gen.evaluate(mu=z3[2] * np.array([1 - 1e-6, 1 + 1e-6]), omega=2.0, order=3, **P)
    assert e["Lambda_3"][0] * e["Lambda_3"][1] < 0  # a sign change of Lambda_3 brackets the zero


@pytest.mark.parametrize("order", [0, 13, 2.5])
def test_bad_order_is_refused(order):
    with pytest.raises(ValueError, match="order"):
        sonine_gen.segregation(mu=8.0, omega=2.0, order=order, **P)
