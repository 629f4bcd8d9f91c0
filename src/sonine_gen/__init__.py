"""sonine_gen: Sonine-approximation tracer diffusion coefficients of a granular suspension.

The fast path is generated code: ``sonine_gen.generated.tracer_d3`` (general scene, inputs
mu, omega, alpha, alpha0, phi, tex) and ``sonine_gen.generated.tracer_dilute_d3`` (dilute
scene, inputs mu, omega, alpha, alpha0, lam).  Both import only numpy.
:mod:`sonine_gen.reference` is the independent mpmath evaluator.
"""

from .generated import tracer_d3 as _general
from .generated import tracer_dilute_d3 as _dilute

__version__ = "0.1.0"
OUTPUT_KEYS = _general.OUTPUT_KEYS


def evaluate(mu, omega, alpha, alpha0, phi, tex):
    """All outputs of the general d = 3 scene (see :mod:`sonine_gen.generated.tracer_d3`).

    Parameters broadcast like numpy arrays: ``mu`` = m0/m, ``omega`` = sigma0/sigma,
    ``alpha``, ``alpha0`` coefficients of restitution in (0, 1], ``phi`` volume fraction in
    (0, 0.6), ``tex`` = T_ex* > 0.  Returns a dict of float64 arrays with the keys
    ``OUTPUT_KEYS``; raises ValueError naming the parameter for invalid input.
    """
    return _general.evaluate(mu=mu, omega=omega, alpha=alpha, alpha0=alpha0, phi=phi, tex=tex)


def evaluate_dilute(mu, omega, alpha, alpha0, lam):
    """All outputs of the dilute scene (phi -> 0 at fixed lambda of 2.20); same keys."""
    return _dilute.evaluate(mu=mu, omega=omega, alpha=alpha, alpha0=alpha0, lam=lam)


__all__ = ["evaluate", "evaluate_dilute", "OUTPUT_KEYS", "__version__"]
