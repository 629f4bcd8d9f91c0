"""The evaluation plan: a scene's steps as every printer consumes them.

Consecutive definitions are grouped into blocks between the roots; each block goes through
SymPy's common-subexpression elimination once, so shared factors (powers of beta, the
prefactors of Appendix C, ...) are computed once.  Each root becomes a :class:`Solve`: the
residual and its derivative, with what does not depend on the root hoisted before the
iteration.  Last, the power rule (``rewriting.POWER_EXPANSION``) decides which powers of the
plan are products.  One plan for every backend (numpy, C), so they compute the same operations.
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from sonine_gen.engine.rewriting import POWER_EXPANSION, PowerExpansion
from sonine_gen.engine.scene import Def, Root, Scene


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


@dataclass(frozen=True)
class Plan:
    """``steps`` in evaluation order, the ``outputs`` (key -> expression) and ``products``:
    the powers of both that the power rule writes as products (Pow -> ``rewriting.Product``),
    which every printer spells and none decides."""

    steps: list
    outputs: dict
    products: dict

    def __iter__(self):
        return iter(self.steps)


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


def evaluation_plan(scene: Scene, powers: PowerExpansion | None = POWER_EXPANSION) -> Plan:
    """The steps of the (pruned) scene as printers consume them: consecutive definitions
    grouped into blocks between the roots, each block CSE'd once (temporaries
    ``_c<block>_<i>``), and one :class:`Solve` per root (temporaries ``_r<block>_<i>``),
    with the products of the power rule ``powers`` (None: every power stays a power).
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
    outputs = dict(scene.outputs)
    return Plan(plan, outputs, powers.decide(_expressions(plan, outputs)) if powers else {})


def _expressions(plan: list, outputs: dict) -> list:
    """Every expression a printer prints: assignments, root start/guess/residuals, outputs."""
    out = []
    for a in plan:
        if isinstance(a, Assignment):
            out.append(a.expr)
        else:
            out += [t.expr for t in a.residual] + [a.f, a.fp, a.root.start]
            out += [] if a.root.guess is None else [a.root.guess]
    return out + list(outputs.values())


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


def count_ops(scene: Scene) -> int:
    """SymPy ``count_ops`` of the scene's steps (reported in each generated module)."""
    total = 0
    for s in scene.steps:
        total += sp.count_ops(s.expr if isinstance(s, Def) else s.residual)
    return total
