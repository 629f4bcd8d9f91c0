# ----------------------------------------------------------------------------
# GENERATED FILE - DO NOT EDIT.
# Produced by sonine_gen.build (sonine_gen.engine.printers) from the scene "state_d3" with SymPy 1.14.0.
# Regenerate with `make`; CI fails when this file differs from a regeneration.
# ----------------------------------------------------------------------------

"""Steady state and closures of the general d = 3 suspension, for the fast paths beside the
Sonine modules: the N-th Sonine runtime (chi0, theta, tau0, gamma0*, and for D^T*, D* the
derivatives of tau0, p*, xi, phi d(mu0/T)/dphi and Phi; the closures' density derivatives for the
non-Gaussian state's) and the DSMC (contact values, drags
R, R0 and the relaxation rates A, C that size its runs).  Same inputs and values as
tracer_d3; everything else is pruned.

Inputs (``PARAMS``: name -> (low, high, doc); ``INTERVALS``: which ends are admitted):

* ``mu`` in (0.0, inf): mass ratio m0/m
* ``omega`` in (0.0, inf): diameter ratio sigma0/sigma
* ``alpha`` in (0.0, 1.0]: grain-grain coefficient of restitution
* ``alpha0`` in (0.0, 1.0]: tracer-grain coefficient of restitution
* ``phi`` in (0.0, 0.6): solid volume fraction (2.9)
* ``tex`` in (0.0, inf): reduced bath temperature T_ex* (2.20)

Outputs of :func:`evaluate` (``OUTPUTS``: key -> meaning; dict of float64 arrays):

* ``chi``: chi, contact value of the grains' pair distribution (5.1)
* ``chi0``: chi0, contact value of the tracer-grain pair distribution (5.2)
* ``R``: R(phi), drag of the gas on a grain over its Stokes value (2.10)
* ``R0``: R0(phi, omega), drag of the gas on the tracer over its Stokes value (2.21)
* ``theta``: theta = T/T_ex, granular temperature over bath temperature (2.18)
* ``tau0``: tau0 = T0/T, tracer over granular temperature (2.29)
* ``gamma``: gamma* = lambda theta^(-1/2), reduced drag of the grains (2.20)
* ``gamma0``: gamma0* = lambda0 theta^(-1/2), reduced drag of the tracer (3.10b)
* ``relax_A``: A, linear relaxation rate of theta at the steady state, per nu (docs/resonance.md)
* ``relax_C``: C, linear relaxation rate of tau0 at the steady state, per nu (docs/resonance.md)
* ``zeta``: zeta*, reduced cooling rate of the grains (2.17)
* ``Phi``: Phi, the coupling of D* to D^T* (b21)
* ``Delta_theta0``: Delta_theta0 = d tau0/d theta, the tracer's temperature ratio response (d4)
* ``phi_Delta_phi0``: phi Delta_phi0 = phi d tau0/d phi at fixed theta (d5)
* ``phi_dmu0``: phi d(mu0/T)/dphi, density derivative of the tracer's chemical potential (5.3)
* ``pstar``: p*, reduced pressure (3.15)
* ``xi``: xi = p* + phi dp*/dphi (Sec. VIII)
* ``phi_dlnchi``: phi dln chi/dphi, density derivative of the grains' contact value (5.1)
* ``phi_dlnchi0``: phi dln chi0/dphi, density derivative of the tracer-grain contact value (5.2)
* ``phi_dlnR``: phi dln R/dphi, density derivative of the grains' drag (2.10)
* ``phi_dlnlam``: phi dln lambda/dphi, density derivative of the grains' reduced drag lambda (2.20)
* ``phi_dlnlam0``: phi dln lambda0/dphi, density derivative of the tracer's reduced drag lambda0 (3.10b)
"""

import numpy

from ._runtime import _chunked, _monotone_newton, _prepare  # noqa: F401

SCENE = 'state_d3'
OPERATION_COUNT = 647  # SymPy count_ops of the emitted steps

#: input name -> (low, high, meaning)
PARAMS = {
    'mu': (0.0, float('inf'), 'mass ratio m0/m'),
    'omega': (0.0, float('inf'), 'diameter ratio sigma0/sigma'),
    'alpha': (0.0, 1.0, 'grain-grain coefficient of restitution'),
    'alpha0': (0.0, 1.0, 'tracer-grain coefficient of restitution'),
    'phi': (0.0, 0.6, 'solid volume fraction (2.9)'),
    'tex': (0.0, float('inf'), 'reduced bath temperature T_ex* (2.20)'),
}
#: input name -> valid interval; a round bracket excludes that end
INTERVALS = {'mu': '(0.0, inf)', 'omega': '(0.0, inf)', 'alpha': '(0.0, 1.0]', 'alpha0': '(0.0, 1.0]', 'phi': '(0.0, 0.6)', 'tex': '(0.0, inf)'}
#: output key -> meaning (equation labels of the paper)
OUTPUTS = {
    'chi': "chi, contact value of the grains' pair distribution (5.1)",
    'chi0': 'chi0, contact value of the tracer-grain pair distribution (5.2)',
    'R': 'R(phi), drag of the gas on a grain over its Stokes value (2.10)',
    'R0': 'R0(phi, omega), drag of the gas on the tracer over its Stokes value (2.21)',
    'theta': 'theta = T/T_ex, granular temperature over bath temperature (2.18)',
    'tau0': 'tau0 = T0/T, tracer over granular temperature (2.29)',
    'gamma': 'gamma* = lambda theta^(-1/2), reduced drag of the grains (2.20)',
    'gamma0': 'gamma0* = lambda0 theta^(-1/2), reduced drag of the tracer (3.10b)',
    'relax_A': 'A, linear relaxation rate of theta at the steady state, per nu (docs/resonance.md)',
    'relax_C': 'C, linear relaxation rate of tau0 at the steady state, per nu (docs/resonance.md)',
    'zeta': 'zeta*, reduced cooling rate of the grains (2.17)',
    'Phi': 'Phi, the coupling of D* to D^T* (b21)',
    'Delta_theta0': "Delta_theta0 = d tau0/d theta, the tracer's temperature ratio response (d4)",
    'phi_Delta_phi0': 'phi Delta_phi0 = phi d tau0/d phi at fixed theta (d5)',
    'phi_dmu0': "phi d(mu0/T)/dphi, density derivative of the tracer's chemical potential (5.3)",
    'pstar': 'p*, reduced pressure (3.15)',
    'xi': 'xi = p* + phi dp*/dphi (Sec. VIII)',
    'phi_dlnchi': "phi dln chi/dphi, density derivative of the grains' contact value (5.1)",
    'phi_dlnchi0': 'phi dln chi0/dphi, density derivative of the tracer-grain contact value (5.2)',
    'phi_dlnR': "phi dln R/dphi, density derivative of the grains' drag (2.10)",
    'phi_dlnlam': "phi dln lambda/dphi, density derivative of the grains' reduced drag lambda (2.20)",
    'phi_dlnlam0': "phi dln lambda0/dphi, density derivative of the tracer's reduced drag lambda0 (3.10b)",
}
OUTPUT_KEYS = tuple(OUTPUTS)


def evaluate(mu, omega, alpha, alpha0, phi, tex):
    """All outputs of the scene 'state_d3' at the given parameters (numpy broadcasting).

    Raises ValueError naming the parameter when an input is outside its valid range,
    is NaN, or when the shapes do not broadcast.  Evaluated in cache-sized blocks
    (``_runtime.CHUNK`` points).
    """
    _args, _shape = _prepare(PARAMS, INTERVALS, {'mu': mu, 'omega': omega, 'alpha': alpha, 'alpha0': alpha0, 'phi': phi, 'tex': tex})
    return _chunked(_block, [_args[a] for a in ('mu', 'omega', 'alpha', 'alpha0', 'phi', 'tex')], _shape, OUTPUT_KEYS)


def _block(mu, omega, alpha, alpha0, phi, tex):
    """The formulas of the scene on 1-d arrays of valid inputs (one block of :func:`evaluate`)."""
    _c0_0 = (mu + 1)**(-1.0)
    M = _c0_0
    M0 = _c0_0*mu
    _c0_1 = (1/2)*phi
    _c0_2 = 1 - _c0_1
    _c0_3 = 1 - phi
    _c0_4 = (_c0_3*_c0_3*_c0_3)
    _c0_5 = _c0_4**(-1.0)
    _c0_6 = _c0_2*_c0_5
    chi = _c0_6  # 5.1
    _c0_7 = _c0_3**(-1.0)
    _c0_8 = _c0_3**2
    _c0_9 = _c0_8**(-1.0)
    _c0_10 = _c0_9*phi
    _c0_11 = omega + 1
    _c0_12 = _c0_11**(-1.0)
    _c0_13 = 3*omega
    _c0_14 = _c0_12*_c0_13
    _c0_15 = phi**2
    _c0_16 = omega**2
    _c0_17 = _c0_16/_c0_11**2
    _c0_18 = _c0_15*_c0_17
    chi0 = _c0_10*_c0_14 + 2*_c0_18*_c0_5 + _c0_7  # 5.2
    _c0_19 = 10*_c0_7
    _c0_20 = numpy.sqrt(phi)
    _c0_21 = (3/2)*_c0_20 + 1
    R = _c0_19*phi + _c0_21*_c0_4  # 2.10
    phi_dR = phi*(10*_c0_10 + _c0_19 - 3*_c0_21*_c0_8 + (3/4)*_c0_4/_c0_20)
    _c0_22 = R - 1
    _c0_23 = omega - 1
    _c0_24 = _c0_23*(omega*(-1137/125*_c0_15 + (5669/500)*(phi*phi*phi) + (133/50)*phi) + 1)
    R0 = R + _c0_22*_c0_24  # 2.21
    phi_dR0 = _c0_22*_c0_23*omega*phi*((17007/500)*_c0_15 - 2274/125*phi + 133/50) + phi_dR*(_c0_24 + 1)
    phi_dlnchi = -_c0_1/_c0_2 + 3*_c0_7*phi
    _c0_25 = 6*phi
    _c0_26 = _c0_5*phi
    _c0_27 = (1/(_c0_3*_c0_3*_c0_3*_c0_3))
    phi_dlnchi0 = phi*(_c0_12*_c0_25*_c0_5*omega + _c0_14*_c0_9 + 4*_c0_17*_c0_26 + 6*_c0_18*_c0_27 + _c0_9)/chi0
    _c0_28 = alpha + 1
    _c0_29 = 2*_c0_28*_c0_6
    _c0_30 = _c0_29*phi + 1
    pstar = _c0_30  # 3.15
    dpstar = _c0_30 + phi*(_c0_2*_c0_25*_c0_27*_c0_28 - _c0_26*_c0_28 + _c0_29)
    _c0_31 = 2 - phi
    _c0_32 = 3*_c0_15 - _c0_25 + 1
    phi_dmu0 = phi*(_c0_10*_c0_13 + 3*_c0_16*(-_c0_10 + 2*_c0_31*_c0_5*phi + _c0_31*_c0_9 - _c0_7) + 3*_c0_7*omega + _c0_7 - (omega*omega*omega)*(_c0_26*(_c0_25 - 6) + 3*_c0_27*_c0_32*phi + _c0_32*_c0_5 - 2*_c0_7))  # 5.3
    _c0_33 = numpy.sqrt(2)
    lambda_ = (1/12)*numpy.pi*R*_c0_33/(phi*numpy.sqrt(tex))  # 2.20
    _c0_34 = R**(-1.0)
    lambda0 = R0*_c0_34*lambda_*omega/mu  # 3.10b
    phi_dlnR = _c0_34*phi_dR
    phi_dlnlam = _c0_34*phi_dR - 1
    phi_dlnlam0 = -1 + phi_dR0/R0
    zeta = (2/3)*numpy.sqrt(numpy.pi)*_c0_28*_c0_33*chi*(1 - alpha)  # 2.17
    eps = (1/2)*zeta/lambda_  # 2.20.1
    _c0_35 = numpy.sqrt(3)
    z_theta = (3/2)*_c0_35*eps
    v_theta_guess = (2/3)*_c0_35*(numpy.cos((1/3)*numpy.arccos(numpy.minimum(1, z_theta))) + numpy.cosh((1/3)*numpy.arccosh(numpy.maximum(1, z_theta))) - 1)
    _h0_0 = -eps
    # u_theta: root of its residual (2.18); theta = (1+u)^-2 solves 2.18
    def _residual_u_theta(u_theta):
        _r1_0 = 3*u_theta**2
        return _h0_0 + _r1_0 + (u_theta*u_theta*u_theta) + 2*u_theta, _r1_0 + 6*u_theta + 2
    u_theta = _monotone_newton(_residual_u_theta, numpy.minimum(eps**(1/3), (1/2)*eps), guess=eps/(v_theta_guess*(v_theta_guess + 1)))
    theta = (1/((u_theta + 1)*(u_theta + 1)))  # 2.18
    _c1_0 = 1/numpy.sqrt(theta)
    gamma = _c1_0*lambda_
    _c1_1 = alpha0 - 1
    _c1_2 = -_c1_1
    one_m_alpha0 = _c1_2
    _c1_3 = u_theta + 2
    _c1_4 = _c1_3*u_theta
    tau0_m1_start = numpy.maximum(_c1_4, _c1_1/(M*_c1_2 + 2*M0))
    _c1_5 = mu + 1
    _c1_6 = alpha0 + 1
    _c1_7 = numpy.sqrt(numpy.pi)*M*_c1_6*chi0*(omega + 1)**2/numpy.sqrt(mu)
    _c1_8 = (1/3)*_c1_7
    P_start = _c1_8*numpy.sqrt(_c1_5 + tau0_m1_start)
    _c1_9 = -2*_c1_0*_c1_3*lambda0*u_theta
    _c1_10 = 2*_c1_0*lambda0
    _c1_11 = M0*_c1_6 + one_m_alpha0
    tau0_m1_guess1 = (-P_start*one_m_alpha0 - _c1_9)/(P_start*_c1_11 + _c1_10)
    _c1_12 = numpy.sqrt(_c1_5 + tau0_m1_guess1)
    _c1_13 = _c1_11*_c1_8
    tau0_m1_guess = (-_c1_12*_c1_8*one_m_alpha0 - _c1_9)/(_c1_10 + _c1_12*_c1_13)
    _h1_0 = -_c1_4
    _h1_1 = _c1_10
    _h1_2 = _c1_5
    _h1_3 = _c1_11
    _h1_4 = _c1_8
    _h1_5 = _c1_13
    _h1_6 = (1/6)*_c1_7
    # tau0_m1: root of its residual (2.29); tau0 - 1, tau0 = T0/T the temperature ratio
    def _residual_tau0_m1(tau0_m1):
        _r2_0 = numpy.sqrt(_h1_2 + tau0_m1)
        _r2_1 = _h1_3*tau0_m1 + one_m_alpha0
        return _h1_1*(_h1_0 + tau0_m1) + _h1_4*_r2_0*_r2_1, _h1_1 + _h1_5*_r2_0 + _h1_6*_r2_1/_r2_0
    tau0_m1 = _monotone_newton(_residual_tau0_m1, tau0_m1_start, guess=tau0_m1_guess)
    tau0 = tau0_m1 + 1  # 2.29
    _c2_0 = numpy.sqrt(theta)
    _c2_1 = _c2_0**(-1.0)
    gamma0 = _c2_1*lambda0
    _c2_2 = tau0**(-1.0)
    beta = _c2_2*mu  # 2.28
    _c2_3 = alpha0 + 1
    s0 = M0*_c2_2*_c2_3*tau0_m1 + one_m_alpha0
    _c2_4 = beta + 1
    _c2_5 = numpy.sqrt(numpy.pi)*chi0/numpy.sqrt(beta)
    zeta0 = (4/3)*M*_c2_3*numpy.sqrt(_c2_4)*_c2_5*s0*((1/2)*omega + 1/2)**2  # 2.25
    beta_dzeta0 = -1/6*_c2_5*(omega + 1)**2*(s0 - 2)*(2*beta*s0 - 4*beta - s0)/(_c2_4*numpy.sqrt(_c2_4))
    _c2_6 = (theta*theta*theta)
    _c2_7 = tau0*theta
    _c2_8 = (theta*theta*theta*theta*theta)
    _c2_9 = (theta*theta*theta*theta*theta*numpy.sqrt(theta))
    _c2_10 = 2*lambda0
    _c2_11 = (theta*theta*theta*theta)
    Delta_theta0 = -_c2_6*(_c2_7*lambda0 - _c2_7*lambda_ - 3*lambda0 + 3*lambda_*tau0)/(-_c2_10*_c2_8 + 3*_c2_11*lambda_ - _c2_8*lambda_ + _c2_9*beta_dzeta0 - _c2_9*zeta0)  # d4
    relax_A = lambda_*(theta - 3)/(theta*numpy.sqrt(theta))
    relax_C = _c2_1*(_c2_0*beta_dzeta0 - _c2_0*zeta0 - _c2_10)
    _c2_12 = (theta*theta*theta*numpy.sqrt(theta))
    _c2_13 = _c2_12*zeta0
    _c2_14 = _c2_10*_c2_6
    _c2_15 = theta**2
    _c2_16 = phi_dlnchi*zeta
    _c2_17 = 2*lambda_*phi_dlnlam
    _c2_18 = Delta_theta0*_c2_17
    _c2_19 = _c2_17*tau0
    phi_Delta_phi0 = -(Delta_theta0*_c2_16*(theta*theta*theta*theta*numpy.sqrt(theta)) + _c2_10*_c2_15*phi_dlnlam0 + _c2_11*_c2_18 + _c2_12*_c2_16*tau0 - _c2_13*phi_dlnchi0*tau0 - _c2_14*phi_dlnlam0*tau0 - _c2_15*_c2_19 - _c2_18*_c2_6 + _c2_19*_c2_6)/(_c2_12*beta_dzeta0 - _c2_13 - _c2_14)  # d5
    Phi_n = zeta*(-phi_dlnR + phi_dlnchi + 1)
    return {
        'chi': chi,
        'chi0': chi0,
        'R': R,
        'R0': R0,
        'theta': theta,
        'tau0': tau0,
        'gamma': gamma,
        'gamma0': gamma0,
        'relax_A': relax_A,
        'relax_C': relax_C,
        'zeta': zeta,
        'Phi': Phi_n,
        'Delta_theta0': Delta_theta0,
        'phi_Delta_phi0': phi_Delta_phi0,
        'phi_dmu0': phi_dmu0,
        'pstar': pstar,
        'xi': dpstar,
        'phi_dlnchi': phi_dlnchi,
        'phi_dlnchi0': phi_dlnchi0,
        'phi_dlnR': phi_dlnR,
        'phi_dlnlam': phi_dlnlam,
        'phi_dlnlam0': phi_dlnlam0,
    }
