"""Scenes: named use cases of the model, as an ordered list of symbolic steps.

A scene (DESIGN.md, principle 4) is what the code generator and the printers consume:

* ``inputs``: the parameters with their valid ranges;
* ``steps``: :class:`Def` (a named quantity ``name = expr`` in terms of inputs and earlier
  names) and :class:`Root` (a quantity fixed by an equation, solved numerically by the
  generated code);
* ``outputs``: the keys returned by ``evaluate`` and the expressions behind them;
* ``output_docs``: what each output means (key -> text with the paper's equation label): the
  single source of the generated ``OUTPUTS``, the CLI's descriptions and the docs.

Steps the outputs do not need are pruned, and definitions that are plain numbers are folded
into their users, so a scene carries no more of the model than it uses.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace

import sympy as sp


@dataclass(frozen=True)
class Param:
    """An input parameter and its valid interval (lo, hi) with open/closed ends."""

    symbol: sp.Symbol
    lo: float
    hi: float
    lo_open: bool = True
    hi_open: bool = True
    doc: str = ""

    def interval(self) -> str:
        lo = "(" if self.lo_open else "["
        hi = ")" if self.hi_open else "]"
        hs = "inf" if self.hi == float("inf") else repr(self.hi)
        return f"{lo}{self.lo!r}, {hs}{hi}"


@dataclass(frozen=True)
class Def:
    """``name = expr``: a named intermediate quantity (equation ``label`` of the paper)."""

    name: sp.Symbol
    expr: sp.Expr
    doc: str = ""
    label: str = ""
    latex: str = ""
    #: a solver aid (the start or guess of a root), not part of the model: evaluated like any
    #: definition, left out of the formula sheet
    aid: bool = False


@dataclass(frozen=True)
class Root:
    """``name`` is the root of ``residual`` (a function of ``name`` and earlier quantities).

    Contract used by the generated solver: on the half-line to the right of the root the
    residual is convex and increasing, and ``start`` is a point there (residual >= 0).
    Newton's method from ``start`` then decreases monotonically to the root.

    ``guess`` (optional): a cheap approximation of the root, on either side of it, where the
    residual is convex on the whole interval between guess and root.  One Newton step from
    it then lands at or right of the root wherever the slope there is positive (the tangent
    of a convex function stays below it); the solver starts from the smaller of that point
    and ``start``, which saves the first iterations.
    """

    name: sp.Symbol
    residual: sp.Expr
    start: sp.Expr
    doc: str = ""
    label: str = ""
    latex: str = ""
    guess: sp.Expr | None = None

    def replaced(self, sub: dict) -> "Root":
        """The same root with ``sub`` applied to residual, start and guess."""
        g = None if self.guess is None else self.guess.xreplace(sub)
        return Root(self.name, self.residual.xreplace(sub), self.start.xreplace(sub), self.doc, self.label,
                    self.latex, g)


Step = Def | Root


@dataclass
class Scene:
    name: str
    doc: str
    inputs: list[Param]
    steps: list[Step]
    outputs: dict[str, sp.Expr]
    output_docs: dict[str, str] = field(default_factory=dict)
    #: numerical rewrites (:mod:`sonine_gen.engine.rewriting`), applied once by :meth:`rewritten`
    rewrites: tuple = ()
    _pruned: bool = field(default=False, repr=False)

    # ------------------------------------------------------------------ structure
    def names(self) -> list[sp.Symbol]:
        return [s.name for s in self.steps]

    def step(self, name: str) -> Step:
        for s in self.steps:
            if s.name.name == name:
                return s
        raise KeyError(name)

    def _deps(self, s: Step) -> set[sp.Symbol]:
        if isinstance(s, Def):
            return s.expr.free_symbols
        guess = s.guess.free_symbols if s.guess is not None else set()
        return (s.residual.free_symbols | s.start.free_symbols | guess) - {s.name}

    def check(self) -> None:
        """Every step uses only inputs and earlier steps; names are unique."""
        known = {p.symbol for p in self.inputs}
        for s in self.steps:
            if s.name in known:
                raise ValueError(f"{self.name}: {s.name} defined twice")
            unknown = self._deps(s) - known
            if unknown:
                raise ValueError(f"{self.name}: {s.name} uses undefined {sorted(map(str, unknown))}")
            known.add(s.name)
        for k, e in self.outputs.items():
            unknown = e.free_symbols - known
            if unknown:
                raise ValueError(f"{self.name}: output {k} uses undefined {unknown}")

    def rewritten(self) -> "Scene":
        """The scene with its rewrites applied to the steps they name (and none left to apply);
        ``applied`` lists (rewrite, step name, before, after) for the checks."""
        from sonine_gen.engine.rewriting import apply

        steps, applied = apply(self.rewrites, self.steps, self.name)
        out = Scene(self.name, self.doc, self.inputs, steps, self.outputs, self.output_docs)
        out.applied = applied
        return out

    def pruned(self) -> "Scene":
        """Fold numeric definitions and aliases into their users; drop steps no output needs.
        Only the kept steps must be well defined (a closure may leave quantities undefined
        that the scene's outputs do not use).  Rewrites are applied first."""
        if self.rewrites:
            return self.rewritten().pruned()
        consts: dict[sp.Symbol, sp.Expr] = {}
        steps: list[Step] = []
        for s in self.steps:
            if isinstance(s, Def):
                e = s.expr.xreplace(consts)
                if e.is_number or isinstance(e, sp.Symbol):  # constants and plain aliases
                    consts[s.name] = e
                    continue
                steps.append(replace(s, expr=e))
            else:
                steps.append(s.replaced(consts))
        outputs = {k: sp.sympify(e).xreplace(consts) for k, e in self.outputs.items()}
        needed: set[sp.Symbol] = set().union(*(e.free_symbols for e in outputs.values()))
        kept: list[Step] = []
        for s in reversed(steps):
            if s.name in needed:
                kept.append(s)
                needed |= self._deps(s)
        kept.reverse()
        out = Scene(self.name, self.doc, self.inputs, kept, outputs, self.output_docs, _pruned=True)
        out.check()
        return out

    def inline(self, expr: sp.Expr) -> sp.Expr:
        """Substitute every definition into ``expr`` (roots stay symbols): the un-simplified,
        un-shared expression a user would write by hand (benchmark baseline)."""
        for s in reversed(self.steps):
            if isinstance(s, Def) and s.name in expr.free_symbols:
                expr = expr.xreplace({s.name: s.expr})
        return expr

    def documented(self) -> dict[str, str]:
        """key -> meaning of every output; ValueError naming the outputs without one."""
        missing = [k for k in self.outputs if k not in self.output_docs]
        if missing:
            raise ValueError(f"{self.name}: outputs without a description: {', '.join(missing)}")
        return {k: self.output_docs[k] for k in self.outputs}

    def roots(self) -> list[Root]:
        return [s for s in self.steps if isinstance(s, Root)]
