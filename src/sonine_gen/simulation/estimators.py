"""What the DSMC's records estimate: the per-sample kurtosis and its finite-N bias (issue 17).

:meth:`simulation.dsmc.Simulation.block` (and :mod:`simulation.event_driven`) average the
per-sample ratio (3/5) <v^4>/<v^2>^2 - 1 over the N particles of each species.  A ratio of
sample means is biased at order 1/N; :func:`measured` returns a record's value as an estimate
of the N -> infinity one, which is what the kinetic theory predicts.  :func:`batch_stats` checks
that a record's block means are independent, so that their standard error is its error.
"""

from __future__ import annotations

import math

import numpy as np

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


#: the quantities whose block means get the independence checks of :func:`batch_stats`
BATCH_KEYS = ("theta", "tau0", "a2", "a2_0", "D0_einstein", "theta_balance", "tau0_balance")
#: block groupings of the batch-means check
BATCH_GROUPS = (1, 2, 4)


def batch_stats(x: np.ndarray) -> dict:
    """Checks that the block means ``x`` are independent, so that their standard error is the
    error: ``err_groups_1_2_4``, the standard error from the means of 1, 2 and 4 consecutive
    blocks (the same within its scatter when the blocks are independent, growing with the
    grouping when they are correlated), and ``lag1``, the lag-1 correlation of the block means
    (-1/n on average for independent blocks)."""
    errs = [float(x[: len(x) // g * g].reshape(-1, g).mean(1).std(ddof=1) / math.sqrt(len(x) // g))
            for g in BATCH_GROUPS]
    # constant block means (theta_balance of elastic grains, exactly 1) have no correlation to measure
    lag1 = float(np.corrcoef(x[:-1], x[1:])[0, 1]) if np.ptp(x) > 0 else 0.0
    return {"err_groups_1_2_4": errs, "lag1": lag1}
