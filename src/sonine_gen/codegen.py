"""Printer: a :class:`~sonine_gen.scene.Scene` to a numpy module (LaTeX: :mod:`sonine_gen.sheet`).

The numpy module imports only numpy.  Consecutive definitions are grouped into blocks
between the roots; each block goes through SymPy's common-subexpression elimination once,
so shared factors (powers of beta, the prefactors of Appendix C, ...) are computed once.
Roots are solved by the monotone Newton iteration described in :class:`Root`.

Output is deterministic: the same SymPy version and the same scene give the same bytes
(the build script also fixes PYTHONHASHSEED).
"""

from __future__ import annotations

import textwrap
from dataclasses import dataclass

import sympy as sp
from sympy.printing.numpy import NumPyPrinter

from .scene import Def, Root, Scene

HEADER = '''\
# ----------------------------------------------------------------------------
# GENERATED FILE - DO NOT EDIT.
# Produced by {producer} from the scene "{scene}" with SymPy {sympy_version}.
# Regenerate with `make`; CI fails when this file differs from a regeneration.
# ----------------------------------------------------------------------------
'''


#: largest |exponent| of an integer or half-integer power written as a product (the scenes
#: use up to 11/2): numpy's ``**`` is a libm ``pow`` call per element except for the exponents
#: 2, -1, 1/2 it special-cases, and a product is several times cheaper (docs/performance.md)
MAX_EXPANDED = 6


class _Printer(NumPyPrinter):
    """NumPy printer with elementwise Min/Max (SymPy prints amin/amax over an axis) and small
    integer and half-integer powers as products of the base and numpy.sqrt of it."""

    def _print_Pow(self, expr, rational=False):
        b, e = expr.base, expr.exp
        twice = 2 * e
        if not (twice.is_Integer and 2 < abs(twice) <= 2 * MAX_EXPANDED and e != -1 and e != 2):
            return super()._print_Pow(expr, rational=rational)
        base = self.parenthesize(b, 60, strict=True)  # 60: PRECEDENCE["Mul"], binds the product
        k = abs(int(twice))
        factors = [base] * (k // 2) + ([f"numpy.sqrt({self._print(b)})"] if k % 2 else [])
        prod = "(" + "*".join(factors) + ")"
        return f"(1/{prod})" if e < 0 else prod

    def _print_Min(self, expr):
        return self._nested("numpy.minimum", expr.args)

    def _print_Max(self, expr):
        return self._nested("numpy.maximum", expr.args)

    def _nested(self, fn, args):
        out = self._print(args[0])
        for a in args[1:]:
            out = f"{fn}({out}, {self._print(a)})"
        return out


def _printer() -> _Printer:
    return _Printer({"fully_qualified_modules": True, "allow_unknown_functions": False})


def _pyname(sym: sp.Symbol) -> str:
    return sym.name


@dataclass(frozen=True)
class Assignment:
    """``name = expr`` in evaluation order; ``label`` is the paper's equation label (or "")."""

    name: sp.Symbol
    expr: sp.Expr
    label: str = ""


@dataclass(frozen=True)
class Solve:
    """Root ``root.name`` by monotone Newton: per iteration the shared subexpressions
    ``residual`` (CSE of f and f'), then ``f`` and ``fp`` = df/d(root.name)."""

    root: Root
    residual: list[Assignment]
    f: sp.Expr
    fp: sp.Expr


def block_assignments(defs: list[Def], prefix: str) -> list[Assignment]:
    """CSE over one block of definitions: the assignments in the order they must run
    (printer-agnostic, shared by the numpy and C printers)."""
    exprs = [d.expr for d in defs]
    repl, reduced = sp.cse(exprs, symbols=sp.numbered_symbols(prefix), order="canonical")
    # Definitions of a block use earlier ones, so a shared subexpression may contain a
    # name defined inside the block: emit each one lazily, just before its first user.
    rdef = dict(repl)
    order = {s: i for i, (s, _) in enumerate(repl)}
    done: set = set()
    out: list[Assignment] = []

    def need(e):
        for s in sorted(e.free_symbols & rdef.keys(), key=order.__getitem__):
            if s not in done:
                need(rdef[s])
                done.add(s)
                out.append(Assignment(s, rdef[s]))

    for d, e in zip(defs, reduced):
        need(e)
        out.append(Assignment(d.name, e, d.label))
    return out


def evaluation_plan(scene: Scene) -> list[Assignment | Solve]:
    """The steps of the (pruned) scene as printers consume them: consecutive definitions
    grouped into blocks between the roots, each block CSE'd once (temporaries
    ``_c<block>_<i>``), and one :class:`Solve` per root (temporaries ``_r<block>_<i>``).
    One plan for every backend, so the numpy and C evaluators compute the same thing."""
    if not scene._pruned:
        scene = scene.pruned()
    plan: list[Assignment | Solve] = []
    block: list[Def] = []
    nblock = 0

    def flush():
        nonlocal block, nblock
        if block:
            plan.extend(block_assignments(block, f"_c{nblock}_"))
            nblock += 1
            block = []

    for s in scene.steps:
        if isinstance(s, Def):
            block.append(s)
            continue
        x = s.name
        fp = sp.diff(s.residual, x)
        # what does not depend on the root is computed once, before the iteration (with the
        # preceding block, so it shares its subexpressions), not in every residual evaluation
        hoisted: dict = {}
        f_h, fp_h = (_hoist(e, x, hoisted, f"_h{nblock}_") for e in (s.residual, fp))
        block.extend(Def(sym, e) for e, sym in hoisted.items())
        flush()
        repl, (fr, fpr) = sp.cse([f_h, fp_h], symbols=sp.numbered_symbols(f"_r{nblock}_"), order="canonical")
        plan.append(Solve(s, [Assignment(a, b) for a, b in repl], fr, fpr))
    flush()
    return plan


def _hoist(e: sp.Expr, x: sp.Symbol, table: dict, prefix: str) -> sp.Expr:
    """``e`` with its maximal subexpressions free of ``x`` replaced by symbols ``prefix<i>``
    (``table``: subexpression -> symbol, in order of discovery); the x-free factors of a
    product and terms of a sum are grouped into one."""
    if e.is_Atom:
        return e
    if not e.has(x):
        if e not in table:
            table[e] = sp.Symbol(f"{prefix}{len(table)}")
        return table[e]
    if e.is_Add or e.is_Mul:
        free = [a for a in e.args if not a.has(x)]
        dep = [_hoist(a, x, table, prefix) for a in e.args if a.has(x)]
        if len(free) > 1 or (free and not free[0].is_Atom):
            free = [_hoist(e.func(*free), x, table, prefix)]
        return e.func(*free, *dep)
    return e.func(*[_hoist(a, x, table, prefix) for a in e.args])


def _count_ops(scene: Scene) -> int:
    total = 0
    for s in scene.steps:
        total += sp.count_ops(s.expr if isinstance(s, Def) else s.residual)
    return total


_RUNTIME = '''"""Input validation and the root solver shared by the generated modules (numpy only)."""

import numpy

_EPS = numpy.finfo(numpy.float64).eps


def _as_array(name, value):
    try:
        x = numpy.asarray(value, dtype=numpy.float64)
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be a real number or array of real numbers, got {value!r}") from None
    return x


def _check_range(name, x, lo, hi, lo_open, hi_open, interval):
    if numpy.isnan(x).any():
        raise ValueError(f"{name} contains NaN; valid range is {interval}")
    bad = (x <= lo) if lo_open else (x < lo)
    bad = bad | ((x >= hi) if hi_open else (x > hi))
    if bad.any():
        first = float(x[bad].flat[0]) if x.ndim else float(x)
        raise ValueError(f"{name} must lie in {interval}, got {first!r}")


def _prepare(params, args):
    """Validate the inputs (name -> value) against ``params`` (name -> (lo, hi, lo_open,
    hi_open, interval text)) and broadcast them to a common shape."""
    arrays = {}
    for name, (lo, hi, lo_open, hi_open, interval) in params.items():
        x = _as_array(name, args[name])
        _check_range(name, x, lo, hi, lo_open, hi_open, interval)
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
'''


def runtime_module(producer: str) -> str:
    """``generated/_runtime.py``: the helpers every generated module imports (one copy)."""
    return HEADER.format(producer=producer, scene="(shared runtime)", sympy_version=sp.__version__) + _RUNTIME.lstrip("\n")


def numpy_module(scene: Scene, producer: str) -> str:
    scene = scene.pruned()
    pr = _printer()
    params = scene.inputs
    argnames = [p.symbol.name for p in params]
    lines: list[str] = []
    lines.append(HEADER.format(producer=producer, scene=scene.name, sympy_version=sp.__version__))
    doc = scene.doc.strip() + "\n\nInputs (valid ranges):\n\n" + "\n".join(
        f"* ``{p.symbol.name}`` in {p.interval()}: {p.doc}" for p in params
    )
    doc += "\n\nOutputs of :func:`evaluate` (dict of float64 arrays):\n\n" + "\n".join(
        f"* ``{k}``" for k in scene.outputs
    )
    lines.append('"""' + doc + '\n"""\n')
    lines.append("import numpy\n")
    lines.append("from ._runtime import _chunked, _monotone_newton, _prepare  # noqa: F401\n")
    lines.append(f"SCENE = {scene.name!r}")
    lines.append(f"OUTPUT_KEYS = {tuple(scene.outputs)!r}")
    lines.append(f"OPERATION_COUNT = {_count_ops(scene)}  # SymPy count_ops of the emitted steps\n")
    lines.append("#: name -> (lo, hi, lo_open, hi_open, interval text)")
    lines.append("_PARAMS = {")
    for p in params:
        hi = "float('inf')" if p.hi == float("inf") else repr(float(p.hi))
        lines.append(f"    {p.symbol.name!r}: ({p.lo!r}, {hi}, {p.lo_open!r}, {p.hi_open!r}, {p.interval()!r}),")
    lines.append("}\n")

    # Roots: one residual function each.
    body: list[str] = []
    ind = "    "
    for a in evaluation_plan(scene):
        if isinstance(a, Assignment):
            comment = f"  # {a.label}" if a.label else ""
            body.append(f"{ind}{_pyname(a.name)} = {pr.doprint(a.expr)}{comment}")
            continue
        s, x = a.root, a.root.name
        inner = [f"{ind}{ind}{r.name} = {pr.doprint(r.expr)}" for r in a.residual]
        inner.append(f"{ind}{ind}return {pr.doprint(a.f)}, {pr.doprint(a.fp)}")
        label = f" ({s.label})" if s.label else ""
        body.append(f"{ind}# {x.name}: root of its residual{label}; {s.doc}".rstrip("; "))
        body.append(f"{ind}def _residual_{x.name}({x.name}):")
        body.extend(inner)
        guess = "" if s.guess is None else f", guess={pr.doprint(s.guess)} + 0.0 * {argnames[0]}"
        body.append(f"{ind}{x.name} = _monotone_newton(_residual_{x.name}, {pr.doprint(s.start)} + 0.0 * {argnames[0]}{guess})")

    sig = ", ".join(argnames)
    lines.append(f"\ndef evaluate({sig}):")
    lines.append(
        textwrap.indent(
            f'"""All outputs of the scene {scene.name!r} at the given parameters (numpy broadcasting).\n\n'
            "Raises ValueError naming the parameter when an input is outside its valid range,\n"
            "is NaN, or when the shapes do not broadcast.  Evaluated in cache-sized blocks\n"
            '(``_runtime.CHUNK`` points).\n"""',
            ind,
        )
    )
    lines.append(f"{ind}_args, _shape = _prepare(_PARAMS, {{{', '.join(f'{a!r}: {a}' for a in argnames)}}})")
    lines.append(f"{ind}return _chunked(_block, [_args[a] for a in {tuple(argnames)!r}], _shape, OUTPUT_KEYS)")
    lines.append(f"\n\ndef _block({sig}):")
    lines.append(f'{ind}"""The formulas of the scene on 1-d arrays of valid inputs (one block of :func:`evaluate`)."""')
    lines.extend(body)
    lines.append(f"{ind}return {{")
    for k, e in scene.outputs.items():
        lines.append(f"{ind}{ind}{k!r}: {pr.doprint(e)},")
    lines.append(f"{ind}}}")

    # One documented accessor per output key.
    for k in scene.outputs:
        lines.append(f"\n\ndef {k}({sig}):")
        lines.append(f'{ind}"""Output ``{k}`` of :func:`evaluate` (same arguments; computes all outputs)."""')
        lines.append(f"{ind}return evaluate({sig})[{k!r}]")
    lines.append("")
    return "\n".join(lines)
