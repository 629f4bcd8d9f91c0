"""What the DSMC's records estimate: the per-sample kurtosis and its finite-N bias (issue 17).

:meth:`simulation.dsmc.Simulation.block` (and :mod:`simulation.event_driven`) average the
per-sample ratio (3/5) <v^4>/<v^2>^2 - 1 over the N particles of each species.  A ratio of
sample means is biased at order 1/N; :func:`measured` returns a record's value as an estimate
of the N -> infinity one, which is what the kinetic theory predicts.
"""

from __future__ import annotations

#: the per-sample kurtosis estimators of :meth:`Simulation.block` and the particle count of each
KURTOSIS_N = {"a2": "N", "a2_0": "N0"}


def kurtosis_bias(n: int, a2: float = 0.0) -> float:
    """Bias of the per-sample estimator (3/5) <v^4>/<v^2>^2 - 1 over n velocities, to first order
    in 1/n: the delta method with Var m2 = (mu4 - mu2^2)/n and Cov(m4, m2) = (mu6 - mu4 mu2)/n at
    the Maxwellian's mu2, mu4, mu6 = 3, 15, 105 (T = m = 1) gives -(2/3)(1 + a2)/n.  Checked on
    elastic grains (tests/simulation/test_event_driven.py) and, with N = 500 and 2000 at alpha = 0.5,
    against the ratio of mean moments, which has no such bias (docs/non_gaussian_state.md)."""
    return -2.0 / 3.0 * (1.0 + a2) / n


def measured(record: dict, key: str) -> float:
    """``record[key]`` as an estimate of the N -> infinity value: the kurtosis estimators (keys of
    :data:`KURTOSIS_N`) less their :func:`kurtosis_bias` (+3.4e-4 for the grains' a2 at N = 2000,
    half to a third of a campaign point's error), everything else as measured."""
    x = record[key]
    return x - kurtosis_bias(record[KURTOSIS_N[key]], x) if key in KURTOSIS_N else x
