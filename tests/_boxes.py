"""Random points of the whole admitted box (the generated scenes' ranges, not the tested
float64 domain of ``runtime.sweep.sample_box``), for the finiteness checks of the Sonine state."""

import numpy as np


def admitted_box(n: int, seed: int) -> dict[str, np.ndarray]:
    """``n`` seeded points: mu in [1e-4, 1e4] and T_ex* in [1e-4, 1e4] log-uniform, omega in
    [0.1, 10] log-uniform, alpha, alpha0 in [1e-3, 1], phi in [1e-3, 0.59]."""
    rng = np.random.default_rng(seed)
    return dict(mu=10 ** rng.uniform(-4, 4, n), omega=10 ** rng.uniform(-1, 1, n), alpha=rng.uniform(1e-3, 1, n),
                alpha0=rng.uniform(1e-3, 1, n), phi=rng.uniform(1e-3, 0.59, n), tex=10 ** rng.uniform(-4, 4, n))
