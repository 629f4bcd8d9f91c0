"""The hard-disk scene (d = 2): generated float64 against a 40-digit step-by-step evaluation
of the same symbolic scene, and the limits that hold in any dimension."""

import numpy as np
import pytest

import sonine_gen
from sonine_gen.generated import tracer_d2

from sonine_gen.validation.scene_mp import evaluate_scene

from derivations import closures, scenes


@pytest.fixture(scope="module")
def scene():
    return scenes.disk_scene()


def test_generated_against_symbolic_scene(scene):
    rng = np.random.default_rng(17)
    for _ in range(25):
        p = dict(mu=10 ** rng.uniform(-2, 2), omega=rng.uniform(0.2, 5), alpha=rng.uniform(0.3, 1),
                 alpha0=rng.uniform(0.3, 1), phi=rng.uniform(0.001, 0.6), lam=10 ** rng.uniform(-2, 2),
                 lam0=10 ** rng.uniform(-2, 2))
        got = tracer_d2.evaluate(**p)
        ref = evaluate_scene(scene, p)
        for k, v in ref.items():
            assert float(got[k]) == pytest.approx(float(v), rel=1e-11, abs=1e-13 * abs(float(ref["D0_1"]))), (k, p)


def test_disks_mechanically_equivalent_and_elastic():
    a = np.linspace(0.3, 1.0, 15)
    out = sonine_gen.evaluate_disks(mu=1.0, omega=1.0, alpha=a, alpha0=a, phi=0.3, lam=2.0, lam0=2.0)
    assert np.max(np.abs(out["tau0"] - 1)) < 1e-14
    assert np.max(np.abs(out["DT_2"])) < 1e-13 and np.max(np.abs(out["DU_2"])) < 1e-13
    el = sonine_gen.evaluate_disks(mu=3.0, omega=0.5, alpha=1.0, alpha0=1.0, phi=0.2, lam=1.0, lam0=0.3)
    assert float(el["theta"]) == 1.0 and abs(float(el["tau0"]) - 1) < 1e-15
    assert "D_1" not in out and set(out) == set(tracer_d2.OUTPUT_KEYS)


def test_disk_closure_contact_values():
    import sympy as sp
    c = closures.disk_closure()
    assert sp.simplify(c["chi0"].subs(closures.omega, 1) - c["chi"]) == 0  # chi0 = chi at omega = 1
    with pytest.raises(ValueError, match=r"^phi must lie in \(0\.0, 0\.8\)"):
        sonine_gen.evaluate_disks(mu=1, omega=1, alpha=0.9, alpha0=0.9, phi=0.85, lam=1, lam0=1)


def test_general_d3_generated_against_symbolic_scene():
    """The same step-by-step check for the d = 3 scene (code generation and float64 roots,
    independently of the physics reference)."""
    scene = scenes.general_scene()
    rng = np.random.default_rng(23)
    for _ in range(6):
        p = dict(mu=10 ** rng.uniform(-2, 2), omega=rng.uniform(0.2, 5), alpha=rng.uniform(0.3, 1),
                 alpha0=rng.uniform(0.3, 1), phi=rng.uniform(0.001, 0.45), tex=10 ** rng.uniform(-3, 2))
        got = sonine_gen.evaluate(**p)
        ref = evaluate_scene(scene, p)
        for k, v in ref.items():
            assert float(got[k]) == pytest.approx(float(v), rel=1e-11, abs=1e-13 * abs(float(ref["D0_1"]))), (k, p)
