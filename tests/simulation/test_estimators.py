"""simulation.estimators: the per-sample kurtosis's finite-N bias, and what ``measured`` returns.
The bias itself is measured against an elastic simulation in test_event_driven.py."""

import pytest

from sonine_gen.simulation import estimators


def test_measured_removes_the_kurtosis_estimators_bias():
    """The per-sample kurtosis is biased by -(2/3)(1 + a2)/N (delta method); ``measured`` adds it
    back with each species' own count and leaves every other key as it is."""
    rec = {"a2": 0.012, "N": 2000, "a2_0": -0.003, "N0": 10000, "theta": 0.61}
    assert estimators.measured(rec, "a2") == pytest.approx(0.012 + 2 / 3 * 1.012 / 2000, rel=1e-15)
    assert estimators.measured(rec, "a2_0") == pytest.approx(-0.003 + 2 / 3 * 0.997 / 10000, rel=1e-15)
    assert estimators.measured(rec, "theta") == 0.61
