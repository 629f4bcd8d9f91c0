"""Points for the checks of the Sonine state: the corners both its state and its first-order
transport are checked at, and random points of the whole admitted box (the generated scenes'
ranges, not the tested float64 domain of ``runtime.sweep.sample_box``) for finiteness."""

import numpy as np


def admitted_box(n: int, seed: int) -> dict[str, np.ndarray]:
    """``n`` seeded points: mu in [1e-4, 1e4] and T_ex* in [1e-4, 1e4] log-uniform, omega in
    [0.1, 10] log-uniform, alpha, alpha0 in [1e-3, 1], phi in [1e-3, 0.59]."""
    rng = np.random.default_rng(seed)
    return dict(mu=10 ** rng.uniform(-4, 4, n), omega=10 ** rng.uniform(-1, 1, n), alpha=rng.uniform(1e-3, 1, n),
                alpha0=rng.uniform(1e-3, 1, n), phi=rng.uniform(1e-3, 0.59, n), tex=10 ** rng.uniform(-4, 4, n))


#: extreme mass ratios and the near-elastic corner, then a light tracer at a weak bath
CORNERS = [
    dict(mu=1e-4, omega=1.0, alpha=0.7, alpha0=0.3, phi=0.3, tex=1.0),
    dict(mu=1e4, omega=3.0, alpha=0.7, alpha0=0.9, phi=0.1, tex=0.1),
    dict(mu=2.0, omega=1.0, alpha=1 - 1e-12, alpha0=1 - 1e-12, phi=0.2, tex=5.0),
    dict(mu=0.5, omega=0.5, alpha=0.5, alpha0=0.5, phi=0.05, tex=100.0),
]
