"""Shared fixtures: a seeded sampler of the parameter box of the core-toolkit issue."""

import numpy as np
import pytest

KEYS = (
    "theta", "tau0", "gamma", "gamma0", "zeta", "zeta0",
    "nu1", "nu2", "nu3", "nu4", "nu5", "nu6",
    "D0_1", "D0_2", "D_1", "D_2", "DT_1", "DT_2", "DU_1", "DU_2",
)
#: further outputs of the general and dilute scenes (issue 8: resonance; the coupling Phi of
#: b21; the Sonine determinants and the decay rate 6.7 of the stability scan; 8.3: segregation)
EXTRA_KEYS = ("relax_ratio", "Phi", "detT_1", "detT_2", "det0_2", "decay_1", "decay_2", "pstar", "xi",
              "Lambda_1", "Lambda_g_1", "Lambda_2", "Lambda_g_2")


def sample_box(n: int, seed: int) -> dict[str, np.ndarray]:
    """mu in [1e-2, 1e2] log-uniform, omega in [0.2, 5], alpha, alpha0 in [0.3, 1],
    phi in [1e-4, 0.45] (log-uniform below 0.01, uniform above: half the points each),
    T_ex* in [1e-3, 1e2] log-uniform."""
    rng = np.random.default_rng(seed)
    low = rng.random(n) < 0.5
    phi = np.where(low, 10 ** rng.uniform(-4, -2, n), rng.uniform(0.01, 0.45, n))
    return {
        "mu": 10 ** rng.uniform(-2, 2, n),
        "omega": rng.uniform(0.2, 5, n),
        "alpha": rng.uniform(0.3, 1, n),
        "alpha0": rng.uniform(0.3, 1, n),
        "phi": phi,
        "tex": 10 ** rng.uniform(-3, 2, n),
    }


@pytest.fixture(scope="session")
def box_points():
    return sample_box(2000, seed=20261213)
