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


def test_continued_curve_is_the_curve_searched_at_that_order():
    """continue_curve (secant from the second-order zeros) against marginal_curve searching
    the whole grid at order 3, Fig. 17's plane: every valid zero of the search is found, to
    1e-12 in m0/m (both converge to rounding), and everything continued is a zero the search
    finds too.  Invalid zeros hugging a pole may be lost by the continuation (documented)."""
    from sonine_gen.runtime.segregate import continue_curve

    kw = dict(alpha=0.7, alpha0=0.7, phi=0.2, tex=0.1, g=-1.0, n_mu=40)
    two = sonine_gen.marginal_curve([2.0, 3.0], order=2, **kw)
    searched = sonine_gen.marginal_curve([2.0, 3.0], order=3, **kw)
    cont = continue_curve(two, 3)
    assert cont.params["order"] == 3 and searched.zeros[:, 4].sum() >= 2
    def near(row, rows):
        same = rows[rows[:, 1] == row[1], 2]
        return len(same) and np.min(np.abs(same / row[2] - 1)) < 1e-12
    assert all(near(z, cont.zeros) for z in searched.zeros if z[4])
    assert all(near(z, searched.zeros) for z in cont.zeros)
    with pytest.raises(ValueError, match="order"):
        continue_curve(two, 2)
    # the dry reference (no gas phase): from its second order (searched) to the third; every
    # valid zero is kept and is a zero of segregation(reference="dry", order=3)
    kw_dry = dict(alpha=0.7, alpha0=0.7, phi=0.2, g=-1.0, reference="dry")
    dry2 = sonine_gen.marginal_curve([2.0, 3.0], order=2, n_mu=40, **kw_dry)
    dry3 = continue_curve(dry2, 3)
    assert dry3.params["reference"] == "dry" and dry3.zeros[:, 4].sum() == dry2.zeros[:, 4].sum() >= 2
    seg = sonine_gen.segregation(dry3.zeros[:, 2], dry3.zeros[:, 1], order=3, **{k: v for k, v in kw_dry.items()
                                                                                 if k != "reference"},
                                 reference="dry")
    assert np.all(np.abs(seg["Lambda_3"]) < 1e-9 * np.abs(seg["Lambda_1"]))
    with pytest.raises(ValueError, match="order"):
        continue_curve(dry2, 13)


def test_elastic_d_over_d0_does_not_depend_on_the_order():
    """alpha = alpha0 = 1: the grad-n source of the D* equation is a state factor times that of
    D0* (Phi = 0), so D*/D0* is the same at every order and the |g*| -> oo boundary
    D0* + D* = 0 of Fig. 15 does not move with the order (docs/convergence.md); with
    alpha0 != 1 it does."""
    kw = dict(mu=np.array([0.3, 3.0, 20.0]), omega=np.array([0.8, 1.7, 3.5]), phi=0.2, tex=0.1, order=4)
    e = sonine_gen.evaluate(alpha=1.0, alpha0=1.0, **kw)
    ratios = np.array([e[f"D_{n}"] / e[f"D0_{n}"] for n in range(1, 5)])
    assert np.max(np.abs(ratios / ratios[0] - 1)) < 1e-12
    i = sonine_gen.evaluate(alpha=1.0, alpha0=0.8, **kw)
    assert np.min(np.abs(i["D_1"] / i["D0_1"] / (i["D_4"] / i["D0_4"]) - 1)) > 1e-6  # 6e-6 at m0/m = 20
