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


def sonine_state_sources(n: int = N_MAX, dim: int = 3) -> tuple[list, list]:
    """The tracer's own cumulant in the sources of 3.7 and 3.9 (issue 17).  On the Sonine state
    f0^(0) = f0M (1 + a2_0 S2(x)) the sources B_0 = -V f0^(0) and E_0 ~ d f0^(0)/dV, projected on
    L_k(x) V and divided by their Maxwellian k = 0 projection, are delta_k0 + a2_0 b_k and
    delta_k0 + a2_0 u_k with (a0 = 1, x = V^2)

        b_k = int f0M S2 L_k V^2 / int f0M V^2,    u_k = int f0M S2 div_V(L_k V) / d

    (u_k by parts, since d/dV f0M = -2 V f0M).  S2 has degree 2, so only k = 1, 2 survive: at
    N = 1 both sources are the Maxwellian's (4.12 and D_U* = (gamma0* - gamma*)/tau0 D0* hold
    on any isotropic state), at N >= 2 they differ."""
    from derivations.nongaussian import S2

    one, s2 = sp.Integer(1), S2(v2).subs(d_sym, dim)
    norm = maxwell_moment(v2, one).subs(d_sym, dim)
    b, u = [], []
    for k in range(n):
        L = sonine(k, v2).subs(d_sym, dim)
        b.append(sp.nsimplify(maxwell_moment(s2 * L * v2, one).subs(d_sym, dim) / norm))
        u.append(sp.nsimplify(maxwell_moment(s2 * (dim * L + 2 * v2 * sp.diff(L, v2)), one).subs(d_sym, dim) / dim))
    return b, u


def tables(dim: int = 3) -> dict[str, list[list[sp.Expr]]]:
    """The named tables of ``generated/sonine_tables_d<dim>.py``."""
    D, F = fokker_planck_unit(N_MAX, dim)
    b, u = sonine_state_sources(N_MAX, dim)
    return {"LAGUERRE": laguerre_coefficients(N_MAX, dim), "FP_DRIFT": D, "FP_DIFFUSION": F,
            "GRAM": [gram(N_MAX, dim)], "SOURCE_D0_A2_0": [b], "SOURCE_DU_A2_0": [u]}


DOC = """Exact tables of the N-th Sonine approximation, d = 3 (derivations/sonine_tables.py).

``LAGUERRE[k, j]``: coefficient of x^j in L_k^(3/2)(x); ``FP_DRIFT``, ``FP_DIFFUSION``: the
Fokker-Planck moments of 3.7 at a0 = m0 = 1 (D(a0) = FP_DRIFT/a0, F(m0) = FP_DIFFUSION/m0);
``GRAM[0, k]`` = int fM L_k^2 V^2 at m = T = 1 (times T0/m0 for the tracer).
``SOURCE_D0_A2_0[0, k]``, ``SOURCE_DU_A2_0[0, k]``: the a2_0 parts of the sources of 3.7 and 3.9
on the Sonine state, per their Maxwellian k = 0 element (``sonine_state_sources``).
Every entry is the exact value rounded to the nearest float64; the leading n x n block is
the table of order n."""
