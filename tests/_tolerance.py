"""Error measure shared by the comparisons against the mpmath reference: see
:mod:`sonine_gen.accuracy` (relative error; for the outputs that change sign, error against
the size of the terms that form them)."""

from sonine_gen.accuracy import error, term_scale  # noqa: F401
