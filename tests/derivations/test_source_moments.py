"""Moments of the inhomogeneous terms 3.11-3.13, derived from f0 = f0M(T0 = tau0 T).

f0^(0) depends on T also through tau0(theta), theta = T/T_ex, and on n through
tau0(phi).  The reduced right-hand sides of the Sonine systems are

    X1*-part = -1/(d n0 T) int m0 V . A0,   X2*-part = -T (2/(d(d+2))) m0/(n0 T0^3) int S0 . A0

(rows of b15 with the normalisations of 4.1 and 4.5), and likewise for C0 (Y1*, Y2*).
Result: X1* and Y1*, Y2* carry the tau0-derivative terms as printed, but X2* must read
(tau0 + theta Delta_theta0)/tau0^2 instead of 1/tau0 (erratum E3).
"""

import sympy as sp

from _gauss import V, gauss3, x, y, z

m0, m, T, Tex, n0, n, p = sp.symbols("m0 m T T_ex n0 n p", positive=True)
Dth, Dph, phi = sp.symbols("Delta_theta0 Delta_phi0 phi", real=True)
tau = sp.Function("tau")
d = 3
r2 = x**2 + y**2 + z**2


def f0M(T0):
    return n0 * (m0 / (2 * sp.pi * T0)) ** sp.Rational(3, 2) * sp.exp(-m0 * r2 / (2 * T0))


def reduced_rows(src_poly, T0v):
    """src = f0M(T0) * src_poly (vector); returns (row-1 part, row-2 part) as above."""
    a = m0 / (2 * T0v)
    pref = n0 * (m0 / (2 * sp.pi * T0v)) ** sp.Rational(3, 2)
    S0 = (m0 * r2 / 2 - sp.Rational(d + 2, 2) * T0v) * V
    i1 = pref * gauss3(sum(m0 * V[i] * src_poly[i] for i in range(3)), a)
    i2 = pref * gauss3(sum(S0[i] * src_poly[i] for i in range(3)), a)
    row1 = sp.simplify(-i1 / (d * n0 * T))
    row2 = sp.simplify(-T * 2 * m0 * i2 / (d * (d + 2) * n0 * T0v**3))
    return row1, row2


def test_thermal_source_X1_X2():
    theta = T / Tex
    T0expr = tau(theta) * T
    t0 = sp.Symbol("tau0", positive=True)
    f = f0M(T0expr)
    TdT = sp.simplify(T * sp.diff(f, T) / f)  # T d ln f0 / dT, a polynomial in V
    # SymPy writes tau'(theta) as Subs(Derivative(tau(_x), _x), _x, T/T_ex): that is Delta_theta0
    TdT = TdT.replace(lambda e: isinstance(e, (sp.Subs, sp.Derivative)), lambda e: Dth)
    assert TdT.has(Dth)
    TdT = sp.simplify(TdT.subs(tau(theta), t0))
    src = -V * TdT  # -V T df0/dT divided by f0M
    row1, row2 = reduced_rows(src, t0 * T)
    row1 = sp.simplify(row1.subs(Tex, T / sp.Symbol("theta", positive=True)))
    row2 = sp.simplify(row2.subs(Tex, T / sp.Symbol("theta", positive=True)))
    th = sp.Symbol("theta", positive=True)
    assert sp.simplify(row1 - (t0 + th * Dth)) == 0  # b16: tau0 + theta Delta_theta0
    assert sp.simplify(row2 - (t0 + th * Dth) / t0**2) == 0  # derived X2* term
    assert sp.simplify(row2 - 1 / t0) != 0  # b17 as printed drops theta Delta_theta0 / tau0^2
    # pressure term -(p/rho) df0/dV: -mu p* in X1*, nothing in X2*
    rho = m * n
    src_p = (p / rho) * (m0 / (t0 * T)) * V  # -(p/rho) d f0M/dV divided by f0M
    r1, r2 = reduced_rows(src_p, t0 * T)
    assert sp.simplify(r1 + m0 * p / (m * n * T)) == 0 and sp.simplify(r2) == 0


def test_density_source_Y1_Y2():
    t0 = sp.Symbol("tau0", positive=True)
    # n d f0/dn at fixed T, n0: only through T0 = tau0(phi) T with n d/dn = phi d/dphi
    T0v = t0 * T
    f = f0M(sp.Symbol("T0", positive=True))
    dlnf_dT0 = sp.simplify(sp.diff(f, sp.Symbol("T0", positive=True)) / f).subs(sp.Symbol("T0", positive=True), T0v)
    ndf = phi * Dph * T * dlnf_dT0  # n d ln f0/dn
    row1, row2 = reduced_rows(-V * ndf, T0v)
    assert sp.simplify(row1 - phi * Dph) == 0  # b21 / b22.1: phi Delta_phi0
    assert sp.simplify(row2 - phi * Dph / t0**2) == 0  # b22.2: tau0^-2 phi Delta_phi0
