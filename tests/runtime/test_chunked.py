"""The generated evaluate works in blocks of _runtime.CHUNK points (issue 7): the result must not
depend on the block size or on the other points of the call, bit for bit (every operation is
elementwise; each Newton iteration stops per element, and the root guesses are per element)."""

import numpy as np

from sonine_gen.generated import _runtime, segregation_d3, tracer_d3
from sonine_gen.runtime.sweep import sample_box

ARGS = ("mu", "omega", "alpha", "alpha0", "phi", "tex")


def test_results_do_not_depend_on_the_block_size():
    p = sample_box(20000, seed=3)  # three blocks of 8192, the last one partial
    whole = tracer_d3.evaluate(**p)
    assert _runtime.CHUNK < 20000
    for chunk in (1, 777, 20000):
        n = 40 if chunk == 1 else 20000
        got = _runtime._chunked(tracer_d3._block, [p[k][:n] for k in ARGS], (n,), tracer_d3.OUTPUT_KEYS, chunk=chunk)
        for k in tracer_d3.OUTPUT_KEYS:
            assert np.array_equal(got[k], whole[k][:n]), (chunk, k)


def test_scalar_and_broadcast_calls_equal_the_batch():
    p = sample_box(50, seed=4)
    batch = segregation_d3.evaluate(**p)
    for i in (0, 17, 49):
        one = segregation_d3.evaluate(**{k: float(v[i]) for k, v in p.items()})
        assert all(one[k].shape == () and one[k] == batch[k][i] for k in batch)
    grid = tracer_d3.evaluate(mu=p["mu"][:5, None], omega=2.0, alpha=0.8, alpha0=p["alpha0"][None, :4], phi=0.2, tex=1.0)
    assert grid["D0_2"].shape == (5, 4)
    ref = tracer_d3.evaluate(mu=np.repeat(p["mu"][:5], 4), omega=2.0, alpha=0.8, alpha0=np.tile(p["alpha0"][:4], 5),
                             phi=0.2, tex=1.0)
    assert np.array_equal(grid["D0_2"].ravel(), ref["D0_2"])
