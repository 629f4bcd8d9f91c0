"""``evaluate(reference_state="sonine")`` (runtime.nongaussian, generated/nongaussian_d3.py, issue 17)
against independent routes.

* The 30-digit reference (``validation.nongaussian_mp`` given the derived equations): the four moment equations
  solved together by mpmath.findroot, no elimination, no generated code.  Tolerance 1e-12
  relative (the issue's float64 target; measured 1.5e-13 at worst on a 40-point box, where a2_0
  is a small difference), with an absolute floor of 1e-15 for the cumulants, whose value
  crosses zero (a2 at alpha = 2^(-1/2)): there the error is rounding of the terms, ~1e-16.
* Exact limits: elastic collisions give theta = tau0 = 1 and a2 = a2_0 = 0 bit for bit (the
  generated rates vanish there without cancellation); a tracer equal to the grains has tau0 = 1
  and a2_0 = a2.
* The generated coefficients against the derivation's expressions at rational points (SymPy,
  exact), and the first-order D0* of the N-th order kernel against the closed form 4.12.
"""

import mpmath as mp
import numpy as np
import pytest
import sympy as sp

import sonine_gen
from derivations import nongaussian as ng
from reports.nongaussian import reference
from sonine_gen.generated import nongaussian_d3
from sonine_gen.runtime import nongaussian
from sonine_gen.runtime.sweep import sample_box

from _boxes import CORNERS as SHARED, admitted_box
from conftest import NONGAUSSIAN_MODEL

pytestmark = pytest.mark.xdist_group(NONGAUSSIAN_MODEL)  # one worker derives it (tests/conftest.py)



KEYS = ("theta", "tau0", "a2", "a2_0", "nu1", "D0_1")
CORNERS = SHARED[:3] + [dict(mu=1.0, omega=1.0, alpha=0.6, alpha0=0.6, phi=0.2, tex=5.0)] + SHARED[3:]


def _points():
    box = sample_box(3, seed=31)
    return CORNERS + [{k: float(v[i]) for k, v in box.items()} for i in range(3)]


@pytest.mark.parametrize("point", _points())
def test_sonine_state_against_the_mpmath_reference(point):
    got = sonine_gen.evaluate(**{k: np.array([v]) for k, v in point.items()}, order=1, reference_state="sonine")
    want = reference(point)["sonine"]
    for k in KEYS:
        w = float(want[k])
        floor = 1e-15 if k.startswith("a2") else 0.0
        assert abs(got[k][0] - w) <= 1e-12 * abs(w) + floor, (k, got[k][0], w)


def test_elastic_collisions_give_the_maxwellian_exactly():
    box = sample_box(300, seed=32)
    box["alpha"] = box["alpha0"] = np.ones(300)
    st = nongaussian.state(**box)
    assert np.all(st["a2"] == 0) and np.all(st["a2_0"] == 0)
    assert np.all(st["theta"] == 1) and np.all(st["tau0"] == 1)


def test_a_tracer_equal_to_the_grains_is_a_grain():
    alpha = np.linspace(0.2, 1.0, 40)
    st = nongaussian.state(mu=1.0, omega=1.0, alpha=alpha, alpha0=alpha, phi=0.25, tex=np.geomspace(0.01, 100, 40))
    np.testing.assert_allclose(st["tau0"], 1.0, rtol=0, atol=4e-16)
    np.testing.assert_allclose(st["a2_0"], st["a2"], rtol=1e-14, atol=1e-17)
    assert np.all(st["a2"][alpha < 0.7] > 0)  # 1 - 2 alpha^2 > 0 below 2^(-1/2): the sign of a2


def test_generated_coefficients_are_the_derivations():
    exprs = ng.coefficients_d3()
    mu, alpha, alpha0, x = sp.Rational(7, 3), sp.Rational(3, 5), sp.Rational(4, 5), sp.Rational(-1, 7)
    sub = {ng.M_s: 1 / (1 + mu), ng.M0_s: mu / (1 + mu), ng.one_m_alpha0: 1 - alpha0, ng.tau0_m1: x, ng.alpha: alpha}
    got = nongaussian_d3.evaluate(mu=float(mu), alpha=float(alpha), alpha0=float(alpha0), tau0_m1=float(x))
    assert set(got) == set(exprs)
    for k, e in exprs.items():
        want = float(e.xreplace(sub).evalf(30))
        assert abs(float(got[k]) - want) <= 1e-13 * abs(want), k


def test_the_generated_rates_are_the_first_order_tracer_rates():
    """Recast coefficients (M, M0, tau0 - 1, 1 - alpha0) equal the engine's (M, beta, alpha0)."""
    rates = ng.tracer_rates()
    M, tau0, alpha0 = sp.Rational(2, 9), sp.Rational(13, 10), sp.Rational(1, 3)
    beta = (1 - M) / M / tau0
    got = nongaussian_d3.evaluate(mu=float((1 - M) / M), alpha=0.5, alpha0=float(alpha0), tau0_m1=float(tau0 - 1))
    z0 = sp.expand(rates["zeta0"].subs(ng.d, 3) / (ng.chi0 * ng.sbar**2)).subs({ng.M: M, ng.beta: beta, ng.alpha0: alpha0})
    z0 = sp.expand(z0)
    for key, part in (("zeta0_g", z0.coeff(ng.a2, 0).coeff(ng.a2_0, 0)), ("zeta0_a20", z0.coeff(ng.a2_0, 1))):
        assert abs(float(got[key]) / float(part) - 1) < 1e-14, key


def test_first_order_d0_of_the_kernel_is_the_closed_form():
    box = sample_box(200, seed=33)
    out = sonine_gen.evaluate(**box, order=6, reference_state="sonine")
    np.testing.assert_allclose(out["D0_1"], out["tau0"] / (out["nu1"] + out["gamma0"]), rtol=1e-15, atol=0)
    # at the first order both sources are the Maxwellian's; beyond it they carry a2_0 differently
    ratio = (out["gamma0"] - out["gamma"]) / out["tau0"]
    np.testing.assert_allclose(out["DU_1"], ratio * out["D0_1"], rtol=1e-14, atol=0)
    assert np.max(np.abs(out["DU_4"] / (ratio * out["D0_4"]) - 1)) > 1e-5
    # the series converges on the corrected state as on the Gaussian one (docs/order_maps.md: 1e-3 by order 6)
    assert np.max(np.abs(out["D0_6"] / out["D0_5"] - 1)) < 1e-3


def test_the_sonine_state_is_finite_on_the_whole_box():
    pts = admitted_box(20000, seed=34)
    st = nongaussian.state(**pts)
    for k, v in st.items():
        assert np.all(np.isfinite(v)), k
    assert np.all(st["tau0"] > 0) and np.all(np.abs(st["a2"]) < 0.1) and np.all(np.abs(st["a2_0"]) < 0.2)


@pytest.mark.parametrize("kw,match", [
    (dict(reference_state="maxwell"), "reference_state must be one of"),
    (dict(reference_state="sonine", scene="lambda", order=4), "scene='full'"),
    (dict(reference_state="sonine", method="quadrature", order=3), "reference_state='sonine'"),
])
def test_bad_reference_state_requests(kw, match):
    with pytest.raises(ValueError, match=match):
        sonine_gen.evaluate(mu=2.0, omega=1.0, alpha=0.8, alpha0=0.8, phi=0.2, tex=1.0, **kw)


def test_the_gaussian_default_is_unchanged():
    box = sample_box(50, seed=35)
    a, b = sonine_gen.evaluate(**box), sonine_gen.evaluate(**box, reference_state="gaussian")
    assert a.keys() == b.keys() and all(np.array_equal(a[k], b[k]) for k in a)
    assert "a2" not in a


def test_cli_reference_state(capsys):
    import json

    from sonine_gen.cli import main

    assert main(["eval", "--alpha", "0.5", "--tex", "10", "--reference-state", "sonine", "--json"]) == 0
    got = json.loads(capsys.readouterr().out)
    want = sonine_gen.evaluate(mu=4.0, omega=2.0, alpha=0.5, alpha0=0.8, phi=0.1, tex=10.0, reference_state="sonine")
    assert got["a2"] == float(want["a2"]) and got["D0_2"] == float(want["D0_2"]) and "DT_2" not in got


def _mp_sources(n):
    """b_k and u_k of derivations.sonine_tables.sonine_state_sources from their definitions by
    mpmath quadrature in |V| (3-D, x = V^2, a0 = 1): int L_k V . V f0M S2 / int V^2 f0M and
    int L_k V . d/dV (f0M S2) / int V . d/dV f0M, with the derivative taken numerically."""
    f0M = lambda V: mp.exp(-V * V) / mp.pi ** 1.5  # noqa: E731
    S2 = lambda V: V**4 / 2 - 5 * V**2 / 2 + mp.mpf(15) / 8  # noqa: E731
    L = lambda k, V: mp.laguerre(k, mp.mpf(3) / 2, V * V)  # noqa: E731
    rad = lambda g: 4 * mp.pi * mp.quad(lambda V: V**2 * g(V), [0, 4, mp.inf])  # noqa: E731
    with mp.workdps(30):
        norm_b = rad(lambda V: V**2 * f0M(V))
        norm_u = rad(lambda V: V * mp.diff(f0M, V))
        b = [rad(lambda V: L(k, V) * V**2 * f0M(V) * S2(V)) / norm_b for k in range(n)]
        u = [rad(lambda V: L(k, V) * V * mp.diff(lambda W: f0M(W) * S2(W), V)) / norm_u for k in range(n)]
    return [float(x) for x in b], [float(x) for x in u]


def test_sources_on_the_sonine_state_against_their_definitions():
    from sonine_gen.generated import sonine_tables_d3 as t

    b, u = _mp_sources(5)
    np.testing.assert_allclose(t.SOURCE_D0_A2_0[0, :5], b, rtol=0, atol=1e-13)
    np.testing.assert_allclose(t.SOURCE_DU_A2_0[0, :5], u, rtol=0, atol=1e-13)
    assert not np.any(t.SOURCE_D0_A2_0[0, 3:]) and not np.any(t.SOURCE_DU_A2_0[0, 3:])


def test_nth_order_d0_du_on_the_sonine_state_against_the_quadrature_matrix():
    """The same systems with the runtime's quadrature matrices (higher_order, not the generated
    tables: J and the a2 part Ja2 with the grains' S2 weight) and the mpmath sources: D0_n and
    DU_n to 1e-12; the (0, 0) element of R is then 3 tau0 (nu1* + gamma0*)/mu with nu1*(a2)."""
    from derivations.nongaussian_orders import HOST_WEIGHT
    from sonine_gen.runtime import higher_order

    p = dict(mu=0.5, omega=0.5, alpha=0.5, alpha0=0.5, phi=0.2, tex=10.0)
    out = sonine_gen.evaluate(**{k: np.array([v]) for k, v in p.items()}, order=6, reference_state="sonine")
    o = {k: float(v[0]) for k, v in out.items()}
    at = (6, p["mu"], o["tau0"], p["alpha0"])
    J = higher_order.collision_matrix(*at) + o["a2"] * higher_order.collision_moments(
        *at, host_weight=[float(c) for c in HOST_WEIGHT])["J"]
    R = higher_order.tracer_R(J, mu=p["mu"], omega=p["omega"], tau0=o["tau0"], theta=o["theta"],
                               gamma0=o["gamma0"], chi0=o["chi0"])
    assert R[0, 0] == pytest.approx(3 * o["tau0"] * (o["nu1"] + o["gamma0"]) / p["mu"], rel=1e-12)
    b, u = _mp_sources(6)
    for n in range(1, 7):
        e0 = np.eye(n)[0]
        d0 = 3 * o["tau0"] ** 2 / p["mu"] * np.linalg.solve(R[:n, :n], e0 + o["a2_0"] * np.array(b[:n]))[0]
        du = (o["gamma0"] - o["gamma"]) / o["tau0"] * 3 * o["tau0"] ** 2 / p["mu"] * np.linalg.solve(
            R[:n, :n], e0 + o["a2_0"] * np.array(u[:n]))[0]
        assert o[f"D0_{n}"] == pytest.approx(d0, rel=1e-12)
        assert o[f"DU_{n}"] == pytest.approx(du, rel=1e-12)
    # the tracer's own cumulant (a2_0 = 0.015 here) moves D0*[6] by about -0.1 %
    assert -3e-3 < o["D0_6"] / (3 * o["tau0"] ** 2 / p["mu"] * np.linalg.solve(R, np.eye(6)[0])[0]) - 1 < -5e-4
