"""Shared fixtures: a seeded sampler of the parameter box of the core-toolkit issue."""

import pytest

from sonine_gen.generated import tracer_d3
from sonine_gen.validation.reference import KEYS as REFERENCE_KEYS
from sonine_gen.runtime.sweep import sample_box  # noqa: F401  (re-exported for the tests)

#: the coefficients the reference returns by default, and the further outputs of the general
#: and dilute scenes (resonance, the coupling Phi of b21, the Sonine determinants, the decay
#: rate 6.7, segregation 8.3): imported from where they are written, not retyped
KEYS = REFERENCE_KEYS
EXTRA_KEYS = tuple(k for k in tracer_d3.OUTPUT_KEYS if k not in REFERENCE_KEYS)


@pytest.fixture(scope="session")
def box_points():
    return sample_box(2000, seed=20261213)
