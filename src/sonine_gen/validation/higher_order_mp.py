"""High-precision reference of the N-th Sonine D0* (:mod:`sonine_gen.runtime.higher_order`):
the collision matrix from the exact moment engine, the Fokker-Planck moments in their direct
a0-dependent form (not the scaled tables the runtime uses), systems solved with mpmath."""

from __future__ import annotations

import mpmath as mp
import sympy as sp

from sonine_gen.engine.moments import (
    d as d_sym, laguerre_collision_matrix, laguerre_transfer_rows, maxwell_moment, sonine, v2)


def fokker_planck_mp(N: int, a0, m0, dps: int = 40):
    """Drift D_kl = int f0M L_l V . V.d(L_k V) and diffusion F_kl = -(1/m0) int f0M L_l V .
    Laplacian(L_k V) (multiply by T_ex), per unit density, d = 3, x = a0 V^2, as mpmath
    matrices: the direct a0-dependent form, not the runtime's scaled tables.  With h = L_k in
    powers of v2 = V^2, V.d(h V) = (2 v2 h' + h) V and Lap(h V) = (10 h' + 4 v2 h'') V; every
    entry is exact (polynomials in v2 with rational coefficients and the Gaussian moments
    <v2^j> = (2j + 1)!!/(2 a0)^j)."""
    from fractions import Fraction

    a0, m0 = Fraction(str(sp.Rational(a0))), Fraction(str(sp.Rational(m0)))

    def lag(k):  # L_k^(3/2)(a0 v2) as coefficients of v2^j
        return [Fraction(str(sp.Rational((-1) ** j * sp.binomial(k + sp.Rational(3, 2), k - j) / sp.factorial(j))))
                * a0**j for j in range(k + 1)]

    def der(c):
        return [j * c[j] for j in range(1, len(c))]

    def mul(a, b):
        out = [Fraction(0)] * (len(a) + len(b) - 1)
        for i, x in enumerate(a):
            for j, y in enumerate(b):
                out[i + j] += x * y
        return out

    def moment(c):  # <sum_j c_j v2^j v2> over the Maxwellian exp(-a0 V^2)
        tot, dbl = Fraction(0), Fraction(1)
        for j in range(len(c) + 1):
            if j:
                dbl *= (2 * j + 1)
                tot += c[j - 1] * dbl / (2 * a0) ** j
        return tot

    L = [lag(k) for k in range(N)]
    D, F = mp.matrix(N, N), mp.matrix(N, N)
    with mp.workdps(dps):
        for k in range(N):
            hp = der(L[k])
            hpp = der(hp)
            drift = [a + b for a, b in zip([0] + [2 * x for x in hp] + [0], L[k] + [0])]  # 2 v2 h' + h
            lap = [10 * x for x in hp] + [0]
            for j, x in enumerate(hpp):
                lap[j + 1] += 4 * x
            for l_ in range(N):
                d_kl, f_kl = moment(mul(L[l_], drift)), -moment(mul(L[l_], lap)) / m0
                D[k, l_] = mp.mpf(d_kl.numerator) / d_kl.denominator
                F[k, l_] = mp.mpf(f_kl.numerator) / f_kl.denominator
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


def _mp_solve(A, b):
    """numpy object arrays of mpf -> solution of A x = b (mpmath LU)."""
    import numpy as np

    x = mp.lu_solve(mp.matrix(A.tolist()), mp.matrix(list(b)))
    return np.array([x[i] for i in range(len(b))], dtype=object)


def transport_orders_mp(N: int, host_state: dict, *, mu, omega, alpha, alpha0, tau0, theta, gamma, gamma0, zeta,
                        chi0, Phi, Delta_theta0, phi_Delta_phi0, phi_dmu0, pstar, xi, phi, dps: int = 40) -> dict:
    """40-digit reference of :func:`sonine_gen.runtime.higher_order.transport_orders` with the
    host at the same order: every matrix element from the exact engine (tracer and host
    perturbed, the transfer rows), the Fokker-Planck moments direct, the host vectors of
    :func:`sonine_gen.validation.host_mp.host_all_orders_mp` (``host_state``: its inputs), the
    same assembly (``transport_from_moments``) on mpmath numbers.  Inputs are taken as exact
    binary values of the floats (or rationals)."""
    import numpy as np

    from sonine_gen.runtime.higher_order import transport_from_moments
    from sonine_gen.validation.host_mp import _gram, host_all_orders_mp

    q = {k: sp.Rational(v) for k, v in dict(mu=mu, tau0=tau0, alpha0=alpha0).items()}
    with mp.workdps(dps):
        f = {k: mp.mpf(sp.Rational(v).p) / sp.Rational(v).q for k, v in dict(
            mu=mu, omega=omega, tau0=tau0, theta=theta, gamma=gamma, gamma0=gamma0, zeta=zeta, chi0=chi0, Phi=Phi,
            Delta_theta0=Delta_theta0, phi_Delta_phi0=phi_Delta_phi0, phi_dmu0=phi_dmu0, pstar=pstar, xi=xi,
            phi=phi).items()}

        def arr(m):
            return np.array(m.tolist(), dtype=object)

        J = arr(laguerre_collision_matrix(N, q["mu"], q["tau0"], q["alpha0"], dps=dps))
        mom = {"J": J, "Jh": arr(laguerre_collision_matrix(N, q["mu"], q["tau0"], q["alpha0"], dps=dps,
                                                            perturbed="host")),
               "KT": arr(laguerre_transfer_rows(N, q["mu"], q["tau0"], q["alpha0"], [sp.Rational(-3, 2), 1],
                                                dps=dps))[:, 0],
               "K1": arr(laguerre_transfer_rows(N, q["mu"], q["tau0"], q["alpha0"], [1], dps=dps))[:, 0]}
        D, F = fokker_planck_mp(N, q["mu"] / (2 * q["tau0"]), q["mu"], dps)
        sbar = (1 + f["omega"]) / 2
        R = f["gamma0"] * (arr(D) + arr(F) / f["theta"]) - f["chi0"] * sbar**2 * J / mp.sqrt(2)
        G0 = np.array([f["tau0"] / f["mu"] * _gram(k) for k in range(N)], dtype=object)
        hv = {n: (np.array(a, dtype=object), np.array(c, dtype=object))
              for n, (a, c) in host_all_orders_mp(N, alpha=alpha, dps=dps, **host_state).items()}
        return transport_from_moments(mom, R, G0, hv, f, solve=_mp_solve, sqrt2=mp.sqrt(2), six_over_pi=6 / mp.pi)
