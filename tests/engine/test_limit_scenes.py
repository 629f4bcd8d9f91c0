"""Limit scenes (sonine_gen.engine.limits): numerical identity of the generated limit modules with
their parent, classical results, and what a limit makes equal or zero.

(The paper's closed forms are proved symbolically on these scenes in test_paper_closed_forms,
through reports/limits_table.py.)
"""

import numpy as np
import pytest
import sympy as sp

import sonine_gen
from sonine_gen.generated import limits_dilute_elastic_d3 as EL
from sonine_gen.generated import limits_dilute_equivalent_d3 as EQ


from derivations import scenes


@pytest.fixture(scope="module")
def elastic():
    return scenes.dilute_elastic_scene()


@pytest.fixture(scope="module")
def equivalent():
    return scenes.dilute_equivalent_scene()


def _inline(scene, key):
    return scene.inline(scene.outputs[key])


def test_limit_modules_match_their_parent():
    rng = np.random.default_rng(2)
    mu, om, lam = 10 ** rng.uniform(-2, 2, 50), rng.uniform(0.2, 5, 50), 10 ** rng.uniform(-2, 2, 50)
    a = EL.evaluate(mu=mu, omega=om, lam=lam)
    b = sonine_gen.evaluate_dilute(mu=mu, omega=om, alpha=1.0, alpha0=1.0, lam=lam)
    for k in a:  # zeta0 vanishes here: compare it on the scale of nu1
        assert np.allclose(a[k], b[k], rtol=1e-13, atol=1e-13 * np.abs(b["nu1"]).max()), k
    al = rng.uniform(0.3, 1, 50)
    c = EQ.evaluate(alpha=al, lam=lam)
    e = sonine_gen.evaluate_dilute(mu=1.0, omega=1.0, alpha=al, alpha0=al, lam=lam)
    for k in c:  # D^T*, D_U* vanish here: compare on the scale of D0*.  rtol 1e-11 (the
        # parent's accuracy bound): at small lambda the parent's D*[2] has cancellation to ~4e-13,
        # the simplified limit scene does not.
        # exact zeros here (D^T*, D_U*, Lambda = 0 for equal particles): absolute tolerance
        atol = 1e-12 if k.startswith(("DT", "DU", "Lambda")) else 1e-13 * np.abs(e["D0_1"]).max()
        assert np.allclose(c[k], e[k], rtol=1e-11, atol=atol), (k, c[k], e[k])
    assert set(EL.PARAMS) == {"mu", "omega", "lam"} and set(EQ.PARAMS) == {"alpha", "lam"}


def test_elastic_bath_free_classical_results():
    """The bath-free elastic dilute scene is the classical tracer in an elastic hard-sphere
    gas: D0*[2]/D0*[1] = 1/(1 - 1/(30 mu^2 + 16 mu + 13)) exactly, -> 13/12 for the Lorentz
    gas (mu -> 0) and -> 1 for the Rayleigh gas (mu -> oo), symbolically."""
    scene = scenes.elastic_bath_free_scene()
    mu = next(p.symbol for p in scene.inputs if p.symbol.name == "mu")
    ratio = sp.simplify(_inline(scene, "D0_2") / _inline(scene, "D0_1"))
    assert sp.simplify(ratio - 1 / (1 - 1 / (30 * mu**2 + 16 * mu + 13))) == 0
    assert sp.limit(ratio, mu, 0) == sp.Rational(13, 12)
    assert sp.limit(ratio, mu, sp.oo) == 1
    assert {p.symbol.name for p in scene.inputs} == {"mu", "omega"}
    assert _inline(scene, "gamma") == 0 and _inline(scene, "theta") == 1


def _box(n, seed):
    rng = np.random.default_rng(seed)
    return dict(omega=rng.uniform(0.2, 5, n), phi=rng.uniform(0.01, 0.5, n), tex=10 ** rng.uniform(-2, 1, n))


def test_finite_density_elastic_and_equivalent_modules_match_the_general_scene():
    from sonine_gen.generated import limits_elastic_d3 as FE
    from sonine_gen.generated import limits_equivalent_d3 as FQ

    p = _box(50, 3)
    mu = 10 ** np.random.default_rng(4).uniform(-2, 2, 50)
    a = FE.evaluate(mu=mu, **p)
    b = sonine_gen.evaluate(mu=mu, alpha=1.0, alpha0=1.0, **p)
    for k in a:
        assert np.allclose(a[k], b[k], rtol=1e-11, atol=1e-13 * np.abs(b["nu1"]).max()), k
    al = np.random.default_rng(5).uniform(0.3, 1, 50)
    p.pop("omega")
    c = FQ.evaluate(alpha=al, **p)
    e = sonine_gen.evaluate(mu=1.0, omega=1.0, alpha=al, alpha0=al, **p)
    for k in c:
        atol = 1e-12 if k.startswith("Lambda") else 1e-13 * np.abs(e["D0_1"]).max()  # Lambda = 0 exactly here
        assert np.allclose(c[k], e[k], rtol=1e-11, atol=atol), k
    # what the limit made exact: D^T*[1] = D_U* = 0 folded to zero, tau0 = 1, D0*[1] = -D*[1]
    assert np.all(c["DT_1"] == 0) and np.all(c["DU_1"] == 0) and np.all(c["DU_2"] == 0)
    assert np.all(c["tau0"] == 1)
    assert np.allclose(c["D0_1"], -c["D_1"], rtol=1e-13)


def test_elastic_limit_keeps_delta_theta_finite():
    """alpha = alpha0 = 1: theta = tau0 = 1 but Delta_theta0 (a 0/0 of d1) stays finite."""
    scene = scenes.elastic_scene()
    names = {s.name.name for s in scene.steps}
    assert "Delta_theta0" in names and "u_theta" not in names and "tau0" not in names
    from sonine_gen.generated import limits_elastic_d3 as FE
    from sonine_gen.validation.reference import reference

    v = reference(mu=3, omega=2, alpha=1, alpha0=1, phi=0.2, tex=0.5, internals=True)
    d = float(v["Delta_theta0"])
    assert np.isfinite(d) and abs(d) > 1e-3
    # the same finite value from the simplified limit scene (DT*[1] depends on it)
    assert np.isclose(float(FE.evaluate(mu=3.0, omega=2.0, phi=0.2, tex=0.5)["DT_1"]), float(v["DT_1"]), rtol=1e-12)


@pytest.mark.parametrize("suffix,mus,rate", [("lorentz", (1e-2, 1e-6), 30), ("brownian", (1e2, 1e6), 3000)])
def test_mass_ratio_leading_orders_converge_to_the_full_elastic_coefficients(suffix, mus, rate):
    """The asymptotic forms of limits_mass_ratio_d3 against the full elastic module: the
    relative error falls as mu -> 0 like sqrt(mu) (the collision frequencies carry
    sqrt(beta) = sqrt(mu)) and as mu -> oo like 1/mu: by 100x and 10^4x over four decades.
    (Below mu ~ 1e-7 the float64 DT* of the full module loses its digits to cancellation:
    DT* ~ mu^2 there; the asymptotic form does not.)"""
    from sonine_gen.generated import limits_elastic_d3 as FE
    from sonine_gen.generated import limits_mass_ratio_d3 as MR

    p = _box(20, 6)
    errs = []
    for m in mus:
        full = FE.evaluate(mu=m, **p)
        asym = MR.evaluate(mu=m, **p)
        errs.append({k: np.max(np.abs(asym[f"{k}_{suffix}"] / full[k] - 1)) for k in scenes.COEFFICIENTS})
    for k in scenes.COEFFICIENTS:
        assert errs[1][k] < 5e-2 and errs[1][k] < errs[0][k] / rate, (k, errs[0][k], errs[1][k])


def test_weakly_inelastic_first_order_is_second_order_accurate():
    from sonine_gen.generated import limits_dilute_equivalent_d3 as EQ
    from sonine_gen.generated import limits_weakly_inelastic_d3 as WI

    lam = 10 ** np.random.default_rng(7).uniform(-1, 1, 20)
    errs = []
    for delta in (1e-2, 1e-3):
        lin = WI.evaluate(alpha=1 - delta, lam=lam)
        full = EQ.evaluate(alpha=1 - delta, lam=lam)
        errs.append(max(np.max(np.abs(lin[k] / full[k] - 1)) for k in ("theta", "D0_1", "D0_2", "D_1", "D_2")))
    assert errs[1] < 1e-3 and 50 < errs[0] / errs[1] < 200, errs  # O(delta^2): a factor 100
