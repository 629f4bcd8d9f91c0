"""The power-expansion rule both printers apply: an integer or half-integer power x**e with
2 < |2e| <= 2 * MAX_EXPANDED is written as a product of |e| (rounded down) factors x and one
sqrt(x) for the half, inverted for e < 0.  numpy's ``**`` and C's ``pow`` are a libm ``pow``
call per element (numpy special-cases only 2, -1 and 1/2), and a product is several times
cheaper and no less accurate here (docs/performance.md)."""

from __future__ import annotations

from typing import NamedTuple

import sympy as sp

#: largest |exponent| written as a product (the scenes use up to 11/2)
MAX_EXPANDED = 6


class Product(NamedTuple):
    """x**e = (x * ... * x [* sqrt(x)])**sign: ``full`` factors x, ``half`` one sqrt(x)."""

    full: int
    half: bool
    inverse: bool


def expansion(exponent: sp.Expr, max_expanded: int = MAX_EXPANDED) -> Product | None:
    """The product for x**exponent under the rule, or None where the power stays a power."""
    twice = 2 * sp.sympify(exponent)
    if not (twice.is_Integer and 2 < abs(twice) <= 2 * max_expanded):
        return None
    k = abs(int(twice))
    return Product(k // 2, bool(k % 2), bool(twice < 0))


def product_text(p: Product, base: str, sqrt_of_base: str, one: str) -> str:
    """The printed product: ``base`` parenthesised for a product, ``sqrt_of_base`` the printed
    sqrt(x), ``one`` the language's literal 1 (C: "1.0")."""
    prod = "(" + "*".join([base] * p.full + ([sqrt_of_base] if p.half else [])) + ")"
    return f"({one}/{prod})" if p.inverse else prod
