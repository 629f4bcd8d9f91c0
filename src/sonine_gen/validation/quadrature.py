"""Direct numerical evaluation of Maxwellian-weighted collision moments (d = 3).

This module is the *independent* check of the collision frequencies nu1..nu6 (b3-b5,
b11-b13), the cooling rate zeta0 (2.25) and the collisional-transfer integrals of the
operator K0 (3.16) used in b7b and b14.  It evaluates the defining integrals by a product
quadrature rule; it knows nothing of the closed forms of Appendix C.

Weak forms used (obtained from 3.10 and 3.16 by the change of variables
(v1'', v2'') -> (v1, v2), Jacobian alpha0, and sigma -> -sigma):

    int dv1 psi(v1) J0[X, Y] = chi0 sbar^(d-1) int dv1 dv2 dsigma Theta(s.g)(s.g) X(v1) Y(v2)
                               [psi(v1') - psi(v1)]
    int dv1 psi(v1) . K0[X]  = chi0 sbar^d int dv1 dv2 dsigma Theta(s.g)(s.g) f0(v1) X(v2)
                               s . [psi(v1) - psi(v1')]

with v1' = v1 - M (1 + alpha0) (s.g) s the post-collisional tracer velocity.  The test
functions are contracted to rotation-invariant scalars, so the direction of g is fixed
along z and the result multiplied by 4 pi.

Coordinates: the two Maxwellians exp(-a0 V1^2 - a V2^2) factorise in the weighted centre
of mass G and the relative velocity g.  G is integrated with a 3-D Gauss-Hermite rule,
|g| with Gauss-Legendre on [0, L] (the Gaussian tail beyond L is below 1e-30), cos(angle)
between sigma and g with Gauss-Legendre on [0, 1] and the azimuth with the trapezoidal
rule.  For polynomial test functions every rule is exact up to its degree, so with the
default node counts the result is exact to rounding (about 1e-14 relative).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Callable

import numpy as np

from sonine_gen.runtime.quadrature_rules import rules

Integrand = Callable[..., np.ndarray]


@dataclass(frozen=True)
class Species:
    """Reduced-unit description of the two colliding Maxwellians.

    Units: m = 1, T = 1, sigma = 1 (host grains).  The tracer has mass ``mu`` (= m0/m),
    diameter ``omega`` (= sigma0/sigma) and temperature ``tau0`` (= T0/T).
    """

    mu: float
    omega: float
    tau0: float
    alpha0: float

    @property
    def M(self) -> float:
        return 1.0 / (1.0 + self.mu)

    @property
    def sbar(self) -> float:
        return 0.5 * (1.0 + self.omega)


def maxwellian_moment(
    integrand: Integrand,
    sp: Species,
    *,
    kind: str = "J",
    n_herm: int = 7,
    n_rad: int = 64,
    n_cos: int = 12,
    n_az: int = 16,
    r_max: float = 9.0,
) -> float:
    """Integral over v1, v2 (normalised Maxwellians, n0 = n = 1) and sigma-hat.

    ``integrand(V1, V2, V1p, s)`` returns the contracted scalar that multiplies
    Theta(s.g)(s.g) f0M(V1) fM(V2); arrays have shape (N, 3).  ``kind`` selects the
    prefactor: "J" -> sbar^(d-1), "K" -> sbar^d (chi0 = 1 in both).
    """
    a0 = sp.mu / (2.0 * sp.tau0)  # m0 / (2 T0)
    a = 0.5  # m / (2 T)
    A = a0 + a
    b = a0 * a / A
    (xh, wh), (r, wr), (c, wc), (az, waz) = rules(n_herm, n_rad, n_cos, n_az, r_max)

    # Relative velocity g = (0, 0, r / sqrt(b)); hemisphere s.g > 0 about z.
    gmag = r / math.sqrt(b)
    sin_c = np.sqrt(1.0 - c**2)
    s = np.stack(
        [np.outer(sin_c, np.cos(az)), np.outer(sin_c, np.sin(az)), np.outer(c, np.ones_like(az))],
        axis=-1,
    ).reshape(-1, 3)  # (n_cos*n_az, 3)
    ws = np.outer(wc, waz).reshape(-1)

    # Grid over (g, sigma): shape (n_rad * n_s, 3)
    g = np.zeros((gmag.size, 3))
    g[:, 2] = gmag
    gg = np.repeat(g, s.shape[0], axis=0)
    ss = np.tile(s, (gmag.size, 1))
    sg = np.einsum("ij,ij->i", ss, gg)
    w_gs = np.repeat(wr * r**2 * np.exp(-(r**2)), s.shape[0]) * np.tile(ws, gmag.size) * sg

    total = 0.0
    M = sp.M
    for ix, wx in zip(xh, wh):
        for iy, wy in zip(xh, wh):
            for iz, wz in zip(xh, wh):
                G = np.array([ix, iy, iz]) / math.sqrt(A)
                V1 = G + (a / A) * gg
                V2 = G - (a0 / A) * gg
                V1p = V1 - (M * (1.0 + sp.alpha0) * sg)[:, None] * ss
                total += wx * wy * wz * np.dot(w_gs, integrand(V1, V2, V1p, ss))
    # Normalisations: Maxwellians (a0 a / pi^2)^(3/2); G rule A^(-3/2) pi^0 (hermgauss
    # weights carry exp(-x^2)); radial r = sqrt(b)|g| gives b^(-3/2); direction of g: 4 pi.
    norm = (a0 * a / math.pi**2) ** 1.5 * A**-1.5 * b**-1.5 * 4.0 * math.pi
    pref = sp.sbar ** (2 if kind == "J" else 3)
    return float(total * norm * pref)


def _dot(x, y):
    return np.einsum("ij,ij->i", x, y)


def _sq(x):
    return _dot(x, x)


def collision_frequencies(sp: Species, n_density: float, **rule) -> dict:
    """nu1*..nu6*, zeta0* and the two K0 moments of b7b / b14, from their definitions.

    Reduced by nu = n sigma^(d-1) sqrt(2T/m) = sqrt(2) n with chi0 = 1, n0 = 1, T = m = 1.
    ``n_density`` is n sigma^3 (only the K0 moments depend on it: they carry one power of n
    through the host distribution).
    """
    m0, T0, d = sp.mu, sp.tau0, 3
    nu = math.sqrt(2.0)  # per unit host density: J-moments are linear in n
    S0 = lambda V: (0.5 * m0 * _sq(V) - 0.5 * (d + 2) * T0)[:, None] * V  # noqa: E731
    S = lambda V: (0.5 * _sq(V) - 0.5 * (d + 2))[:, None] * V  # noqa: E731
    J = lambda f: maxwellian_moment(f, sp, kind="J", **rule)  # noqa: E731
    K = lambda f: maxwellian_moment(f, sp, kind="K", **rule)  # noqa: E731
    c45 = 2.0 / (d * (d + 2)) * m0
    out = {}
    # b3: nu1 = -1/(d n0 T0) int m0 V . J0[f0M V, f]
    out["nu1"] = -J(lambda V1, V2, V1p, s: m0 * _dot(V1, V1p - V1)) / (d * T0) / nu
    # b4: nu2 = -1/(d n0 T0^2) int m0 V . J0[f0M S0, f]
    out["nu2"] = -J(lambda V1, V2, V1p, s: m0 * _dot(S0(V1), V1p - V1)) / (d * T0**2) / nu
    # b5: nu3 = -1/(d n0 T0^2) int m0 V . J0[f0, fM S]
    out["nu3"] = -J(lambda V1, V2, V1p, s: m0 * _dot(S(V2), V1p - V1)) / (d * T0**2) / nu
    # b11: nu4 = -2/(d(d+2)) m0/(n0 T0^3) int S0 . J0[f0M S0, f]
    out["nu4"] = -c45 * J(lambda V1, V2, V1p, s: _dot(S0(V1), S0(V1p) - S0(V1))) / T0**3 / nu
    # b12: nu5 = -2/(d(d+2)) m0/(n0 T0^2) int S0 . J0[f0M V, f]
    out["nu5"] = -c45 * J(lambda V1, V2, V1p, s: _dot(V1, S0(V1p) - S0(V1))) / T0**2 / nu
    # b13: nu6 = -2/(d(d+2)) m0/(n0 T0^3) int S0 . J0[f0, fM S]
    out["nu6"] = -c45 * J(lambda V1, V2, V1p, s: _dot(S(V2), S0(V1p) - S0(V1))) / T0**3 / nu
    # 2.25: zeta0 = -1/(d n0 T0) int m0 v^2 J0[f0, f]
    out["zeta0"] = -J(lambda V1, V2, V1p, s: m0 * (_sq(V1p) - _sq(V1))) / (d * T0) / nu
    # K0 moments with X = T dfM/dT = fM (m V^2/(2T) - d/2); these carry n (host density).
    TdT = lambda V2: 0.5 * _sq(V2) - 0.5 * d  # noqa: E731
    out["K_V"] = n_density * K(lambda V1, V2, V1p, s: TdT(V2) * m0 * _dot(s, V1 - V1p))
    out["K_S0"] = n_density * K(lambda V1, V2, V1p, s: TdT(V2) * _dot(s, S0(V1) - S0(V1p)))
    return out
