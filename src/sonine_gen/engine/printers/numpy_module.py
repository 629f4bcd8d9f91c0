"""Printer: a :class:`~sonine_gen.engine.scene.Scene` to a numpy module (LaTeX: :mod:`sonine_gen.engine.printers.latex_sheet`).

The numpy module imports only numpy.  Consecutive definitions are grouped into blocks
between the roots; each block goes through SymPy's common-subexpression elimination once,
so shared factors (powers of beta, the prefactors of Appendix C, ...) are computed once.
Roots are solved by the monotone Newton iteration described in :class:`Root`.

Output is deterministic: the same SymPy version and the same scene give the same bytes
(the build script also fixes PYTHONHASHSEED).
"""

from __future__ import annotations

import textwrap
from pathlib import Path

import sympy as sp
from sympy.printing.numpy import NumPyPrinter
from sympy.printing.precedence import PRECEDENCE

from sonine_gen.engine.plan import Assignment, count_ops, evaluation_plan
from sonine_gen.engine.printers.powers import product_text
from sonine_gen.engine.scene import Scene

HEADER = '''\
# ----------------------------------------------------------------------------
# GENERATED FILE - DO NOT EDIT.
# Produced by {producer} from the scene "{scene}" with SymPy {sympy_version}.
# Regenerate with `make`; CI fails when this file differs from a regeneration.
# ----------------------------------------------------------------------------
'''




class _Printer(NumPyPrinter):
    """NumPy printer with elementwise Min/Max (SymPy prints amin/amax over an axis) and the
    plan's products (``Plan.products``) spelled with numpy.sqrt."""

    def __init__(self, settings, products=None):
        super().__init__(settings)
        self.products = products or {}

    def _print_Pow(self, expr, rational=False):
        b, e = expr.base, expr.exp
        p = None if e == 2 else self.products.get(expr)  # numpy squares natively
        if p is None:
            return super()._print_Pow(expr, rational=rational)
        base = self.parenthesize(b, PRECEDENCE["Pow"], strict=True)  # a power as base: (x**a)*(x**a)
        return product_text(p, base, f"numpy.sqrt({self._print(b)})", "1")

    def _print_Min(self, expr):
        return self._nested("numpy.minimum", expr.args)

    def _print_Max(self, expr):
        return self._nested("numpy.maximum", expr.args)

    def _nested(self, fn, args):
        out = self._print(args[0])
        for a in args[1:]:
            out = f"{fn}({out}, {self._print(a)})"
        return out


def _printer(products=None) -> _Printer:
    return _Printer({"fully_qualified_modules": True, "allow_unknown_functions": False}, products)


def _pyname(sym: sp.Symbol) -> str:
    return sym.name




def runtime_module(producer: str) -> str:
    """``generated/_runtime.py``: a copy of :mod:`numpy_runtime` (the helpers every generated
    module imports) under the generated-file header."""
    src = Path(__file__).with_name("numpy_runtime.py").read_text()
    return HEADER.format(producer=producer, scene="(shared runtime)", sympy_version=sp.__version__) + src


def numpy_module(scene: Scene, producer: str) -> str:
    scene = scene.pruned()
    plan = evaluation_plan(scene)
    pr = _printer(plan.products)
    params = scene.inputs
    argnames = [p.symbol.name for p in params]
    lines: list[str] = []
    lines.append(HEADER.format(producer=producer, scene=scene.name, sympy_version=sp.__version__))
    outputs = scene.documented()
    doc = scene.doc.strip() + "\n\nInputs (``PARAMS``: name -> (low, high, doc); ``INTERVALS``: which ends are admitted):\n\n"
    doc += "\n".join(f"* ``{p.symbol.name}`` in {p.interval()}: {p.doc}" for p in params)
    doc += "\n\nOutputs of :func:`evaluate` (``OUTPUTS``: key -> meaning; dict of float64 arrays):\n\n"
    doc += "\n".join(f"* ``{k}``: {v}" for k, v in outputs.items())
    lines.append('"""' + doc + '\n"""\n')
    lines.append("import numpy\n")
    lines.append("from ._runtime import _chunked, _monotone_newton, _prepare  # noqa: F401\n")
    lines.append(f"SCENE = {scene.name!r}")
    lines.append(f"OPERATION_COUNT = {count_ops(scene)}  # SymPy count_ops of the emitted steps\n")
    lines.append("#: input name -> (low, high, meaning)")
    lines.append("PARAMS = {")
    for p in params:
        hi = "float('inf')" if p.hi == float("inf") else repr(float(p.hi))
        lines.append(f"    {p.symbol.name!r}: ({float(p.lo)!r}, {hi}, {p.doc!r}),")
    lines.append("}")
    lines.append("#: input name -> valid interval; a round bracket excludes that end")
    lines.append("INTERVALS = {" + ", ".join(f"{p.symbol.name!r}: {p.interval()!r}" for p in params) + "}")
    lines.append("#: output key -> meaning (equation labels of the paper)")
    lines.append("OUTPUTS = {")
    lines.extend(f"    {k!r}: {v!r}," for k, v in outputs.items())
    lines.append("}")
    lines.append("OUTPUT_KEYS = tuple(OUTPUTS)\n")

    # Roots: one residual function each.
    body: list[str] = []
    ind = "    "
    for a in plan:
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
        guess = "" if s.guess is None else f", guess={pr.doprint(s.guess)}"
        body.append(f"{ind}{x.name} = _monotone_newton(_residual_{x.name}, {pr.doprint(s.start)}{guess})")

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
    lines.append(f"{ind}_args, _shape = _prepare(PARAMS, INTERVALS, {{{', '.join(f'{a!r}: {a}' for a in argnames)}}})")
    lines.append(f"{ind}return _chunked(_block, [_args[a] for a in {tuple(argnames)!r}], _shape, OUTPUT_KEYS)")
    lines.append(f"\n\ndef _block({sig}):")
    lines.append(f'{ind}"""The formulas of the scene on 1-d arrays of valid inputs (one block of :func:`evaluate`)."""')
    lines.extend(body)
    lines.append(f"{ind}return {{")
    for k, e in scene.outputs.items():
        lines.append(f"{ind}{ind}{k!r}: {pr.doprint(e)},")
    lines.append(f"{ind}}}")

    lines.append("")
    return "\n".join(lines)
