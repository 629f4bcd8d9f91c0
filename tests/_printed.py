"""Appendix C of the paper (c1-c10) and 2.27, transcribed in SymPy for general d.

Used only as the *checked* side of comparisons: the toolkit derives these quantities with
its moment engine.  ``lam_c10`` is the symbol printed in c10; the erratum (E1) is that it
must be xi.
"""

import sympy as sp

d, M, beta, alpha0, chi0, sbar = sp.symbols("d M beta alpha0 chi0 sbar", positive=True)
lam_c10 = sp.Symbol("lambda_c10", real=True)


def appendix_c(c10_coefficient=None) -> dict:
    M0 = 1 - M
    b, a0 = beta, alpha0
    tau0 = M0 / (M * b)
    xi = M0 * (1 - 1 / tau0)
    L = xi if c10_coefficient is None else c10_coefficient
    pre = sp.pi ** ((d - 1) / 2) / (d * sp.gamma(d / 2)) * sbar ** (d - 1) * chi0
    q = 2 * a0**2 - (d + 3) / 2 * a0 + d + 1
    k = (11 + d) * a0 - 5 * d - 7
    A = (2 * M**2 * ((1 + b) / b) ** 2 * q * (d + 5 + (d + 2) * b)
         - M * (1 + b) * (xi / b**2 * ((d + 5) + (d + 2) * b) * k
                          - (20 + d * (15 - 7 * a0) + d**2 * (1 - a0) - 28 * a0) / b - (d + 2) ** 2 * (1 - a0))
         + 3 * (d + 3) * xi**2 / b**2 * (d + 5 + (d + 2) * b) + 2 * xi / b * (24 + 11 * d + d**2 + (d + 2) ** 2 * b)
         + (d + 2) / b * (d + 3 + (d + 8) * b) - (d + 2) * (1 + b) / b**2 * (d + 3 + (d + 2) * b))  # c7
    B = ((d + 2) * (1 + 2 * xi) + M * (1 + b) * ((d + 2) * (1 - a0) - k * xi / b) + 3 * (d + 3) * xi**2 / b
         + 2 * M**2 * q / b * (1 + b) ** 2 - (d + 2) / b * (1 + b))  # c8
    C = (2 * M**2 * (1 + b) ** 2 * q * (d + 2 + (d + 5) * b)
         - M * (1 + b) * (xi * (d + 2 + (d + 5) * b) * k + b * (20 + d * (15 - 7 * a0) + d**2 * (1 - a0) - 28 * a0)
                          + (d + 2) ** 2 * (1 - a0))
         + 3 * (d + 3) * xi**2 * (d + 2 + (d + 5) * b) - 2 * xi * ((d + 2) ** 2 + (24 + 11 * d + d**2) * b)
         + (d + 2) * b * (d + 8 + (d + 3) * b) - (d + 2) * (1 + b) * (d + 2 + (d + 3) * b))  # c9
    D = ((d + 2) * (2 * xi - b) + M * (1 + b) * ((d + 2) * (1 - a0) + k * L) - 3 * (d + 3) * xi**2
         - 2 * M**2 * q * (1 + b) ** 2 + (d + 2) * (1 + b))  # c10 (printed: L = lambda)
    return {
        "nu1": 2 * pre * M * (1 + a0) * sp.sqrt((1 + b) / b),
        "nu2": pre * M * (1 + a0) / sp.sqrt(b * (1 + b)),
        "nu3": -pre * M**2 / M0 * (1 + a0) * b ** sp.Rational(5, 2) / sp.sqrt(1 + b),
        "nu4": pre / (d + 2) * M * (1 + a0) * (b / (1 + b)) ** sp.Rational(3, 2) * (A - (d + 2) * (1 + b) / b * B),
        "nu5": 2 * pre / (d + 2) * M * (1 + a0) * sp.sqrt(b / (1 + b)) * B,
        "nu6": -pre / (d + 2) * M**2 / M0 * (1 + a0) * (b / (1 + b)) ** sp.Rational(3, 2) * (C + (d + 2) * (1 + b) * D),
        "zeta0": 4 * pre * M * sp.sqrt((1 + b) / b) * (1 + a0) * (1 - M * (1 + b) * (1 + a0) / 2),  # 2.27
    }
