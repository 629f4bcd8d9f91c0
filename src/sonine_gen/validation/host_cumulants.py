"""The grains' homogeneous steady state to Sonine order K: theta and the cumulants a2..aK.

Issue 17 found the first-order a2 of the driven grains 8 % (4 sigma) above the DSMC at
alpha = 0.5 (docs/non_gaussian_state.md), and neither a3 nor the products a2^2 explain it.
This module asks whether the Sonine series itself converges there, from the defining
equations and independently of the engine: d = 3,

    f = fM (1 + sum_{k=2}^{K} a_k S_k(x)),   x = c^2 = m V^2 / (2 T),   S_k = L_k^(1/2)(x),

projected on psi_1 = x (the energy) and psi_p = S_p(x), p = 2..K.  Per nu = n sigma^2 (2T/m)^(1/2)
and in units m = T = sigma = 1, the Fokker-Planck bath of 2.7 contributes (weak form)

    gamma* < -2 x psi' + (2 x psi'' + 3 psi') / theta >_f,     gamma* = lam / sqrt(theta) (2.20),

with exact rational Maxwellian moments, and the collisions chi <Delta psi>_{ff}, whose linear
(a_k) and bilinear (a_j a_k) coefficients are product-Gauss quadratures of

    int dV1 dV2 fM fM [1 + sum a_j S_j(x1)][1 + sum a_k S_k(x2)] int dsigma Theta(s.g)(s.g)
        [psi(V1') - psi(V1)],   V1' = V1 - (1 + alpha)/2 (s.g) s.

In centre-of-mass and relative velocities (V1, V2 = G +- g/2), with g along z and G in the
x-z plane (the integrand is rotation invariant), the integrand is a polynomial in |G|, cos(G, g),
|g|, cos(s, g) and the azimuth of s: Gauss-Legendre in the first four and the trapezoidal rule
in the last are exact for it to rounding once the node counts exceed half its degree
(|g| and |G| carry Gaussian weights, integrated on [0, 12] where the tail is below 1e-30).
With K = 2 and 3 and no products this is step 1 and step 3 of ``derivations.nongaussian`` and
``derivations.nongaussian_a3`` (tests/validation/test_host_cumulants.py).
"""

from __future__ import annotations

import math
from fractions import Fraction
from functools import lru_cache

import numpy as np

R_MAX = 12.0  # |g|/2 and |G| cut-off: r^40 exp(-r^2) at 12 is e^-85 of its peak
NU = math.sqrt(2.0)  # n sigma^2 sqrt(2 T/m) at n = sigma = T = m = 1


# ----------------------------------------------------------------- 1-D: Sonine polynomials
def sonine(k: int) -> list[Fraction]:
    """Coefficients (ascending powers of x) of L_k^(1/2)(x), by the three-term recurrence."""
    half = Fraction(1, 2)
    prev, cur = [Fraction(1)], [1 + half, Fraction(-1)]
    if k == 0:
        return prev
    for j in range(1, k):  # (j+1) L_{j+1} = (2j + 1 + a - x) L_j - (j + a) L_{j-1}
        nxt = [Fraction(0)] * (j + 2)
        for i, c in enumerate(cur):
            nxt[i] += (2 * j + 1 + half) * c
            nxt[i + 1] -= c
        for i, c in enumerate(prev):
            nxt[i] -= (j + half) * c
        prev, cur = cur, [c / (j + 1) for c in nxt]
    return cur


def _mul(p, q) -> list[Fraction]:
    """The product of two coefficient lists, exactly (numpy's convolution of Fraction objects)."""
    return list(np.convolve(np.array(p, dtype=object), np.array(q, dtype=object)))


def _mean(p) -> Fraction:
    """<p(x)>_M with x ~ Gamma(3/2): <x^j> = (3/2)(5/2)...(1/2 + j)."""
    total, mom = Fraction(0), Fraction(1)
    for j, c in enumerate(p):
        total += c * mom
        mom *= Fraction(3, 2) + j
    return total


def test_functions(K: int) -> list[list[Fraction]]:
    """psi_1 = x, psi_p = S_p (p = 2..K)."""
    return [[Fraction(0), Fraction(1)]] + [sonine(p) for p in range(2, K + 1)]


@lru_cache(maxsize=None)
def bath_tables(K: int) -> tuple[np.ndarray, np.ndarray]:
    """(drag, noise): the bath's weak form per gamma*, as constant column plus a_k columns,
    drag_p = <-2 x psi_p'>_f and noise_p = <2 x psi_p'' + 3 psi_p'>_f (to be divided by theta)."""
    drag, noise = np.zeros((K, K)), np.zeros((K, K))
    weights = [[Fraction(1)]] + [sonine(k) for k in range(2, K + 1)]  # 1, S_2..S_K
    for p, psi in enumerate(test_functions(K)):
        d1 = [i * c for i, c in enumerate(psi)][1:] or [Fraction(0)]
        d2 = [i * c for i, c in enumerate(d1)][1:] or [Fraction(0)]
        dr = [Fraction(0)] + [-2 * c for c in d1]  # -2 x psi'
        nz = [3 * c for c in d1] + [Fraction(0)]
        for i, c in enumerate(d2):
            nz[i + 1] += 2 * c  # + 2 x psi''
        for k, w in enumerate(weights):
            drag[p, k] = float(_mean(_mul(dr, w)))
            noise[p, k] = float(_mean(_mul(nz, w)))
    return drag, noise


# ------------------------------------------------------------------ collision quadrature
def _poly(coeffs, x):
    out = np.zeros_like(x)
    for c in reversed(coeffs):
        out = out * x + float(c)
    return out


@lru_cache(maxsize=None)
def collision_tables(alpha: float, K: int, bilinear: bool = False) -> dict[str, np.ndarray]:
    """Per nu and per chi: ``lin[p, k]`` (k = 0: the Maxwellian term; k = 1..K-1: a_{k+1},
    both partners) and, if ``bilinear``, ``quad[p, j, k]`` (a_{j+2} of particle 1 times a_{k+2}
    of particle 2) of the collisional rate of psi_{p+1}."""
    deg = 2 * K * (3 if bilinear else 2) + 1  # polynomial degree in each variable
    n = deg // 2 + 2
    xl, wl = np.polynomial.legendre.leggauss(n)
    xr, wr = np.polynomial.legendre.leggauss(2 * n + 24)  # |g|/2 and |G|: Gaussian weights, not exact
    r, wr = 0.5 * R_MAX * (xr + 1), 0.5 * R_MAX * wr
    c, wc = 0.5 * (xl + 1), 0.5 * wl  # cos(s, g) on [0, 1]
    cb, wcb = xl, wl  # cos(G, g) on [-1, 1]
    az = 2 * np.pi * np.arange(deg + 1) / (deg + 1)
    waz = np.full(az.size, 2 * np.pi / az.size)
    # s in the frame of g = 2 r z: (sin c cos az, sin c sin az, c)
    sc = np.sqrt(1 - c**2)
    s = np.stack([np.outer(sc, np.cos(az)), np.outer(sc, np.sin(az)), np.outer(c, np.ones_like(az))],
                 -1).reshape(-1, 3)
    ws = np.outer(wc, waz).reshape(-1)
    psis = test_functions(K)
    weights = [sonine(k) for k in range(2, K + 1)]
    lin = np.zeros((K, K))
    quad = np.zeros((K, K - 1, K - 1)) if bilinear else None
    q = 0.5 * (1 + alpha)
    for G, wG in zip(r, wr * r**2 * np.exp(-(r**2))):
        for cg, wcg in zip(cb, wcb):
            Gv = G * np.array([math.sqrt(1 - cg * cg), 0.0, cg])
            # arrays over (|g|, s): shape (n_r, n_s)
            gz = 2 * r[:, None]
            sg = gz * s[None, :, 2]
            V1 = Gv[None, None, :] + 0.5 * gz[..., None] * np.array([0, 0, 1.0])
            V1 = np.broadcast_to(V1, (r.size, s.shape[0], 3))
            V2 = Gv[None, None, :] - 0.5 * gz[..., None] * np.array([0, 0, 1.0])
            V1p = V1 - (q * sg)[..., None] * s[None]
            x1 = 0.5 * (V1**2).sum(-1)
            x2 = 0.5 * np.broadcast_to((V2**2).sum(-1), x1.shape)
            x1p = 0.5 * (V1p**2).sum(-1)
            w = (wG * wcg) * (wr * r**2 * np.exp(-(r**2)))[:, None] * ws[None, :] * sg
            dpsi = np.stack([_poly(ps, x1p) - _poly(ps, x1) for ps in psis]).reshape(K, -1) * w.reshape(-1)
            S1 = np.stack([np.ones_like(x1)] + [_poly(sk, x1) for sk in weights]).reshape(K, -1)
            S2 = np.stack([np.ones_like(x2)] + [_poly(sk, x2) for sk in weights]).reshape(K, -1)
            lin += dpsi @ S1.T
            lin[:, 1:] += dpsi @ S2[1:].T
            if bilinear:
                quad += np.einsum("pn,jn,kn->pjk", dpsi, S1[1:], S2[1:], optimize=True)
    # (2 pi)^-3 Maxwellians, d^3g = 4 pi |g|^2 d|g| = 32 pi r^2 dr, d^3G -> 2 pi G^2 dG dcos
    norm = (2 * math.pi) ** -3 * 32 * math.pi * 2 * math.pi / NU
    out = {"lin": lin * norm}
    if bilinear:
        out["quad"] = quad * norm
    return out


# --------------------------------------------------------------------------- the solve
def residuals(theta: float, a: np.ndarray, alpha: float, lam: float, chi: float, K: int,
              bilinear: bool = False) -> np.ndarray:
    """The K projected equations at (theta, a = (a2..aK))."""
    drag, noise = bath_tables(K)
    col = collision_tables(alpha, K, bilinear)
    ext = np.concatenate([[1.0], a])
    out = lam / math.sqrt(theta) * (drag @ ext + noise @ ext / theta) + chi * col["lin"] @ ext
    if bilinear:
        out = out + chi * np.einsum("pjk,j,k->p", col["quad"], a, a)
    return out


def _gaussian_theta(alpha, lam, chi, K) -> float:
    """The energy equation at a = 0 (the paper's 2.18), by bisection in theta on (0, 1]: the start."""
    f = lambda th: residuals(th, np.zeros(K - 1), alpha, lam, chi, K)[0]  # noqa: E731
    lo, hi = 1e-12, 1.0
    if f(hi) >= 0:  # elastic: theta = 1
        return hi
    for _ in range(80):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if f(mid) > 0 else (lo, mid)
    return 0.5 * (lo + hi)


def steady_state(alpha: float, lam: float, chi: float, K: int, *, bilinear: bool = False,
                 tol: float = 1e-15) -> dict:
    """theta and a2..aK: Newton's method on all K equations from the Gaussian state
    (central-difference Jacobian; steps halved while they would make theta <= 0)."""
    if K < 2:
        raise ValueError(f"K must be >= 2, got {K}")
    if not 0 < alpha <= 1:
        raise ValueError(f"alpha must be in (0, 1], got {alpha}")
    u = np.concatenate([[_gaussian_theta(alpha, lam, chi, K)], np.zeros(K - 1)])
    for _ in range(60):
        f = residuals(u[0], u[1:], alpha, lam, chi, K, bilinear)
        J = np.empty((K, K))
        for i in range(K):
            h = 1e-7 * max(1.0, abs(u[i]))
            e = np.zeros(K)
            e[i] = h
            J[:, i] = (residuals(*_split(u + e), alpha, lam, chi, K, bilinear)
                       - residuals(*_split(u - e), alpha, lam, chi, K, bilinear)) / (2 * h)
        step = np.linalg.solve(J, -f)
        while u[0] + step[0] <= 0:
            step = step / 2
        u = u + step
        if np.abs(step).max() < tol * max(1.0, abs(u[0])):
            break
    else:
        raise RuntimeError("steady_state: Newton did not converge")
    return {"theta": float(u[0]), **{f"a{k}": float(u[k - 1]) for k in range(2, K + 1)}}


def _split(u):
    return u[0], u[1:]
