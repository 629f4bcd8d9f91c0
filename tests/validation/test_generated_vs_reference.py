"""Generated float64 evaluators against the independent 50-digit mpmath reference.

Tolerance 1e-11 (the issue's target): the generated code evaluates closed forms with a
few hundred float64 operations and roots polished to rounding level, so errors of order
1e-14 are expected; 1e-11 leaves room for the cancellation near mu -> 1e-2 and 1e2 while
still catching any transcription or code-generation error (those are O(1e-3) or larger).
"""

import numpy as np
import pytest

import sonine_gen
from sonine_gen.generated import tracer_d3, tracer_dilute_d3

from sonine_gen.validation import accuracy
from sonine_gen.validation.accuracy import error
from conftest import EXTRA_KEYS, KEYS

TOL = 1e-11


def _worst(got, ref):
    """Max error per key; ``ref`` from accuracy.reference_arrays (with the internals the
    measure needs, mu p* among them)."""
    return {k: float(np.max(error(k, got[k], ref))) for k in KEYS}


def test_box_2000_points(box_points):
    got = sonine_gen.evaluate(**box_points)
    ref = accuracy.reference_arrays(box_points)
    worst = _worst(got, ref)
    bad = {k: v for k, v in worst.items() if not v <= TOL}
    assert not bad, f"max errors above {TOL}: {bad}"


SPECIAL = [
    dict(mu=1, omega=1, alpha=1, alpha0=1, phi=0.2, tex=1.0),  # elastic, equivalent
    dict(mu=1, omega=1, alpha=0.6, alpha0=0.6, phi=0.3, tex=0.05),  # equivalent
    dict(mu=5, omega=0.4, alpha=1, alpha0=1, phi=0.1, tex=0.1),  # elastic, different
    dict(mu=0.3, omega=2.5, alpha=0.7, alpha0=0.7, phi=0.25, tex=3.0),  # alpha0 = alpha
    dict(mu=8, omega=2, alpha=0.9, alpha0=0.5, phi=0.2, tex=1.0),  # Figs. 9-12
    dict(mu=0.5, omega=0.5 ** (1 / 3), alpha=0.9, alpha0=1.0, phi=0.2, tex=1.0),
    dict(mu=4, omega=2, alpha=1 - 1e-9, alpha0=1 - 1e-12, phi=0.1, tex=0.1),  # alpha -> 1
]


@pytest.mark.parametrize("point", SPECIAL, ids=lambda p: ",".join(f"{k}={v:.3g}" for k, v in p.items()))
def test_special_points(point):
    pts = {k: np.array([v], dtype=float) for k, v in point.items()}
    got = sonine_gen.evaluate(**pts)
    ref = accuracy.reference_arrays(pts)
    worst = _worst(got, ref)
    bad = {k: v for k, v in worst.items() if not v <= TOL}
    assert not bad, bad
    assert all(np.isfinite(got[k]).all() for k in KEYS)


def test_dilute_scene_against_reference():
    rng = np.random.default_rng(7)
    n = 200
    pts = {
        "mu": 10 ** rng.uniform(-2, 2, n), "omega": rng.uniform(0.2, 5, n),
        "alpha": rng.uniform(0.3, 1, n), "alpha0": rng.uniform(0.3, 1, n),
        "lam": 10 ** rng.uniform(-3, 2, n),
    }
    pts["alpha"][:5] = 1.0
    pts["alpha0"][:5] = 1.0
    got = tracer_dilute_d3.evaluate(**pts)
    ref = accuracy.reference_arrays(pts)
    worst = _worst(got, ref)
    bad = {k: v for k, v in worst.items() if not v <= TOL}
    assert not bad, bad


def test_public_evaluate_runs_the_generated_module(box_points):
    sub = {k: v[:50] for k, v in box_points.items()}
    a, b = sonine_gen.evaluate(**sub), tracer_d3.evaluate(**sub)
    # further keys, checked against the reference in test_resonance and test_segregation
    assert set(a) == set(KEYS) | set(EXTRA_KEYS) and all(np.array_equal(a[k], b[k]) for k in a)
