"""The alternative of issue 16, measured: the hard-sphere bracket integrals of a binary
mixture as exact finite sums over the Sonine indices (Lindenfeld & Shizgal, Chem. Phys. 41
(1979) 81; in the form of Tompson, Tipton & Loyalka, Physica A 375 (2007) 253), for elastic
collisions at equal temperatures (alpha0 = 1, tau0 = 1: the sums are not generalised to
restitution here).

With M1 = m0/(m0 + m), M2 = m/(m0 + m), F = (M1^2 + M2^2)/(2 M1 M2), G = (M1 - M2)/M2:

    H1(p, q)  = [S^p C1, S^q C1]'_12  = 8 sum_{l, r} A'(p, q, r, l) Omega(l, r),
    H12(p, q) = [S^p C1, S^q C2]''_12 = 8 M2^(p + 1/2) M1^(q + 1/2) sum_{l, r} A(p, q, r, l) Omega(l, r),

with S^p the Sonine polynomials S_{3/2}^(p) of C_i^2 = m_i c_i^2/(2T) and the hard-sphere
Omega(l, r) = (r + 1)!/2 [1 - (1 + (-1)^l)/(2(l + 1))] (per sqrt(T/(2 pi m_red)) pi sigma12^2).
A' is a triple sum over i, k, w of powers F^(i - k) G^w M1^i M2^(p + q - i - w) with factorial
coefficients of both signs; A a single sum of rationals.

They are the tracer's J and Jh of the generated tables (``tracer_orders_tables_d3``) at
delta = 0, in other units (:func:`in_table_units`).  Written here from the published formulas
as an independent check (tests/validation/test_bracket_sums.py) and to measure what the
issue asks: the float64 behaviour and the cost of the sums against the Chebyshev tables
(``python -m benchmarks.bracket_sums``).  Arithmetic is generic: exact with Fractions, float64
with floats or numpy arrays (the way codes that use these sums evaluate them).
"""

from __future__ import annotations

import math
from fractions import Fraction

fac = math.factorial


def omega_hs(l: int, r: int) -> Fraction:
    """Omega(l, r) of hard spheres per sqrt(T/(2 pi m_red)) pi sigma12^2 (Chapman & Cowling 10.31)."""
    return Fraction(fac(r + 1), 2) * (1 - Fraction(1 + (-1) ** l, 2 * (l + 1)))


def _terms_prime(p: int, q: int, r: int, l: int):
    """The terms of A'(p, q, r, l): (rational coefficient, a, b, c, d, e) of
    coefficient F^a G^b M1^c M2^d times M1 (e = 1) or M2 (e = 2)."""
    out = []
    for i in range(l - 1, min(p, q, r, p + q + 1 - r) + 1):
        for k in range(l - 1, min(l, i) + 1):
            for w in range(0, min(p, q, p + q + 1 - r) - i + 1):
                head = Fraction(8 ** i * fac(p + q - 2 * i - w) * (-1) ** (r + i) * fac(r + 1)
                                * fac(2 * (p + q + 2 - i - w)) * 4 ** (r + w),
                                fac(p - i - w) * fac(q - i - w) * fac(r - i) * fac(p + q + 1 - i - r - w)
                                * fac(2 * r + 2) * fac(p + q + 2 - i - w) * 4 ** (p + q + 1) * fac(k) * fac(i - k)
                                * fac(w))
                powers = (i - k, w, i, p + q - i - w)
                if k == l and p + q + 1 - i - r - w:
                    out.append((head * (p + q + 1 - i - r - w), *powers, 1))
                if k == l - 1 and r - i:
                    out.append((-head * (r - i), *powers, 2))
    return out


def a_cross(p: int, q: int, r: int, l: int) -> Fraction:
    """A(p, q, r, l) of H12 (a sum of rationals, free of the masses)."""
    val = Fraction(0)
    for i in range(l - 1, min(p, q, r, p + q + 1 - r) + 1):
        val += Fraction(8 ** i * fac(p + q - 2 * i) * (-1) ** (l + r + i) * fac(r + 1) * fac(2 * (p + q + 2 - i)) * 4 ** r,
                        fac(p - i) * fac(q - i) * fac(l) * fac(i + 1 - l) * fac(r - i) * fac(p + q + 1 - i - r)
                        * fac(2 * r + 2) * fac(p + q + 2 - i) * 4 ** (p + q + 1)) \
            * ((i + 1 - l) * (p + q + 1 - i - r) - l * (r - i))
    return val


def _pairs(p: int, q: int):
    return [(l, r) for l in range(1, min(p, q) + 2) for r in range(l, p + q + 3 - l)]


def terms(p: int, q: int) -> list:
    """Every term of H1(p, q) with its Omega folded in: (coefficient, a, b, c, d, e) as in
    :func:`_terms_prime` (the sum as such codes evaluate it, unmerged)."""
    return [(8 * c * omega_hs(l, r), *rest) for l, r in _pairs(p, q) for c, *rest in _terms_prime(p, q, r, l)]


def partial(p: int, q: int, M1, M2, as_float: bool = False):
    """H1(p, q) at the mass fractions M1, M2: exact for Fractions; ``as_float``: every
    coefficient rounded to float64 and the sum run in the arithmetic of M1, M2."""
    F = (M1 * M1 + M2 * M2) / (2 * M1 * M2)
    G = (M1 - M2) / M2
    val = 0
    for c, a, b, cc, d, e in terms(p, q):
        val = val + (float(c) if as_float else c) * F ** a * G ** b * M1 ** cc * M2 ** d * (M1 if e == 1 else M2)
    return val


def cross(p: int, q: int, M1, M2, as_float: bool = False):
    """H12(p, q); the mass factor is a monomial, so float64 loses nothing here but its
    square roots."""
    s = 8 * sum((a_cross(p, q, r, l) * omega_hs(l, r) for l, r in _pairs(p, q)), Fraction(0))
    s = float(s) if as_float else s
    return s * M2 ** p * M1 ** q * (M1 * M2) ** 0.5 if as_float else (s, M2 ** p * M1 ** q)


def in_table_units(mu: float) -> tuple[float, float]:
    """(u, uh) with J = u H1 and Jh = uh H12 (tables at tau0 = 1, alpha0 = 1, mu = m0/m):
    u = -sqrt(2 pi) (1 + mu)^(1/2) mu^(-3/2), the bracket's sqrt(T/2 pi m_red) pi sigma^2 and
    C1 = (m0/2T)^(1/2) c against the tables' units and sign (R of 3.7 subtracts the collision
    part); uh = u mu^(1/2) (C2 carries the host's mass)."""
    u = -math.sqrt(2 * math.pi) * math.sqrt(1 + mu) * mu ** -1.5
    return u, u * math.sqrt(mu)
