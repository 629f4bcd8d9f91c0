# ----------------------------------------------------------------------------
# GENERATED FILE - DO NOT EDIT.
# Produced by sonine_gen.build (sonine_gen.engine.printers) from the scene "tracer_d3" with SymPy 1.14.0.
# Regenerate with `make`; CI fails when this file differs from a regeneration.
# ----------------------------------------------------------------------------

"""Tracer diffusion coefficients of a moderately dense granular suspension, d = 3.

First (``*_1``) and second (``*_2``) Sonine approximations of the reduced coefficients
D0*, D*, D^T*, D_U* (4.8-4.9), with the steady state theta = T/T_ex (2.18), tau0 = T0/T
(2.29), gamma* = lambda theta^(-1/2), gamma0* = lambda0 theta^(-1/2), zeta* (2.17),
zeta0* (2.27) and the collision frequencies nu1*..nu6* (Appendix C).  Closures 5.1-5.3,
2.10, 2.21-2.22.  Paper: ../shared/paper/000_2d0c5526e7e48afd.txt; corrections of its
misprints: docs/errata.md.

Inputs (``PARAMS``: name -> (low, high, doc); ``INTERVALS``: which ends are admitted):

* ``mu`` in (0.0, inf): mass ratio m0/m
* ``omega`` in (0.0, inf): diameter ratio sigma0/sigma
* ``alpha`` in (0.0, 1.0]: grain-grain coefficient of restitution
* ``alpha0`` in (0.0, 1.0]: tracer-grain coefficient of restitution
* ``phi`` in (0.0, 0.6): solid volume fraction (2.9)
* ``tex`` in (0.0, inf): reduced bath temperature T_ex* (2.20)

Outputs of :func:`evaluate` (``OUTPUTS``: key -> meaning; dict of float64 arrays):

* ``theta``: theta = T/T_ex, granular temperature over bath temperature (2.18)
* ``tau0``: tau0 = T0/T, tracer over granular temperature (2.29)
* ``gamma``: gamma* = lambda theta^(-1/2), reduced drag of the grains (2.20)
* ``gamma0``: gamma0* = lambda0 theta^(-1/2), reduced drag of the tracer (3.10b)
* ``zeta``: zeta*, reduced cooling rate of the grains (2.17)
* ``zeta0``: zeta0*, reduced cooling rate of the tracer (2.25, 2.27)
* ``nu1``: nu1*, reduced collision frequency (b3)
* ``nu2``: nu2*, reduced collision frequency (b4)
* ``nu3``: nu3*, reduced collision frequency (b5)
* ``nu4``: nu4*, reduced collision frequency (b11)
* ``nu5``: nu5*, reduced collision frequency (b12)
* ``nu6``: nu6*, reduced collision frequency (b13)
* ``D0_1``: D0*, reduced tracer diffusion coefficient (4.8), 1st Sonine
* ``D0_2``: D0*, reduced tracer diffusion coefficient (4.8), 2nd Sonine
* ``D_1``: D*, reduced mutual diffusion coefficient (4.8), 1st Sonine
* ``D_2``: D*, reduced mutual diffusion coefficient (4.8), 2nd Sonine
* ``DT_1``: D^T*, reduced thermal diffusion coefficient (4.8), 1st Sonine
* ``DT_2``: D^T*, reduced thermal diffusion coefficient (4.8), 2nd Sonine
* ``DU_1``: D_U*, reduced velocity diffusion coefficient (4.9), 1st Sonine
* ``DU_2``: D_U*, reduced velocity diffusion coefficient (4.9), 2nd Sonine
* ``relax_ratio``: C/A, relaxation rate of tau0 over that of theta; D^T*, D*, Lambda have a pole at 1 (docs/resonance.md)
* ``Phi``: Phi, the coupling of D* to D^T* (b21)
* ``detT_1``: nu1* + gamma0* - 2 gamma*/theta - zeta*/2, the first-Sonine D^T* rate (<= 0: D^T* in doubt)
* ``detT_2``: determinant of the 2x2 D^T* Sonine system (b15)
* ``det0_2``: determinant of the 2x2 D0*, D*, D_U* Sonine system (b18.1)
* ``decay_1``: tracer-mode decay rate per k^2 (6.7), 1st Sonine
* ``decay_2``: tracer-mode decay rate per k^2 (6.7), 2nd Sonine
* ``pstar``: p*, reduced pressure (3.15)
* ``xi``: xi = p* + phi dp*/dphi (Sec. VIII)
* ``Lambda_1``: Lambda at g* = 0, segregation factor Lambda = Lambda_k + g* Lambda_g_k (8.3), 1st Sonine
* ``Lambda_g_1``: dLambda/dg*, segregation factor Lambda = Lambda_k + g* Lambda_g_k (8.3), 1st Sonine
* ``Lambda_2``: Lambda at g* = 0, segregation factor Lambda = Lambda_k + g* Lambda_g_k (8.3), 2nd Sonine
* ``Lambda_g_2``: dLambda/dg*, segregation factor Lambda = Lambda_k + g* Lambda_g_k (8.3), 2nd Sonine
"""

import numpy

from ._runtime import _chunked, _monotone_newton, _prepare  # noqa: F401

SCENE = 'tracer_d3'
OPERATION_COUNT = 1140  # SymPy count_ops of the emitted steps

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
    'theta': 'theta = T/T_ex, granular temperature over bath temperature (2.18)',
    'tau0': 'tau0 = T0/T, tracer over granular temperature (2.29)',
    'gamma': 'gamma* = lambda theta^(-1/2), reduced drag of the grains (2.20)',
    'gamma0': 'gamma0* = lambda0 theta^(-1/2), reduced drag of the tracer (3.10b)',
    'zeta': 'zeta*, reduced cooling rate of the grains (2.17)',
    'zeta0': 'zeta0*, reduced cooling rate of the tracer (2.25, 2.27)',
    'nu1': 'nu1*, reduced collision frequency (b3)',
    'nu2': 'nu2*, reduced collision frequency (b4)',
    'nu3': 'nu3*, reduced collision frequency (b5)',
    'nu4': 'nu4*, reduced collision frequency (b11)',
    'nu5': 'nu5*, reduced collision frequency (b12)',
    'nu6': 'nu6*, reduced collision frequency (b13)',
    'D0_1': 'D0*, reduced tracer diffusion coefficient (4.8), 1st Sonine',
    'D0_2': 'D0*, reduced tracer diffusion coefficient (4.8), 2nd Sonine',
    'D_1': 'D*, reduced mutual diffusion coefficient (4.8), 1st Sonine',
    'D_2': 'D*, reduced mutual diffusion coefficient (4.8), 2nd Sonine',
    'DT_1': 'D^T*, reduced thermal diffusion coefficient (4.8), 1st Sonine',
    'DT_2': 'D^T*, reduced thermal diffusion coefficient (4.8), 2nd Sonine',
    'DU_1': 'D_U*, reduced velocity diffusion coefficient (4.9), 1st Sonine',
    'DU_2': 'D_U*, reduced velocity diffusion coefficient (4.9), 2nd Sonine',
    'relax_ratio': 'C/A, relaxation rate of tau0 over that of theta; D^T*, D*, Lambda have a pole at 1 (docs/resonance.md)',
    'Phi': 'Phi, the coupling of D* to D^T* (b21)',
    'detT_1': 'nu1* + gamma0* - 2 gamma*/theta - zeta*/2, the first-Sonine D^T* rate (<= 0: D^T* in doubt)',
    'detT_2': 'determinant of the 2x2 D^T* Sonine system (b15)',
    'det0_2': 'determinant of the 2x2 D0*, D*, D_U* Sonine system (b18.1)',
    'decay_1': 'tracer-mode decay rate per k^2 (6.7), 1st Sonine',
    'decay_2': 'tracer-mode decay rate per k^2 (6.7), 2nd Sonine',
    'pstar': 'p*, reduced pressure (3.15)',
    'xi': 'xi = p* + phi dp*/dphi (Sec. VIII)',
    'Lambda_1': 'Lambda at g* = 0, segregation factor Lambda = Lambda_k + g* Lambda_g_k (8.3), 1st Sonine',
    'Lambda_g_1': 'dLambda/dg*, segregation factor Lambda = Lambda_k + g* Lambda_g_k (8.3), 1st Sonine',
    'Lambda_2': 'Lambda at g* = 0, segregation factor Lambda = Lambda_k + g* Lambda_g_k (8.3), 2nd Sonine',
    'Lambda_g_2': 'dLambda/dg*, segregation factor Lambda = Lambda_k + g* Lambda_g_k (8.3), 2nd Sonine',
}
OUTPUT_KEYS = tuple(OUTPUTS)


def evaluate(mu, omega, alpha, alpha0, phi, tex):
    """All outputs of the scene 'tracer_d3' at the given parameters (numpy broadcasting).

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
    _c2_4 = M0*_c2_3
    s0 = _c2_2*_c2_4*tau0_m1 + one_m_alpha0
    _c2_5 = beta + 1
    _c2_6 = numpy.sqrt(_c2_5)
    _c2_7 = numpy.sqrt(numpy.pi)
    _c2_8 = _c2_7*chi0
    _c2_9 = _c2_8/numpy.sqrt(beta)
    _c2_10 = (1/2)*omega + 1/2
    _c2_11 = _c2_10**2*_c2_3
    _c2_12 = M*_c2_11
    _c2_13 = _c2_12*_c2_9
    _c2_14 = (4/3)*_c2_13*_c2_6
    zeta0 = _c2_14*s0  # 2.25
    _c2_15 = (1/(_c2_5*numpy.sqrt(_c2_5)))
    _c2_16 = _c2_15*_c2_9
    beta_dzeta0 = -1/6*_c2_16*(omega + 1)**2*(s0 - 2)*(2*beta*s0 - 4*beta - s0)
    nu1 = _c2_14  # b3
    _c2_17 = _c2_6**(-1.0)
    _c2_18 = (2/3)*_c2_17
    nu2 = _c2_13*_c2_18  # b4
    _c2_19 = M**2
    _c2_20 = M0**(-1.0)
    _c2_21 = _c2_19*_c2_20
    _c2_22 = _c2_11*_c2_21*_c2_8*(beta*beta*numpy.sqrt(beta))
    nu3 = -_c2_18*_c2_22  # b5
    _c2_23 = beta*s0
    _c2_24 = beta**2
    _c2_25 = s0**2
    nu4 = (2/15)*_c2_12*_c2_16*(33*_c2_23 + 30*_c2_24 + 12*_c2_25 + 16*beta - 6*s0 + 13)  # b11
    nu5 = (4/15)*_c2_13*_c2_17*(5*_c2_23 + 4*_c2_25 - 2*s0 + 1)  # b12
    nu6 = -2/5*_c2_15*_c2_22*(1 - s0)*(9 - 4*s0)  # b13
    _c2_26 = (theta*theta*theta)
    _c2_27 = tau0*theta
    _c2_28 = (theta*theta*theta*theta*theta)
    _c2_29 = (theta*theta*theta*theta*theta*numpy.sqrt(theta))
    _c2_30 = 2*lambda0
    _c2_31 = (theta*theta*theta*theta)
    Delta_theta0 = -_c2_26*(_c2_27*lambda0 - _c2_27*lambda_ - 3*lambda0 + 3*lambda_*tau0)/(-_c2_28*_c2_30 - _c2_28*lambda_ + _c2_29*beta_dzeta0 - _c2_29*zeta0 + 3*_c2_31*lambda_)  # d4
    relax_A = lambda_*(theta - 3)/(theta*numpy.sqrt(theta))
    relax_C = _c2_1*(_c2_0*beta_dzeta0 - _c2_0*zeta0 - _c2_30)
    relax_ratio = relax_C/relax_A
    _c2_32 = (theta*theta*theta*numpy.sqrt(theta))
    _c2_33 = _c2_32*zeta0
    _c2_34 = _c2_26*_c2_30
    _c2_35 = theta**2
    _c2_36 = phi_dlnchi*zeta
    _c2_37 = 2*lambda_*phi_dlnlam
    _c2_38 = Delta_theta0*_c2_37
    _c2_39 = _c2_37*tau0
    phi_Delta_phi0 = -(Delta_theta0*_c2_36*(theta*theta*theta*theta*numpy.sqrt(theta)) - _c2_26*_c2_38 + _c2_26*_c2_39 + _c2_30*_c2_35*phi_dlnlam0 + _c2_31*_c2_38 + _c2_32*_c2_36*tau0 - _c2_33*phi_dlnchi0*tau0 - _c2_34*phi_dlnlam0*tau0 - _c2_35*_c2_39)/(_c2_32*beta_dzeta0 - _c2_33 - _c2_34)  # d5
    _c2_40 = numpy.sqrt(2)
    _c2_41 = alpha + 1
    nu_kappa = (8/15)*_c2_40*_c2_41*_c2_7*chi*(49/16 - 33/16*alpha)  # a7
    _c2_42 = chi*phi
    a_star = ((3/5)*_c2_41**2*_c2_42*(2*alpha - 1) + 1)/(gamma + nu_kappa - 3/2*zeta)  # a5
    Phi_n = zeta*(-phi_dlnR + phi_dlnchi + 1)
    c_star = (Phi_n*a_star + (6/5)*_c2_41*_c2_42*alpha*(alpha - 1)*((1/2)*phi_dlnchi + 1))/(3*gamma + nu_kappa)  # a6
    L11 = gamma0 + nu1
    _c2_43 = tau0**2
    L12 = _c2_43*nu2
    _c2_44 = 2/theta
    _c2_45 = (1/(M0*M0))
    _c2_46 = _c2_19*_c2_24*_c2_45
    L21 = _c2_2*_c2_44*_c2_46*gamma0*(_c2_27 - 1) + nu5/_c2_43  # b15
    L22 = 3*gamma0 + nu4
    shift_T = _c2_44*gamma + (1/2)*zeta
    _c2_47 = (_c2_10*_c2_10*_c2_10)*chi0*phi
    _c2_48 = beta**(-1.0)
    _c2_49 = M*beta
    _c2_50 = Delta_theta0*_c2_49*theta - M + 1
    X1 = 4*_c2_4*_c2_47 - mu*pstar + _c2_48*_c2_50/M  # b16
    _c2_51 = 2*M
    _c2_52 = _c2_51*alpha0
    X2 = (12/5)*(M*M*M)*_c2_20*_c2_24*_c2_3**2*_c2_47*(_c2_51*beta + _c2_51 + _c2_52*beta + _c2_52 - 3) + _c2_45*_c2_49*_c2_50  # b17
    _c2_53 = mu**(-1.0)
    gamma0_m_gamma = _c2_53*gamma*(R*(-mu + omega) + omega*(R - 1)*(omega - 1)*(omega*((5669/500)*(phi*phi*phi) - 1137/125*phi**2 + (133/50)*phi) + 1))/R  # 3.9
    _c2_54 = L11 - shift_T
    DT_1 = X1/_c2_54  # 4.11
    _c2_55 = L12*L21
    _c2_56 = L11*L22 - L11*shift_T - L22*shift_T - _c2_55 + shift_T**2
    _c2_57 = _c2_56**(-1.0)
    _c2_58 = _c2_43*nu3
    _c2_59 = _c2_58*a_star
    DT_2 = _c2_57*(-L12*X2 + L12*a_star*nu6 + L22*X1 - L22*_c2_59 - X1*shift_T + _c2_43*a_star*nu3*shift_T)  # b18
    _c2_60 = a_star*nu6
    a0_2 = _c2_57*(L11*X2 - L11*_c2_60 - L21*X1 + L21*_c2_59 - X2*shift_T + _c2_60*shift_T)  # b22.3
    _c2_61 = L11**(-1.0)
    D0_1 = _c2_61*tau0  # 4.12
    _c2_62 = L11*L22 - _c2_55
    _c2_63 = _c2_62**(-1.0)
    _c2_64 = L22*_c2_63
    D0_2 = _c2_64*tau0  # b20
    DU_1 = _c2_61*gamma0_m_gamma  # 4.14
    DU_2 = _c2_64*gamma0_m_gamma  # b25
    _c2_65 = (1/2)*_c2_4*_c2_48*_c2_5*phi_dmu0 - dpstar*mu + phi_Delta_phi0
    Y1_1 = DT_1*Phi_n + _c2_65  # b21
    Y1_2 = DT_2*Phi_n + _c2_65  # b22.1
    _c2_66 = M*alpha0
    _c2_67 = M + _c2_49 + _c2_66*beta + _c2_66
    Y2_2 = Phi_n*a0_2 + (3/10)*_c2_21*_c2_3*beta*phi_dmu0*(_c2_67 - 2)*(_c2_67 - 1) + _c2_46*phi_Delta_phi0  # b22.2
    D_1 = Y1_1*_c2_61  # 4.13
    D_2 = _c2_63*(-L12*Y2_2 + L12*c_star*nu6 + L22*Y1_2 - L22*_c2_58*c_star)  # b22
    detT_1 = _c2_54
    detT_2 = _c2_56
    det0_2 = _c2_62
    _c2_68 = (1/4)*_c2_40*_c2_53
    decay_1 = D0_1*_c2_68  # 6.7
    decay_2 = D0_2*_c2_68  # 6.7
    _c2_69 = D0_1 + D_1
    _c2_70 = dpstar**(-1.0)
    _c2_71 = _c2_70/D0_1
    Lambda_1 = _c2_71*(DT_1*dpstar - _c2_69*pstar)  # 8.3
    Lambda_g_1 = -_c2_69*_c2_71  # 8.3
    _c2_72 = D0_2 + D_2
    _c2_73 = _c2_70/D0_2
    Lambda_2 = _c2_73*(DT_2*dpstar - _c2_72*pstar)  # 8.3
    Lambda_g_2 = -_c2_72*_c2_73  # 8.3
    return {
        'theta': theta,
        'tau0': tau0,
        'gamma': gamma,
        'gamma0': gamma0,
        'zeta': zeta,
        'zeta0': zeta0,
        'nu1': nu1,
        'nu2': nu2,
        'nu3': nu3,
        'nu4': nu4,
        'nu5': nu5,
        'nu6': nu6,
        'D0_1': D0_1,
        'D0_2': D0_2,
        'D_1': D_1,
        'D_2': D_2,
        'DT_1': DT_1,
        'DT_2': DT_2,
        'DU_1': DU_1,
        'DU_2': DU_2,
        'relax_ratio': relax_ratio,
        'Phi': Phi_n,
        'detT_1': detT_1,
        'detT_2': detT_2,
        'det0_2': det0_2,
        'decay_1': decay_1,
        'decay_2': decay_2,
        'pstar': pstar,
        'xi': dpstar,
        'Lambda_1': Lambda_1,
        'Lambda_g_1': Lambda_g_1,
        'Lambda_2': Lambda_2,
        'Lambda_g_2': Lambda_g_2,
    }
