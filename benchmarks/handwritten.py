"""Hand-written vectorised numpy transcription of the paper (d = 3): the notebook baseline of
`make bench` (issue 7).

Written directly from the paper's LaTeX (Gomez Gonzalez & Garzo), equation numbers in the
comments, with the corrections of docs/errata.md applied where they matter (each marked
"erratum En").  Independent of derivations/ and generated/: no SymPy, every derivative
(phi d/dphi of the closures, beta d zeta0*/d beta) done by hand.

    evaluate(mu, omega, alpha, alpha0, phi, tex) -> dict of numpy arrays

mu = m0/m, omega = sigma0/sigma, alpha, alpha0 the coefficients of restitution, phi the solid
volume fraction, tex = T_ex* (2.20).  Inputs broadcast against each other.
"""

from __future__ import annotations

import numpy as np

SQRT_PI = np.sqrt(np.pi)
# d = 3 prefactors:  pi^((d-1)/2) / (d Gamma(d/2)) = 2 sqrt(pi)/3
C_NU = 2 * SQRT_PI / 3


# ---------------------------------------------------------------- closures (Sec. VI, II, III)

#: the outputs this transcription provides (24 of the general scene's 33)
KEYS = ("theta", "tau0", "gamma", "gamma0", "zeta", "zeta0",
        "nu1", "nu2", "nu3", "nu4", "nu5", "nu6",
        "D0_1", "D0_2", "D_1", "D_2", "DT_1", "DT_2", "DU_1", "DU_2",
        "Lambda_1", "Lambda_2", "pstar", "xi")


def chi_cs(phi):
    """5.1, Carnahan-Starling, and phi d ln chi / d phi."""
    chi = (1 - phi / 2) / (1 - phi) ** 3
    phi_dlnchi = phi * (3 / (1 - phi) - 1 / (2 - phi))
    return chi, phi_dlnchi


def chi0_boublik(phi, omega):
    """5.2 (Boublik) and phi d ln chi0 / d phi."""
    w = omega / (1 + omega)
    chi0 = 1 / (1 - phi) + 3 * w * phi / (1 - phi) ** 2 + 2 * w**2 * phi**2 / (1 - phi) ** 3
    dchi0 = (1 / (1 - phi) ** 2 + 3 * w * (1 + phi) / (1 - phi) ** 3
             + 2 * w**2 * phi * (2 + phi) / (1 - phi) ** 4)
    return chi0, phi * dchi0 / chi0


def dmu0_dphi(phi, omega):
    """d(mu0/T)/d phi at fixed T, n0, from 5.3 (the constant C3 and ln n0 drop out)."""
    q = 1 - phi
    return (1 / q + 3 * omega / q**2
            + 3 * omega**2 * (2 / q**3 - 1 / q)
            - omega**3 * ((1 - 10 * phi + 3 * phi**2) / q**4 - 2 / q))


def drag_R(phi):
    """2.10 and phi d ln R / d phi."""
    s = np.sqrt(phi)
    R = 10 * phi / (1 - phi) + (1 - phi) ** 3 * (1 + 1.5 * s)
    dR = 10 / (1 - phi) ** 2 - 3 * (1 - phi) ** 2 * (1 + 1.5 * s) + 0.75 * (1 - phi) ** 3 / s
    return R, dR


def drag_R0(phi, omega, R, dR):
    """2.21-2.22 and d R0 / d phi."""
    a = 1 - 2.660 * phi + 9.096 * phi**2 - 11.338 * phi**3
    da = -2.660 + 2 * 9.096 * phi - 3 * 11.338 * phi**2
    w = a * omega + (1 - a) * omega**2
    R0 = 1 + (R - 1) * w
    dR0 = dR * w + (R - 1) * da * (omega - omega**2)
    return R0, dR0


# ---------------------------------------------------------------- steady state (2.18, 2.29)

def theta_cardano(eps):
    """Physical root of 2.18 written as x^3 - x = eps, x = theta^(-1/2): the paper's closed
    form 2.20.1-2.20.2.  For eps^2 < 4/27 the square root is imaginary and |Xi| = 1, so the
    expression is evaluated in complex arithmetic (principal roots) and is real up to rounding.
    Near alpha = 1 (eps -> 0) the numerator (Xi^(1/3) + Xi^(-1/3) - 1) ~ 3 eps is a
    cancellation: theta carries a relative rounding error ~ 1e-16/eps (as printed, no polish)."""
    eps = np.asarray(eps, dtype=float)
    e2 = eps**2
    Xi = (3 * np.sqrt(3) * np.sqrt(27 * e2**2 - 4 * e2 + 0j) + 27 * e2 - 2) / 2
    cr = Xi ** (1 / 3)
    with np.errstate(invalid="ignore", divide="ignore"):
        theta = ((cr + 1 / cr - 1) ** 2).real / (9 * e2)
    return np.where(eps == 0, 1.0, theta)


def zeta0_star(tau0, mu, omega, alpha0, chi0):
    """2.27 (with m0 in the Maxwellian, erratum E5 is harmless here) in units of nu, and
    beta d zeta0*/d beta (needed by d4, d5); beta = m0 T/(m T0) = mu/tau0 (2.28)."""
    M = 1 / (1 + mu)
    beta = mu / tau0
    # 4 pi^((d-1)/2)/(d Gamma(d/2)) (sigma_bar/sigma)^(d-1) = 4 C_NU ((1+omega)/2)^2
    K = 4 * C_NU * chi0 * M * ((1 + omega) / 2) ** 2 * (1 + alpha0)
    root = np.sqrt((1 + beta) / beta)
    bracket = 1 - 0.5 * M * (1 + beta) * (1 + alpha0)
    z0 = K * root * bracket
    # beta d/d beta: of sqrt((1+beta)/beta) -> -1/(2(1+beta)) times itself; of the bracket -> -M beta (1+alpha0)/2
    bdz0 = -z0 / (2 * (1 + beta)) - K * root * 0.5 * M * beta * (1 + alpha0)
    return z0, bdz0


def solve_tau0(theta, gamma0, mu, omega, alpha0, chi0, tol=1e-15, maxiter=100):
    """tau0 of 2.29:  F(tau0) = 2 gamma0* (1/theta - tau0) - tau0 zeta0*(tau0) = 0.

    tau0 zeta0* = K sqrt(1 + tau0/mu) [(1 - c) tau0 - c mu], c = M(1+alpha0)/2 < 1, is convex
    in tau0, so F is concave with F(0) > 0: one positive root, and Newton started to the right
    of it (where F < 0) converges monotonically from above."""
    M = 1 / (1 + mu)
    K = 4 * C_NU * chi0 * M * ((1 + omega) / 2) ** 2 * (1 + alpha0)
    c = 0.5 * M * (1 + alpha0)
    x = 1.01 * np.maximum(1 / theta, c * mu / (1 - c))  # F(x) < 0 here
    for _ in range(maxiter):
        s = np.sqrt(1 + x / mu)
        g = (1 - c) * x - c * mu
        F = 2 * gamma0 * (1 / theta - x) - K * s * g
        dF = -2 * gamma0 - K * (g / (2 * mu * s) + (1 - c) * s)
        step = F / dF
        x = x - step
        if np.all(np.abs(step) <= tol * np.abs(x)):
            break
    return x


# ---------------------------------------------------------------- collision frequencies (App. C)

def collision_frequencies(mu, omega, alpha0, chi0, tau0):
    """c1-c10 at d = 3, beta = mu/tau0, xi = M0 (1 - 1/tau0)."""
    d = 3
    M = 1 / (1 + mu)
    M0 = mu / (1 + mu)
    beta = mu / tau0
    xi = M0 * (1 - 1 / tau0)
    pre = C_NU * ((1 + omega) / 2) ** 2 * chi0 * (1 + alpha0)  # pi^((d-1)/2)/(d Gamma) (s_bar/s)^(d-1) chi0 (1+alpha0)
    q = 2 * alpha0**2 - (d + 3) / 2 * alpha0 + d + 1
    r = (11 + d) * alpha0 - 5 * d - 7
    s = 20 + d * (15 - 7 * alpha0) + d**2 * (1 - alpha0) - 28 * alpha0
    b1 = 1 + beta

    A = (2 * M**2 * (b1 / beta) ** 2 * q * (d + 5 + (d + 2) * beta)
         - M * b1 * (xi / beta**2 * (d + 5 + (d + 2) * beta) * r - s / beta - (d + 2) ** 2 * (1 - alpha0))
         + 3 * (d + 3) * xi**2 / beta**2 * (d + 5 + (d + 2) * beta)
         + 2 * xi / beta * (24 + 11 * d + d**2 + (d + 2) ** 2 * beta)
         + (d + 2) / beta * (d + 3 + (d + 8) * beta)
         - (d + 2) * b1 / beta**2 * (d + 3 + (d + 2) * beta))                                      # c7
    B = ((d + 2) * (1 + 2 * xi) + M * b1 * ((d + 2) * (1 - alpha0) - r * xi / beta)
         + 3 * (d + 3) * xi**2 / beta + 2 * M**2 * q * b1**2 / beta - (d + 2) * b1 / beta)           # c8
    C = (2 * M**2 * b1**2 * q * (d + 2 + (d + 5) * beta)
         - M * b1 * (xi * (d + 2 + (d + 5) * beta) * r + beta * s + (d + 2) ** 2 * (1 - alpha0))
         + 3 * (d + 3) * xi**2 * (d + 2 + (d + 5) * beta)
         - 2 * xi * ((d + 2) ** 2 + (24 + 11 * d + d**2) * beta)
         + (d + 2) * beta * (d + 8 + (d + 3) * beta)
         - (d + 2) * b1 * (d + 2 + (d + 3) * beta))                                                  # c9
    # c10, erratum E1: the printed lambda multiplying [(11+d) alpha0 - 5d - 7] is xi
    D = ((d + 2) * (2 * xi - beta) + M * b1 * ((d + 2) * (1 - alpha0) + r * xi)
         - 3 * (d + 3) * xi**2 - 2 * M**2 * q * b1**2 + (d + 2) * b1)

    nu1 = 2 * pre * M * np.sqrt(b1 / beta)                                                         # c1
    nu2 = pre * M / np.sqrt(beta * b1)                                                             # c2
    nu3 = -pre * M**2 / M0 * beta**2.5 / np.sqrt(b1)                                               # c3
    bb = (beta / b1) ** 1.5
    nu4 = pre / (d + 2) * M * bb * (A - (d + 2) * b1 / beta * B)                                   # c4
    nu5 = 2 * pre / (d + 2) * M * np.sqrt(beta / b1) * B                                           # c5
    nu6 = -pre / (d + 2) * M**2 / M0 * bb * (C + (d + 2) * b1 * D)                                 # c6
    return nu1, nu2, nu3, nu4, nu5, nu6


# ---------------------------------------------------------------- everything

def evaluate(mu, omega, alpha, alpha0, phi, tex):
    mu, omega, alpha, alpha0, phi, tex = np.broadcast_arrays(
        *(np.asarray(v, dtype=float) for v in (mu, omega, alpha, alpha0, phi, tex)))
    d = 3
    M = 1 / (1 + mu)
    M0 = mu / (1 + mu)

    # closures
    chi, phi_dlnchi = chi_cs(phi)                                  # 5.1
    chi0, phi_dlnchi0 = chi0_boublik(phi, omega)                   # 5.2
    dmu0 = dmu0_dphi(phi, omega)                                   # 5.3
    R, dR = drag_R(phi)                                            # 2.10
    R0, dR0 = drag_R0(phi, omega, R, dR)                           # 2.21, 2.22
    pstar = 1 + 2 ** (d - 2) * chi * phi * (1 + alpha)             # 3.15
    phi_dpstar = 2 ** (d - 2) * chi * phi * (1 + alpha) * (1 + phi_dlnchi)
    xi_p = pstar + phi_dpstar                                      # xi of 8.3

    # drag parameters: 2.20 (sqrt(2) pi^(3/2)/(2^3 3 Gamma(3/2)) = sqrt(2) pi/12) and 3.10b
    lam = np.sqrt(2) * np.pi / 12 * R / (phi * np.sqrt(tex))
    lam0 = omega / mu * R0 / R * lam
    phi_dlnR = phi * dR / R
    dlam = lam * (dR / R - 1 / phi)                                # d lambda/d phi at fixed T_ex*
    dlam0 = lam0 * (dR0 / R0 - 1 / phi)

    # host steady state: 2.17cooling in units of nu, 2.18 by Cardano (2.20.1, 2.20.2)
    zeta = 2 * np.sqrt(2) * SQRT_PI / 3 * chi * (1 - alpha**2)
    theta = theta_cardano(zeta / (2 * lam))
    gamma = lam / np.sqrt(theta)
    gamma0 = lam0 / np.sqrt(theta)

    # tracer steady state 2.29 with 2.27
    tau0 = solve_tau0(theta, gamma0, mu, omega, alpha0, chi0)
    beta = mu / tau0
    zeta0, bdzeta0 = zeta0_star(tau0, mu, omega, alpha0, chi0)

    nu1, nu2, nu3, nu4, nu5, nu6 = collision_frequencies(mu, omega, alpha0, chi0, tau0)

    # App. D: d4 and d5 (phi Delta_phi0 computed directly)
    Dtheta0 = ((gamma0 / theta * (3 / theta - tau0) - gamma * tau0 / theta * (3 / theta - 1))
               / (gamma * (3 / theta - 1) - 2 * gamma0 - zeta0 + bdzeta0))                           # d4
    den_phi = 2 * gamma0 + zeta0 - bdzeta0
    phi_Dphi0 = ((zeta * phi_dlnchi - 2 * phi * dlam / np.sqrt(theta) * (1 / theta - 1)) * (theta * Dtheta0 + tau0)
                 + 2 * phi * dlam0 / np.sqrt(theta) * (1 / theta - tau0)
                 - tau0 * zeta0 * phi_dlnchi0) / den_phi                                            # d5 times phi

    # host second Sonine coefficients, App. A (a5-a7)
    nu_kappa = (8 / (np.sqrt(2) * (d + 2)) * 2 * SQRT_PI * (1 + alpha) / d * chi
                * ((d - 1) / 2 + 3 / 16 * (d + 8) * (1 - alpha)))                                    # a7
    a_star = ((1 + 3 * 2 ** (d - 3) / (d + 2) * chi * phi * (1 + alpha) ** 2 * (2 * alpha - 1))
              / (nu_kappa + gamma - 1.5 * zeta))                                                    # a5
    Phi = zeta * (1 + phi_dlnchi) - 2 * (1 / theta - 1) * gamma * phi_dlnR   # bracket of b21, a6, b22.1, b22.2
    c_star = (a_star * Phi + 3 * 2 ** (d - 2) / (d + 2) * chi * phi * (1 + alpha)
              * (1 + 0.5 * phi_dlnchi) * alpha * (alpha - 1)) / (nu_kappa + 3 * gamma)                # a6

    # the Sonine matrices of b15 / b18.1 / b23
    opT = nu1 - 2 * gamma / theta - zeta / 2 + gamma0          # (1,1) of b15
    opT4 = nu4 + 3 * gamma0 - 2 * gamma / theta - zeta / 2      # (2,2) of b15
    nu5g = nu5 + 2 * gamma0 * (1 - 1 / (theta * tau0))          # tau0^2 x (2,1) of b15, b18.1, b23
    op0 = nu1 + gamma0
    op4 = nu4 + 3 * gamma0
    det0 = nu2 * nu5g - op0 * op4                              # denominators of b20, b22, b25 (up to sign)

    # ---- thermal diffusion D^T*
    # b16 (b7b with the factor T of erratum E6: 2^(d-1)(s_bar/s)^d = (1+omega)^d/2)
    X1 = tau0 + theta * Dtheta0 - mu * pstar + 0.5 * (1 + omega) ** d * M0 * chi0 * phi * (1 + alpha0)
    # b14 moment, in X2* (b17) with prefactor 2/(d(d+2)) m0 T/(n0 T0^3) x d/4 n0 M0 T^2/m = mu M0/(2(d+2) tau0^3)
    b14 = (M * tau0 / M0 * ((d + 2) * (M0**2 - 1) + (2 * d - 5 - 9 * alpha0) * M0 * M
                            + (d - 1 + 3 * alpha0 + 6 * alpha0**2) * M**2)
           + 6 * M**2 * (1 + alpha0) ** 2)
    K0S = mu * M0 / (2 * (d + 2) * tau0**3) * (1 + omega) ** d * chi0 * phi * (1 + alpha0) * b14
    # b17, erratum E3: the printed 1/tau0 is (tau0 + theta Delta_theta0)/tau0^2
    X2 = (tau0 + theta * Dtheta0) / tau0**2 + K0S
    DT_1 = X1 / opT                                                                                  # 4.11
    detT = nu2 * nu5g - opT * opT4
    DT_2 = (opT4 * (a_star * nu3 * tau0**2 - X1) - nu2 * tau0**2 * (a_star * nu6 - X2)) / detT        # b18
    a0_star = (nu5g / tau0**2 * (X1 - a_star * nu3 * tau0**2) - opT * (X2 - a_star * nu6)) / detT    # b22.3

    # ---- tracer diffusion D0* (4.12 = b19, b20)
    D0_1 = tau0 / op0
    D0_2 = op4 * tau0 / (-det0)

    # ---- mutual diffusion D* (b21, b22 with b22.1, b22.2)
    kin = phi_Dphi0 - mu * xi_p + 0.5 * M0 * phi * (1 + alpha0) * (1 + beta) / beta * dmu0
    D_1 = (Phi * DT_1 + kin) / op0                                                                  # b21
    Y1 = Phi * DT_2 + kin                                                                            # b22.1
    poly = (((d + 8) * M0**2 + (7 + 2 * d - 9 * alpha0) * M0 * M + (2 + d + 3 * alpha0**2 - 3 * alpha0) * M**2) * beta
            + 3 * M**2 * (1 + alpha0) ** 2 * beta**3
            + ((d + 2) * M0**2 + (2 * d - 5 - 9 * alpha0) * M0 * M + (d - 1 + 3 * alpha0 + 6 * alpha0**2) * M**2) * beta**2
            - (d + 2) * beta * (1 + beta))
    Y2 = Phi * a0_star + phi_Dphi0 / tau0**2 + M**2 / (2 * (d + 2) * M0) * phi * (1 + alpha0) * dmu0 * poly  # b22.2
    D_2 = (op4 * (c_star * nu3 * tau0**2 - Y1) - nu2 * tau0**2 * (c_star * nu6 - Y2)) / det0          # b22

    # ---- velocity diffusion D_U* (4.14 = b24, b25)
    DU_1 = (gamma0 - gamma) / op0
    DU_2 = op4 * (gamma - gamma0) / det0

    # ---- thermal diffusion factor 8.3 at g* = 0
    Lambda_1 = (xi_p * DT_1 - (D0_1 + D_1) * pstar) / (xi_p * D0_1)
    Lambda_2 = (xi_p * DT_2 - (D0_2 + D_2) * pstar) / (xi_p * D0_2)

    return {
        "theta": theta, "tau0": tau0, "gamma": gamma, "gamma0": gamma0, "zeta": zeta, "zeta0": zeta0,
        "nu1": nu1, "nu2": nu2, "nu3": nu3, "nu4": nu4, "nu5": nu5, "nu6": nu6,
        "D0_1": D0_1, "D0_2": D0_2, "D_1": D_1, "D_2": D_2, "DT_1": DT_1, "DT_2": DT_2,
        "DU_1": DU_1, "DU_2": DU_2, "Lambda_1": Lambda_1, "Lambda_2": Lambda_2,
        "pstar": pstar, "xi": xi_p,
    }
