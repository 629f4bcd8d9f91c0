"""The builder of a model: the ordered steps under construction and the symbols they define.

Every stage (``closures``, ``steady_state``, ``host``, ``tracer``, ``dry``) appends its steps
to one :class:`Steps` in the order of the paper; the order is the order of the generated code
(its common-subexpression elimination is order-sensitive), so a stage never reorders.
"""

from __future__ import annotations

import sympy as sp

from derivations import collision
from derivations.closures import pos, real, sbar_
from sonine_gen.engine.rewriting import Rewrite
from sonine_gen.engine.scene import Def


class Steps:
    """The ordered steps of a model under construction and the symbols they define."""

    def __init__(self, closure: dict[str, sp.Expr], dim: int):
        self.steps: list = []
        self.S: dict[str, sp.Symbol] = {}
        self.closure, self.dim = closure, dim
        self.M0sym = pos("M0")
        #: the numerical rewrites of the model's steps (sonine_gen.engine.rewriting), in the
        #: order they are applied; the scenes carry them
        self.rewrites: list[Rewrite] = []

    def define(self, name, expr, label="", doc="", latex="", kind=real, aid=False):
        sym = kind(name)
        self.steps.append(Def(sym, sp.sympify(expr), doc=doc, label=label, latex=latex, aid=aid))
        self.S[name] = sym
        return sym

    def rewrite(self, name: str, doc: str, value, steps, identities=None) -> Rewrite:
        """Register a numerical rewrite of the named steps (applied by Scene.rewritten);
        ``identities``: relations its check may use (e.g. the steady state 2.18)."""
        rw = Rewrite(name, doc, value, tuple(steps), dict(identities or {}))
        self.rewrites.append(rw)
        return rw

    def engine(self, e):
        """An expression of derivations/collision.py in this model's symbols (d = dim); the
        factor M - 1 = -M0 is named so that no 1 - M is formed in floating point."""
        M = self.S["M"]
        e = sp.factor(collision.reduced(e, self.dim))
        e = e.replace(lambda z: z.is_Add and sp.expand(z - (M - 1)) == 0, lambda z: -self.M0sym)
        return e.xreplace({collision.sbar: sbar_, collision.phi: self.closure["phi"]})
