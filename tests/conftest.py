"""Shared fixtures: a seeded sampler of the parameter box of the core-toolkit issue."""

import pytest

from sonine_gen.generated import tracer_d3
from sonine_gen.validation.paper import PaperNotFound
from sonine_gen.validation.reference import KEYS as REFERENCE_KEYS
from sonine_gen.runtime.sweep import sample_box  # noqa: F401  (re-exported for the tests)

#: the coefficients the reference returns by default, and the further outputs of the general
#: and dilute scenes (resonance, the coupling Phi of b21, the Sonine determinants, the decay
#: rate 6.7, segregation 8.3): imported from where they are written, not retyped
KEYS = REFERENCE_KEYS
EXTRA_KEYS = tuple(k for k in tracer_d3.OUTPUT_KEYS if k not in REFERENCE_KEYS)

#: xdist groups (``make test`` runs ``--dist loadgroup``): the tests that need one slow, per-process
#: derivation run on one worker, so that it is done once and the other worker goes on meanwhile.
#: SHEET: the formula sheet of every scene (about a minute); NONGAUSSIAN_MODEL: the moment
#: equations of the non-Gaussian state, ``derivations.nongaussian.steady_residuals(3)`` (half a minute)
SHEET, NONGAUSSIAN_MODEL = "formula_sheet", "nongaussian_model"


@pytest.fixture(scope="session")
def box_points():
    return sample_box(2000, seed=20261213)


@pytest.hookimpl(wrapper=True)
def pytest_runtest_call(item):
    """A test that reads the paper's LaTeX source is skipped, with the one-line reason, when
    the source is absent (validation.paper.PaperNotFound: $SONINE_GEN_PAPER or ../shared);
    in CI it is present and every such test runs."""
    try:
        return (yield)
    except PaperNotFound as exc:
        pytest.skip(str(exc))
