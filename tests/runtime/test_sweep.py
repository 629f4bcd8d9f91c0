"""Sweeps through dask: the chunked evaluation equals the plain numpy one bit for bit."""

import numpy as np
import pytest

import sonine_gen
from sonine_gen.generated import tracer_dry_d3
from sonine_gen.runtime.sweep import sweep

pytest.importorskip("dask")


def test_sweep_equals_numpy_on_the_local_scheduler():
    mu = np.geomspace(0.1, 10, 60)[:, None]
    omega = np.linspace(0.3, 4, 50)[None, :]
    kw = dict(mu=mu, omega=omega, alpha=0.8, alpha0=0.7, phi=0.2, tex=0.1)
    got = sweep(chunks=(16, 20), scheduler="threads", **kw)
    want = sonine_gen.evaluate(**kw)
    assert set(got) == set(want)
    for k in want:
        assert got[k].shape == (60, 50) and np.array_equal(got[k], want[k], equal_nan=True), k


def test_sweep_of_another_scene_lazy_and_selected_keys():
    kw = dict(mu=np.geomspace(0.1, 10, 30), omega=2.0, alpha=0.9, alpha0=0.9, phi=0.1)
    lazy = sweep(tracer_dry_d3.evaluate, chunks=7, keys=["Lambda_1"], compute=False, **kw)
    assert list(lazy) == ["Lambda_1"] and hasattr(lazy["Lambda_1"], "compute")
    assert np.array_equal(lazy["Lambda_1"].compute(scheduler="sync"), tracer_dry_d3.evaluate(**kw)["Lambda_1"])


def test_sweep_errors():
    with pytest.raises(ValueError, match="alpha"):
        sweep(mu=1.0, omega=1.0, alpha=2.0, alpha0=1.0, phi=0.1, tex=1.0)
    with pytest.raises(ValueError, match="unknown output"):
        sweep(mu=1.0, omega=1.0, alpha=1.0, alpha0=1.0, phi=0.1, tex=1.0, keys=["nope"])
    with pytest.raises(ValueError, match="broadcast"):
        sweep(mu=np.ones(3), omega=np.ones(4), alpha=1.0, alpha0=1.0, phi=0.1, tex=1.0)
