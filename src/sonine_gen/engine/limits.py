"""Limit scenes: a scene restricted to a limiting case, simplified symbolically.

``restrict(scene, name, fixed, roots)`` substitutes fixed values for some inputs (e.g.
alpha = alpha0 = 1 for the elastic limit, mu = omega = 1 and alpha0 = alpha for mechanically
equivalent particles), replaces the roots that the limit determines by their known values
after *proving* that each value makes the residual vanish identically (SymPy simplifies the
substituted residual to 0), and simplifies every remaining definition; a definition that
the limit makes equal to an earlier one (chi0 = chi for omega = 1) becomes an alias of it.  The result is a
smaller scene (fewer inputs, fewer roots), printed by the same code generator.
"""

from __future__ import annotations

import dataclasses

import sympy as sp

from sonine_gen.engine.scene import Def, Root, Scene


class _Twins:
    """Finds an earlier definition equal to a new one (chi0 = chi once omega = 1), or that the
    new one vanishes identically: values at
    two random points (40 digits, every free input and root set to a random positive number)
    select a candidate, which is then proved equal by cancelling the inlined difference."""

    def __init__(self, max_ops: int = 300):
        import random

        rng = random.Random(1)
        self.points = [{}, {}]
        self.rng, self.max_ops = rng, max_ops
        self.values: dict[sp.Symbol, tuple] = {}
        self.defs: dict[sp.Symbol, sp.Expr] = {}

    def _value(self, e, k):
        env = self.points[k]
        for x in e.free_symbols:
            if x in self.values:
                env.setdefault(x, self.values[x][k])
            else:
                env.setdefault(x, sp.Rational(self.rng.randint(101, 999), 1000))
        return sp.N(e.xreplace(env), 40)

    def _inline(self, x):
        return _inline_from(self.defs, x)

    def find(self, e: sp.Expr):
        v = (self._value(e, 0), self._value(e, 1))
        if all(abs(a) <= 1e-30 for a in v):  # vanishes: prove it, e.g. X1* = 0 for equal particles
            ei = self._inline(e)
            if sp.count_ops(ei) <= self.max_ops and sp.cancel(ei) == 0:
                return sp.Integer(0)
        for name, w in self.values.items():
            if all(abs(a - b) <= 1e-30 * (1 + abs(a)) for a, b in zip(v, w) if a.is_real and b.is_real):
                ei, ti = self._inline(e), self._inline(self.defs[name])
                if max(sp.count_ops(ei), sp.count_ops(ti)) <= self.max_ops and sp.cancel(ei - ti) == 0:
                    return name
        return None

    def add(self, name, e):
        self.values[name] = (self._value(e, 0), self._value(e, 1))
        self.defs[name] = e


def restrict(scene: Scene, name: str, doc: str, fixed: dict, roots: dict | None = None,
             simplify: bool = True) -> Scene:
    """``fixed``: input symbol -> value (number or expression in the remaining inputs);
    ``roots``: root symbol -> value it must take in this limit (checked).  The limit is taken
    of the rewritten steps (the parent's rewrites are applied first)."""
    scene = scene.rewritten()
    roots = roots or {}
    sub = dict(fixed)
    steps = []
    kept_roots: list[Root] = []
    twins = _Twins()
    for s in scene.steps:
        if isinstance(s, Root):
            if s.name in roots:
                val = sp.sympify(roots[s.name]).xreplace(sub)
                # the residual with every definition inlined, so that the check is a proof
                res = sp.simplify(scene.inline(s.residual).xreplace(sub).xreplace({s.name: val}))
                for r in kept_roots:  # or zero modulo an earlier root's (polynomial) equation
                    if res == 0:
                        break
                    num = sp.expand(sp.numer(sp.together(res)))
                    eq = sp.expand(sp.numer(sp.together(scene.inline(r.residual).xreplace(sub))))
                    if num.is_polynomial(r.name) and eq.is_polynomial(r.name):
                        res = sp.simplify(sp.rem(num, eq, r.name))
                if res != 0:
                    raise ValueError(f"{name}: {s.name} = {val} does not solve its residual (left {res})")
                sub[s.name] = val
                continue
            steps.append(s.replaced(sub))
            kept_roots.append(s)
            continue
        e = s.expr.xreplace(sub)
        if simplify:
            e = sp.simplify(e)
        if e.is_number or isinstance(e, sp.Symbol):  # constants and plain aliases
            sub[s.name] = e
            continue
        if e.has(sp.zoo, sp.nan):  # undefined here; outputs that use it are left out below
            sub[s.name] = sp.nan
            continue
        twin = twins.find(e)
        if twin is not None:  # the limit made two quantities equal (chi0 = chi at omega = 1)
            sub[s.name] = twin
            continue
        twins.add(s.name, e)
        steps.append(dataclasses.replace(s, expr=e))
    inputs = [p for p in scene.inputs if p.symbol not in fixed]
    outputs = {k: sp.sympify(v).xreplace(sub) for k, v in scene.outputs.items()}
    undefined = sorted(k for k, v in outputs.items() if sp.sympify(v).has(sp.zoo, sp.nan, sp.oo, -sp.oo))
    if undefined:  # e.g. relax_ratio = C/A without a bath: theta does not relax at all (A = 0)
        outputs = {k: v for k, v in outputs.items() if k not in undefined}
        doc += f"\nUndefined in this limit (left out): {', '.join(undefined)}."
    out = Scene(name, doc, inputs, steps, outputs, scene.output_docs)
    return out.pruned()


def _dependent(scene: Scene, var: sp.Symbol) -> dict:
    """The definitions that depend on ``var`` (directly or through earlier ones), in order."""
    dep, defs = {var}, {}
    for s in scene.steps:
        if isinstance(s, Def) and s.expr.free_symbols & dep:
            dep.add(s.name)
            defs[s.name] = s.expr
        elif isinstance(s, Root) and (s.residual.free_symbols - {s.name}) & dep:
            raise ValueError(f"{scene.name}: root {s.name} depends on {var}; expand it first")
    return defs


def _inline_from(defs: dict, e: sp.Expr) -> sp.Expr:
    for name in reversed(list(defs)):
        if name in e.free_symbols:
            e = e.xreplace({name: defs[name]})
    return e


def asymptotic(scene: Scene, name: str, doc: str, var: sp.Symbol, limits, keys) -> Scene:
    """Leading term ``c var^k`` of each output in ``keys`` as ``var`` -> each point of
    ``limits`` (a list of (point, suffix), point 0 or oo).

    Only the definitions that depend on ``var`` are inlined, so the coefficient ``c`` is
    written in the scene's other quantities (chi0, lambda, R, ...), which stay steps.  SymPy's
    ``as_leading_term`` is taken in x = var (point 0) or x = 1/var (point oo); outputs are named
    ``<key>_<suffix>``."""
    scene = scene.rewritten()
    defs = _dependent(scene, var)
    x = sp.Dummy("x", positive=True)
    outputs, docs = {}, {}
    for point, suffix in limits:
        for k in keys:
            e = _inline_from(defs, sp.sympify(scene.outputs[k])).xreplace({var: x if point == 0 else 1 / x})
            lt = sp.simplify(e.as_leading_term(x))
            outputs[f"{k}_{suffix}"] = lt.xreplace({x: var if point == 0 else 1 / var})
            docs[f"{k}_{suffix}"] = f"{scene.output_docs.get(k, k)}: leading term as {var} -> {point}"
    out = Scene(name, doc, scene.inputs, list(scene.steps), outputs, docs)
    return out.pruned()


def first_order(scene: Scene, name: str, doc: str, var: sp.Symbol, at, root_values: dict, keys) -> Scene:
    """``value + (var - at) * slope`` of each output at ``var = at`` (e.g. leading order in
    1 - alpha), with the slope of each root from the implicit function theorem on its residual:
    r'(at) = -(d res/d var) / (d res/d r).  ``root_values``: the roots at ``var = at`` (proved
    by :func:`restrict` for the scene at that point).  Outputs ``<key>`` (the linear form) and
    ``<key>_slope``."""
    scene = scene.rewritten()
    defs = {s.name: s.expr for s in scene.steps if isinstance(s, Def)}
    point = {var: at} | {r: v for r, v in root_values.items()}
    slopes, docs = {}, {}
    for s in scene.steps:
        if isinstance(s, Root):
            res = _inline_from(defs, s.residual)  # earlier roots enter through their slopes
            d_var = sp.diff(res, var) + sum(sp.diff(res, r) * dr for r, dr in slopes.items())
            d_root = sp.diff(res, s.name)
            slopes[s.name] = sp.simplify((-d_var / d_root).subs(point))
    outputs = {}
    for k in keys:
        e = _inline_from(defs, sp.sympify(scene.outputs[k]))
        value = sp.simplify(e.subs(point))
        slope = sp.simplify((sp.diff(e, var) + sum(sp.diff(e, r) * dr for r, dr in slopes.items())).subs(point))
        outputs[k] = value + (var - at) * slope
        outputs[f"{k}_slope"] = slope
        docs[k] = f"{scene.output_docs.get(k, k)}: to first order in {var} - {at}"
        docs[f"{k}_slope"] = f"d/d{var} of {k} at {var} = {at}"
    out = Scene(name, doc, scene.inputs, [], outputs, docs)
    return out.pruned()
