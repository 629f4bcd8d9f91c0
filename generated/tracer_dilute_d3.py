# ----------------------------------------------------------------------------
# GENERATED FILE - DO NOT EDIT.
# Produced by sonine_gen.build (sonine_gen.engine.printers) from the scene "tracer_dilute_d3" with SymPy 1.14.0.
# Regenerate with `make`; CI fails when this file differs from a regeneration.
# ----------------------------------------------------------------------------

"""Dilute limit (phi -> 0 at fixed lambda) of the tracer diffusion coefficients, d = 3.

Same outputs as the general scene.  Input ``lam`` is lambda of 2.20; then
gamma* = lam theta^(-1/2) and gamma0* = (omega/mu) lam theta^(-1/2) (3.10b with
R0/R -> 1), chi = chi0 = 1, p* = 1.  Terms proportional to phi vanish except
phi*Delta_phi0, which stays finite because phi dln(lambda)/dphi -> -1.

Inputs (``PARAMS``: name -> (low, high, doc); ``INTERVALS``: which ends are admitted):

* ``mu`` in (0.0, inf): mass ratio m0/m
* ``omega`` in (0.0, inf): diameter ratio sigma0/sigma
* ``alpha`` in (0.0, 1.0]: grain-grain coefficient of restitution
* ``alpha0`` in (0.0, 1.0]: tracer-grain coefficient of restitution
* ``lam`` in (0.0, inf): lambda of 2.20, the reduced drag at theta = 1 (gamma* = lambda theta^(-1/2))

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

SCENE = 'tracer_dilute_d3'
OPERATION_COUNT = 674  # SymPy count_ops of the emitted steps

#: input name -> (low, high, meaning)
PARAMS = {
    'mu': (0.0, float('inf'), 'mass ratio m0/m'),
    'omega': (0.0, float('inf'), 'diameter ratio sigma0/sigma'),
    'alpha': (0.0, 1.0, 'grain-grain coefficient of restitution'),
    'alpha0': (0.0, 1.0, 'tracer-grain coefficient of restitution'),
    'lam': (0.0, float('inf'), 'lambda of 2.20, the reduced drag at theta = 1 (gamma* = lambda theta^(-1/2))'),
}
#: input name -> valid interval; a round bracket excludes that end
INTERVALS = {'mu': '(0.0, inf)', 'omega': '(0.0, inf)', 'alpha': '(0.0, 1.0]', 'alpha0': '(0.0, 1.0]', 'lam': '(0.0, inf)'}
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


def evaluate(mu, omega, alpha, alpha0, lam):
    """All outputs of the scene 'tracer_dilute_d3' at the given parameters (numpy broadcasting).

    Raises ValueError naming the parameter when an input is outside its valid range,
    is NaN, or when the shapes do not broadcast.  Evaluated in cache-sized blocks
    (``_runtime.CHUNK`` points).
    """
    _args, _shape = _prepare(PARAMS, INTERVALS, {'mu': mu, 'omega': omega, 'alpha': alpha, 'alpha0': alpha0, 'lam': lam})
    return _chunked(_block, [_args[a] for a in ('mu', 'omega', 'alpha', 'alpha0', 'lam')], _shape, OUTPUT_KEYS)


def _block(mu, omega, alpha, alpha0, lam):
    """The formulas of the scene on 1-d arrays of valid inputs (one block of :func:`evaluate`)."""
    _c0_0 = (mu + 1)**(-1.0)
    M = _c0_0
    M0 = _c0_0*mu
    lambda0 = lam*omega/mu  # 3.10b
    zeta = (2/3)*numpy.sqrt(2)*numpy.sqrt(numpy.pi)*(1 - alpha)*(alpha + 1)  # 2.17
    eps = (1/2)*zeta/lam  # 2.20.1
    _c0_1 = numpy.sqrt(3)
    z_theta = (3/2)*_c0_1*eps
    v_theta_guess = (2/3)*_c0_1*(numpy.cos((1/3)*numpy.arccos(numpy.minimum(1, z_theta))) + numpy.cosh((1/3)*numpy.arccosh(numpy.maximum(1, z_theta))) - 1)
    _h0_0 = -eps
    # u_theta: root of its residual (2.18); theta = (1+u)^-2 solves 2.18
    def _residual_u_theta(u_theta):
        _r1_0 = 3*u_theta**2
        return _h0_0 + _r1_0 + (u_theta*u_theta*u_theta) + 2*u_theta, _r1_0 + 6*u_theta + 2
    u_theta = _monotone_newton(_residual_u_theta, numpy.minimum(eps**(1/3), (1/2)*eps), guess=eps/(v_theta_guess*(v_theta_guess + 1)))
    theta = (1/((u_theta + 1)*(u_theta + 1)))  # 2.18
    _c1_0 = 1/numpy.sqrt(theta)
    gamma = _c1_0*lam
    _c1_1 = alpha0 - 1
    _c1_2 = -_c1_1
    one_m_alpha0 = _c1_2
    _c1_3 = u_theta + 2
    _c1_4 = _c1_3*u_theta
    tau0_m1_start = numpy.maximum(_c1_4, _c1_1/(M*_c1_2 + 2*M0))
    _c1_5 = mu + 1
    _c1_6 = alpha0 + 1
    _c1_7 = numpy.sqrt(numpy.pi)*M*_c1_6*(omega + 1)**2/numpy.sqrt(mu)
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
    _c2_5 = numpy.sqrt(_c2_4)
    _c2_6 = numpy.sqrt(numpy.pi)
    _c2_7 = _c2_6/numpy.sqrt(beta)
    _c2_8 = _c2_3*((1/2)*omega + 1/2)**2
    _c2_9 = M*_c2_8
    _c2_10 = _c2_7*_c2_9
    _c2_11 = (4/3)*_c2_10*_c2_5
    zeta0 = _c2_11*s0  # 2.25
    _c2_12 = (1/(_c2_4*numpy.sqrt(_c2_4)))
    _c2_13 = _c2_12*_c2_7
    beta_dzeta0 = -1/6*_c2_13*(omega + 1)**2*(s0 - 2)*(2*beta*s0 - 4*beta - s0)
    nu1 = _c2_11  # b3
    _c2_14 = _c2_5**(-1.0)
    _c2_15 = (2/3)*_c2_14
    nu2 = _c2_10*_c2_15  # b4
    _c2_16 = M**2
    _c2_17 = _c2_16*_c2_6*_c2_8*(beta*beta*numpy.sqrt(beta))/M0
    nu3 = -_c2_15*_c2_17  # b5
    _c2_18 = beta*s0
    _c2_19 = beta**2
    _c2_20 = s0**2
    nu4 = (2/15)*_c2_13*_c2_9*(33*_c2_18 + 30*_c2_19 + 12*_c2_20 + 16*beta - 6*s0 + 13)  # b11
    nu5 = (4/15)*_c2_10*_c2_14*(5*_c2_18 + 4*_c2_20 - 2*s0 + 1)  # b12
    nu6 = -2/5*_c2_12*_c2_17*(1 - s0)*(9 - 4*s0)  # b13
    _c2_21 = (theta*theta*theta)
    _c2_22 = tau0*theta
    _c2_23 = (theta*theta*theta*theta*theta)
    _c2_24 = (theta*theta*theta*theta*theta*numpy.sqrt(theta))
    _c2_25 = (theta*theta*theta*theta)
    _c2_26 = 2*lambda0
    Delta_theta0 = -_c2_21*(-_c2_22*lam + 3*lam*tau0 + lambda0*tau0*theta - 3*lambda0)/(-_c2_23*_c2_26 - _c2_23*lam + _c2_24*beta_dzeta0 - _c2_24*zeta0 + 3*_c2_25*lam)  # d4
    relax_A = lam*(theta - 3)/(theta*numpy.sqrt(theta))
    relax_C = _c2_1*(_c2_0*beta_dzeta0 - _c2_0*zeta0 - _c2_26)
    relax_ratio = relax_C/relax_A
    _c2_27 = (theta*theta*theta*numpy.sqrt(theta))
    _c2_28 = theta**2
    _c2_29 = 2*lam
    phi_Delta_phi0 = -(2*Delta_theta0*_c2_21*lam - Delta_theta0*_c2_25*_c2_29 - _c2_21*_c2_29*tau0 + 2*_c2_21*lambda0*tau0 - _c2_26*_c2_28 + 2*_c2_28*lam*tau0)/(-_c2_21*_c2_26 + _c2_27*beta_dzeta0 - _c2_27*zeta0)  # d5
    _c2_30 = numpy.sqrt(2)
    nu_kappa = (8/15)*_c2_30*_c2_6*(49/16 - 33/16*alpha)*(alpha + 1)  # a7
    a_star = (gamma + nu_kappa - 3/2*zeta)**(-1.0)  # a5
    c_star = a_star*zeta/(3*gamma + nu_kappa)  # a6
    L11 = gamma0 + nu1
    _c2_31 = tau0**2
    L12 = _c2_31*nu2
    _c2_32 = 2/theta
    _c2_33 = (1/(M0*M0))
    _c2_34 = _c2_16*_c2_19*_c2_33
    L21 = _c2_2*_c2_32*_c2_34*gamma0*(_c2_22 - 1) + nu5/_c2_31  # b15
    L22 = 3*gamma0 + nu4
    shift_T = _c2_32*gamma + (1/2)*zeta
    _c2_35 = M*beta
    _c2_36 = Delta_theta0*_c2_35*theta - M + 1
    X1 = -mu + _c2_36/(M*beta)  # b16
    X2 = _c2_33*_c2_35*_c2_36  # b17
    _c2_37 = mu**(-1.0)
    gamma0_m_gamma = _c2_37*gamma*(-mu + omega)  # 3.9
    _c2_38 = L11 - shift_T
    DT_1 = X1/_c2_38  # 4.11
    _c2_39 = L12*L21
    _c2_40 = L11*L22 - L11*shift_T - L22*shift_T - _c2_39 + shift_T**2
    _c2_41 = _c2_40**(-1.0)
    _c2_42 = _c2_31*nu3
    _c2_43 = _c2_42*a_star
    DT_2 = _c2_41*(-L12*X2 + L12*a_star*nu6 + L22*X1 - L22*_c2_43 - X1*shift_T + _c2_31*a_star*nu3*shift_T)  # b18
    _c2_44 = a_star*nu6
    a0_2 = _c2_41*(L11*X2 - L11*_c2_44 - L21*X1 + L21*_c2_43 - X2*shift_T + _c2_44*shift_T)  # b22.3
    _c2_45 = L11**(-1.0)
    D0_1 = _c2_45*tau0  # 4.12
    _c2_46 = L11*L22 - _c2_39
    _c2_47 = _c2_46**(-1.0)
    _c2_48 = L22*_c2_47
    D0_2 = _c2_48*tau0  # b20
    DU_1 = _c2_45*gamma0_m_gamma  # 4.14
    DU_2 = _c2_48*gamma0_m_gamma  # b25
    _c2_49 = -mu + phi_Delta_phi0
    Y1_1 = DT_1*zeta + _c2_49  # b21
    Y1_2 = DT_2*zeta + _c2_49  # b22.1
    Y2_2 = _c2_34*phi_Delta_phi0 + a0_2*zeta  # b22.2
    D_1 = Y1_1*_c2_45  # 4.13
    D_2 = _c2_47*(-L12*Y2_2 + L12*c_star*nu6 + L22*Y1_2 - L22*_c2_42*c_star)  # b22
    detT_1 = _c2_38
    detT_2 = _c2_40
    det0_2 = _c2_46
    _c2_50 = (1/4)*_c2_30*_c2_37
    decay_1 = D0_1*_c2_50  # 6.7
    decay_2 = D0_2*_c2_50  # 6.7
    _c2_51 = D0_1**(-1.0)
    _c2_52 = D0_1 + D_1
    Lambda_1 = _c2_51*(DT_1 - _c2_52)  # 8.3
    Lambda_g_1 = -_c2_51*_c2_52  # 8.3
    _c2_53 = D0_2**(-1.0)
    _c2_54 = D0_2 + D_2
    Lambda_2 = _c2_53*(DT_2 - _c2_54)  # 8.3
    Lambda_g_2 = -_c2_53*_c2_54  # 8.3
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
        'Phi': zeta,
        'detT_1': detT_1,
        'detT_2': detT_2,
        'det0_2': det0_2,
        'decay_1': decay_1,
        'decay_2': decay_2,
        'pstar': 1,
        'xi': 1,
        'Lambda_1': Lambda_1,
        'Lambda_g_1': Lambda_g_1,
        'Lambda_2': Lambda_2,
        'Lambda_g_2': Lambda_g_2,
    }
