"""The hand-written numpy transcription of the paper (benchmarks/handwritten.py, the notebook
baseline of `make bench`) against the generated module, on 300 seeded points of the
benchmark box (bench_evaluate.sample).

Both are float64 evaluations of the same corrected formulas written independently (one
generated from the SymPy model, one typed from the LaTeX), so they must agree to rounding:
1e-10, relative, and for the coefficients that can vanish (D^T*, D*, D_U*, zeta*, zeta0*)
against their term scale (sonine_gen.validation.accuracy).  The transcription solves 2.18 with the
paper's Cardano form 2.20.1-2.20.2, whose relative rounding error is ~1e-16/eps
(eps = zeta*/(2 lambda)); on these points eps >= 1e-4, on 2e5 points it reaches 4e-10.
"""


import numpy as np
import pytest

import sonine_gen

from sonine_gen.validation.accuracy import error

from benchmarks import bench_evaluate, handwritten

TOL = 1e-10
KEYS = handwritten.KEYS


@pytest.fixture(scope="module")
def both():
    pts = bench_evaluate.sample(300)
    return pts, sonine_gen.evaluate(**pts), handwritten.evaluate(**pts)


def test_covers_keys(both):
    _, gen, hand = both
    assert set(hand) == set(KEYS) and set(hand) <= set(gen)


@pytest.mark.parametrize("key", KEYS)
def test_agrees_with_generated(both, key):
    pts, gen, hand = both
    assert np.all(np.isfinite(hand[key]))
    e = error(key, hand[key], gen, pts["mu"] * gen["pstar"])
    i = int(np.argmax(e))
    assert e[i] <= TOL, f"{key}: {e[i]:.2e} at " + ", ".join(f"{n}={v[i]:.6g}" for n, v in pts.items())


def test_broadcasting():
    out = handwritten.evaluate(mu=4, omega=2, alpha=np.linspace(0.5, 1, 6)[:, None], alpha0=0.8,
                               phi=np.array([0.1, 0.3]), tex=0.1)
    ref = sonine_gen.evaluate(mu=4, omega=2, alpha=np.linspace(0.5, 1, 6)[:, None], alpha0=0.8,
                              phi=np.array([0.1, 0.3]), tex=0.1)
    assert out["D0_2"].shape == (6, 2)
    # alpha = 1 exactly: eps = 0, theta = 1 (2.20.1 is 0/0 there)
    np.testing.assert_allclose(out["theta"], ref["theta"], rtol=1e-12)
    np.testing.assert_allclose(out["D0_2"], ref["D0_2"], rtol=1e-10)
