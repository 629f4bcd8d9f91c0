"""Maxwellian-weighted collision moments in general dimension d, in closed form.

For two Maxwellians (tracer: mass m0, temperature T0; host: m, T) and polynomial test
functions this module returns, as SymPy expressions with the dimension ``d`` a symbol,

    J-moment:  int dV1 dV2 dsigma Theta(s.g)(s.g) f0M(V1) fM(V2) F(V1, V2, V1', s)
    with F = P(V1) Q(V2) [psi(V1') - psi(V1)]         (weak form of J0, 3.10)
    K-moment:  F = P(V1) Q(V2) s.[psi(V1) - psi(V1')]  (weak form of K0, 3.16)

(see ``sonine_gen.validation.quadrature`` for the weak forms), without numerical integration:

1. vectors are linear combinations of the weighted centre of mass G, the relative velocity
   g and the unit vector s (``Vec``); with V1 = G + (a/A) g, V2 = G - (a0/A) g and
   V1' = V1 - M(1+alpha0)(s.g) s, every integrand is a polynomial in the dot products
   r = G.G, x = G.g, y = G.s, g2 = g.g, w = g.s (s.s = 1), because the two Gaussians
   exp(-a0 V1^2 - a V2^2) = exp(-A G^2 - b g^2) factorise (a0 = m0/2T0, a = m/2T,
   A = a0 + a, b = a0 a / A);
2. the isotropic Gaussian average over G uses the generating function
   int d^dG exp(-A G^2 + J.G) = (pi/A)^(d/2) exp(J^2/4A) with J = t1 g + t2 s, and
   (-d/dA)^m for powers of G^2 (Wick's theorem, d symbolic);
3. the angular integral int ds Theta(c) c^j = pi^((d-1)/2) Gamma((j+1)/2)/Gamma((j+d)/2),
   c = s.g/|g|;
4. the radial moment int d^dg exp(-b g^2) g^n = Omega_d Gamma((n+d)/2) / (2 b^((n+d)/2)).

Single-species moments (Fokker-Planck terms, source terms) are item 4 alone.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache, reduce

import sympy as sp

d = sp.Symbol("d", positive=True)

# invariants of (G, g, s)
r, x, y, g2, w = sp.symbols("_r _x _y _g2 _w", real=True)
_BASIS = ("G", "g", "s")
_GRAM = {
    ("G", "G"): r, ("G", "g"): x, ("G", "s"): y,
    ("g", "g"): g2, ("g", "s"): w, ("s", "s"): sp.Integer(1),
}


def _gram(i, j):
    return _GRAM.get((i, j), _GRAM.get((j, i)))


@dataclass(frozen=True)
class Vec:
    """A vector sum_i c_i e_i over the basis (G, g, s) with scalar (SymPy) coefficients."""

    G: sp.Expr = sp.Integer(0)
    g: sp.Expr = sp.Integer(0)
    s: sp.Expr = sp.Integer(0)

    def coeffs(self):
        return {"G": self.G, "g": self.g, "s": self.s}

    def __add__(self, o):
        return Vec(self.G + o.G, self.g + o.g, self.s + o.s)

    def __sub__(self, o):
        return Vec(self.G - o.G, self.g - o.g, self.s - o.s)

    def __mul__(self, k):
        return Vec(k * self.G, k * self.g, k * self.s)

    __rmul__ = __mul__

    def dot(self, o) -> sp.Expr:
        a, b = self.coeffs(), o.coeffs()
        return sp.expand(sum(a[i] * b[j] * _gram(i, j) for i in _BASIS for j in _BASIS))

    def sq(self) -> sp.Expr:
        return self.dot(self)


S_HAT = Vec(s=sp.Integer(1))


@dataclass(frozen=True)
class Pair:
    """The colliding pair: tracer (mass ``m0``, temperature ``T0``) and host (``m``, ``T``),
    reduced mass fraction ``M`` = m/(m+m0) and restitution ``alpha0``."""

    m0: sp.Expr
    T0: sp.Expr
    m: sp.Expr
    T: sp.Expr
    alpha0: sp.Expr

    @property
    def a0(self):
        return self.m0 / (2 * self.T0)

    @property
    def a(self):
        return self.m / (2 * self.T)

    @property
    def A(self):
        return self.a0 + self.a

    @property
    def b(self):
        return self.a0 * self.a / self.A

    @property
    def M(self):
        return self.m / (self.m + self.m0)

    def velocities(self):
        """(V1, V2, V1') in the (G, g, s) basis; V1' is the post-collisional tracer velocity."""
        V1 = Vec(G=sp.Integer(1), g=self.a / self.A)
        V2 = Vec(G=sp.Integer(1), g=-self.a0 / self.A)
        V1p = V1 - S_HAT * (self.M * (1 + self.alpha0) * w)
        return V1, V2, V1p


def _rising(p, m):
    return reduce(lambda acc, i: acc * (p + i), range(m), sp.Integer(1))


@lru_cache(maxsize=None)
def _wick_terms(k: int, l_: int) -> tuple:
    """k! l! [t1^k t2^l] exp((t1^2 g2 + 2 t1 t2 w + t2^2)/(4A)) as ((i, j, n, c), ...):
    terms c g2^i w^j (4A)^0 with the power A^-n, n = (k+l)/2 (Wick's theorem for
    <(G.g)^k (G.s)^l>)."""
    if (k + l_) % 2:
        return ()
    n = (k + l_) // 2
    out = []
    for j in range(min(k, l_) + 1):
        if (k - j) % 2 or (l_ - j) % 2:
            continue
        i, h = (k - j) // 2, (l_ - j) // 2
        c = sp.factorial(k) * sp.factorial(l_) * sp.Integer(2) ** j / (
            4**n * sp.factorial(i) * sp.factorial(j) * sp.factorial(h))
        out.append((i, j, n, sp.Rational(c)))
    return tuple(out)


def _gauss_G(poly: sp.Poly, A) -> sp.Expr:
    """int d^dG exp(-A G^2) * poly(r, x, y; g2, w) as an expression in g2, w:
    (pi/A)^(d/2) A^-n from the generating function, then (-d/dA)^m for r^m = (G^2)^m."""
    out = 0
    for (m_, k, l_), coeff in poly.terms():
        for i, j, n, c in _wick_terms(k, l_):
            p = d / 2 + n
            out += coeff * c * g2**i * w**j * sp.pi ** (d / 2) * _rising(p, m_) * A ** (-p - m_)
    return out


def angular(j) -> sp.Expr:
    """int d sigma Theta(c) c^j over the unit sphere in d dimensions."""
    return sp.pi ** ((d - 1) / 2) * sp.gamma(sp.Rational(j + 1, 2)) / sp.gamma((j + d) / 2)


def solid_angle() -> sp.Expr:
    return 2 * sp.pi ** (d / 2) / sp.gamma(d / 2)


def radial(n, b) -> sp.Expr:
    """int d^dg exp(-b g^2) |g|^n."""
    return solid_angle() * sp.gamma((n + d) / 2) / (2 * b ** ((n + d) / 2))


_K1, _K2, _Q, _A, _B = sp.symbols("_k1 _k2 _q _A _B", positive=True)


def pair_moment(integrand, pair: Pair, numeric: bool = False) -> sp.Expr:
    """Closed form of the J- or K-moment (module docstring) with unit densities, chi0 = 1
    and sbar = 1 (multiply by n0 n chi0 sbar^(d-1) resp. sbar^d).

    ``integrand(V1, V2, V1p, s)`` receives :class:`Vec` objects and returns a scalar
    polynomial in their dot products (use ``Vec.dot``).  The kinematic coefficients
    a/A, a0/A, M(1+alpha0) and the Gaussian parameters A, b enter as plain symbols while
    the polynomial is expanded (fast sparse arithmetic) and are substituted at the end.
    With ``numeric`` (all pair parameters are numbers) they enter as numbers from the start,
    which keeps high-order Sonine moments cheap."""
    k1, k2, q = (_K1, _K2, _Q) if not numeric else (pair.a / pair.A, pair.a0 / pair.A, pair.M * (1 + pair.alpha0))
    V1 = Vec(G=sp.Integer(1), g=k1)
    V2 = Vec(G=sp.Integer(1), g=-k2)
    V1p = V1 - S_HAT * (q * w)
    F = sp.Poly(integrand(V1, V2, V1p, S_HAT) * w, r, x, y)  # the weight (s.g); Theta below
    after_G = sp.Poly(sp.expand(_gauss_G(F, _A)), g2, w)
    total = 0
    for (i, j), coeff in after_G.terms():
        total += coeff * angular(j) * radial(2 * i + j, _B)
    total *= (pair.a0 / sp.pi) ** (d / 2) * (pair.a / sp.pi) ** (d / 2)
    return total.xreplace({_K1: pair.a / pair.A, _K2: pair.a0 / pair.A, _Q: pair.M * (1 + pair.alpha0),
                           _A: pair.A, _B: pair.b})


def maxwell_moment(f, a) -> sp.Expr:
    """int d^dV (a/pi)^(d/2) exp(-a V^2) f(V^2) for a polynomial f in v2 = V^2
    (``f`` is a SymPy polynomial expression in the symbol ``v2``)."""
    total = 0
    for (k,), c in sp.Poly(sp.expand(f), v2).terms():
        total += c * radial(2 * k, a)
    return sp.expand(total * (a / sp.pi) ** (d / 2))


v2 = sp.Symbol("_v2", positive=True)


def sonine(k: int, xarg) -> sp.Expr:
    """Generalised Laguerre (Sonine) polynomial L_k^(d/2)(xarg), the basis of the vector
    unknowns f0M L_k(m0 V^2/2T0) V."""
    return sp.expand(sum((-1) ** j * sp.expand_func(sp.binomial(k + d / 2, k - j)) * xarg**j / sp.factorial(j)
                         for j in range(k + 1)))


class ExactPair:
    """The pair integrals of :func:`pair_moment` at exact rational parameters (unit densities,
    chi0 = sbar = 1, m = T = 1, m0 = mu, T0 = tau0), with the integrand held in a sparse
    multivariate polynomial over QQ (python-flint's ``fmpq_mpoly``: C arithmetic, which keeps
    N = 12, polynomials of degree 48 in six invariants, to seconds where SymPy's pure-Python
    ring took minutes), and the Gaussian and angular integrals at ``dps`` digits.

    Exposes the dot products of V1, V2, V1' and s as ring elements (``v1sq``, ``v2sq``,
    ``v1psq``, ``v1v1p``, ``v2v1``, ``v2v1p``, ``v1s``, ``v1ps``) and the Sonine polynomials of
    x1 = a0 V1^2, x1' = a0 V1'^2 (tracer) and x2 = a V2^2 (host).

    ``alpha0=None`` keeps the kick q = M (1 + alpha0) of V1' = V1 - q (s.g) s a generator of
    the ring: every moment is a polynomial in q, and :meth:`integrate_q` returns its
    coefficients (the host's matrices at all alpha from one integration)."""

    def __init__(self, mu, tau0, alpha0, *, dim: int = 3, dps: int = 40):
        import flint
        import mpmath as mp

        self._ctx = flint.fmpq_mpoly_ctx.get(("r", "x", "y", "g2", "w", "q"), "lex")
        r_, x_, y_, g2_, w_, q_ = self._ctx.gens()
        self.dim, self.dps = dim, dps
        mu, tau0 = sp.Rational(mu), sp.Rational(tau0)
        a0, a = mu / (2 * tau0), sp.Rational(1, 2)
        A, b = a0 + a, a0 * a / (a0 + a)
        k1, k2 = _fmpq(a / A), _fmpq(a0 / A)
        q = q_ if alpha0 is None else _fmpq((1 + sp.Rational(alpha0)) / (1 + mu))
        self.a0q, self.aq = _fmpq(a0), _fmpq(a)
        self.w = w_
        self.v1sq = r_ + 2 * k1 * x_ + k1**2 * g2_
        self.v2sq = r_ - 2 * k2 * x_ + k2**2 * g2_
        self.v2v1 = r_ + (k1 - k2) * x_ - k1 * k2 * g2_
        self.v1s = y_ + k1 * w_  # V1 . s
        v2s = y_ - k2 * w_
        self.v1ps = self.v1s - q * w_  # V1' . s
        self.v1v1p = self.v1sq - q * w_ * self.v1s
        self.v2v1p = self.v2v1 - q * w_ * v2s
        self.v1psq = self.v1sq - 2 * q * w_ * self.v1s + q**2 * w_**2
        self._mp = mp
        with mp.workdps(dps):
            self.Am, self.bm, self.D = self.mpq(A), self.mpq(b), mp.mpf(dim)
            self.norm = (self.mpq(a0) / mp.pi) ** (self.D / 2) * (self.mpq(a) / mp.pi) ** (self.D / 2)
        self._A, self._b = _fmpq(A), _fmpq(b)
        self._weights: dict = {}

    def mpq(self, v):
        v = sp.Rational(v)
        return self._mp.mpf(int(v.p)) / int(v.q)

    def sonine_coeffs(self, N: int) -> list:
        """QQ coefficients of L_k^(d/2)(x), k < N, lowest power first."""
        xs = sp.Symbol("xs")
        return [[_fmpq(c) for c in reversed(sp.Poly(sonine(k, xs).subs(d, self.dim), xs).all_coeffs())]
                for k in range(N)]

    def horner(self, cs, X):
        acc = self._ctx.from_dict({})
        for c in reversed(cs):
            acc = acc * X + c
        return acc

    def _weight(self, em, ek, el, eg, ew):
        """int dG dg ds exp(-A G^2 - b g^2) Theta(s.g) r^em x^ek y^el g2^eg w^ew as an exact
        rational R and a class (e, h): the integral is R pi^(e/2) b^(-h/2) times the
        monomial-independent :meth:`_constant`.  The Gaussian over G (Wick's theorem, powers
        A^-(d/2 + n + em)), the angular integral pi^((d-1)/2) Gamma((j+1)/2)/Gamma((j+d)/2)
        and the radial one Omega_d Gamma((n+d)/2)/(2 b^((n+d)/2)) have Gamma functions of
        half-integers (rational times sqrt(pi) or not) and half-integer powers of b whose
        parities depend only on ek + ew, so the sum over Wick terms is exact."""
        key = (em, ek, el, eg, ew)
        if key not in self._weights:
            terms, cls = monomial_terms(em, ek, el, eg, ew, self.dim)
            R = sum((rat * self._A ** (-nA) * self._b ** (-jb) for rat, nA, jb in terms), _fmpq(0))
            self._weights[key] = (R, cls)
        return self._weights[key]

    def _constant(self, cls):
        """pi^(e/2) b^(-h/2) times what every monomial shares: A^(-d/2), pi^(d/2) (Gaussian),
        pi^((d-1)/2) (angle), Omega_d/2 = pi^(d/2)/Gamma(d/2) (radius) and the norm."""
        mp, D = self._mp, self.D
        e, h = cls
        return (mp.pi ** (mp.mpf(e) / 2) * self.bm ** (-mp.mpf(h) / 2) * self.Am ** (-D / 2)
                * mp.pi ** ((3 * D - 1) / 2) / mp.gamma(D / 2) * self.norm)

    def integrate_q(self, F) -> dict:
        """int dV1 dV2 dsigma Theta(s.g)(s.g) f0M(V1) fM(V2) F for a ring element F, as
        {power of q: mpf coefficient} (one entry, power 0, when q is a number).  The sum over
        monomials is exact (rationals per parity class); only the final products are at
        ``dps`` digits."""
        return self._to_mp(self._integrate_exact(F))

    def _integrate_exact(self, F) -> dict:
        """{(power of q, parity class): exact rational} of :meth:`integrate_q`."""
        sums: dict = {}
        for exps, c in (F * self.w).terms():
            em, ek, el, eg, ew, eq = map(int, exps)
            if (ek + el) % 2:
                continue  # odd Gaussian moments vanish
            R, cls = self._weight(em, ek, el, eg, ew)
            sums[(eq, cls)] = sums.get((eq, cls), 0) + c * R
        return sums

    def _to_mp(self, sums: dict) -> dict:
        mp = self._mp
        with mp.workdps(self.dps):
            tot: dict = {}
            for (eq, cls), v in sums.items():
                tot[eq] = tot.get(eq, 0) + mp.mpf(int(v.p)) / int(v.q) * self._constant(cls)
            return dict(sorted(tot.items()))

    def integrate(self, F):
        """The moment of :meth:`integrate_q` at a numeric q (mpf)."""
        with self._mp.workdps(self.dps):
            return sum(self.integrate_q(F).values(), self._mp.mpf(0))


    def projections(self, N: int, sq, scale, tests) -> list:
        """P[k][l] = integrate_q(L_l(scale * sq) tests[k]) for l < N: the perturbation
        L_l(x), x = scale * sq, expanded in powers of sq, so that each power costs one product
        by the three-term ``sq`` instead of one by a polynomial of degree l (the moments are
        linear in the perturbation)."""
        with self._mp.workdps(self.dps):
            return self._projections(N, sq, scale, tests)

    def _projections(self, N, sq, scale, tests):
        coeffs = self.sonine_coeffs(N)
        out = []
        for t in tests:
            powers, acc = [], t
            for j in range(N):
                powers.append(self._integrate_exact(acc))
                acc = acc * sq
            row = []
            for l_ in range(N):  # exact: the Laguerre coefficients cancel strongly at large scale (mu = 1e4)
                tot: dict = {}
                for j, c in enumerate(coeffs[l_]):
                    cj = c * scale**j
                    for key, v in powers[j].items():
                        tot[key] = tot.get(key, 0) + cj * v
                row.append(self._to_mp(tot))
            out.append(row)
        return out


def _fmpq(v):
    """A SymPy rational (or int) as python-flint's exact rational."""
    import flint

    v = sp.Rational(v)
    return flint.fmpq(int(v.p), int(v.q))


def monomial_terms(em, ek, el, eg, ew, dim: int):
    """The pair integral of r^em x^ek y^el g2^eg w^ew (:meth:`ExactPair._weight`) as Wick
    terms [(rational, nA, jb)], each rational * A^-nA * b^-jb, and the parity class (e, h)
    they share (the integral is their sum times pi^(e/2) b^(-h/2) and the common constant)."""
    out, cls = [], None
    for i, j, n, c in _wick_terms(ek, el):
        n_g, j_s = 2 * (eg + i) + ew + j, ew + j
        rf = reduce(lambda acc, t: acc * _fmpq(sp.Rational(dim + 2 * n + 2 * t, 2)), range(em), _fmpq(1))
        g1, e1 = _half_gamma(j_s + 1)
        g2, e2 = _half_gamma(j_s + dim)
        g3, e3 = _half_gamma(n_g + dim)
        h = (n_g + dim) % 2
        out.append((_fmpq(c) * rf * g1 / g2 * g3, n + em, (n_g + dim - h) // 2))
        if cls not in (None, (e1 - e2 + e3, h)):
            raise ValueError("parity classes of one monomial differ")
        cls = (e1 - e2 + e3, h)
    return out, cls


def _half_gamma(m: int):
    """Gamma(m/2) for an integer m >= 1 as (rational, e) with Gamma(m/2) = rational * sqrt(pi)^e."""
    if m % 2 == 0:
        return _fmpq(sp.factorial(m // 2 - 1)), 0
    k = (m - 1) // 2  # Gamma(k + 1/2) = (2k)! sqrt(pi) / (4^k k!)
    return _fmpq(sp.factorial(2 * k) / (4**k * sp.factorial(k))), 1


def _collision_tests(P: ExactPair, N: int, partner: str) -> list:
    """psi_k-differences L_k(x1') V1' - L_k(x1) V1 dotted with V1 (tracer perturbed) or V2
    (host perturbed), k < N."""
    coeffs = P.sonine_coeffs(N)
    out = []
    for cs in coeffs:
        Lk, Lkp = P.horner(cs, P.a0q * P.v1sq), P.horner(cs, P.a0q * P.v1psq)
        out.append(Lkp * P.v1v1p - Lk * P.v1sq if partner == "tracer" else Lkp * P.v2v1p - Lk * P.v2v1)
    return out


def laguerre_collision_matrix(N: int, mu, tau0, alpha0, *, dim: int = 3, dps: int = 40, perturbed: str = "tracer",
                              host_weight=None):
    """J_kl = int L_k(x1) V1 . J0[f0M L_l V, fM] (``perturbed="tracer"``) or
    int L_k(x1) V1 . J0[f0M, fM L_l(x2) V] (``perturbed="host"``: the collision partner
    perturbed), unit densities, chi0 = sbar = 1, m = T = 1, m0 = mu, T0 = tau0,
    x1 = m0 V1^2/2T0, x2 = m V2^2/2T, for k, l < N, as an mpmath matrix at ``dps`` digits
    (:class:`ExactPair`).  The high-precision reference of the N-th Sonine approximation;
    with mu = tau0 = 1, alpha0 = alpha the sum of the two is minus the linearised Boltzmann
    operator of identical particles (:func:`host_collision_tables` keeps alpha free).
    ``alpha0=None``: each entry a dict {power of q: coefficient}, q = (1 + alpha0)/(1 + mu).
    ``host_weight``: rationals [c0, c1, ...] of a polynomial P(x2) multiplying the host's
    Maxwellian (fM -> fM P, as in :func:`laguerre_transfer_rows`); None is P = 1."""
    if perturbed not in ("tracer", "host"):
        raise ValueError(f"perturbed must be 'tracer' or 'host', got {perturbed!r}")
    P = ExactPair(mu, tau0, alpha0, dim=dim, dps=dps)
    tests = _collision_tests(P, N, perturbed)
    if host_weight is not None:
        weight = P.horner([_fmpq(c) for c in host_weight], P.aq * P.v2sq)
        tests = [weight * t for t in tests]
    sq, scale = (P.v1sq, P.a0q) if perturbed == "tracer" else (P.v2sq, P.aq)
    rows = P.projections(N, sq, scale, tests)
    if alpha0 is None:
        return rows
    with P._mp.workdps(dps):
        J = P._mp.matrix(N, N)
        for k in range(N):
            for l_ in range(N):
                J[k, l_] = sum(rows[k][l_].values(), P._mp.mpf(0))
        return J


def laguerre_transfer_rows(N: int, mu, tau0, alpha0, host_weight, *, dim: int = 3, dps: int = 40):
    """K_k = int L_k(x1) V1 . K0[fM Q] (3.16, weak form: f0M(V1) fM(V2) Q(x2) s.[psi(V1) -
    psi(V1')] with psi = L_k(x1) V1), k < N, for the polynomial Q(x2) = sum_j host_weight[j]
    x2^j (rationals), x2 = m V2^2/2T; unit densities, chi0 = sbar = 1 (multiply by
    n0 n chi0 sbar^d).  Q = x2 - d/2 is T d ln fM/dT (3.11), Q = 1 gives K0[fM] (3.13).
    An mpmath vector, or with ``alpha0=None`` a list of {power of q: coefficient}."""
    P = ExactPair(mu, tau0, alpha0, dim=dim, dps=dps)
    Q = P.horner([_fmpq(c) for c in host_weight], P.aq * P.v2sq)
    out = []
    for cs in P.sonine_coeffs(N):
        F = Q * (P.horner(cs, P.a0q * P.v1sq) * P.v1s - P.horner(cs, P.a0q * P.v1psq) * P.v1ps)
        out.append(P.integrate_q(F))
    if alpha0 is None:
        return out
    with P._mp.workdps(dps):
        vec = P._mp.matrix(N, 1)
        for k, v in enumerate(out):
            vec[k] = sum(v.values(), P._mp.mpf(0))
        return vec
