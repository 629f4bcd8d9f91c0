# ----------------------------------------------------------------------------
# GENERATED FILE - DO NOT EDIT.
# Produced by sonine_gen.build (sonine_gen.engine.printers) from the scene "limits_equivalent_d3" with SymPy 1.14.0.
# Regenerate with `make`; CI fails when this file differs from a regeneration.
# ----------------------------------------------------------------------------

"""Mechanically equivalent tracer at finite density (mu = omega = 1, alpha0 = alpha), d = 3:
tau0 = 1; D^T* = D_U* = 0 and D0* = -D* (4.15, Sec. VIII A).

Inputs (``PARAMS``: name -> (low, high, doc); ``INTERVALS``: which ends are admitted):

* ``alpha`` in (0.0, 1.0]: grain-grain coefficient of restitution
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

SCENE = 'limits_equivalent_d3'
OPERATION_COUNT = 442  # SymPy count_ops of the emitted steps

#: input name -> (low, high, meaning)
PARAMS = {
    'alpha': (0.0, 1.0, 'grain-grain coefficient of restitution'),
    'phi': (0.0, 0.6, 'solid volume fraction (2.9)'),
    'tex': (0.0, float('inf'), 'reduced bath temperature T_ex* (2.20)'),
}
#: input name -> valid interval; a round bracket excludes that end
INTERVALS = {'alpha': '(0.0, 1.0]', 'phi': '(0.0, 0.6)', 'tex': '(0.0, inf)'}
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


def evaluate(alpha, phi, tex):
    """All outputs of the scene 'limits_equivalent_d3' at the given parameters (numpy broadcasting).

    Raises ValueError naming the parameter when an input is outside its valid range,
    is NaN, or when the shapes do not broadcast.  Evaluated in cache-sized blocks
    (``_runtime.CHUNK`` points).
    """
    _args, _shape = _prepare(PARAMS, INTERVALS, {'alpha': alpha, 'phi': phi, 'tex': tex})
    return _chunked(_block, [_args[a] for a in ('alpha', 'phi', 'tex')], _shape, OUTPUT_KEYS)


def _block(alpha, phi, tex):
    """The formulas of the scene on 1-d arrays of valid inputs (one block of :func:`evaluate`)."""
    _c0_0 = phi - 2
    _c0_1 = phi - 1
    _c0_2 = (_c0_1*_c0_1*_c0_1)
    _c0_3 = _c0_2**(-1.0)
    chi = (1/2)*_c0_0*_c0_3  # 5.1
    _c0_4 = _c0_1**(-1.0)
    _c0_5 = (_c0_1*_c0_1*_c0_1*_c0_1)
    _c0_6 = numpy.sqrt(phi)
    _c0_7 = 3*_c0_6 + 2
    R = (1/2)*_c0_4*(-_c0_5*_c0_7 - 20*phi)  # 2.10
    _c0_8 = _c0_1**2
    phi_dR = (1/4)*_c0_3*_c0_6*(-3*(_c0_1*_c0_1*_c0_1*_c0_1*_c0_1*_c0_1) - 6*(_c0_1*_c0_1*_c0_1*_c0_1*_c0_1)*_c0_6*_c0_7 + 40*_c0_1*(phi*numpy.sqrt(phi)) - 40*_c0_6*_c0_8)
    _c0_9 = 2*phi
    phi_dlnchi = _c0_4*phi*(5 - _c0_9)/_c0_0
    _c0_10 = alpha + 1
    _c0_11 = _c0_0*phi
    _c0_12 = _c0_10*_c0_11
    pstar = _c0_3*(_c0_12 + _c0_2)  # 3.15
    dpstar = (_c0_1*_c0_12 + _c0_10*phi*(-3*_c0_11 + 2*_c0_8) + _c0_5)/_c0_5
    phi_dmu0 = _c0_9*(4 - phi)/((phi*phi*phi*phi) - 4*(phi*phi*phi) + 6*phi**2 - 4*phi + 1)  # 5.3
    _c0_13 = numpy.sqrt(2)
    lambda_ = (1/12)*numpy.pi*R*_c0_13/(phi*numpy.sqrt(tex))  # 2.20
    phi_dlnR = phi_dR/R
    zeta = (2/3)*numpy.sqrt(numpy.pi)*_c0_13*chi*(1 - alpha**2)  # 2.17
    eps = (1/2)*zeta/lambda_  # 2.20.1
    _c0_14 = numpy.sqrt(3)
    z_theta = (3/2)*_c0_14*eps
    v_theta_guess = (2/3)*_c0_14*(numpy.cos((1/3)*numpy.arccos(numpy.minimum(1, z_theta))) + numpy.cosh((1/3)*numpy.arccosh(numpy.maximum(1, z_theta))) - 1)
    _h0_0 = -eps
    # u_theta: root of its residual (2.18); theta = (1+u)^-2 solves 2.18
    def _residual_u_theta(u_theta):
        _r1_0 = 3*u_theta**2
        return _h0_0 + _r1_0 + (u_theta*u_theta*u_theta) + 2*u_theta, _r1_0 + 6*u_theta + 2
    u_theta = _monotone_newton(_residual_u_theta, numpy.minimum(eps**(1/3), (1/2)*eps), guess=eps/(v_theta_guess*(v_theta_guess + 1)))
    theta = (1/((u_theta + 1)*(u_theta + 1)))  # 2.18
    _c1_0 = lambda_/numpy.sqrt(theta)
    gamma = _c1_0
    _c1_1 = alpha - 1
    one_m_alpha0 = -_c1_1
    _c1_2 = numpy.sqrt(2)
    _c1_3 = numpy.sqrt(numpy.pi)*_c1_2
    beta_dzeta0 = -1/6*_c1_3*chi*(one_m_alpha0 - 4)*(one_m_alpha0 - 2)
    _c1_4 = alpha + 1
    _c1_5 = _c1_4*chi
    _c1_6 = _c1_3*_c1_5
    nu1 = (2/3)*_c1_6  # b3
    _c1_7 = (1/6)*_c1_6
    nu2 = _c1_7  # b4
    nu3 = -_c1_7  # b5
    _c1_8 = one_m_alpha0**2
    nu4 = (1/60)*_c1_6*(12*_c1_8 + 27*one_m_alpha0 + 59)  # b11
    nu5 = (1/15)*_c1_6*(4*_c1_8 + 3*one_m_alpha0 + 1)  # b12
    nu6 = -1/20*_c1_6*(one_m_alpha0 - 1)*(4*one_m_alpha0 - 9)  # b13
    relax_A = lambda_*(theta - 3)/(theta*numpy.sqrt(theta))
    relax_C = -2*_c1_0 + beta_dzeta0 - zeta
    relax_ratio = relax_C/relax_A
    nu_kappa = -1/30*_c1_6*(33*alpha - 49)  # a7
    _c1_9 = 2*gamma
    _c1_10 = _c1_4**2*chi*phi*(2*alpha - 1)
    a_star = (2/5)*(3*_c1_10 + 5)/(_c1_9 + 2*nu_kappa - 3*zeta)  # a5
    Phi_n = zeta*(-phi_dlnR + phi_dlnchi + 1)
    _c1_11 = 3*gamma
    _c1_12 = _c1_1*alpha
    c_star = (Phi_n*a_star + (3/5)*_c1_12*_c1_5*phi*(phi_dlnchi + 2))/(_c1_11 + nu_kappa)  # a6
    L11 = gamma + nu1
    _c1_13 = _c1_9/theta
    L21 = -_c1_13 + _c1_9 + nu5  # b15
    L22 = _c1_11 + nu4
    shift_T = _c1_13 + (1/2)*zeta
    X2 = (3/5)*_c1_10 + 1  # b17
    _c1_14 = a_star*nu3
    _c1_15 = a_star*nu6
    _c1_16 = L21*nu2
    _c1_17 = L11*L22
    _c1_18 = L11*shift_T + L22*shift_T + _c1_16 - _c1_17 - shift_T**2
    _c1_19 = _c1_18**(-1.0)
    DT_2 = _c1_19*(L22*_c1_14 + X2*nu2 - _c1_14*shift_T - _c1_15*nu2)  # b18
    a0_2 = _c1_19*(-L11*X2 + L11*a_star*nu6 - L21*_c1_14 + X2*shift_T - _c1_15*shift_T)  # b22.3
    _c1_20 = L11**(-1.0)
    D0_1 = _c1_20  # 4.12
    _c1_21 = -_c1_16 + _c1_17
    _c1_22 = _c1_21**(-1.0)
    D0_2 = L22*_c1_22  # b20
    Y1_1 = (1/2)*_c1_4*phi_dmu0 - dpstar  # b21
    _c1_23 = _c1_4*phi_dmu0
    Y1_2 = DT_2*Phi_n + (1/2)*_c1_23 - dpstar  # b22.1
    Y2_2 = Phi_n*a0_2 + (3/20)*_c1_12*_c1_23  # b22.2
    D_1 = Y1_1*_c1_20  # 4.13
    D_2 = _c1_22*(L22*Y1_2 - L22*c_star*nu3 - Y2_2*nu2 + c_star*nu2*nu6)  # b22
    detT_1 = L11 - shift_T
    detT_2 = -_c1_18
    det0_2 = _c1_21
    _c1_24 = (1/4)*_c1_2
    decay_1 = D0_1*_c1_24  # 6.7
    decay_2 = D0_2*_c1_24  # 6.7
    _c1_25 = D0_2 + D_2
    _c1_26 = 1/(D0_2*dpstar)
    Lambda_2 = _c1_26*(DT_2*dpstar - _c1_25*pstar)  # 8.3
    Lambda_g_2 = -_c1_25*_c1_26  # 8.3
    return {
        'theta': theta,
        'tau0': 1,
        'gamma': gamma,
        'gamma0': gamma,
        'zeta': zeta,
        'zeta0': zeta,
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
        'DT_1': 0,
        'DT_2': DT_2,
        'DU_1': 0,
        'DU_2': 0,
        'relax_ratio': relax_ratio,
        'Phi': Phi_n,
        'detT_1': detT_1,
        'detT_2': detT_2,
        'det0_2': det0_2,
        'decay_1': decay_1,
        'decay_2': decay_2,
        'pstar': pstar,
        'xi': dpstar,
        'Lambda_1': 0,
        'Lambda_g_1': 0,
        'Lambda_2': Lambda_2,
        'Lambda_g_2': Lambda_g_2,
    }
