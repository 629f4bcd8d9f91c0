"""Shared fixtures: a seeded sampler of the parameter box of the core-toolkit issue."""

import numpy as np
import pytest

from sonine_gen.runtime.sweep import sample_box  # noqa: F401  (re-exported for the tests)

KEYS = (
    "theta", "tau0", "gamma", "gamma0", "zeta", "zeta0",
    "nu1", "nu2", "nu3", "nu4", "nu5", "nu6",
    "D0_1", "D0_2", "D_1", "D_2", "DT_1", "DT_2", "DU_1", "DU_2",
)
#: further outputs of the general and dilute scenes (issue 8: resonance; the coupling Phi of
#: b21; the Sonine determinants and the decay rate 6.7 of the stability scan; 8.3: segregation)
EXTRA_KEYS = ("relax_ratio", "Phi", "detT_1", "detT_2", "det0_2", "decay_1", "decay_2", "pstar", "xi",
              "Lambda_1", "Lambda_g_1", "Lambda_2", "Lambda_g_2")


@pytest.fixture(scope="session")
def box_points():
    return sample_box(2000, seed=20261213)
