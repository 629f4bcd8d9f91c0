"""N-th Sonine approximations of the tracer diffusion coefficient D0* (and D_U*), d = 3.

The unknown of 3.7 is expanded as B0 = -f0M sum_l b_l L_l(x) V, x = m0 V^2/(2 T0), with
the generalised Laguerre (Sonine) polynomials L_l = L_l^(d/2), l = 0..N-1.  Projecting 3.7
on L_k(x) V gives the N x N system R b = e_0 (d T0/m0) with, per unit n0 and in units of
nu = sqrt(2) n sigma^2 sqrt(T/m) (m = T = sigma = 1),

    R_kl = gamma0* [D_kl + (T_ex/m0) F_kl] - chi0 sbar^2 J_kl / sqrt(2)

where D, F are the drift and diffusion parts of the Fokker-Planck moment (exact Gaussian
integrals, ``moments.maxwell_moment``) and J_kl = int L_k V . J0[f0M L_l V, fM] (weak form),
evaluated by an exact product quadrature.  Then D0*[N] = tau0 (d T0/m0) (R^-1)_00; for
N = 1, 2 this is 4.12 and b20.  D_U*[N] = (gamma0* - gamma*)/tau0 D0*[N] for every N, because
the source of 3.9 is proportional to the same f0M V as that of 3.7.

Quadrature (float64): the direction of g is fixed along z and, by the symmetry about that
axis, the azimuth of sigma-hat is fixed too (factor 2 pi); G by Gauss-Hermite (nodes of
negligible weight dropped), |g| by Gauss-Legendre on [0, L], cos(sigma, g) by Gauss-Legendre
on [0, 1].  The rules are exact up to degree about 2 n_herm - 1 in G, which bounds the
usable order: the integrand has degree 4N in V, so n_herm >= 2N + 2.  The quadrature error is
measured by changing the rules (``collision_matrix(..., n_herm=..., n_rad=...)`` with other
node counts; docs/sonine_reliability.md: <= 1.3e-14 relative at 66 points) and checked
against the exact rational engine, :func:`sonine_gen.validation.higher_order_mp.d0_orders_mp`.
"""

from __future__ import annotations

import math

import numpy as np

from sonine_gen.generated import sonine_tables_d3 as tables
from sonine_gen.runtime.quadrature_rules import rules


def _laguerre_coeffs(N: int) -> np.ndarray:
    """Coefficients c[k, j] of L_k^(3/2)(x) = sum_j c[k, j] x^j, k, j < N (generated, exact)."""
    return tables.LAGUERRE[:N, :N]


def _laguerre(c: np.ndarray, x: np.ndarray) -> np.ndarray:
    """All L_k(x) for k < N (rows) at the points x (Horner per row)."""
    N = c.shape[0]
    out = np.zeros((N,) + x.shape)
    for k in range(N):
        acc = np.zeros_like(x)
        for j in range(N - 1, -1, -1):
            acc = acc * x + c[k, j]
        out[k] = acc
    return out


def fokker_planck_matrices(N: int, a0: float, m0: float) -> tuple[np.ndarray, np.ndarray]:
    """Drift D_kl = int f0M L_l V . V.d(L_k V) and diffusion F_kl = -(m0)^-1 int f0M L_l V .
    Laplacian(L_k V) (multiply F by T_ex), per unit n0, exact.  With W = sqrt(a0) V the
    Maxwellian and the Sonine polynomials depend on W alone, V.d/dV is scale-free, V.V = W.W/a0
    and the Laplacian is a0 times that in W: D = D(a0 = 1)/a0 and F = F(m0 = 1)/m0, with the
    unit moments exact from ``generated/sonine_tables_d3.py`` (derivations/sonine_tables.py;
    the validation's ``d0_orders_mp`` keeps the direct a0-dependent form)."""
    return tables.FP_DRIFT[:N, :N] / a0, tables.FP_DIFFUSION[:N, :N] / m0


def collision_matrix(N: int, mu: float, tau0: float, alpha0: float, *, n_herm: int | None = None,
                     n_rad: int = 96, n_cos: int | None = None, r_max: float = 10.0) -> np.ndarray:
    """J_kl = int L_k(x1) V1 . J0[f0M L_l V, fM] with unit densities, chi0 = sbar = 1."""
    n_herm = n_herm or max(8, 2 * N + 4)
    n_cos = n_cos or max(8, 2 * N + 4)
    m0, T0 = mu, tau0
    a0, a = m0 / (2 * T0), 0.5
    A, b = a0 + a, a0 * a / (a0 + a)
    M = 1.0 / (1.0 + mu)
    (xh, wh), (rr, wr), (c, wc), _ = rules(n_herm, n_rad, n_cos, 1, r_max)
    G = np.stack(np.meshgrid(xh, xh, xh, indexing="ij"), -1).reshape(-1, 3) / math.sqrt(A)
    wG = np.prod(np.stack(np.meshgrid(wh, wh, wh, indexing="ij"), -1).reshape(-1, 3), axis=1)
    keep = wG > wG.max() * 1e-22  # nodes below this weight cannot matter at 1e-16
    G, wG = G[keep], wG[keep]
    wr = wr * rr**2 * np.exp(-(rr**2))
    gmag = rr / math.sqrt(b)
    s = np.stack([np.sqrt(1 - c**2), np.zeros_like(c), c], -1)  # azimuth 0 (axial symmetry)
    # (g, s) grid
    gg = np.repeat(gmag, c.size)
    ss = np.tile(s, (gmag.size, 1))
    sg = ss[:, 2] * gg
    w_gs = np.repeat(wr, c.size) * np.tile(wc, gmag.size) * sg
    coef = _laguerre_coeffs(N)
    J = np.zeros((N, N))
    kick = M * (1.0 + alpha0) * sg
    for i0 in range(0, G.shape[0], 64):
        Gc, wc_ = G[i0:i0 + 64], wG[i0:i0 + 64]
        V1 = Gc[:, None, :] + (a / A) * np.stack([np.zeros_like(gg), np.zeros_like(gg), gg], -1)[None]
        V1p = V1 - (kick[:, None] * ss)[None]
        v1sq = np.einsum("ijk,ijk->ij", V1, V1)
        v1psq = np.einsum("ijk,ijk->ij", V1p, V1p)
        dot = np.einsum("ijk,ijk->ij", V1, V1p)
        Lk1 = _laguerre(coef, a0 * v1sq)  # (N, nG, ngs)
        Lk1p = _laguerre(coef, a0 * v1psq)
        W = wc_[:, None] * w_gs[None, :]
        # J_kl = sum w L_l(x1) [L_k(x1') V1.V1' - L_k(x1) V1^2]
        J += np.einsum("lij,kij->kl", Lk1 * W, Lk1p * dot) - np.einsum("lij,kij->kl", Lk1 * W, Lk1 * v1sq)
    norm = (a0 * a / math.pi**2) ** 1.5 * A**-1.5 * b**-1.5 * 4.0 * math.pi * 2.0 * math.pi
    return J * norm


def tracer_matrix(N: int, *, mu, omega, alpha0, tau0, theta, gamma0, chi0, **rule) -> np.ndarray:
    """R of the module docstring at a steady state (tau0, theta, gamma0* = gamma0/nu, chi0
    given); ``rule``: node counts of :func:`collision_matrix`."""
    a0 = mu / (2 * tau0)
    tex = 1.0 / theta  # T_ex/T
    J = collision_matrix(N, mu, tau0, alpha0, **rule)
    D, F = fokker_planck_matrices(N, float(a0), float(mu))
    sbar = 0.5 * (1.0 + omega)
    return gamma0 * (D + tex * F) - chi0 * sbar**2 * J / math.sqrt(2.0)


def d0_from_matrix(R: np.ndarray, *, mu, tau0) -> np.ndarray:
    """D0*[1..N] from the leading n x n blocks of R (all orders from one system)."""
    out = []
    for n in range(1, R.shape[0] + 1):
        e0 = np.zeros(n)
        e0[0] = 1.0
        out.append(tau0 * 3 * tau0 / mu * np.linalg.solve(R[:n, :n], e0)[0])
    return np.array(out)


def d0_orders(N: int, *, mu, omega, alpha0, tau0, theta, gamma0, chi0, **rule) -> np.ndarray:
    """D0*[1..N] at a steady state (tau0, theta, gamma0* = gamma0/nu, chi0 given)."""
    R = tracer_matrix(N, mu=mu, omega=omega, alpha0=alpha0, tau0=tau0, theta=theta, gamma0=gamma0, chi0=chi0, **rule)
    return d0_from_matrix(R, mu=mu, tau0=tau0)
