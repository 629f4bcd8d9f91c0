"""The time-step-free simulation of the grains (sonine_gen.simulation.event_driven): controls with
exact answers.  Elastic grains in the bath are Maxwellian at T_ex; the candidate process gives
the Enskog collision frequency of N - 1 partners; and the per-sample kurtosis estimator of both
simulations has its delta-method bias -(2/3)/N, which the ratio of mean moments does not."""

import math

import numpy as np
import pytest

import sonine_gen

from sonine_gen.simulation import event_driven
from sonine_gen.simulation.dsmc import Params

ELASTIC = Params(mu=8.0, omega=2.0, alpha=1.0, alpha0=1.0, phi=0.3, tex=10.0)


@pytest.fixture(scope="module")
def small():
    """100 grains for 8000 mean free times (a few seconds)."""
    return event_driven.run(ELASTIC, 100, t_burn=20, t_run=8000, seed=11)


def test_elastic_grains_are_at_the_bath_temperature(small):
    assert abs(small["theta"] - 1) < 3 * small["theta_err"]
    assert small["theta_err"] < 3e-3


def test_collision_frequency_is_enskog_with_n_minus_one_partners(small):
    # Poisson count: relative error 1/sqrt(collisions); the sampled <|g|> adds less
    err = 1 / math.sqrt(small["nu_gg"] * 100 * 8000 / 2 * small["tau_c"])
    assert small["nu_gg"] / small["nu_gg_enskog"] == pytest.approx(1 - 1 / 100, abs=4 * err)


def test_per_sample_kurtosis_carries_its_finite_n_bias(small):
    """(3/5) <v^4>/<v^2>^2 - 1 per sample: E = a2 - (2/3)(1 + a2)/N + O(N^-2) for independent
    velocities (the delta method with the Maxwellian's 3, 15, 105): -0.0067 at N = 100, 7 of its
    errors from 0."""
    assert abs(small["a2"] + 2 / 3 / 100) < 3 * small["a2_err"]
    assert abs(small["a2"]) > 4 * small["a2_err"]
    assert abs(small["a2_ratio_of_means"]) < 3 * small["a2_ratio_of_means_err"]


def test_theta_of_the_internal_motion_has_no_drift_bias():
    """50 grains at alpha = 0.5 (phi = 0.3, T_ex* = 10): theta measured about the grains' mean
    velocity, over N - 1 degrees of freedom, is the Sonine state's within 3 sigma.  In the lab
    frame it would read (1 - theta)/N = 0.0078 higher (the mean velocity is a mode at T_ex), more
    than six of the errors (8.1 here); what remains of the finite-N effect, -4e-4 +- 3e-4 at 50 grains (-1.3e-3 at
    20: docs/non_gaussian_state.md), is below the error."""
    p = Params(mu=8.0, omega=2.0, alpha=0.5, alpha0=0.5, phi=0.3, tex=10.0)
    want = float(sonine_gen.evaluate(**{k: np.array([v]) for k, v in vars(p).items()},
                                     reference_state="sonine")["theta"][0])
    r = event_driven.run(p, 50, t_burn=50, t_run=25000, seed=5)
    assert abs(r["theta"] - want) < 3 * r["theta_err"]
    assert (1 - want) / 50 > 6 * r["theta_err"]
    # in the lab frame the mean velocity, an Ornstein-Uhlenbeck mode at T_ex, adds its share 1/N:
    # per sample theta_lab = (N - 1)/N theta + theta_cm/N, so this checks <theta_cm> = 1; its time
    # average over gamma t ~ 3500 relaxation times of the mode scatters by sqrt(2/3 / (gamma t)) ~ 0.014
    assert abs(50 * (r["theta_lab"] - 49 / 50 * r["theta"]) - 1) < 0.05


def test_input_errors():
    with pytest.raises(ValueError, match="n_grains"):
        event_driven.run(ELASTIC, 1)
