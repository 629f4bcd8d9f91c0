"""Steady state: roots theta (2.18), tau0 (2.29) and the derivatives Delta_theta0, Delta_phi0.

Roots: the generated monotone Newton iterations against mpmath.findroot at 50 digits, to
1e-13 relative (the issue's bound; a root polished to rounding is good to ~1e-16).
Derivatives: the l'Hopital values derived symbolically in the model against (i) the printed
d4, d5 (exact symbolic identity), (ii) the reference's numerical l'Hopital and (iii) a
derivative-free slope of the invariant line of d1 (``reference.relaxation_slope``).
"""

import mpmath as mp
import numpy as np
import pytest
import sympy as sp

import sonine_gen
from sonine_gen.validation import reference as ref_mod
from _model import general


def test_roots_over_box(box_points):
    sub = {k: v[:600] for k, v in box_points.items()}
    got = sonine_gen.evaluate(**sub)
    for i in range(600):
        r = ref_mod.reference(**{k: float(v[i]) for k, v in sub.items()})
        for k in ("theta", "tau0"):
            assert abs(got[k][i] / float(r[k]) - 1) <= 1e-13, (k, {kk: v[i] for kk, v in sub.items()})


@pytest.mark.parametrize("one_minus_alpha", [0.0, 1e-16, 1e-14, 1e-12, 1e-10, 1e-8, 1e-6, 1e-4])
def test_roots_near_elastic(one_minus_alpha):
    a = 1.0 - one_minus_alpha
    p = dict(mu=3.0, omega=0.7, alpha=a, alpha0=a, phi=0.15, tex=0.5)
    got = sonine_gen.evaluate(**p)
    r = ref_mod.reference(**p)
    for k in ("theta", "tau0"):
        assert abs(float(got[k]) / float(r[k]) - 1) <= 1e-13
    if one_minus_alpha == 0.0:
        assert float(got["theta"]) == 1.0 and abs(float(got["tau0"]) - 1) <= 1e-15


def cardano_theta(zeta, lam):
    """The printed closed form 2.20.1-2.20.2 (complex arithmetic in the three-root case)."""
    eps = zeta / (2 * lam)
    Xi = (3 * np.sqrt(3) * np.sqrt(complex(27 * eps**4 - 4 * eps**2)) + 27 * eps**2 - 2) / 2
    c = Xi ** (1 / 3)
    return ((c + 1 / c - 1) ** 2 / (9 * eps**2)).real


def test_printed_cardano_loses_digits_where_ours_does_not():
    """2.20.1 cancels catastrophically as alpha -> 1 (error ~ 1e-16/eps); the generated
    root keeps full precision.  At 1 - alpha = 1e-9 the printed form is off by > 1e-9."""
    p = dict(mu=1.0, omega=1.0, alpha=1 - 1e-9, alpha0=1 - 1e-9, phi=0.1, tex=0.1)
    got = sonine_gen.evaluate(**p)
    exact = float(ref_mod.reference(**p)["theta"])
    ours = abs(float(got["theta"]) / exact - 1)
    printed = abs(cardano_theta(float(got["zeta"]), float(got["gamma"]) * np.sqrt(float(got["theta"]))) / exact - 1)
    assert ours <= 1e-15
    assert printed > 1e-9
    # away from the elastic limit the printed form is fine: it is a check of our root too
    q = dict(mu=1.0, omega=1.0, alpha=0.5, alpha0=0.5, phi=0.1, tex=3.0)
    g = sonine_gen.evaluate(**q)
    lam = float(g["gamma"]) * np.sqrt(float(g["theta"]))
    assert cardano_theta(float(g["zeta"]), lam) == pytest.approx(float(g["theta"]), rel=1e-12)


def _sym(name):
    for s in general().steps:
        if s.name.name == name:
            return s
    raise KeyError(name)


def test_delta_theta_equals_printed_d4():
    ns = general()
    S = ns.symbols
    th, t0 = sp.Symbol("theta", positive=True), sp.Symbol("tau0", positive=True)
    g, g0 = S["lambda_"] / sp.sqrt(th), S["lambda0"] / sp.sqrt(th)
    z0, bz0 = S["zeta0"], S["beta_dzeta0"]
    d4 = (g0 / th * (3 / th - t0) - g * t0 / th * (3 / th - 1)) / (g * (3 / th - 1) - 2 * g0 - z0 + bz0)
    assert sp.simplify(_sym("Delta_theta0").expr - d4) == 0


def test_phi_delta_phi_equals_printed_d5():
    S = general().symbols
    th, t0 = sp.Symbol("theta", positive=True), sp.Symbol("tau0", positive=True)
    lam, lam0 = S["lambda_"], S["lambda0"]
    g0 = lam0 / sp.sqrt(th)
    phi_dlam, phi_dlam0 = lam * S["phi_dlnlam"], lam0 * S["phi_dlnlam0"]
    d5 = ((S["zeta"] * S["phi_dlnchi"] - 2 * phi_dlam / sp.sqrt(th) * (1 / th - 1)) * (th * S["Delta_theta0"] + t0)
          + 2 * phi_dlam0 / sp.sqrt(th) * (1 / th - t0) - t0 * S["zeta0"] * S["phi_dlnchi0"]) / (
        2 * g0 + S["zeta0"] - S["beta_dzeta0"])  # phi times d5
    assert sp.simplify(_sym("phi_Delta_phi0").expr - d5) == 0


POINTS = [
    dict(mu=4, omega=2, alpha=0.8, alpha0=0.8, phi=0.1, tex=0.1),
    dict(mu=0.05, omega=0.4, alpha=0.5, alpha0=0.9, phi=0.3, tex=2.0),
    dict(mu=30, omega=3, alpha=0.95, alpha0=0.4, phi=0.02, tex=0.01),
    dict(mu=0.5, omega=0.5 ** (1 / 3), alpha=0.9, alpha0=0.6, phi=0.2, tex=1.0),
]


@pytest.mark.parametrize("p", POINTS)
def test_delta_theta_against_derivative_free_slope(p):
    """Delta_theta0 as the slope of the invariant line of d1 (no derivatives, no l'Hopital)
    equals the numerical l'Hopital value of the reference to 1e-15 relative, and the model's
    symbolic expression evaluated at the reference state to 1e-12."""
    r = ref_mod.reference(**p, internals=True)
    slope = ref_mod.relaxation_slope(**p)
    assert abs(slope / r["Delta_theta0"] - 1) < 1e-15
    # the model's expression at the same state
    S = general().symbols
    expr = _sym("Delta_theta0").expr
    env = {sp.Symbol("theta", positive=True): r["theta"], sp.Symbol("tau0", positive=True): r["tau0"],
           S["lambda_"]: r["gamma"] * mp.sqrt(r["theta"]), S["lambda0"]: r["gamma0"] * mp.sqrt(r["theta"]),
           S["zeta0"]: r["zeta0"], S["beta_dzeta0"]: r["beta_dzeta0"]}
    val = sp.N(expr.xreplace({k: sp.Float(v, 40) for k, v in env.items()}), 30)
    assert abs(float(val) / float(r["Delta_theta0"]) - 1) < 1e-12


def test_newton_stops_at_the_rounding_noise_of_the_residual():
    """Regression: here the tau0 residual has rounding noise larger than slope x ulp, and an
    iteration that waits for a step below 4 eps |x| cycles forever."""
    p = dict(mu=0.03195599681127199, omega=0.3814480573900301, alpha=0.9970299241356015,
             alpha0=0.9331384172833508, phi=0.4294594504775217, tex=76.3641733539532)
    got = sonine_gen.evaluate(**p)
    r = ref_mod.reference(**p)
    assert abs(float(got["tau0"]) / float(r["tau0"]) - 1) <= 1e-13


def test_roots_converge_on_a_wide_box():
    """Half a million points of a box wider than the tested one (mu in [1e-4, 1e4],
    omega in [0.1, 10], alpha, alpha0 in [0.05, 1], phi in [1e-8, 0.59], T_ex* in [1e-6, 1e6]):
    every root converges and stays in its physical range."""
    rng = np.random.default_rng(3)
    n = 500_000
    p = dict(mu=10 ** rng.uniform(-4, 4, n), omega=10 ** rng.uniform(-1, 1, n), alpha=rng.uniform(0.05, 1, n),
             alpha0=rng.uniform(0.05, 1, n), phi=10 ** rng.uniform(-8, np.log10(0.59), n), tex=10 ** rng.uniform(-6, 6, n))
    out = sonine_gen.evaluate(**p)
    assert np.all((out["theta"] > 0) & (out["theta"] <= 1))
    assert np.all(np.isfinite(out["tau0"]) & (out["tau0"] > 0))
    assert all(np.isfinite(v).all() for v in out.values())  # poles of D^T*, D* are not hit at random
    assert np.all(out["D0_1"] > 0) and np.all(out["D0_2"] > 0)  # Sec. VII: D0* > 0
