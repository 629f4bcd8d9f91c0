"""The tracer's Laguerre moments with the mass and temperature ratios and alpha0 kept exact
(d = 3): the closed forms that the generated N-th order modules print.

In the pair integrals of :class:`sonine_gen.engine.moments.ExactPair` the tracer parameters
enter through beta = mu/tau0 (a0 = beta/2, k1 = K = 1/(1 + beta), k2 = beta/(1 + beta), the
Gaussian widths A = 1/(2 K) and b = k2/2) and through the kick q = M(1 + alpha0),
M = 1/(1 + mu), of V1' = V1 - q (s.g) s.  The kick is written as q = K (1 - u): with

    delta = 1 + u = 2 - q (1 + beta) = [(1 - alpha0)(1 + beta) + 2 beta (tau0 - 1)]/(1 + mu)

the tracer's energy change in a collision, V1'^2 - V1^2 = -2 q (s.g)(s.G) - q K delta (s.g)^2,
has its (s.g)^2 part proportional to delta, which vanishes for elastic collisions between
mechanically equivalent particles and, at tau0 = 1, for every elastic pair.  In powers of q
the matrix elements cancel there (terms 1e8 times the sum at mu = 1e4, alpha0 = 1, N = 4);
in powers of delta they do not, and where delta is not small the Chebyshev polynomials of u
(|u| <= 1 on the physical states: q/K = (1 + alpha0)(1 + beta)/(1 + mu) lies in (0, 2] there)
keep the sum of the absolute terms within a few hundred times the element scale at N = 8
(docs/sonine_reliability.md).  One integration with B = beta, K and delta as generators of
the ring gives every moment as

    X = c_cls k2^(3/2 - h/2 - a) K^c sum_{j, m} C[j, m] T_j(u) T_m(4 t - 1),

C exact rationals, t = k2 for beta < 1 and t = K = 1 - k2 otherwise (two coefficient sets,
each expanded in the smaller variable so that no root at k2 = 0 or 1 costs digits; in powers
of t the terms reach 3e3 times the element at beta = 1, in Chebyshev polynomials of
4 t - 1 on [0, 1/2] six times), a and c
the powers of k2 and K that the polynomial's roots at k2 = 0, 1 give, and c_cls
= sqrt(pi/2) pi^(e/2) 2^(h/2) from the parity class (e, h) of the Gaussian integrals
(:func:`sonine_gen.engine.moments.monomial_terms`), which is one class per moment.
"""

from __future__ import annotations

from fractions import Fraction

import sympy as sp

from sonine_gen.engine.chebyshev import powers_in_chebyshev
from sonine_gen.engine.moments import _fmpq, d, monomial_terms, sonine

DIM = 3
#: the moments :func:`moment_tables` knows: the collision matrices of
#: ``moments.laguerre_collision_matrix`` with the tracer or the host perturbed, and the
#: collisional-transfer rows of ``moments.laguerre_transfer_rows`` with Q = x2 - 3/2 and Q = 1
KINDS = ("tracer", "host", "transfer_T", "transfer_1")


def _ring():
    import flint

    ctx = flint.fmpq_mpoly_ctx.get(("r", "x", "y", "g2", "w", "e", "B", "K"), "lex")
    return ctx, ctx.gens()


def _weights(em, ek, el, eg, ew, cache):
    """The Gaussian, angular and radial integral of r^em x^ek y^el g2^eg w^ew (per the
    constant of its class) as [(rational, power of B, power of K)] and its parity class:
    :func:`moments.monomial_terms` with A^-nA = (2 K)^nA and b^-jb = (2/(B K))^jb."""
    key = (em, ek, el, eg, ew)
    if key not in cache:
        terms, cls = monomial_terms(em, ek, el, eg, ew, DIM)
        cache[key] = ([(rat * 2 ** (nA + jb), -jb, nA - jb) for rat, nA, jb in terms], cls)
    return cache[key]


def _integrate(F, w, cache):
    """({power of delta: {(power of B, power of K): rational}}, parity class) of the pair
    integral of F (flux factor w = s.g included)."""
    sums: dict = {}
    classes = set()
    for exps, c in (F * w).terms():
        em, ek, el, eg, ew, ee, eB, eK = map(int, exps)
        if (ek + el) % 2:
            continue  # odd Gaussian moments vanish
        terms, cls = _weights(em, ek, el, eg, ew, cache)
        classes.add(cls)
        dct = sums.setdefault(ee, {})
        for rat, dB, dK in terms:
            kk = (eB + dB, eK + dK)
            dct[kk] = dct.get(kk, 0) + c * rat
    if len(classes) > 1:
        raise ValueError(f"one moment spans parity classes {sorted(classes)}: no common prefactor")
    return sums, (classes.pop() if classes else (0, 0))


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


def _entry(sums: dict, cls) -> dict:
    """One moment in the form of the module docstring: {"a", "c", "cls", "small", "large"}
    with C[j][n] (Fractions) in t = k2 ("small") and t = K ("large")."""
    import flint

    ONE_M = flint.fmpq_poly([1, -1])
    parts = {p: _in_k2(dct) for p, dct in sums.items() if dct}
    parts = {p: v for p, v in parts.items() if v[0] != 0}
    if not parts:
        return None
    amax = max(a for _, a, _ in parts.values())
    cmin = min(-b for _, _, b in parts.values())
    X = flint.fmpq_poly([0, 1])
    polys = {p: P * X ** (amax - a) * ONE_M ** (-b - cmin) for p, (P, a, b) in parts.items()}
    cheb = powers_in_chebyshev(max(polys) + 1)  # delta^p = (1 + u)^p
    out = {"a": amax, "c": cmin, "cls": cls}
    for name, sub in (("small", None), ("large", flint.fmpq_poly([1, -1]))):
        C: dict = {}
        for p, P in polys.items():
            PP = P if sub is None else P(sub)  # the same polynomial in K = 1 - k2
            for n_, cf in enumerate(PP.coeffs()):
                f = Fraction(int(cf.p), int(cf.q))
                for j, m in enumerate(cheb[p]):
                    if m:
                        C[j, n_] = C.get((j, n_), 0) + f * m
        out[name] = _chebyshev_in_t({k: v for k, v in C.items() if v})
    return out


def _chebyshev_in_t(C: dict) -> dict:
    """C[j, n] of t^n as the coefficients of T_m(4 t - 1) (t in [0, 1/2]): t^n = (1 + w)^n/4^n."""
    M = powers_in_chebyshev(1 + max(n_ for _, n_ in C))
    out: dict = {}
    for (j, n_), c in C.items():
        for m, v in enumerate(M[n_]):
            if v:
                out[j, m] = out.get((j, m), 0) + c * v / Fraction(4) ** n_  # t = (1 + w)/4
    return {k: v for k, v in out.items() if v}


def _kinematics(ctx, gens):
    """The dot products of :class:`moments.ExactPair` with B, K and delta as generators."""
    r, x, y, g2, w, e, B, K = gens
    k1, k2 = K, B * K
    q = 2 * K - K * e  # q = K (2 - delta)
    v = dict(w=w, q=q, a0=B / 2)
    v["v1sq"] = r + 2 * k1 * x + k1**2 * g2
    v["v2sq"] = r - 2 * k2 * x + k2**2 * g2
    v2v1 = r + (k1 - k2) * x - k1 * k2 * g2
    v["v1s"], v2s = y + k1 * w, y - k2 * w
    v["v1ps"] = v["v1s"] - q * w
    v["v1v1p"], v["v2v1p"], v["v2v1"] = v["v1sq"] - q * w * v["v1s"], v2v1 - q * w * v2s, v2v1
    v["v1psq"] = v["v1sq"] - 2 * q * w * v["v1s"] + q**2 * w**2
    return v


def moment_tables(N: int, kind: str = "tracer", progress=None, host_weight=None) -> dict:
    """{key: entry} for k, l < N: the moments of ``kind`` (:data:`KINDS`), key (k, l) for the
    collision matrices (the J_kl of ``moments.laguerre_collision_matrix``) and k for the
    transfer rows; entry as :func:`_entry` (module docstring), None where the moment is 0.
    ``host_weight``: rational coefficients [c0, c1, ...] of a polynomial P(x2) in the host's
    x2 = V2^2/2 that multiplies the host's Maxwellian (fM -> fM P; a non-Gaussian host, issue
    17); None is P = 1.  ``progress``: a callable stepped once per row k."""
    import flint

    if kind not in KINDS:
        raise ValueError(f"kind must be one of {KINDS}, got {kind!r}")
    ctx, gens = _ring()
    v = _kinematics(ctx, gens)
    xs = sp.Symbol("xs")
    coeffs = [[_fmpq(c) for c in reversed(sp.Poly(sonine(k, xs).subs(d, DIM), xs).all_coeffs())] for k in range(N)]

    def horner(cs, X):
        acc = ctx.from_dict({})
        for c in reversed(cs):
            acc = acc * X + c
        return acc

    half = flint.fmpq(1, 2)
    weight = horner([_fmpq(sp.Rational(c)) for c in (host_weight or [1])], half * v["v2sq"])
    cache: dict = {}
    out = {}
    if kind.startswith("transfer"):
        Q = weight * horner([flint.fmpq(-3, 2), 1] if kind == "transfer_T" else [1], half * v["v2sq"])
        for k in range(N):
            F = Q * (horner(coeffs[k], v["a0"] * v["v1sq"]) * v["v1s"] - horner(coeffs[k], v["a0"] * v["v1psq"]) * v["v1ps"])
            out[k] = _entry(*_integrate(F, v["w"], cache))
            progress and progress()
        return out
    pert = [weight * horner(coeffs[l_], v["a0"] * v["v1sq"] if kind == "tracer" else half * v["v2sq"])
            for l_ in range(N)]
    for k in range(N):
        Lk, Lkp = horner(coeffs[k], v["a0"] * v["v1sq"]), horner(coeffs[k], v["a0"] * v["v1psq"])
        test = Lkp * v["v1v1p"] - Lk * v["v1sq"] if kind == "tracer" else Lkp * v["v2v1p"] - Lk * v["v2v1"]
        for l_ in range(N):
            out[k, l_] = _entry(*_integrate(test * pert[l_], v["w"], cache))
        progress and progress()
    return out


def evaluate(entry: dict, mu, tau0, alpha0):
    """One moment in float64 at the points mu, tau0, alpha0 (1-d arrays), as the generated
    modules evaluate it (``engine/printers/orders_runtime.py``: delta without cancellation,
    the Chebyshev polynomials from angles)."""
    import numpy as np

    from sonine_gen.engine.printers import orders_runtime as rt

    mu, tau0, alpha0 = (np.atleast_1d(np.asarray(v, float)) for v in (mu, tau0, alpha0))
    k2, K, delta, small = rt.variables(mu, tau0, alpha0)
    t = np.where(small, k2, K)
    nj = 1 + max(j for side in ("small", "large") for j, _ in entry[side])
    nm = 1 + max(m for side in ("small", "large") for _, m in entry[side])
    Tu, Tw = rt.chebyshev(delta, nj), rt.chebyshev(4 * t, nm)
    tot = np.zeros_like(mu)
    for name, sel in (("small", small), ("large", ~small)):
        part = sum(float(c) * Tu[:, j] * Tw[:, m] for (j, m), c in entry[name].items())
        tot = tot + np.where(sel, part, 0.0)
    e, h = entry["cls"]
    const = np.sqrt(np.pi / 2) * np.pi ** (e / 2) * 2.0 ** (h / 2)
    return const * k2 ** (1.5 - h / 2 - entry["a"]) * K ** entry["c"] * tot
