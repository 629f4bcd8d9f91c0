"""Fokker-Planck moments of the tracer integral equations, derived from the operator.

The bath term of 3.6-3.9 is L_FP[F] = -gamma0 d/dV.(V F) - gamma0 T_ex/m0 d^2F/dV^2.
Its V- and S0-moments, with the normalisations of the Sonine coefficients (4.5-4.7.1),
give the Fokker-Planck part of the 2x2 matrices.  Computed here exactly from the operator
(SymPy derivatives and Gaussian integrals), independently of the model.  The result
decides between b9 (a factor 1/(d+2) on T_ex/T0) and b15 (none): b15 is right
(erratum E2).
"""

import sympy as sp

from _gauss import V, gauss3, strip_gaussian, x, y, z

m0, T0, Tex, n0, g0 = sp.symbols("m0 T0 T_ex n0 gamma0", positive=True)
d = 3
a0 = m0 / (2 * T0)
pref = n0 * (m0 / (2 * sp.pi * T0)) ** sp.Rational(3, 2)
f0M = pref * sp.exp(-a0 * (x**2 + y**2 + z**2))
r2 = x**2 + y**2 + z**2
S0 = (m0 * r2 / 2 - sp.Rational(d + 2, 2) * T0) * V


def L_fp(F):
    """Component-wise Fokker-Planck operator of 3.7 on a vector function F(V)."""
    out = []
    for Fi in F:
        div = sum(sp.diff(V[j] * Fi, V[j]) for j in range(3))
        lap = sum(sp.diff(Fi, V[j], 2) for j in range(3))
        out.append(-g0 * div - g0 * Tex / m0 * lap)
    return sp.Matrix(out)


def moment(psi, F):
    """int psi(V) . L_FP[F] d^3V for F = f0M * (vector polynomial)."""
    integrand = sum(psi[i] * strip_gaussian(L_fp(F)[i], a0, pref) for i in range(3))
    return sp.simplify(pref * gauss3(integrand, a0))


N1 = lambda X: X / (d * n0 * T0)  # noqa: E731  row 1: (1/(d n0 T0)) int m0 V . X
N2 = lambda X: 2 * m0 * X / (d * (d + 2) * n0 * T0**3)  # noqa: E731  row 2: a0 normalisation (4.5)


def test_row1():
    assert sp.simplify(N1(moment(m0 * V, f0M * V)) - g0) == 0  # gamma0* in Lambda_11
    assert sp.simplify(N1(moment(m0 * V, f0M * S0))) == 0  # no FP term in Lambda_12


def test_row2_decides_b9_against_b15():
    e21 = sp.simplify(T0 * N2(moment(S0, f0M * V)))  # coefficient of the V-part (times T0)
    e22 = sp.simplify(N2(moment(S0, f0M * S0)))
    assert sp.simplify(e21 - 2 * g0 * (1 - Tex / T0)) == 0  # b15: 2 gamma0 (1 - (theta tau0)^-1)
    b9 = 2 * g0 * (1 - Tex / ((d + 2) * T0))
    assert sp.simplify(e21 - b9) != 0  # b9 as printed is not the moment
    assert sp.simplify(e22 - 3 * g0) == 0  # 3 gamma0* in Lambda_22
