"""D^T*[1], D*[1] and Lambda on the Sonine state (runtime.normal_solution, issue 17) against
independent routes.

* The 30-digit reference (``validation.nongaussian_mp.first_order``): the Jacobian of the four
  derived balances by numerical differentiation, its eigenvectors by mpmath.eig, the phi
  derivatives by differentiating the closures, and the assembly of 4.11, 4.13 and 8.3 from the
  Gaussian reference's own pieces.  The runtime differentiates the generated rates by hand and
  solves the blocks in closed form.  Tolerance 1e-10 relative (measured: 1e-15 at generic
  points, 9e-12 at mu = 1e-4 where D^T*'s numerator cancels); the near-elastic corner is
  looser, 1e-4 on phi Delta_phi0 and 1e-9 elsewhere: there phi Delta_phi0 ~ 1 - alpha is
  formed from rates of size 1, so float64 leaves 1e-16/1e-12 of it (measured 8e-6).
* The Gaussian Appendix D as the 2 x 2 case: with the cumulants cut out of the balances
  (their rates zeroed), the normal solution's slope is d4 and its phi derivative d5, and the
  first-order transport is the generated tracer_d3's, to rounding.
* Mechanically equivalent particles: tau0 = 1 and a2_0 = a2 along the whole normal solution,
  so Delta_theta0 = phi Delta_phi0 = 0, a2_0 follows T as a2 does, D^T*[1] = 0 and
  D*[1] = -D0*[1] (4.15).
* The time-dependent balances themselves: integrated from a kick of theta, their trajectory
  settles on the line of slope Delta_theta0 (where the temperature mode is the slowest).
"""

import numpy as np
import pytest
import sympy as sp

import sonine_gen
from derivations import nongaussian as ng
from reports.nongaussian import first_order_reference
from sonine_gen.generated import nongaussian_d3, state_d3
from sonine_gen.runtime import nongaussian, normal_solution
from sonine_gen.runtime.sweep import sample_box

from _boxes import CORNERS as SHARED, admitted_box
from conftest import NONGAUSSIAN_MODEL

pytestmark = pytest.mark.xdist_group(NONGAUSSIAN_MODEL)  # one worker derives it (tests/conftest.py)

CORNERS = (SHARED[:3] + [dict(mu=8.0, omega=2.0, alpha=0.5, alpha0=0.5, phi=0.2, tex=100.0)] + SHARED[3:]
           + [dict(mu=2.3, omega=1.2, alpha=0.3, alpha0=0.9, phi=0.45, tex=1.5)])


def _flat(point):
    st, parts = nongaussian.solve_flat(**{k: np.array([v]) for k, v in point.items()})
    st.pop("shape")
    return st, parts


@pytest.mark.parametrize("point", CORNERS)
def test_first_order_transport_against_the_mpmath_reference(point):
    got = sonine_gen.evaluate(**{k: np.array([v]) for k, v in point.items()}, order=1, reference_state="sonine")
    want = first_order_reference(point)
    near_elastic = point["alpha"] > 0.999
    for k, w in want.items():
        w = float(w)
        tol = (1e-4 if k == "phi_Delta_phi0" else 1e-9) if near_elastic else 1e-10
        floor = 1e-15 if k.startswith(("theta_da2", "phi_da2")) else 0.0
        assert abs(got[k][0] - w) <= tol * abs(w) + floor, (k, got[k][0], w)


def test_without_cumulants_the_normal_solution_is_appendix_d():
    """The runtime's blocks at the Gaussian state with zeta*, zeta0* cut free of a2, a2_0: theta
    and tau0 then relax as the paper's two equations d1, whatever the cumulants do."""
    box = sample_box(300, seed=41)
    st, parts = nongaussian.solve_flat(**box)
    st.pop("shape")
    g = parts["gaussian"]
    c = nongaussian_d3.evaluate(mu=parts["mu"], alpha=parts["alpha"], alpha0=parts["alpha0"], tau0_m1=g["tau0"] - 1.0)
    for key in ("zeta0_a2", "zeta0_a20", "zeta0_a2_x", "zeta0_a20_x"):
        c[key] = np.zeros_like(c[key])
    parts = dict(parts, tracer=c, host=dict(parts["host"], zeta_a2=np.zeros_like(parts["host"]["zeta_a2"])))
    zero = np.zeros_like(g["tau0"])
    st = {**{k: g[k] for k in ("theta", "tau0", "gamma", "gamma0", "zeta", "chi0")}, "a2": zero, "a2_0": zero,
          "zeta0": parts["cs"] * c["zeta0_g"]}
    der = normal_solution.derivatives(st, parts)
    ok = np.abs(g["relax_C"] / g["relax_A"] - 1) > 0.05  # off d4's pole, where both are large differences
    assert ok.sum() > 250
    np.testing.assert_allclose(der["rate_T"], g["relax_A"], rtol=1e-13, atol=0)
    np.testing.assert_allclose(der["Delta_theta0"][ok], g["Delta_theta0"][ok], rtol=1e-11, atol=0)
    np.testing.assert_allclose(der["phi_Delta_phi0"][ok], g["phi_Delta_phi0"][ok], rtol=1e-9, atol=1e-14)
    tr = normal_solution.transport(st, parts)
    gen = sonine_gen.evaluate(**box, order=1)
    for k in ("DT_1", "D_1", "Lambda_1", "Lambda_g_1"):
        np.testing.assert_allclose(tr[k][ok], gen[k][ok], rtol=1e-9, atol=1e-13, err_msg=k)


def test_mechanically_equivalent_particles():
    alpha = np.linspace(0.2, 1.0, 30)
    tex = np.geomspace(0.01, 100, 30)
    out = sonine_gen.evaluate(mu=1.0, omega=1.0, alpha=alpha, alpha0=alpha, phi=0.25, tex=tex, order=1,
                              reference_state="sonine")
    for k in ("Delta_theta0", "phi_Delta_phi0", "DT_1"):
        np.testing.assert_allclose(out[k], 0.0, rtol=0, atol=1e-13, err_msg=k)
    np.testing.assert_allclose(out["theta_da2_0"], out["theta_da2"], rtol=1e-10, atol=1e-15)
    np.testing.assert_allclose(out["phi_da2_0"], out["phi_da2"], rtol=1e-10, atol=1e-15)
    np.testing.assert_allclose(out["D_1"], -out["D0_1"], rtol=1e-13, atol=0)
    assert np.max(np.abs(out["theta_da2"])) > 1e-3  # the cumulant does follow T: the check has content


def test_transport_keys_and_first_order_d0():
    box = sample_box(200, seed=42)
    out = sonine_gen.evaluate(**box, order=3, reference_state="sonine")
    assert set(normal_solution.KEYS) <= set(out) and "DT_2" not in out and "D_3" not in out
    assert all(np.all(np.isfinite(out[k])) for k in normal_solution.KEYS)
    # the D0* of the first-order system is 4.12 with nu1*(a2): Lambda rests on the state's own D0_1
    D0 = out["D0_1"]
    lam_g = -(D0 + out["D_1"]) / (state_d3.evaluate(**box)["xi"] * D0)
    np.testing.assert_allclose(out["Lambda_g_1"], lam_g, rtol=1e-13, atol=0)


def test_finite_on_the_whole_box():
    """Finite everywhere on the admitted box (20000 random points, as the state's own test),
    poles included: near them (the temperature rate equal to one of the tracer's) the
    derivatives are large, as d4 is at C = A, but no point is exactly on one."""
    pts = admitted_box(20000, seed=43)
    out = normal_solution.first_order(**pts)
    for k, v in out.items():
        assert np.all(np.isfinite(v)), k
    assert np.all(out["rate_T"] < 0) and np.all(np.abs(out["theta_da2"]) < 0.5) and np.all(out["relax_ratio"] > 0)


def test_relax_ratio_marks_the_sonine_pole():
    """Delta_theta0 of the Sonine state has its pole where its relax_ratio crosses 1 (a tracer mode
    as slow as the temperature mode), at T_ex* = 9.98 on this line, not at the Gaussian's 9.84;
    ``resonance.validity`` reads it as it reads the Gaussian C/A."""
    from sonine_gen.runtime import resonance

    tex = np.geomspace(5.0, 20.0, 400)
    kw = dict(mu=2.0, omega=1.0, alpha=0.9, alpha0=0.9, phi=0.1, tex=tex, order=1)
    son, gau = sonine_gen.evaluate(**kw, reference_state="sonine"), sonine_gen.evaluate(**kw)
    flip = np.flatnonzero(np.diff(np.sign(son["Delta_theta0"])) != 0)
    jump = flip[np.argmax(np.abs(son["Delta_theta0"][flip]))]  # the sign change through infinity
    cross = np.flatnonzero(np.diff(np.sign(son["relax_ratio"] - 1)) != 0)
    assert cross.size == 1 and abs(int(cross[0]) - int(jump)) <= 1
    gauss_cross = np.flatnonzero(np.diff(np.sign(gau["relax_ratio"] - 1)) != 0)
    assert gauss_cross.size == 1 and tex[gauss_cross[0]] < 0.99 * tex[cross[0]]
    v = resonance.validity(son)
    assert v["near_resonance"][cross[0]] and not v["near_resonance"][0]


def _balances(params):
    """The derived time-dependent balances as float functions of (theta, a2, tau0, a2_0) at the
    parameters ``params`` (numbers put in first: a far smaller tree to print)."""
    model = ng.steady_residuals(3)
    sub = {s: sp.Float(v, 30) for s, v in zip(model["params"], params)}
    return [sp.lambdify(model["unknowns"], model["rates"][k].xreplace(sub), "math", cse=True)
            for k in ("theta", "a2", "tau0", "a2_0")]


def test_the_balances_relax_along_the_normal_solution():
    """RK4 of the four balances after theta is kicked by 2e-3: once the tracer's and the
    cumulant's modes have decayed (rates 2.6 and 4.2 times the temperature mode's here), the
    slope d tau0/d theta of the trajectory is Delta_theta0 of the Sonine state and not d4's
    (they differ by 2.5 % here, elastic collisions: the tracer's cumulant follows T).  The
    kick's own nonlinearity biases the slope by ~1e-3 of it."""
    point = dict(mu=0.5, omega=1.0, alpha=1.0, alpha0=1.0, phi=0.1, tex=100.0)
    st, parts = _flat(point)
    der = normal_solution.derivatives(st, parts)
    g = parts["gaussian"]
    p = (0.5, 1.0, 1.0, g["gamma"][0] * np.sqrt(g["theta"][0]), g["gamma0"][0] * np.sqrt(g["theta"][0]),
         g["chi"][0], g["chi0"][0], 1.0)
    f = _balances(p)
    x0 = np.array([st[k][0] for k in ("theta", "a2", "tau0", "a2_0")])

    def rhs(x):
        return np.array([float(fi(*x)) for fi in f])

    x, h = x0 + np.array([2e-3, 0, 0, 0]), 0.04 / abs(der["rate_T"][0])  # h x fastest rate 0.4: RK4 is stable
    for _ in range(200):  # 8 relaxation times of theta
        k1 = rhs(x)
        k2 = rhs(x + h / 2 * k1)
        k3 = rhs(x + h / 2 * k2)
        k4 = rhs(x + h * k3)
        x = x + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
    slope = (x[2] - x0[2]) / (x[0] - x0[0])
    gauss = g["Delta_theta0"][0]
    assert abs(slope / der["Delta_theta0"][0] - 1) < 2e-3, (slope, der["Delta_theta0"][0], gauss)
    assert abs(slope / gauss - 1) > 1e-2
