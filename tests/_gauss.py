"""Exact integrals of polynomial x isotropic Gaussian over R^3 (for symbolic tests).

int x^(2i) y^(2j) z^(2k) exp(-a r^2) d^3r = Gamma(i+1/2) Gamma(j+1/2) Gamma(k+1/2) / a^(i+j+k+3/2)
(odd powers vanish): the one-dimensional Gaussian moments, nothing of the model.
"""

import sympy as sp

x, y, z = sp.symbols("x y z", real=True)
V = sp.Matrix([x, y, z])


def gauss3(poly: sp.Expr, a: sp.Expr) -> sp.Expr:
    """int_{R^3} poly(x, y, z) exp(-a (x^2+y^2+z^2)) dx dy dz for a polynomial ``poly``."""
    P = sp.Poly(sp.expand(poly), x, y, z)
    total = 0
    for (i, j, k), c in P.terms():
        if i % 2 or j % 2 or k % 2:
            continue
        total += c * sp.gamma(sp.Rational(i + 1, 2)) * sp.gamma(sp.Rational(j + 1, 2)) * sp.gamma(sp.Rational(k + 1, 2)) \
            / a ** sp.Rational(i + j + k + 3, 2)
    return sp.simplify(total)


def strip_gaussian(expr: sp.Expr, a: sp.Expr, prefactor: sp.Expr) -> sp.Expr:
    """expr = prefactor * exp(-a r^2) * polynomial  ->  the polynomial."""
    r2 = x**2 + y**2 + z**2
    return sp.simplify(expr / (prefactor * sp.exp(-a * r2)))
