"""Numerical rewrites as data (in the style of ``sympy.codegen.rewriting``).

A :class:`Rewrite` replaces parts of the expressions of named steps by an equal form that
float64 evaluates without cancellation: (1 - alpha)(1 + alpha) for 1 - alpha^2, the
collision frequencies as polynomials in s0, gamma0* - gamma* through R0 - R.  Each carries
its equivalence check; a scene lists the rewrites it uses, and :meth:`Scene.rewritten`
applies them once, before pruning, so that the evaluation plan of every printer and the
formula sheet see the same expressions.  A rewrite that changes none of its steps raises
(a query that silently stops matching would silently lose the accuracy).

:class:`PowerExpansion` is the one rule that acts on the evaluation plan instead of the
steps (after CSE, so that shared powers stay shared): it decides, once per plan, which powers
are written as products of the base and its square root; the printers only spell them.
"""

from __future__ import annotations

import random
from dataclasses import dataclass, field
from typing import Callable, NamedTuple

import sympy as sp


@dataclass(frozen=True)
class Rewrite:
    """``value(expr)`` is applied to the expression of every step named in ``steps``.

    ``identities``: what the symbols the rewrite introduces stand for (symbol -> expression in
    the scene's quantities), used by :meth:`check` beside the scene's own definitions."""

    name: str
    doc: str
    value: Callable[[sp.Expr], sp.Expr]
    steps: tuple[str, ...]
    identities: dict = field(default_factory=dict)

    def __call__(self, expr: sp.Expr) -> sp.Expr:
        return self.value(expr)

    def check(self, scene, before: sp.Expr, after: sp.Expr, points: int = 3, digits: int = 40) -> float:
        """Largest |after - before| / (|before| + tiny) at random points of the scene's inputs and
        roots (every definition inlined, ``identities`` substituted): 0 up to ``digits``
        for a true identity.  A test asserts it is below 1e-25."""
        inline = scene.inline
        diff = inline((after - before).xreplace(self.identities))
        diff = inline(diff)  # identities may name steps again
        ref = inline(before)
        free = sorted(diff.free_symbols | ref.free_symbols, key=str)
        rng = random.Random(f"{scene.name}:{self.name}")
        worst = 0.0
        for _ in range(points):
            at = {s: sp.Rational(rng.randint(11, 89), 100) for s in free}
            d = abs(sp.N(diff.xreplace(at), digits))
            r = abs(sp.N(ref.xreplace(at), digits))
            worst = max(worst, float(d / (r + sp.Float(10) ** -digits)))
        return worst


def apply(rewrites, steps, scene_name: str):
    """``steps`` with every rewrite applied to its named steps; returns (steps, applied) with
    ``applied`` a list of (rewrite, step name, before, after) for the steps it changed.
    ValueError when a rewrite changes none of the scene's steps it names."""
    from sonine_gen.engine.scene import Def, Root

    by_name = {s.name.name: i for i, s in enumerate(steps)}
    steps = list(steps)
    applied = []
    for rw in rewrites:
        present = [n for n in rw.steps if n in by_name]  # a pruned or restricted variant may lack some
        changed = 0
        for name in present:
            i = by_name[name]
            s = steps[i]
            before = s.expr if isinstance(s, Def) else s.residual
            after = rw(before)
            if after == before:
                continue
            steps[i] = Def(s.name, after, s.doc, s.label, s.latex, s.aid) if isinstance(s, Def) else \
                Root(s.name, after, s.start, s.doc, s.label, s.latex, s.guess)
            applied.append((rw, name, before, after))
            changed += 1
        if present and not changed:
            raise ValueError(f"{scene_name}: rewrite {rw.name!r} changes none of its steps {present}")
    return steps, applied


class Product(NamedTuple):
    """x**e = (x * ... * x [* sqrt(x)])**sign: ``full`` factors x, ``half`` one sqrt(x)."""

    full: int
    half: bool
    inverse: bool

    def value(self, base: sp.Expr) -> sp.Expr:
        """The product as a SymPy expression (for the check)."""
        p = sp.Mul(*([base] * self.full), sp.sqrt(base) if self.half else 1, evaluate=False)
        return 1 / p if self.inverse else p


@dataclass(frozen=True)
class PowerExpansion:
    """An integer or half-integer power x**e with 2 < |2e| <= 2 * ``max_expanded`` is written
    as a product of |e| (rounded down) factors x and one sqrt(x) for the half, inverted for
    e < 0.  numpy's ``**`` and C's ``pow`` are a libm ``pow`` call per element (numpy
    special-cases only 2, -1 and 1/2); a product is several times cheaper and no less accurate
    here (docs/performance.md)."""

    name: str = "power_expansion"
    max_expanded: int = 6  # the scenes use |exponent| up to 11/2

    def __call__(self, exponent: sp.Expr) -> Product | None:
        """The product for x**exponent, or None where the power stays a power."""
        twice = 2 * sp.sympify(exponent)
        if not (twice.is_Integer and 2 < abs(twice) <= 2 * self.max_expanded):
            return None
        k = abs(int(twice))
        return Product(k // 2, bool(k % 2), bool(twice < 0))

    def decide(self, exprs) -> dict:
        """Pow -> Product for every power of ``exprs`` the rule expands.  A negative power is
        recorded with its reciprocal too: a printer writes a*b**-3 as a/b**3."""
        out: dict = {}
        for e in exprs:
            for p in sp.sympify(e).atoms(sp.Pow):
                for q in (p, sp.Pow(p.base, -p.exp, evaluate=False)):
                    prod = self(q.exp)
                    if prod is not None:
                        out[q] = prod
        return out

    def check(self, products: dict, digits: int = 40) -> float:
        """Largest relative difference of x**e and its product at a random positive base, per
        recorded power: 0 up to ``digits`` when every decision is an identity."""
        rng = random.Random(self.name)
        worst = 0.0
        for p, prod in products.items():
            x = sp.Rational(rng.randint(11, 389), 100)
            a, b = sp.N(x**p.exp, digits), sp.N(prod.value(x), digits)
            worst = max(worst, float(abs(a - b) / abs(a)))
        return worst


#: the power rule of every generated module (numpy and C)
POWER_EXPANSION = PowerExpansion()
