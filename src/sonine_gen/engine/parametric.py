"""The tracer's Laguerre collision matrices with the mass and temperature ratios kept exact
(d = 3): the closed forms that generated N-th order modules can print.

In the pair integrals of :class:`sonine_gen.engine.moments.ExactPair` the tracer parameters
enter through beta = mu/tau0 (a0 = beta/2, k1 = 1/(1 + beta), k2 = beta/(1 + beta), the
Gaussian widths A = 1/(2 k1) and b = beta k1/2) and through the kick q = M(1 + alpha0),
M = 1/(1 + mu).  Keeping beta as the generator B (with K = k1, so k2 = B K) besides q in the
polynomial ring, one integration gives every element as

    J_kl = sqrt(pi/2) k2^(3/2) sum_p q^p P_klp(k2) k2^(-a_klp) K^(-b_klp),

with P_klp an exact rational polynomial in k2 whose roots at k2 = 0 and k2 = 1 are divided
out into the powers a, b (a root left in P would cost float digits next to it: at beta = 1e4
the factor 1 - k2 = K is 1e-4 and computed directly, not as a difference).  Every monomial
of the Gaussian integrals falls into the same parity class in d = 3 for these moments, which
is what makes the prefactor common (checked).  Evaluated in float64 with K = 1/(1 + beta) and
k2 = beta/(1 + beta) from beta, and P expanded in the smaller of the two, the elements are
within 7e-16 of the sum of their terms from beta = 1e-4 to 1e4 at N = 8, for both
perturbations (tests/engine/test_parametric.py).  That bound is per term: the sum over the
powers of q itself cancels near q = 2 (a condition number of 1.8e7 for one element at
mu = 1e-3, N = 6), so float64 code printed from these monomials in q would lose up to 1e-9 of
an element there; a basis in q that does not cancel (Chebyshev terms of q - 1 reach 35 at
fixed beta, but not yet jointly with the k2 forms) is open.  Nothing prints these yet.
"""

from __future__ import annotations

import sympy as sp

from sonine_gen.engine.moments import _fmpq, d, monomial_terms, sonine

DIM = 3


def _ring():
    import flint

    ctx = flint.fmpq_mpoly_ctx.get(("r", "x", "y", "g2", "w", "q", "B", "K"), "lex")
    return ctx, ctx.gens()


def _weights(em, ek, el, eg, ew, cache):
    """The Gaussian, angular and radial integral of r^em x^ek y^el g2^eg w^ew (per the
    common prefactor) as [(rational, power of B, power of K)] and its parity class:
    :func:`moments.monomial_terms` with A^-nA = (2 K)^nA and b^-jb = (2/(B K))^jb."""
    key = (em, ek, el, eg, ew)
    if key not in cache:
        terms, cls = monomial_terms(em, ek, el, eg, ew, DIM)
        cache[key] = ([(rat * 2 ** (nA + jb), -jb, nA - jb) for rat, nA, jb in terms], cls)
    return cache[key]


def _integrate(F, w, cache) -> dict:
    """{power of q: {(power of B, power of K): rational}} of the pair integral of F."""
    sums: dict = {}
    for exps, c in (F * w).terms():
        em, ek, el, eg, ew, eq, eB, eK = map(int, exps)
        if (ek + el) % 2:
            continue  # odd Gaussian moments vanish
        terms, cls = _weights(em, ek, el, eg, ew, cache)
        if cls != (0, 0):  # the prefactor sqrt(pi/2) k2^(3/2) holds for class (0, 0) only
            raise ValueError(f"monomial of parity class {cls}: the common prefactor does not apply")
        dct = sums.setdefault(eq, {})
        for rat, dB, dK in terms:
            kk = (eB + dB, eK + dK)
            dct[kk] = dct.get(kk, 0) + c * rat
    return sums


def _in_k2(dct: dict):
    """sum c B^i K^j (B = k2/(1 - k2), K = 1 - k2) as (P, a, b): P(k2) k2^-a (1 - k2)^-b, P
    exact with its roots at 0 and 1 divided out."""
    import flint

    X, ONE_M = flint.fmpq_poly([0, 1]), flint.fmpq_poly([1, -1])
    lo = min(i for i, _ in dct)
    hi = max(i - j for i, j in dct)
    P = flint.fmpq_poly([0])
    for (i, j), c in dct.items():
        P += c * X ** (i - lo) * ONE_M ** (hi - (i - j))
    a, b = -lo, hi
    while P != 0 and P(0) == 0:
        P, a = P // X, a - 1
    while P != 0 and P(1) == 0:
        P, b = P // ONE_M, b - 1
    return P, a, b


def collision_tables(N: int, perturbed: str = "tracer") -> dict:
    """{(k, l): {p: (coefficients of P_klp in k2, the same in K = 1 - k2, a, b)}} (coefficients
    lowest first, as fractions.Fraction) for k, l < N: J_kl of :func:`sonine_gen.engine.moments.laguerre_collision_matrix` with beta and
    q free (module docstring).  ``perturbed`` as there ("tracer" or "host")."""
    from fractions import Fraction

    import flint

    if perturbed not in ("tracer", "host"):
        raise ValueError(f"perturbed must be 'tracer' or 'host', got {perturbed!r}")
    ctx, (r, x, y, g2, w, q, B, K) = _ring()
    k1, k2 = K, B * K
    v1sq = r + 2 * k1 * x + k1**2 * g2
    v2sq = r - 2 * k2 * x + k2**2 * g2
    v2v1 = r + (k1 - k2) * x - k1 * k2 * g2
    v1s, v2s = y + k1 * w, y - k2 * w
    v1v1p, v2v1p = v1sq - q * w * v1s, v2v1 - q * w * v2s
    v1psq = v1sq - 2 * q * w * v1s + q**2 * w**2
    a0 = B * flint.fmpq(1, 2)
    xs = sp.Symbol("xs")
    coeffs = [[_fmpq(c) for c in reversed(sp.Poly(sonine(k, xs).subs(d, DIM), xs).all_coeffs())] for k in range(N)]

    def horner(cs, X):
        acc = ctx.from_dict({})
        for c in reversed(cs):
            acc = acc * X + c
        return acc

    pert = (lambda l_: horner(coeffs[l_], a0 * v1sq)) if perturbed == "tracer" else (
        lambda l_: horner(coeffs[l_], v2sq * flint.fmpq(1, 2)))
    perts = [pert(l_) for l_ in range(N)]
    cache: dict = {}
    out = {}
    for k in range(N):
        Lk, Lkp = horner(coeffs[k], a0 * v1sq), horner(coeffs[k], a0 * v1psq)
        test = Lkp * v1v1p - Lk * v1sq if perturbed == "tracer" else Lkp * v2v1p - Lk * v2v1
        for l_ in range(N):
            out[k, l_] = {}
            for p, dct in sorted(_integrate(test * perts[l_], w, cache).items()):
                P, a, b = _in_k2(dct)
                PK = P(flint.fmpq_poly([1, -1]))  # the same polynomial in K = 1 - k2
                out[k, l_][p] = tuple([Fraction(int(c.p), int(c.q)) for c in poly.coeffs()] for poly in (P, PK)) + (a, b)
    return out


def evaluate(entry: dict, beta, q):
    """One element sum_p q^p sqrt(pi/2) k2^(3/2) P_p(k2) k2^-a K^-b in float64 (numpy,
    broadcasting over beta and q), with k2 and K computed from beta directly and P expanded in
    the smaller of the two (k2 for beta < 1, K otherwise: no cancellation near either end)."""
    import numpy as np

    beta, q = np.asarray(beta, float), np.asarray(q, float)
    k2, K = beta / (1 + beta), 1 / (1 + beta)
    small = beta < 1
    t = np.where(small, k2, K)
    tot = 0.0
    for p, (cs, cs_K, a, b) in entry.items():
        poly = 0.0
        for c, c_K in zip(reversed(cs), reversed(cs_K)):  # Horner in k2 or in K
            poly = poly * t + np.where(small, float(c), float(c_K))
        tot = tot + q**p * poly * k2 ** (1.5 - a) * K ** (-b)
    return np.sqrt(np.pi / 2) * tot
