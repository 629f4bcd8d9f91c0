"""What the runtime takes from generated code instead of the reference: the steady state and
closures of ``state_d3`` and the exact Sonine tables, each against an independent source."""

import mpmath as mp
import numpy as np
import sympy as sp

from sonine_gen.engine.moments import d as d_sym, maxwell_moment, sonine, v2
from sonine_gen.generated import sonine_tables_d3 as T
from sonine_gen.generated import state_d3, tracer_d3
from sonine_gen.runtime.sweep import sample_box
from sonine_gen.validation import reference as ref


def test_state_scene_equals_the_general_scene():
    pts = sample_box(500, seed=11)
    st, gen = state_d3.evaluate(**pts), tracer_d3.evaluate(**pts)
    for k in ("theta", "tau0", "gamma", "gamma0"):
        np.testing.assert_allclose(st[k], gen[k], rtol=2e-15, atol=0)  # same formulas, other CSE grouping: a few ulps
    np.testing.assert_allclose(st["relax_C"] / st["relax_A"], gen["relax_ratio"], rtol=1e-14, atol=0)


def test_state_closures_against_the_reference():
    """chi, chi0, R, R0 of 5.1, 5.2, 2.10, 2.21 at 50 digits (the reference's own transcription)."""
    pts = sample_box(40, seed=12)
    st = state_d3.evaluate(**pts)
    with mp.workdps(50):
        for i in range(40):
            phi, om = pts["phi"][i], pts["omega"][i]
            want = {"chi": ref.chi(phi), "chi0": ref.chi0(phi, om), "R": ref.R(phi), "R0": ref.R0(phi, om)}
            for k, v in want.items():
                assert abs(st[k][i] / float(v) - 1) < 4e-15, (k, i)


def test_sonine_tables_are_the_engines_exact_values():
    """Every entry is the exact moment of the engine rounded once (bit for bit)."""
    x = sp.Symbol("x")
    for k in range(T.LAGUERRE.shape[0]):
        coeffs = dict(sp.Poly(sonine(k, x).subs(d_sym, 3), x).terms())
        assert [T.LAGUERRE[k, j] for j in range(k + 1)] == [float(coeffs.get((j,), 0)) for j in range(k + 1)]
    for k in range(4):
        h = sonine(k, v2).subs(d_sym, 3)
        hp, hpp = sp.diff(h, v2), sp.diff(h, v2, 2)
        for l_ in range(4):
            p = sonine(l_, v2).subs(d_sym, 3)
            drift = maxwell_moment(p * (2 * v2 * hp + h) * v2, sp.Integer(1)).subs(d_sym, 3)
            diffusion = -maxwell_moment(p * (10 * hp + 4 * v2 * hpp) * v2, sp.Integer(1)).subs(d_sym, 3)
            assert (T.FP_DRIFT[k, l_], T.FP_DIFFUSION[k, l_]) == (float(drift), float(diffusion))
    assert np.count_nonzero(T.FP_DRIFT[:4, :4]) > 4 and not T.FP_DRIFT.flags.writeable
