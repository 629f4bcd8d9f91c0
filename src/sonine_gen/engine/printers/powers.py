"""How a printer spells a product of the power rule (``engine.rewriting.PowerExpansion``,
decided once per evaluation plan): ``(x*x*x)``, ``(x*x*sqrt(x))``, ``(1/(x*x))``."""

from __future__ import annotations

from sonine_gen.engine.rewriting import Product


def product_text(p: Product, base: str, sqrt_of_base: str, one: str) -> str:
    """The printed product: ``base`` parenthesised for a product, ``sqrt_of_base`` the printed
    sqrt(x), ``one`` the language's literal 1 (C: "1.0")."""
    prod = "(" + "*".join([base] * p.full + ([sqrt_of_base] if p.half else [])) + ")"
    return f"({one}/{prod})" if p.inverse else prod
