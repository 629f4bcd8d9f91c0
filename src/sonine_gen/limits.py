"""Limit scenes: a scene restricted to a limiting case, simplified symbolically.

``restrict(scene, name, fixed, roots)`` substitutes fixed values for some inputs (e.g.
alpha = alpha0 = 1 for the elastic limit, mu = omega = 1 and alpha0 = alpha for mechanically
equivalent particles), replaces the roots that the limit determines by their known values
after *proving* that each value makes the residual vanish identically (SymPy simplifies the
substituted residual to 0), and simplifies every remaining definition.  The result is a
smaller scene (fewer inputs, fewer roots), printed by the same code generator.
"""

from __future__ import annotations

import sympy as sp

from .scene import Def, Root, Scene


def restrict(scene: Scene, name: str, doc: str, fixed: dict, roots: dict | None = None,
             simplify: bool = True) -> Scene:
    """``fixed``: input symbol -> value (number or expression in the remaining inputs);
    ``roots``: root symbol -> value it must take in this limit (checked)."""
    roots = roots or {}
    sub = dict(fixed)
    steps = []
    kept_roots: list[Root] = []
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
            steps.append(Root(s.name, s.residual.xreplace(sub), s.start.xreplace(sub), s.doc, s.label, s.latex))
            kept_roots.append(s)
            continue
        e = s.expr.xreplace(sub)
        if simplify:
            e = sp.simplify(e)
        if e.is_number:
            sub[s.name] = e
            continue
        steps.append(Def(s.name, e, s.doc, s.label, s.latex))
    inputs = [p for p in scene.inputs if p.symbol not in fixed]
    outputs = {k: sp.sympify(v).xreplace(sub) for k, v in scene.outputs.items()}
    out = Scene(name, doc, inputs, steps, outputs)
    return out.pruned()
