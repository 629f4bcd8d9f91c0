"""The generated N-th Sonine scenes (generated/*_orders_d3.py, issue 16) through evaluate(order=N):
every output at every order N <= 8 against the 40-digit exact engine at the hard corners,
orders 1 and 2 against the closed forms, the quadrature path against the generated one, the
pruned scenes against the full one, and the order checks."""

import warnings

import numpy as np
import pytest

import sonine_gen
from sonine_gen.generated import d0_orders_d3, host_d3, lambda_orders_d3, state_d3, tracer_d3, tracer_orders_d3
from sonine_gen.runtime import higher_order, host
from sonine_gen.runtime.evaluate import GENERATED_ORDER, segregation_factors
from sonine_gen.validation.orders_accuracy import CORNERS, corner_errors

N = GENERATED_ORDER


@pytest.mark.parametrize("name", list(CORNERS))
def test_every_order_is_the_exact_engine_at_the_corners(name):
    """Every output at every generated order 1..N within 1e-12 of the 40-digit engine, in the
    measures of validation.orders_accuracy (relative to the term sizes where a coefficient changes
    sign), from the numpy scenes and from their compiled C version (one reference for both);
    <= 6.1e-15 seen for either (python -m sonine_gen.validation.orders_accuracy)."""
    for method in ("auto", "compiled"):
        err = corner_errors(CORNERS[name], N, method)
        for k, v in err.items():
            assert max(v) < 1e-12, (name, method, k, v)


@pytest.mark.parametrize("name", ["light", "generic", "equivalent"])
def test_orders_1_and_2_are_the_closed_forms(name):
    """The N-th order scene at n = 1, 2 (Laguerre basis, batched solves) against the
    generated first- and second-Sonine formulas of tracer_d3 (the paper's V, S0 systems)."""
    p = CORNERS[name]
    s = state_d3.evaluate(**p)
    vec = host.solve_orders((2,), alpha=np.float64(p["alpha"]), **{k: host_d3.evaluate(
        alpha=p["alpha"], phi=p["phi"], tex=p["tex"])[k] for k in host.STATE_KEYS})
    r = tracer_orders_d3.evaluate(**{k: p[k] for k in ("mu", "omega", "alpha0", "phi")},
                                  **{k: s[k] for k in higher_order.STATE_KEYS}, host=vec, order=2)
    g = tracer_d3.evaluate(**p)
    scale_T = abs(s["tau0"] + s["theta"] * s["Delta_theta0"]) + p["mu"] * s["pstar"]
    for n in (1, 2):
        assert abs(r[f"D0_{n}"] / g[f"D0_{n}"] - 1) < 1e-13
        assert abs(r[f"DT_{n}"] - g[f"DT_{n}"]) < 1e-13 * scale_T
        assert abs(r[f"D_{n}"] - g[f"D_{n}"]) < 1e-12 * (abs(g[f"D_{n}"]) + abs(s["Phi"] * g[f"DT_{n}"]))


def test_quadrature_path_agrees_with_the_generated_one():
    """The independent path (per-point quadrature of the matrix elements, its own assembly in
    higher_order.transport_from_moments) at order 6 on a small random batch, including the
    dilute and dry scenes."""
    rng = np.random.default_rng(16)
    n = 3
    args = dict(mu=10 ** rng.uniform(-2, 2, n), omega=10 ** rng.uniform(-0.3, 0.3, n), alpha=rng.uniform(0.5, 1, n),
                alpha0=rng.uniform(0.5, 1, n))
    for fn, extra in ((sonine_gen.evaluate, dict(phi=rng.uniform(0.05, 0.4, n), tex=10 ** rng.uniform(-1, 1, n))),
                      (sonine_gen.evaluate_dry, dict(phi=rng.uniform(0.05, 0.4, n)))):
        g = fn(**args, **extra, order=6)
        q = fn(**args, **extra, order=6, method="quadrature")
        assert set(g) == set(q)
        for k in q:
            if k.split("_")[0] in ("D0", "DU", "rateT", "detT"):
                assert np.allclose(g[k], q[k], rtol=1e-11, atol=0), k


def test_pruned_scenes_are_the_full_one():
    """The D0*-only and Lambda-only scenes give the full scene's numbers."""
    p = {k: np.array([v, v * 0.9]) if k in ("mu", "phi") else v for k, v in CORNERS["generic"].items()}
    s = state_d3.evaluate(**p)
    hs = host_d3.evaluate(alpha=p["alpha"], phi=p["phi"], tex=p["tex"])
    vec = host.solve_orders(range(2, N + 1), alpha=np.broadcast_to(p["alpha"], (2,)), **{k: hs[k] for k in host.STATE_KEYS})
    st = {k: s[k] for k in higher_order.STATE_KEYS}
    full = tracer_orders_d3.evaluate(**{k: p[k] for k in ("mu", "omega", "alpha0", "phi")}, **st, host=vec, order=N)
    d0 = d0_orders_d3.evaluate(mu=p["mu"], omega=p["omega"], alpha0=p["alpha0"], **{k: s[k] for k in (
        "tau0", "theta", "gamma0", "chi0", "zeta")}, order=N)
    lam = lambda_orders_d3.evaluate(**{k: p[k] for k in ("mu", "omega", "alpha0", "phi")}, **st, host=vec, order=N)
    assert set(lam) == {f"{k}_{N}" for k in ("Lambda", "Lambda_g", "D0", "DT", "D", "detT", "rateT")}
    for k, v in {**d0, **lam}.items():
        assert np.allclose(v, full[k], rtol=1e-14, atol=0), k
    lam_ref = segregation_factors(full[f"DT_{N}"], full[f"D0_{N}"], full[f"D_{N}"], s["pstar"], s["xi"])
    assert np.allclose(lam[f"Lambda_{N}"], lam_ref[0], rtol=1e-14)


def test_shapes_broadcast_like_numpy():
    out = sonine_gen.evaluate(mu=np.array([[0.5], [2.0]]), omega=1.2, alpha=0.9, alpha0=np.array([0.7, 0.8, 0.95]),
                              phi=0.2, tex=1.0, order=4)
    assert out["DT_4"].shape == (2, 3) and np.isfinite(out["Lambda_4"]).all()
    one = sonine_gen.evaluate(mu=2.0, omega=1.2, alpha=0.9, alpha0=0.8, phi=0.2, tex=1.0, order=4)
    assert abs(out["DT_4"][1, 1] / one["DT_4"] - 1) < 1e-14


@pytest.mark.parametrize("order", [0, N + 1, 2.0, True])
def test_generated_orders_are_checked(order):
    with pytest.raises(ValueError, match=rf"order must be an integer in \[1, {N}\]"):
        d0_orders_d3.evaluate(mu=1.0, omega=1.0, alpha0=1.0, tau0=1.0, theta=1.0, gamma0=1.0, chi0=1.0, zeta=0.0,
                              order=order)


def test_evaluate_says_which_orders_are_generated():
    p = CORNERS["generic"]
    with pytest.raises(ValueError, match=rf"orders 1..{N}.*method='quadrature'"):
        sonine_gen.evaluate(**p, order=N + 1, method="generated")
    with pytest.raises(ValueError, match="method must be one of"):
        sonine_gen.evaluate(**p, order=3, method="fast")
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # no warning inside the generated range
        sonine_gen.evaluate(**p, order=N)


def test_bad_state_input_names_the_parameter():
    with pytest.raises(ValueError, match="tau0"):
        d0_orders_d3.evaluate(mu=1.0, omega=1.0, alpha0=1.0, tau0=-1.0, theta=1.0, gamma0=1.0, chi0=1.0, zeta=0.0)
    with pytest.raises(ValueError, match="host must hold"):
        lambda_orders_d3.evaluate(mu=1.0, omega=1.0, alpha0=1.0, phi=0.1, **{k: 1.0 for k in higher_order.STATE_KEYS},
                                  host={}, order=3)


def test_one_singular_point_does_not_stop_the_batch():
    """At a pole of the steady state the runtime passes infinite inputs on: that point's
    results are NaN, the others are what they are alone."""
    p = CORNERS["generic"]
    s = state_d3.evaluate(**p)
    st = {k: np.array([float(s[k])] * 2) for k in higher_order.STATE_KEYS}
    st["gamma"][1] = np.inf  # R_T not finite at the second point
    hs = host_d3.evaluate(alpha=p["alpha"], phi=p["phi"], tex=p["tex"])
    vec = host.solve_orders((4,), alpha=np.float64(p["alpha"]), **{k: hs[k] for k in host.STATE_KEYS})
    args = {k: p[k] for k in ("mu", "omega", "alpha0", "phi")}
    both = lambda_orders_d3.evaluate_unchecked(**args, **st, host=vec, order=4)
    one = lambda_orders_d3.evaluate(**args, **{k: v[0] for k, v in st.items()}, host=vec, order=4)
    assert np.isnan(both["DT_4"][1]) and np.isnan(both["rateT_4"][1])
    for k, v in one.items():
        assert abs(both[k][0] - v) <= 1e-14 * abs(v), k
