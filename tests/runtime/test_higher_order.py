"""N-th Sonine approximations of D0* (sonine_gen.runtime.higher_order).

Checks: orders 1 and 2 equal the closed forms of the generated module; the collision matrix
equals the symbolic moment engine element by element at N = 3 (two points); elastic,
equal-temperature detailed balance makes the linearised operator symmetric; refining the
quadrature changes nothing at 1e-10; Lorentz gas (mu -> 0) converges monotonically and
slowly to 32/(9 pi); Rayleigh gas (mu -> oo) has D0[N]/D0[1] -> 1.
"""

import math

import numpy as np
import pytest
import sympy as sp

import sonine_gen
from sonine_gen.runtime import higher_order as H
from sonine_gen.validation.higher_order_mp import d0_orders_mp
from sonine_gen.engine.moments import Pair, d, pair_moment, sonine
from sonine_gen.validation.reference import chi0 as chi0_of

POINTS = [
    dict(mu=0.5, omega=0.5 ** (1 / 3), alpha=0.9, alpha0=0.6, phi=0.2, tex=1.0),
    dict(mu=8.0, omega=2.0, alpha=0.9, alpha0=0.8, phi=0.2, tex=1.0),
    dict(mu=0.05, omega=0.3, alpha=0.5, alpha0=0.4, phi=0.05, tex=0.1),
]


def _orders(p, N, **rule):
    g = sonine_gen.evaluate(**p)
    return H.d0_orders(N, mu=p["mu"], omega=p["omega"], alpha0=p["alpha0"], tau0=float(g["tau0"]),
                       theta=float(g["theta"]), gamma0=float(g["gamma0"]), chi0=float(chi0_of(p["phi"], p["omega"])),
                       **rule), g


@pytest.mark.parametrize("p", POINTS)
def test_first_two_orders_are_the_closed_forms(p):
    v, g = _orders(p, 3)
    assert v[0] == pytest.approx(float(g["D0_1"]), rel=1e-11)
    assert v[1] == pytest.approx(float(g["D0_2"]), rel=1e-11)
    # D_U*[N] = (gamma0* - gamma*)/tau0 D0*[N]: check it where both are closed forms
    assert float(g["DU_2"]) == pytest.approx((float(g["gamma0"]) - float(g["gamma"])) / float(g["tau0"]) * float(g["D0_2"]),
                                           rel=1e-12)


@pytest.mark.parametrize("mu,tau0,alpha0", [(sp.Rational(1, 2), sp.Rational(9, 10), sp.Rational(4, 5)),
                                             (sp.Rational(7, 2), sp.Rational(13, 10), sp.Rational(1, 2))])
def test_collision_matrix_against_symbolic_engine(mu, tau0, alpha0):
    N = 3
    J = H.collision_matrix(N, float(mu), float(tau0), float(alpha0))
    pair = Pair(m0=mu, T0=tau0, m=sp.Integer(1), T=sp.Integer(1), alpha0=alpha0)
    for k in range(N):
        for l_ in range(N):
            psi_k = lambda V, k=k: V * sonine(k, pair.a0 * V.sq()).subs(d, 3)  # noqa: E731
            psi_l = lambda V, l_=l_: V * sonine(l_, pair.a0 * V.sq()).subs(d, 3)  # noqa: E731
            exact = pair_moment(lambda V1, V2, V1p, s: psi_l(V1).dot(psi_k(V1p) - psi_k(V1)), pair, numeric=True)
            assert J[k, l_] == pytest.approx(float(sp.N(exact.subs(d, 3), 20)), rel=1e-11, abs=1e-12), (k, l_)


def test_detailed_balance_symmetry():
    """alpha0 = 1 and T0 = T: the linearised Lorentz operator is self-adjoint in the
    Maxwellian-weighted Sonine basis, and so is the Fokker-Planck operator at T_ex = T0."""
    N = 5
    J = H.collision_matrix(N, 3.0, 1.0, 1.0)
    assert np.max(np.abs(J - J.T)) <= 1e-11 * np.max(np.abs(J))
    D, F = H.fokker_planck_matrices(N, 1.5, 3.0)
    FP = D + 1.0 * F  # T_ex = T0 = 1
    assert np.max(np.abs(FP - FP.T)) <= 1e-12 * np.max(np.abs(FP))


def test_quadrature_error_bar():
    p = POINTS[0]
    coarse, _ = _orders(p, 6)
    fine, _ = _orders(p, 6, n_herm=20, n_rad=128, n_cos=20)
    assert np.max(np.abs(coarse / fine - 1)) <= 1e-10


def test_lorentz_gas_converges_monotonically_to_32_over_9pi():
    v = H.d0_orders(8, mu=1e-6, omega=1.0, alpha0=1.0, tau0=1.0, theta=1.0, gamma0=0.0, chi0=1.0)
    ratio = v / v[0]
    exact = 32 / (9 * math.pi)
    assert ratio[1] == pytest.approx(13 / 12, rel=1e-5)  # 4.18 at mu -> 0, gamma0 = 0
    assert np.all(np.diff(ratio) > 0)
    assert 0 < exact - ratio[-1] < 0.006  # 1.1274 at N = 8 against 1.1318: slow convergence


def test_rayleigh_gas_ratio_tends_to_one():
    v = H.d0_orders(6, mu=1e4, omega=1.0, alpha0=1.0, tau0=1.0, theta=1.0, gamma0=0.0, chi0=1.0)
    assert np.max(np.abs(v / v[0] - 1)) < 1e-4


def test_evaluate_order_keys_and_validation():
    out = sonine_gen.evaluate(mu=4, omega=2, alpha=0.8, alpha0=0.8, phi=0.1, tex=0.1, order=4)
    assert {"D0_3", "D0_4", "DU_3", "DU_4"} <= set(out)
    assert out["D0_4"] == pytest.approx(out["D0_2"], rel=1e-4)
    with pytest.raises(ValueError, match="^order must be an integer"):
        sonine_gen.evaluate(mu=4, omega=2, alpha=0.8, alpha0=0.8, phi=0.1, tex=0.1, order=0)


def test_float64_orders_against_exact_engine_at_N8():
    """D0*[1..8] by float64 quadrature against the exact moment engine solved at 40 digits
    (sonine_gen.validation.higher_order_mp.d0_orders_mp): agreement to 1e-12 (measured: ~1e-14)."""
    p = POINTS[0]
    g = sonine_gen.evaluate(**p)
    st = dict(mu=p["mu"], omega=p["omega"], alpha0=p["alpha0"], tau0=float(g["tau0"]), theta=float(g["theta"]),
              gamma0=float(g["gamma0"]), chi0=float(chi0_of(p["phi"], p["omega"])))
    exact = d0_orders_mp(8, **st)
    fast = H.d0_orders(8, **st)
    assert max(abs(fast[i] / float(exact[i]) - 1) for i in range(8)) <= 1e-12


def test_self_diffusion_of_elastic_hard_spheres():
    """Mechanically equivalent, elastic, no bath: D[2]/D[1] = 59/58 (4.18 at mu = 1) and the
    higher orders increase monotonically, converging fast (Chapman-Cowling: ~1.02)."""
    v = H.d0_orders(8, mu=1.0, omega=1.0, alpha0=1.0, tau0=1.0, theta=1.0, gamma0=0.0, chi0=1.0)
    ratio = v / v[0]
    assert ratio[1] == pytest.approx(59 / 58, rel=1e-12)
    assert np.all(np.diff(ratio) > 0)
    assert abs(ratio[-1] - ratio[-2]) < 1e-5 and 1.018 < ratio[-1] < 1.021


def test_cli_order():
    import json
    import subprocess
    import sys
    res = subprocess.run([sys.executable, "-m", "sonine_gen", "eval", "--order", "3", "--json"], capture_output=True, text=True)
    assert res.returncode == 0, res.stderr
    data = json.loads(res.stdout)
    assert {"D0_3", "DU_3"} <= set(data) and abs(data["D0_3"] / data["D0_2"] - 1) < 1e-4
