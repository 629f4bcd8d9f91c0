"""Printer: a :class:`~sonine_gen.engine.scene.Scene` to a self-contained C99 evaluator (issue 7).

The C file computes what the numpy module of the same scene computes, from the same
:func:`sonine_gen.engine.plan.evaluation_plan` (pruned steps, the same CSE blocks, the roots by
the monotone Newton rule of ``_monotone_newton``), one point at a time in a loop.  The
arithmetic follows the numpy module operation for operation where C allows it: x**2 is
x*x (numpy: square), x**-1 is 1.0/x, x**(+-1/2) is sqrt, small integer and half-integer
powers are products of x and sqrt(x) in the same order as the numpy printer writes them
(``expand_powers``, default; off: ``pow`` with a double exponent), other powers ``pow``
(x**(1/3) stays ``pow(x, 1.0/3.0)``, not ``cbrt``, as in numpy); every
number is a double literal, so no integer arithmetic (``1/2``) can occur; pi and the other
constants are the float64 that numpy uses (no ``M_PI``: not C99).  What remains different
is the last bit of the remaining ``pow`` calls (numpy's SIMD power against libm's) and of
sqrt-free libm functions; see tests/test_compiled.py.

Compiled and loaded by :mod:`sonine_gen.runtime.compiled`; `make` writes the sources of the scenes in
sonine_gen/build.py C_SCENES into ``generated/`` (committed, like the numpy modules).
"""

from __future__ import annotations

import json

import sympy as sp
from sympy.printing.c import C99CodePrinter, known_functions_C99
from sympy.printing.precedence import PRECEDENCE

from sonine_gen.engine.printers.powers import product_text
from sonine_gen.engine.rewriting import POWER_EXPANSION
from sonine_gen.engine.plan import Assignment, count_ops, evaluation_plan
from sonine_gen.engine.scene import Scene
from sonine_gen.runtime.c_abi import META_SYMBOL, entry_point

C_HEADER = """\
// ----------------------------------------------------------------------------
// GENERATED FILE - DO NOT EDIT.
// Produced by {producer} from the scene "{scene}" with SymPy {sympy_version}.
// Built on demand by sonine_gen.runtime.compiled (cached by the hash of this text).
// ----------------------------------------------------------------------------
"""

#: the C symbol every compiled scene exports: JSON with scene name, entry point, inputs
#: (name, lo, hi, lo_open, hi_open, interval text) and output keys, so a library describes
#: itself to :mod:`sonine_gen.runtime.compiled`.
#: same values as ``_monotone_newton`` of the generated runtime
MAXITER = 200

#: identifiers of the emitted loop; a scene quantity of the same name would shadow them
_INTERNAL = {"n", "in", "out", "i", "it", "f", "fp", "step", "DBL_EPSILON", "SONINE_MAXITER", META_SYMBOL}
#: math.h names a scene quantity must not shadow (they are suffixed with "_")
_LIBM = {v for v in known_functions_C99.values() if isinstance(v, str)} | {
    "abs", "pow", "sqrt", "fmin", "fmax", "fabs", "cbrt", "errno", "INFINITY", "NAN", "HUGE_VAL"}


class _CPrinter(C99CodePrinter):
    """C99 printer with numpy's operations (see the module docstring) and no math.h macros;
    ``products``: the plan's products of the power rule (x*x*x, x*x*sqrt(x)) instead of
    ``pow``, which is most of the kernel's time."""

    reserved_words = C99CodePrinter.reserved_words | _LIBM

    def __init__(self, products=None):
        super().__init__({"math_macros": {}})
        self.products = products or {}

    def _print_Integer(self, expr):
        return f"{int(expr)}.0"

    def _print_Float(self, expr):
        return repr(float(expr))

    def _print_NumberSymbol(self, expr):
        return repr(float(expr))

    def _print_Pi(self, expr):
        return repr(float(expr))

    def _print_Abs(self, expr):  # SymPy prints int abs() for integer arguments
        return f"fabs({self._print(expr.args[0])})"

    def _print_Pow(self, expr):
        b, e = expr.base, expr.exp
        if e == -1:
            return f"(1.0/{self.parenthesize(b, PRECEDENCE['Pow'], strict=True)})"
        if e == sp.S.Half:
            return f"sqrt({self._print(b)})"
        if e == -sp.S.Half:
            return f"(1.0/sqrt({self._print(b)}))"
        p = self.products.get(expr)
        if p is not None or e == 2:  # x*x even without the power rule, as numpy squares
            base = self.parenthesize(b, PRECEDENCE["Mul"], strict=True)
            return product_text(p or POWER_EXPANSION(2), base, f"sqrt({self._print(b)})", "1.0")
        return f"pow({self._print(b)}, {self._print(e)})"


def _c_string(text: str) -> str:
    return '"' + text.replace("\\", "\\\\").replace('"', '\\"') + '"'


def c_source(scene: Scene, producer: str, *, expand_powers: bool = True) -> str:
    """The C99 source of ``scene``: ``int <scene>_evaluate(long n, const double *const *in,
    double *const *out)`` evaluates n points; ``in[j][i]`` is input j (the scene's input
    order) at point i, ``out[k][i]`` output k (``OUTPUT_KEYS`` order).  Returns 0, or r > 0
    when the Newton iteration of the r-th root did not converge at some point (the points
    before it are written).  ``expand_powers``: see :class:`_CPrinter` (off: every power
    other than x**2, x**-1, x**(+-1/2) is ``pow``, as in the numpy module).  Deterministic:
    the same SymPy and scene give the same bytes."""
    scene = scene.pruned()
    fn = entry_point(scene.name)

    def name(sym: sp.Symbol) -> str:
        s = pr.doprint(sym)
        if s in _INTERNAL:
            raise ValueError(f"{scene.name}: quantity {s!r} clashes with a name of the C loop")
        return s

    plan = evaluation_plan(scene, POWER_EXPANSION if expand_powers else None)
    pr = _CPrinter(plan.products)
    roots = [a.root for a in plan if not isinstance(a, Assignment)]
    keys = list(scene.outputs)
    meta = {
        "scene": scene.name,
        "entry": fn,
        "inputs": [[p.symbol.name, p.lo, float(p.hi), p.lo_open, p.hi_open, p.interval()] for p in scene.inputs],
        "outputs": keys,
        "roots": [r.name.name for r in roots],
    }
    L: list[str] = [C_HEADER.format(producer=producer, scene=scene.name, sympy_version=sp.__version__)]
    doc = scene.doc.strip() + "\n\nInputs in[j], j = 0, 1, ... (valid ranges, checked by the caller):\n" + "\n".join(
        f"  {j}: {p.symbol.name} in {p.interval()}: {p.doc}" for j, p in enumerate(scene.inputs)
    )
    doc += "\n\nOutputs out[k]:\n" + "\n".join(f"  {k}: {key}" for k, key in enumerate(keys))
    doc += f"\n\nOperations: {count_ops(scene)} (SymPy count_ops of the emitted steps)."
    doc += "\nPowers: " + (f"products up to |exponent| {POWER_EXPANSION.max_expanded}, else pow." if expand_powers
                           else "pow, except x**2 = x*x, x**-1 = 1.0/x, x**(+-1/2) by sqrt.")
    L.append("/*\n" + "\n".join((" * " + line).rstrip() for line in doc.replace("*/", "* /").splitlines()) + "\n */\n")
    L += ["#include <float.h>", "#include <math.h>", "", f"#define SONINE_MAXITER {MAXITER}", ""]
    L.append(f"const char {META_SYMBOL}[] = {_c_string(json.dumps(meta, sort_keys=True))};\n")
    L.append(f"int {fn}(long n, const double *const *in, double *const *out)")
    L.append("{")
    L.append("    for (long i = 0; i < n; ++i) {")
    ind = " " * 8
    for j, p in enumerate(scene.inputs):
        L.append(f"{ind}const double {name(p.symbol)} = in[{j}][i];")
    for a in plan:
        if isinstance(a, Assignment):
            comment = f"  /* {a.label} */" if a.label else ""
            L.append(f"{ind}const double {name(a.name)} = {pr.doprint(a.expr)};{comment}")
            continue
        r = a.root
        x = name(r.name)

        def residual(indent, a=a):  # f, fp and their shared temporaries at the current value of x
            return ([f"{indent}const double {name(t.name)} = {pr.doprint(t.expr)};" for t in a.residual]
                    + [f"{indent}const double f = {pr.doprint(a.f)};", f"{indent}const double fp = {pr.doprint(a.fp)};"])

        label = f" ({r.label})" if r.label else ""
        L.append(f"{ind}/* {r.name.name}: root of its residual{label}; {r.doc}".rstrip("; ") + " */")
        if r.guess is None:
            L.append(f"{ind}double {x} = {pr.doprint(r.start)};")
        else:  # one Newton step from the guess, kept where it lands left of the start (Root.guess)
            L.append(f"{ind}double _x0_{x} = {pr.doprint(r.start)};")
            L.append(f"{ind}{{")
            L.append(f"{ind}    const double {x} = {pr.doprint(r.guess)};")
            L.extend(residual(ind + "    "))
            L.append(f"{ind}    const double g = {x} - f/fp;")
            L.append(f"{ind}    if (fp > 0.0 && g < _x0_{x}) _x0_{x} = g;")
            L.append(f"{ind}}}")
            L.append(f"{ind}double {x} = _x0_{x};")
        L.append(f"{ind}{{")
        L.append(f"{ind}    int it;")
        L.append(f"{ind}    for (it = 0; it < SONINE_MAXITER; ++it) {{")
        L.extend(residual(ind + "        "))
        L.append(f"{ind}        const double step = f/fp;")
        L.append(f"{ind}        {x} = {x} - step;")
        L.append(f"{ind}        if (fabs(step) <= 4.0*DBL_EPSILON*fabs({x}) || step <= 0.0) break;")
        L.append(f"{ind}    }}")
        L.append(f"{ind}    if (it == SONINE_MAXITER) return {roots.index(r) + 1};")
        L.append(f"{ind}}}")
    for k, (key, e) in enumerate(scene.outputs.items()):
        L.append(f"{ind}out[{k}][i] = {pr.doprint(e)};  /* {key} */")
    L.append("    }")
    L.append("    return 0;")
    L.append("}")
    L.append("")
    return "\n".join(L)
