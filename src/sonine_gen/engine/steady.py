"""Derivatives of the tracer temperature ratio at the steady state (Appendix D).

The time-dependent relation d1 of the normal solution,

    Omega(theta) * theta * d tau0/d theta = -tau0 * Omega(theta) + Omega0(theta, tau0),

is 0/0 at the steady state (Omega = Omega0 = 0).  Differentiating it once more and then
imposing the steady state (l'Hopital's rule) gives a *linear* equation for
Delta_theta0 = d tau0/d theta; differentiating with respect to phi at fixed theta gives
Delta_phi0 = d tau0/d phi.  Both are derived here symbolically from Omega, Omega0 (d2),
not typed in, and compared with d4, d5 in the tests.
"""

from __future__ import annotations

import sympy as sp


def delta_theta(Omega: sp.Expr, Omega0: sp.Expr, theta: sp.Symbol, tau0: sp.Symbol) -> sp.Expr:
    """Delta_theta0 from d1 by implicit differentiation and l'Hopital (derived d4).

    With D = d tau0/d theta, d/dtheta of d1 at Omega = 0 reads
    theta Omega_theta D = -tau0 Omega_theta + Omega0_theta + Omega0_tau0 D.
    """
    D = sp.Symbol("_D")
    A, C = relaxation_rates(Omega, Omega0, theta, tau0)
    eq = sp.Eq(A * D, -tau0 * sp.diff(Omega, theta) + sp.diff(Omega0, theta) + C * D)
    (sol,) = sp.solve(eq, D)
    return sol


def relaxation_rates(Omega: sp.Expr, Omega0: sp.Expr, theta: sp.Symbol, tau0: sp.Symbol):
    """(A, C): the linear relaxation rates of theta and tau0 at the steady state,
    A = theta dOmega/dtheta and C = dOmega0/dtau0 (time in units of the collision time).

    Linearising d theta/ds = theta Omega, d tau0/ds = Omega0 - tau0 Omega about the steady
    state gives the matrix [[A, 0], [B, C]] with B = dOmega0/dtheta - tau0 dOmega/dtheta; its
    eigenvalues are A and C, and the eigenvector of A has slope B/(A - C) = Delta_theta0 (the
    normal solution).  At C = A it is defective and Delta_theta0 has a pole.
    """
    return theta * sp.diff(Omega, theta), sp.diff(Omega0, tau0)


def delta_phi(
    Omega: sp.Expr,
    Omega0: sp.Expr,
    theta: sp.Symbol,
    tau0: sp.Symbol,
    dphi,
    delta_theta0: sp.Expr,
) -> sp.Expr:
    """phi * Delta_phi0 from d1 differentiated along phi at fixed theta (derived d5).

    ``dphi(expr)`` returns phi * d expr/d phi at fixed theta, tau0 (the scene decides how
    phi enters: through closures at finite density, or through lambda ~ 1/phi in the dilute
    limit).  At Omega = Omega0 = 0:
    theta Delta_theta0 phi Omega_phi = -tau0 phi Omega_phi + phi Omega0_phi + Omega0_tau0 (phi D_phi).
    """
    X = sp.Symbol("_X")  # phi * Delta_phi0
    eq = sp.Eq(theta * delta_theta0 * dphi(Omega), -tau0 * dphi(Omega) + dphi(Omega0) + sp.diff(Omega0, tau0) * X)
    (sol,) = sp.solve(eq, X)
    return sol
