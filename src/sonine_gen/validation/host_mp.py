"""High-precision reference of the host at Sonine order N (:mod:`sonine_gen.runtime.host`):
the linearised Enskog operator and the transfer rows from the exact moment engine at the
numeric alpha (``moments.laguerre_collision_matrix`` with both partners, not the runtime's
q-polynomial tables), the Fokker-Planck moments in their direct form, solved with mpmath."""

from __future__ import annotations

import mpmath as mp
import sympy as sp

from sonine_gen.engine.moments import laguerre_collision_matrix, laguerre_transfer_rows
from sonine_gen.validation.higher_order_mp import fokker_planck_mp


def host_orders_mp(N: int, *, alpha, theta, gamma, zeta, chi, n_sigma_d, phi_dlnchi, Phi, dps: int = 40):
    """(a_vec, c_vec) at order N as lists of mpf (modes k = 1..N-1): the systems of
    derivations/host_sonine.py with every matrix from the exact engine at ``dps`` digits.
    The state is taken as given (exact binary values of the floats)."""
    return host_all_orders_mp(N, alpha=alpha, theta=theta, gamma=gamma, zeta=zeta, chi=chi, n_sigma_d=n_sigma_d,
                              phi_dlnchi=phi_dlnchi, Phi=Phi, dps=dps)[N]


def host_all_orders_mp(N: int, *, alpha, theta, gamma, zeta, chi, n_sigma_d, phi_dlnchi, Phi, dps: int = 40):
    """{n: (a_vec, c_vec)} for n = 2..N (:func:`host_orders_mp`), the exact matrices computed
    once at order N: the basis is nested, so order n solves their leading blocks."""
    a_q = sp.Rational(alpha)
    with mp.workdps(dps):
        own = laguerre_collision_matrix(N, 1, 1, a_q, perturbed="tracer", dps=dps)
        partner = laguerre_collision_matrix(N, 1, 1, a_q, perturbed="host", dps=dps)
        kT = laguerre_transfer_rows(N, 1, 1, a_q, [sp.Rational(-3, 2), 1], dps=dps)
        k1 = laguerre_transfer_rows(N, 1, 1, a_q, [1], dps=dps)
        D, F = fokker_planck_mp(N, sp.Rational(1, 2), 1, dps)
        th, ga, ze, ch, ns, pd, Ph = (mp.mpf(v) for v in (theta, gamma, zeta, chi, n_sigma_d, phi_dlnchi, Phi))
        G = [_gram(k) for k in range(N)]
        out = {}
        for order in range(2, N + 1):
            n = order - 1
            MA, MC = mp.matrix(n, n), mp.matrix(n, n)
            for i in range(n):
                for j in range(n):
                    k, l_ = i + 1, j + 1
                    K = ga * (D[k, l_] + F[k, l_] / th) - ch * (own[k, l_] + partner[k, l_]) / mp.sqrt(2)
                    MC[i, j] = K
                    MA[i, j] = K - (2 * ga / th + ze / 2) * (G[k] if k == l_ else 0)
            rhs_a = mp.matrix([(G[1] if i == 0 else 0) - ch * ns * kT[i + 1] for i in range(n)])
            a = mp.lu_solve(MA, rhs_a)
            rhs_c = mp.matrix([-(1 + pd / 2) * ch * ns * k1[i + 1] + Ph * G[i + 1] * a[i] for i in range(n)])
            c = mp.lu_solve(MC, rhs_c)
            out[order] = ([a[i] for i in range(n)], [c[i] for i in range(n)])
        return out


def _gram(k: int):
    """int fM L_k(x)^2 V^2 per unit density, m = T = 1, d = 3, in closed form from the norm of
    the generalised Laguerre polynomials: 3 Gamma(k + 5/2)/(k! Gamma(5/2))."""
    return 3 * mp.gamma(k + mp.mpf(5) / 2) / (mp.factorial(k) * mp.gamma(mp.mpf(5) / 2))
