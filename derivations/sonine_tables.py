"""Exact tables of the N-th Sonine approximation (d = 3) that the numpy runtime needs.

The runtime's :mod:`sonine_gen.runtime.higher_order` assembles the N x N tracer matrix of
3.7 at each point; the pieces that do not depend on the point are exact numbers, derived
here with the moment engine and printed to ``generated/sonine_tables_d3.py`` by `make`:

* the coefficients c[k, j] of the Sonine polynomials L_k^(d/2)(x) = sum_j c[k, j] x^j;
* the Fokker-Planck moments of 3.7 at a0 = m0 = 1: drift D_kl = int f0M L_l V . V.d(L_k V)
  and diffusion F_kl = -int f0M L_l V . Laplacian(L_k V).  With W = sqrt(a0) V the
  Maxwellian and the L_k depend on W alone, V.d/dV is scale-free and the Laplacian is a0
  times that in W, so D(a0) = D(1)/a0 and F(m0) = F(1)/m0 (per unit n0; F is multiplied by
  T_ex).
"""

from __future__ import annotations

import sympy as sp

from sonine_gen.engine.moments import d as d_sym, maxwell_moment, sonine, v2

#: largest Sonine order the runtime offers (the quadrature rules are sized for it)
N_MAX = 12


def laguerre_coefficients(n: int = N_MAX, dim: int = 3) -> list[list[sp.Rational]]:
    """c[k][j] of L_k^(dim/2)(x) = sum_j c[k][j] x^j, k, j < n (zero above the diagonal)."""
    x = sp.Symbol("x")
    out = [[sp.Integer(0)] * n for _ in range(n)]
    for k in range(n):
        for (j,), c in sp.Poly(sonine(k, x).subs(d_sym, dim), x).terms():
            out[k][j] = sp.nsimplify(c)
    return out


def fokker_planck_unit(n: int = N_MAX, dim: int = 3) -> tuple[list[list[sp.Expr]], list[list[sp.Expr]]]:
    """Drift D[k][l] and diffusion F[k][l] of the module docstring at a0 = m0 = 1 (exact)."""
    one = sp.Integer(1)
    D = [[sp.Integer(0)] * n for _ in range(n)]
    F = [[sp.Integer(0)] * n for _ in range(n)]
    for k in range(n):
        h = sonine(k, v2).subs(d_sym, dim)
        hp, hpp = sp.diff(h, v2), sp.diff(h, v2, 2)
        for l_ in range(n):
            p = sonine(l_, v2).subs(d_sym, dim)
            D[k][l_] = maxwell_moment(p * (2 * v2 * hp + h) * v2, one).subs(d_sym, dim)
            F[k][l_] = -maxwell_moment(p * (2 * (dim + 2) * hp + 4 * v2 * hpp) * v2, one).subs(d_sym, dim)
    return D, F


def gram(n: int = N_MAX, dim: int = 3) -> list:
    """G_kk = int fM L_k(x)^2 V^2 per unit density at m = T = 1 (x = V^2/2); the Sonine basis
    is orthogonal, so G is diagonal (at m0, T0: G(m0/T0) = (T0/m0) G)."""
    return [maxwell_moment(sonine(k, v2 / 2) ** 2 * v2, sp.Rational(1, 2)).subs(d_sym, dim) for k in range(n)]


def tables(dim: int = 3) -> dict[str, list[list[sp.Expr]]]:
    """The named tables of ``generated/sonine_tables_d<dim>.py``."""
    D, F = fokker_planck_unit(N_MAX, dim)
    return {"LAGUERRE": laguerre_coefficients(N_MAX, dim), "FP_DRIFT": D, "FP_DIFFUSION": F,
            "GRAM": [gram(N_MAX, dim)]}


DOC = """Exact tables of the N-th Sonine approximation, d = 3 (derivations/sonine_tables.py).

``LAGUERRE[k, j]``: coefficient of x^j in L_k^(3/2)(x); ``FP_DRIFT``, ``FP_DIFFUSION``: the
Fokker-Planck moments of 3.7 at a0 = m0 = 1 (D(a0) = FP_DRIFT/a0, F(m0) = FP_DIFFUSION/m0);
``GRAM[0, k]`` = int fM L_k^2 V^2 at m = T = 1 (times T0/m0 for the tracer).
Every entry is the exact value rounded to the nearest float64; the leading n x n block is
the table of order n."""
