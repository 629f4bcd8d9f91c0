# ----------------------------------------------------------------------------
# GENERATED FILE - DO NOT EDIT.
# Produced by sonine_gen.build (sonine_gen.engine.printers) from the scene "(shared runtime)" with SymPy 1.14.0.
# Regenerate with `make`; CI fails when this file differs from a regeneration.
# ----------------------------------------------------------------------------
"""Input validation, chunked evaluation and the root solver of the generated modules (numpy only).

A real source file (linted and tested like any other); `make` copies it to
``generated/_runtime.py`` under the generated-file header, so that the generated package is
self-contained.  Each generated module passes its ``PARAMS`` (name -> (low, high, doc)) and
``INTERVALS`` (name -> interval text such as "(0.0, 1.0]", whose brackets say which ends are
admitted) to :func:`_prepare`.
"""

import numpy

_EPS = numpy.finfo(numpy.float64).eps


def _as_array(name, value):
    try:
        x = numpy.asarray(value, dtype=numpy.float64)
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be a real number or array of real numbers, got {value!r}") from None
    return x


def _check_range(name, x, lo, hi, interval):
    """ValueError unless every element of ``x`` lies in ``interval`` ("(lo, hi]" etc.)."""
    if numpy.isnan(x).any():
        raise ValueError(f"{name} contains NaN; valid range is {interval}")
    bad = (x <= lo) if interval[0] == "(" else (x < lo)
    bad = bad | ((x >= hi) if interval[-1] == ")" else (x > hi))
    if bad.any():
        first = float(x[bad].flat[0]) if x.ndim else float(x)
        raise ValueError(f"{name} must lie in {interval}, got {first!r}")


def _prepare(params, intervals, args):
    """Validate the inputs ``args`` (name -> value) against ``params`` (name -> (low, high,
    doc)) and ``intervals`` (name -> interval text) and broadcast them to one shape: every
    array the formulas see has that shape, so a constant expression needs no shape trick."""
    arrays = {}
    for name, (lo, hi, _doc) in params.items():
        x = _as_array(name, args[name])
        _check_range(name, x, lo, hi, intervals[name])
        arrays[name] = x
    try:
        shape = numpy.broadcast_shapes(*(a.shape for a in arrays.values()))
    except ValueError:
        shapes = ", ".join(f"{k}={a.shape}" for k, a in arrays.items())
        raise ValueError(f"parameter shapes do not broadcast: {shapes}") from None
    return {k: numpy.broadcast_to(a, shape) for k, a in arrays.items()}, shape


#: points per block of the chunked evaluation: the ~1000 temporaries of a block then stay in
#: the CPU caches (8192 float64 = 64 kB each); whole 10^6-point arrays ran 3-5x slower
#: (issue 7, docs/performance.md)
CHUNK = 8192


def _chunked(block, args, shape, keys, chunk=CHUNK):
    """Evaluate ``block`` (the scene's formulas on 1-d arrays) over the broadcast inputs
    ``args`` in blocks of ``chunk`` points and assemble the outputs in ``shape``.  Every
    operation is elementwise and the roots stop per element, so the result does not depend
    on the chunk size (bit for bit)."""
    flat = [numpy.ravel(a) for a in args]
    n = flat[0].size
    out = {k: numpy.empty(n) for k in keys}
    for i in range(0, n, chunk):
        part = block(*(f[i:i + chunk] for f in flat))
        for k in keys:
            out[k][i:i + chunk] = part[k]
    return {k: v.reshape(shape) for k, v in out.items()}


def _monotone_newton(fun, x, maxiter=200, guess=None):
    """Newton's method for f(x) = 0 from a start to the right of the root of a function
    that is convex and increasing there: the iterates decrease monotonically to the root.
    ``fun(x)`` returns (f, f').  An element stops once its step is at rounding level or
    once the step turns non-positive: in exact arithmetic every step is positive, so a
    non-positive one means the rounding noise of f has been reached (without this test an
    element can cycle between two neighbouring floats).  Elements stop independently, so a
    result does not depend on the other elements of the batch.  With ``guess`` (Root.guess),
    one Newton step from it replaces ``x`` where it lands left of ``x`` with a positive slope
    (for a residual convex between guess and root, at or right of the root)."""
    x = numpy.asarray(x, dtype=numpy.float64)
    if guess is not None:
        with numpy.errstate(all="ignore"):  # a guess outside the domain is simply not used
            f, fp = fun(guess)
            g = guess - f / fp
        x = numpy.where((fp > 0.0) & (g < x), g, x)
    done = numpy.zeros(numpy.shape(x), dtype=bool)
    for _ in range(maxiter):
        f, fp = fun(x)
        step = numpy.where(done, 0.0, f / fp)
        x = x - step
        done = done | (numpy.abs(step) <= 4.0 * _EPS * numpy.abs(x)) | (step <= 0.0)
        if done.all():
            return x
    raise RuntimeError("Newton iteration did not converge")  # pragma: no cover
