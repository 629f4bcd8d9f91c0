"""High-precision reference of the N-th Sonine D0* (:mod:`sonine_gen.runtime.higher_order`):
the collision matrix from the exact moment engine, the Fokker-Planck moments in their direct
a0-dependent form (not the scaled tables the runtime uses), systems solved with mpmath."""

from __future__ import annotations

import mpmath as mp
import sympy as sp

from sonine_gen.engine.moments import d as d_sym, laguerre_collision_matrix, maxwell_moment, sonine, v2


def fokker_planck_mp(N: int, a0, m0, dps: int = 40):
    """Drift D_kl = int f0M L_l V . V.d(L_k V) and diffusion F_kl = -(1/m0) int f0M L_l V .
    Laplacian(L_k V) (multiply by T_ex), per unit density, d = 3, x = a0 V^2, as mpmath
    matrices: the direct a0-dependent form, not the runtime's scaled tables."""
    D, F = mp.matrix(N, N), mp.matrix(N, N)
    for k in range(N):
        h = sonine(k, a0 * v2).subs(d_sym, 3)
        hp, hpp = sp.diff(h, v2), sp.diff(h, v2, 2)
        for l_ in range(N):
            p = sonine(l_, a0 * v2).subs(d_sym, 3)
            D[k, l_] = mp.mpf(sp.N(maxwell_moment(p * (2 * v2 * hp + h) * v2, a0).subs(d_sym, 3), dps + 10))
            F[k, l_] = -mp.mpf(sp.N(maxwell_moment(p * (10 * hp + 4 * v2 * hpp) * v2, a0).subs(d_sym, 3) / m0, dps + 10))
    return D, F


def d0_orders_mp(N: int, *, mu, omega, alpha0, tau0, theta, gamma0, chi0, dps: int = 40):
    """High-precision reference of :func:`d0_orders`: collision matrix by the exact moment
    engine (``moments.laguerre_collision_matrix``), Fokker-Planck matrices exact, systems
    solved with mpmath at ``dps`` digits.  The state (tau0, theta, gamma0, chi0) is taken as
    given (exact binary values of the floats)."""
    mu_q, tau_q = sp.Rational(mu), sp.Rational(tau0)
    with mp.workdps(dps):
        J = laguerre_collision_matrix(N, mu_q, tau_q, sp.Rational(alpha0), dps=dps)
        D, F = fokker_planck_mp(N, mu_q / (2 * tau_q), mu_q, dps)
        R = mp.matrix(N, N)
        sbar = (1 + mp.mpf(omega)) / 2
        for k in range(N):
            for l_ in range(N):
                fp = D[k, l_] + F[k, l_] / mp.mpf(theta)
                R[k, l_] = mp.mpf(gamma0) * fp - mp.mpf(chi0) * sbar**2 * J[k, l_] / mp.sqrt(2)
        out = []
        for n in range(1, N + 1):
            x = mp.lu_solve(R[:n, :n], mp.matrix([1] + [0] * (n - 1)))
            out.append(mp.mpf(tau0) * 3 * mp.mpf(tau0) / mp.mpf(mu) * x[0])
        return out
