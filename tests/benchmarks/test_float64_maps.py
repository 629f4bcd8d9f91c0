"""Issue 7, item 2: the float64 generated code against the 50-digit reference on a coarse
version of the stability maps (benchmarks/float64_maps.py, `make maps`): worst error of every
output <= 1e-12 in the measure of sonine_gen.validation.accuracy, including the points exactly at
alpha = 1, mu = omega = 1 (and their neighbourhood down to 1e-12), phi = 1e-12 and the dilute
scene (phi = 0 at fixed lambda)."""


import numpy as np

from sonine_gen.validation import accuracy
from benchmarks import float64_maps

TARGET = 1e-12


def test_coarse_maps_within_target():
    res = float64_maps.run(coarse=True, progress=False)
    # the grids reach the corners the issue names
    pts = accuracy.flat(res["alpha0 = alpha, omega = 1"][0])
    assert np.isclose((1 - pts["alpha"]).min(), 1e-12, rtol=1e-3) and pts["mu"].min() == 1e-4 and pts["mu"].max() == 1e4
    eq = accuracy.flat(res["equivalent point, alpha = alpha0 = 0.9"][0])
    assert ((eq["mu"] == 1) & (eq["omega"] == 1)).any() and np.abs(eq["mu"] - 1)[eq["mu"] != 1].min() < 1e-11
    ex = res["exact points"][0]
    assert (ex["alpha"] == 1).any() and ((ex["mu"] == 1) & (ex["omega"] == 1)).any() and ex["phi"].min() == 1e-12
    n_keys = {title: len(errs) for title, (_, errs, _) in res.items()}
    assert min(n_keys.values()) >= 20 and n_keys["alpha0 = alpha, omega = 1"] == 33  # every output of the general scene
    table = float64_maps.worst_table(res)
    bad = {k: (e, where) for k, e, where in table if not e <= TARGET}
    assert not bad, bad


def test_error_measure_catches_a_perturbation():
    """The measure is not blind: a relative perturbation of 1e-11 of zeta0* near the elastic
    point is above target, and a signed output is measured in units of its term size."""
    p = accuracy.stack([dict(mu=10.0, omega=0.1, alpha=1 - 1e-12, alpha0=1 - 1e-12, phi=0.1, tex=1.0)])
    ref = accuracy.reference_arrays(p)
    bad = dict(ref)
    bad["zeta0"] = ref["zeta0"] * (1 + 1e-11)
    assert accuracy.error("zeta0", bad["zeta0"], ref)[0] > 5e-12
    signed = accuracy.error("DT_1", ref["DT_1"] + 1e-9 * accuracy.term_scale("DT_1", ref), ref)[0]
    assert np.isclose(signed, 1e-9, rtol=1e-6)
