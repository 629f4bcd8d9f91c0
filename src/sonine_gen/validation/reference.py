"""Independent high-precision reference evaluator (mpmath, 50 digits by default).

Nothing here is shared with the symbolic model or the generated code: the paper's defining
relations are transcribed separately and evaluated numerically,

* theta from 2.18 and tau0 from 2.29 by ``mpmath.findroot`` on a bracket,
* Delta_theta0 and Delta_phi0 by l'Hopital's rule applied *numerically*: the partial
  derivatives of Omega*, Omega0* (d2) come from ``mpmath.diff``, not from d4, d5,
* every phi-derivative of a closure (chi, chi0, R, lambda, p*, mu0) by ``mpmath.diff`` in
  ln(phi),
* the Sonine systems (b15, b18.1, b23 and the one for D) by ``mpmath.lu_solve``, never the
  closed forms b8, b18-b25.

The collision frequencies are Appendix C evaluated in mpmath (with the erratum of c10);
they are checked against direct quadratures of their defining integrals in the tests.
The dilute scene is obtained as the general one at phi = 1e-40 with T_ex* chosen to hold
lambda fixed (the ordering of the dilute limit, docs/errata.md).
"""

from __future__ import annotations

from dataclasses import dataclass

import mpmath as mp

KEYS = (
    "theta", "tau0", "gamma", "gamma0", "zeta", "zeta0",
    "nu1", "nu2", "nu3", "nu4", "nu5", "nu6",
    "D0_1", "D0_2", "D_1", "D_2", "DT_1", "DT_2", "DU_1", "DU_2",
)
D = 3  # dimension of the closures


# ----------------------------------------------------------------------------- closures
def chi(phi):  # 5.1
    return (1 - phi / 2) / (1 - phi) ** 3


def chi0(phi, omega):  # 5.2
    return (1 / (1 - phi) + 3 * omega / (1 + omega) * phi / (1 - phi) ** 2
            + 2 * omega**2 / (1 + omega) ** 2 * phi**2 / (1 - phi) ** 3)


def mu0_over_T(phi, omega):  # 5.3 without the constants C3 + ln n0
    L = mp.log(1 - phi)
    return (-L + 3 * omega * phi / (1 - phi)
            + 3 * omega**2 * (L + phi * (2 - phi) / (1 - phi) ** 2)
            - omega**3 * (2 * L + phi * (1 - 6 * phi + 3 * phi**2) / (1 - phi) ** 3))


def R(phi):  # 2.10
    return 10 * phi / (1 - phi) + (1 - phi) ** 3 * (1 + mp.mpf(3) / 2 * mp.sqrt(phi))


def a_fit(phi):  # 2.22
    return 1 - mp.mpf("2.660") * phi + mp.mpf("9.096") * phi**2 - mp.mpf("11.338") * phi**3


def R0(phi, omega):  # 2.21
    a = a_fit(phi)
    return 1 + (R(phi) - 1) * (a * omega + (1 - a) * omega**2)


def lam_of(phi, tex):  # 2.20
    return mp.sqrt(2) * mp.pi ** (mp.mpf(D) / 2) / (2**D * D * mp.gamma(mp.mpf(D) / 2) * phi) * R(phi) / mp.sqrt(tex)


def pstar(phi, alpha):  # 3.15
    return 1 + 2 ** (D - 2) * chi(phi) * phi * (1 + alpha)


def phi_deriv(f, phi):
    """phi * df/dphi, as the derivative in s = ln(phi) (safe for phi -> 0)."""
    s0 = mp.log(phi)
    return mp.diff(lambda s: f(mp.exp(s)), s0)


# ------------------------------------------------------------------ collision quantities
def zeta_star(phi, alpha):  # 2.17
    return mp.sqrt(2) * mp.pi ** (mp.mpf(D - 1) / 2) / (D * mp.gamma(mp.mpf(D) / 2)) * chi(phi) * (1 - alpha**2)


def zeta0_star(beta, mu, omega, alpha0, c0):  # 2.27 with chi0 = c0
    M = 1 / (1 + mu)
    sb = (1 + omega) / 2
    return (4 * mp.pi ** (mp.mpf(D - 1) / 2) / (D * mp.gamma(mp.mpf(D) / 2)) * c0 * M * sb ** (D - 1)
            * mp.sqrt((1 + beta) / beta) * (1 + alpha0) * (1 - M * (1 + beta) * (1 + alpha0) / 2))


def collision_frequencies(beta, tau0, mu, omega, alpha0, c0):
    """nu1*..nu6* of Appendix C (c1-c10), with xi in place of the lambda printed in c10."""
    d = D
    M, M0 = 1 / (1 + mu), mu / (1 + mu)
    b, a0 = beta, alpha0
    xi = M0 * (1 - 1 / tau0)
    sb = (1 + omega) / 2
    pre = mp.pi ** (mp.mpf(d - 1) / 2) / (d * mp.gamma(mp.mpf(d) / 2)) * sb ** (d - 1) * c0
    q = 2 * a0**2 - mp.mpf(d + 3) / 2 * a0 + d + 1
    k = (11 + d) * a0 - 5 * d - 7
    A = (2 * M**2 * ((1 + b) / b) ** 2 * q * (d + 5 + (d + 2) * b)
         - M * (1 + b) * (xi / b**2 * ((d + 5) + (d + 2) * b) * k
                          - (20 + d * (15 - 7 * a0) + d**2 * (1 - a0) - 28 * a0) / b - (d + 2) ** 2 * (1 - a0))
         + 3 * (d + 3) * xi**2 / b**2 * (d + 5 + (d + 2) * b) + 2 * xi / b * (24 + 11 * d + d**2 + (d + 2) ** 2 * b)
         + (d + 2) / b * (d + 3 + (d + 8) * b) - (d + 2) * (1 + b) / b**2 * (d + 3 + (d + 2) * b))
    B = ((d + 2) * (1 + 2 * xi) + M * (1 + b) * ((d + 2) * (1 - a0) - k * xi / b) + 3 * (d + 3) * xi**2 / b
         + 2 * M**2 * q / b * (1 + b) ** 2 - (d + 2) / b * (1 + b))
    C = (2 * M**2 * (1 + b) ** 2 * q * (d + 2 + (d + 5) * b)
         - M * (1 + b) * (xi * (d + 2 + (d + 5) * b) * k + b * (20 + d * (15 - 7 * a0) + d**2 * (1 - a0) - 28 * a0)
                          + (d + 2) ** 2 * (1 - a0))
         + 3 * (d + 3) * xi**2 * (d + 2 + (d + 5) * b) - 2 * xi * ((d + 2) ** 2 + (24 + 11 * d + d**2) * b)
         + (d + 2) * b * (d + 8 + (d + 3) * b) - (d + 2) * (1 + b) * (d + 2 + (d + 3) * b))
    Dc = ((d + 2) * (2 * xi - b) + M * (1 + b) * ((d + 2) * (1 - a0) + k * xi) - 3 * (d + 3) * xi**2
          - 2 * M**2 * q * (1 + b) ** 2 + (d + 2) * (1 + b))
    return {
        "nu1": 2 * pre * M * (1 + a0) * mp.sqrt((1 + b) / b),
        "nu2": pre * M * (1 + a0) / mp.sqrt(b * (1 + b)),
        "nu3": -pre * M**2 / M0 * (1 + a0) * b ** mp.mpf(2.5) / mp.sqrt(1 + b),
        "nu4": pre / (d + 2) * M * (1 + a0) * (b / (1 + b)) ** mp.mpf(1.5) * (A - (d + 2) * (1 + b) / b * B),
        "nu5": 2 * pre / (d + 2) * M * (1 + a0) * mp.sqrt(b / (1 + b)) * B,
        "nu6": -pre / (d + 2) * M**2 / M0 * (1 + a0) * (b / (1 + b)) ** mp.mpf(1.5) * (C + (d + 2) * (1 + b) * Dc),
        # nu6* changes sign: the size of its two terms (error measure, sonine_gen.validation.accuracy)
        "nu6_scale": pre / (d + 2) * M**2 / M0 * (1 + a0) * (b / (1 + b)) ** mp.mpf(1.5) * (abs(C) + (d + 2) * (1 + b) * abs(Dc)),
    }


# ------------------------------------------------------------------------ steady state
def _bracket_root(f, lo, hi):
    """Shrink lo / grow hi until f(lo) > 0 > f(hi) (f decreasing), then findroot."""
    while f(lo) <= 0:
        lo /= 16
    while f(hi) >= 0:
        hi *= 16
    return mp.findroot(lambda x: f(x), (lo, hi), solver="anderson")  # one-argument wrapper: findroot probes f(*x0)


@dataclass
class _State:
    mu: object
    omega: object
    alpha: object
    alpha0: object
    phi: object
    tex: object

    def lam(self, phi=None):
        return lam_of(self.phi if phi is None else phi, self.tex)

    def lam0(self, phi=None):
        p = self.phi if phi is None else phi
        return self.omega / self.mu * R0(p, self.omega) / R(p) * lam_of(p, self.tex)

    def Omega(self, theta, phi=None):  # d2: grains
        p = self.phi if phi is None else phi
        return 2 * self.lam(p) * theta ** mp.mpf(-0.5) * (1 / theta - 1) - zeta_star(p, self.alpha)

    def Omega0(self, theta, tau0, phi=None):  # d2: tracer, zeta0* at beta = mu/tau0
        p = self.phi if phi is None else phi
        z0 = zeta0_star(self.mu / tau0, self.mu, self.omega, self.alpha0, chi0(p, self.omega))
        return 2 * self.lam0(p) * theta ** mp.mpf(-0.5) * (1 / theta - tau0) - tau0 * z0

    def theta(self):
        if self.alpha == 1:
            return mp.mpf(1)  # 2.18 with zeta* = 0
        return _bracket_root(self.Omega, mp.mpf("0.5"), mp.mpf(1))  # Omega decreasing, Omega(1) < 0

    def tau0(self, theta):
        return _bracket_root(lambda t: self.Omega0(theta, t), mp.mpf("0.5"), mp.mpf(2))


def _xi(phi, alpha):  # xi = p* + phi dp*/dphi (Sec. VIII)
    return pstar(phi, alpha) + phi_deriv(lambda p: pstar(p, alpha), phi)


def _x1(t0_total, mu, ps, omega, M0, c0, phi, alpha0):  # b16; t0_total = tau0 + theta Delta_theta0
    return t0_total - mu * ps + (1 + omega) ** D * M0 * c0 * phi * (1 + alpha0) / 2


def _y1_sources(phiDph, mu, xi, M0, alpha0, beta, phi_dmu0):  # b21 / b22.1 without Phi D^T*
    return phiDph - mu * xi + M0 * (1 + alpha0) * (1 + beta) / beta * phi_dmu0 / 2


def _segregation(xi, ps, DT, D0, Dm):  # 8.3: Lambda = Lambda_k + g* Lambda_g_k
    return (xi * DT - (D0 + Dm) * ps) / (xi * D0), -(D0 + Dm) / (xi * D0)


def reference(mu, omega, alpha, alpha0, phi=None, tex=None, *, lam=None, dps=50, internals=False) -> dict:
    """All outputs of the general scene (``phi``, ``tex``) or of the dilute scene (``lam``),
    as mpmath numbers computed at ``dps`` decimal digits.  With ``internals`` the dict also
    holds intermediate quantities (Delta_theta0, phi_Delta_phi0, a_star, c_star, X1, X2, ...)."""
    with mp.workdps(dps):
        mu, omega, alpha, alpha0 = (mp.mpf(x) for x in (mu, omega, alpha, alpha0))
        if lam is not None:
            phi = mp.mpf("1e-40")
            lam = mp.mpf(lam)
            tex = (lam_of(phi, 1) / lam) ** 2  # lambda(phi, tex) = lam
        else:
            phi, tex = mp.mpf(phi), mp.mpf(tex)
        st = _State(mu, omega, alpha, alpha0, phi, tex)
        th = st.theta()
        t0 = st.tau0(th)
        out = _coefficients(st, th, t0)
        return out if internals else {k: out[k] for k in KEYS}


def _coefficients(st: _State, th, t0) -> dict:
    d = D
    mu, omega, alpha, alpha0, phi = st.mu, st.omega, st.alpha, st.alpha0, st.phi
    M, M0 = 1 / (1 + mu), mu / (1 + mu)
    beta = mu / t0
    c, c0 = chi(phi), chi0(phi, omega)
    lam, lam0 = st.lam(), st.lam0()
    gamma, gamma0 = lam / mp.sqrt(th), lam0 / mp.sqrt(th)
    zeta = zeta_star(phi, alpha)
    zeta0 = zeta0_star(beta, mu, omega, alpha0, c0)
    nu = collision_frequencies(beta, t0, mu, omega, alpha0, c0)

    # l'Hopital of d1 with numerical partial derivatives (Appendix D)
    O_th = mp.diff(lambda t: st.Omega(t), th)
    O0_th = mp.diff(lambda t: st.Omega0(t, t0), th)
    O0_t0 = mp.diff(lambda t: st.Omega0(th, t), t0)
    Dth = (O0_th - t0 * O_th) / (th * O_th - O0_t0)
    O_phi = phi_deriv(lambda p: st.Omega(th, p), phi)  # phi dOmega/dphi
    O0_phi = phi_deriv(lambda p: st.Omega0(th, t0, p), phi)
    phiDph = (th * Dth * O_phi + t0 * O_phi - O0_phi) / O0_t0

    # host (Appendix A)
    phi_dlnchi = phi_deriv(lambda p: mp.log(chi(p)), phi)
    phi_dlnR = phi_deriv(lambda p: mp.log(R(p)), phi)
    nuk = (8 / (mp.sqrt(2) * (d + 2)) * mp.pi ** (mp.mpf(d - 1) / 2) / mp.gamma(mp.mpf(d) / 2) * (1 + alpha) / d * c
           * (mp.mpf(d - 1) / 2 + mp.mpf(3) / 16 * (d + 8) * (1 - alpha)))
    a_st = (1 + 3 * mp.mpf(2) ** (d - 3) / (d + 2) * c * phi * (1 + alpha) ** 2 * (2 * alpha - 1)) / (
        nuk + gamma - mp.mpf(3) / 2 * zeta)
    Phi = zeta * (1 + phi_dlnchi) - 2 * (1 / th - 1) * gamma * phi_dlnR
    c_st = (a_st * Phi + 3 * mp.mpf(2) ** (d - 2) / (d + 2) * c * phi * (1 + alpha) * (1 + phi_dlnchi / 2)
            * alpha * (alpha - 1)) / (nuk + 3 * gamma)

    # source terms
    ps = pstar(phi, alpha)
    dps_ = _xi(phi, alpha)
    phi_dmu0 = phi_deriv(lambda p: mu0_over_T(p, omega), phi)
    X1 = _x1(t0 + th * Dth, mu, ps, omega, M0, c0, phi, alpha0)
    b14 = (mp.mpf(d) / 4 * M0 * (1 + omega) ** d * c0 * phi * (1 + alpha0) * (  # b14 / (n0 T^2/m)
        M * t0 / M0 * ((d + 2) * (M0**2 - 1) + (2 * d - 5 - 9 * alpha0) * M0 * M
                       + (d - 1 + 3 * alpha0 + 6 * alpha0**2) * M**2) + 6 * M**2 * (1 + alpha0) ** 2))
    X2 = (t0 + th * Dth) / t0**2 + mp.mpf(2) / (d * (d + 2)) * mu / t0**3 * b14  # b17 + tau0(theta) term
    poly = (((d + 8) * M0**2 + (7 + 2 * d - 9 * alpha0) * M0 * M + (2 + d + 3 * alpha0**2 - 3 * alpha0) * M**2) * beta
            + 3 * M**2 * (1 + alpha0) ** 2 * beta**3
            + ((d + 2) * M0**2 + (2 * d - 5 - 9 * alpha0) * M0 * M + (d - 1 + 3 * alpha0 + 6 * alpha0**2) * M**2) * beta**2
            - (d + 2) * beta * (1 + beta))

    def Y1(DT):  # b22.1
        return Phi * DT + _y1_sources(phiDph, mu, dps_, M0, alpha0, beta, phi_dmu0)

    def Y2(a0):  # b22.2
        return Phi * a0 + phiDph / t0**2 + M**2 / M0 * (1 + alpha0) * phi_dmu0 / (2 * (d + 2)) * poly

    L = mp.matrix([[nu["nu1"] + gamma0, t0**2 * nu["nu2"]],
                   [(nu["nu5"] + 2 * gamma0 * (1 - 1 / (th * t0))) / t0**2, nu["nu4"] + 3 * gamma0]])
    LT = L - (2 * gamma / th + zeta / 2) * mp.eye(2)

    def solve(A, rhs, order):
        if order == 1:
            return [rhs[0] / A[0, 0]]
        x = mp.lu_solve(A, mp.matrix(rhs))
        return [x[0], x[1]]

    out = {"theta": th, "tau0": t0, "gamma": gamma, "gamma0": gamma0, "zeta": zeta, "zeta0": zeta0, **nu}
    for n in (1, 2):
        a, cc = (a_st, c_st) if n == 2 else (0, 0)  # host Sonine coefficients vanish at first order
        DT = solve(LT, [X1 - t0**2 * nu["nu3"] * a, X2 - nu["nu6"] * a], n)
        out[f"DT_{n}"] = DT[0]
        out[f"D0_{n}"] = solve(L, [t0, 0], n)[0]
        out[f"DU_{n}"] = solve(L, [gamma0 - gamma, 0], n)[0]
        a0 = DT[1] if n == 2 else 0
        out[f"D_{n}"] = solve(L, [Y1(DT[0]) - t0**2 * nu["nu3"] * cc, Y2(a0) - nu["nu6"] * cc], n)[0]
    for n in (1, 2):
        out[f"Lambda_{n}"], out[f"Lambda_g_{n}"] = _segregation(dps_, ps, out[f"DT_{n}"], out[f"D0_{n}"], out[f"D_{n}"])
    # where the Sonine systems fail (stability scan) and the tracer-mode decay rate 6.7
    out.update(detT_1=LT[0, 0], detT_2=mp.det(LT), det0_2=mp.det(L), Phi=Phi, pstar=ps, xi=dps_,
               detT_scale=abs(LT[0, 0] * LT[1, 1]) + abs(LT[0, 1] * LT[1, 0]),
               det0_scale=abs(L[0, 0] * L[1, 1]) + abs(L[0, 1] * L[1, 0]),
               **{f"decay_{n}": out[f"D0_{n}"] / (2 * mp.sqrt(2) * mu) for n in (1, 2)})
    # relaxation rates of theta and tau0 from the numerical derivatives above
    out.update(relax_ratio=O0_t0 / (th * O_th), relax_A=th * O_th, relax_C=O0_t0)
    out.update(Delta_theta0=Dth, phi_Delta_phi0=phiDph, a_star=a_st, c_star=c_st, X1=X1, X2=X2,
               beta_dzeta0=beta * mp.diff(lambda b_: zeta0_star(b_, mu, omega, alpha0, c0), beta))
    return out


def relaxation_slope(mu, omega, alpha, alpha0, phi, tex, *, h="1e-20", dps=50):
    """Delta_theta0 as the slope of the invariant line tau0(theta) of the time-dependent
    relation d1, without derivatives: s solves s = F_h(s), where F_h(s) is the ratio
    (Omega0* - tau0 Omega*)/(theta Omega*) of d1 evaluated at theta_s + h,
    tau0_s + s h.  F_h is affine in s up to O(h), so two evaluations fix s."""
    with mp.workdps(dps):
        st = _State(*(mp.mpf(x) for x in (mu, omega, alpha, alpha0, phi, tex)))
        th = st.theta()
        t0 = st.tau0(th)
        hh = mp.mpf(h)

        def F(s):
            t, tt = th + hh, t0 + s * hh
            return (st.Omega0(t, tt) - tt * st.Omega(t)) / (t * st.Omega(t))

        f0, f1 = F(mp.mpf(0)), F(mp.mpf(1))
        return f0 / (1 - (f1 - f0))  # s = f0 + (f1 - f0) s


DRY_KEYS = ("tau0", "zeta", "zeta0", "nu1", "D0_1", "D_1", "DT_1", "Lambda_1", "Lambda_g_1")


def reference_dry(mu, omega, alpha, alpha0, phi, *, dps=50, internals=False) -> dict:
    """The dry granular mixture (no gas phase) in first Sonine (docs/dry_reference.md), at
    ``dps`` digits: tau0 of the homogeneous cooling state by ``findroot`` on zeta0* = zeta*,
    phi Delta_phi0 as phi d tau0/d phi of that root by ``mpmath.diff`` (not the implicit
    function theorem the model uses), the shifts -zeta/2 (every row) and -zeta/2 more (D^T
    row) of the time derivative of the reference state, and the sources of b16, b21 with
    Delta_theta0 = 0 and no bath."""
    with mp.workdps(dps):
        mu, omega, alpha, alpha0, phi = (mp.mpf(x) for x in (mu, omega, alpha, alpha0, phi))
        M0 = mu / (1 + mu)

        def tau0_of(p):
            z = zeta_star(p, alpha)
            return _bracket_root(lambda t: z - zeta0_star(mu / t, mu, omega, alpha0, chi0(p, omega)),
                                 mp.mpf("0.5"), mp.mpf(2))  # zeta0* increases with tau0

        t0 = tau0_of(phi)
        beta, c0 = mu / t0, chi0(phi, omega)
        zeta = zeta_star(phi, alpha)
        nu1 = collision_frequencies(beta, t0, mu, omega, alpha0, c0)["nu1"]
        phiDph = phi_deriv(tau0_of, phi)
        ps, xi = pstar(phi, alpha), _xi(phi, alpha)
        Phi = zeta * (1 + phi_deriv(lambda p: mp.log(chi(p)), phi))
        phi_dmu0 = phi_deriv(lambda p: mu0_over_T(p, omega), phi)
        X1 = _x1(t0, mu, ps, omega, M0, c0, phi, alpha0)  # Delta_theta0 = 0
        DT = X1 / (nu1 - zeta)
        D0 = t0 / (nu1 - zeta / 2)
        Y1 = Phi * DT + _y1_sources(phiDph, mu, xi, M0, alpha0, beta, phi_dmu0)
        Dm = Y1 / (nu1 - zeta / 2)
        out = {"tau0": t0, "zeta": zeta, "zeta0": zeta0_star(beta, mu, omega, alpha0, c0), "nu1": nu1,
               "D0_1": D0, "D_1": Dm, "DT_1": DT}
        out["Lambda_1"], out["Lambda_g_1"] = _segregation(xi, ps, DT, D0, Dm)
        if internals:
            out.update(phi_Delta_phi0=phiDph, X1=X1, Y1_1=Y1)
        return out
