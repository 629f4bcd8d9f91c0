# ----------------------------------------------------------------------------
# GENERATED FILE - DO NOT EDIT.
# Produced by sonine_gen.build (sonine_gen.engine.printers) from the scene "limits_dilute_equivalent_d3" with SymPy 1.14.0.
# Regenerate with `make`; CI fails when this file differs from a regeneration.
# ----------------------------------------------------------------------------

"""Dilute limit for a mechanically equivalent tracer (mu = omega = 1, alpha0 = alpha), d = 3:
tau0 = 1, gamma0* = gamma*; 4.16 and 4.17 in closed form.

Inputs (``PARAMS``: name -> (low, high, doc); ``INTERVALS``: which ends are admitted):

* ``alpha`` in (0.0, 1.0]: grain-grain coefficient of restitution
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

SCENE = 'limits_dilute_equivalent_d3'
OPERATION_COUNT = 260  # SymPy count_ops of the emitted steps

#: input name -> (low, high, meaning)
PARAMS = {
    'alpha': (0.0, 1.0, 'grain-grain coefficient of restitution'),
    'lam': (0.0, float('inf'), 'lambda of 2.20, the reduced drag at theta = 1 (gamma* = lambda theta^(-1/2))'),
}
#: input name -> valid interval; a round bracket excludes that end
INTERVALS = {'alpha': '(0.0, 1.0]', 'lam': '(0.0, inf)'}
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


def evaluate(alpha, lam):
    """All outputs of the scene 'limits_dilute_equivalent_d3' at the given parameters (numpy broadcasting).

    Raises ValueError naming the parameter when an input is outside its valid range,
    is NaN, or when the shapes do not broadcast.  Evaluated in cache-sized blocks
    (``_runtime.CHUNK`` points).
    """
    _args, _shape = _prepare(PARAMS, INTERVALS, {'alpha': alpha, 'lam': lam})
    return _chunked(_block, [_args[a] for a in ('alpha', 'lam')], _shape, OUTPUT_KEYS)


def _block(alpha, lam):
    """The formulas of the scene on 1-d arrays of valid inputs (one block of :func:`evaluate`)."""
    zeta = (2/3)*numpy.sqrt(2)*numpy.sqrt(numpy.pi)*(1 - alpha**2)  # 2.17
    eps = (1/2)*zeta/lam  # 2.20.1
    _c0_0 = numpy.sqrt(3)
    z_theta = (3/2)*_c0_0*eps
    v_theta_guess = (2/3)*_c0_0*(numpy.cos((1/3)*numpy.arccos(numpy.minimum(1, z_theta))) + numpy.cosh((1/3)*numpy.arccosh(numpy.maximum(1, z_theta))) - 1)
    _h0_0 = -eps
    # u_theta: root of its residual (2.18); theta = (1+u)^-2 solves 2.18
    def _residual_u_theta(u_theta):
        _r1_0 = 3*u_theta**2
        return _h0_0 + _r1_0 + (u_theta*u_theta*u_theta) + 2*u_theta, _r1_0 + 6*u_theta + 2
    u_theta = _monotone_newton(_residual_u_theta, numpy.minimum(eps**(1/3), (1/2)*eps), guess=eps/(v_theta_guess*(v_theta_guess + 1)))
    theta = (1/((u_theta + 1)*(u_theta + 1)))  # 2.18
    _c1_0 = lam/numpy.sqrt(theta)
    gamma = _c1_0
    one_m_alpha0 = 1 - alpha
    _c1_1 = numpy.sqrt(2)
    _c1_2 = numpy.sqrt(numpy.pi)*_c1_1
    _c1_3 = (1/6)*_c1_2
    beta_dzeta0 = -_c1_3*(one_m_alpha0 - 4)*(one_m_alpha0 - 2)
    _c1_4 = alpha + 1
    _c1_5 = _c1_2*_c1_4
    nu1 = (2/3)*_c1_5  # b3
    nu2 = (1/6)*_c1_5  # b4
    nu3 = -_c1_3*_c1_4  # b5
    _c1_6 = one_m_alpha0**2
    nu4 = (1/60)*_c1_5*(12*_c1_6 + 27*one_m_alpha0 + 59)  # b11
    nu5 = (1/15)*_c1_5*(4*_c1_6 + 3*one_m_alpha0 + 1)  # b12
    nu6 = -1/20*_c1_5*(one_m_alpha0 - 1)*(4*one_m_alpha0 - 9)  # b13
    relax_A = lam*(theta - 3)/(theta*numpy.sqrt(theta))
    relax_C = -2*_c1_0 + beta_dzeta0 - zeta
    relax_ratio = relax_C/relax_A
    nu_kappa = -1/30*_c1_5*(33*alpha - 49)  # a7
    _c1_7 = 2*gamma
    a_star = 2/(_c1_7 + 2*nu_kappa - 3*zeta)  # a5
    _c1_8 = 3*gamma
    c_star = a_star*zeta/(_c1_8 + nu_kappa)  # a6
    L11 = gamma + nu1
    _c1_9 = _c1_7/theta
    L21 = _c1_7 - _c1_9 + nu5  # b15
    L22 = _c1_8 + nu4
    shift_T = _c1_9 + (1/2)*zeta
    _c1_10 = a_star*nu3
    _c1_11 = a_star*nu6
    _c1_12 = L21*nu2
    _c1_13 = L11*L22
    _c1_14 = L11*shift_T + L22*shift_T + _c1_12 - _c1_13 - shift_T**2
    _c1_15 = _c1_14**(-1.0)
    DT_2 = _c1_15*(L22*_c1_10 - _c1_10*shift_T - _c1_11*nu2 + nu2)  # b18
    _c1_16 = L11 - shift_T
    a0_2 = _c1_15*(L11*a_star*nu6 - L21*_c1_10 - _c1_11*shift_T - _c1_16)  # b22.3
    _c1_17 = L11**(-1.0)
    D0_1 = _c1_17  # 4.12
    _c1_18 = -_c1_12 + _c1_13
    _c1_19 = _c1_18**(-1.0)
    D0_2 = L22*_c1_19  # b20
    Y1_2 = DT_2*zeta - 1  # b22.1
    Y2_2 = a0_2*zeta  # b22.2
    D_1 = -_c1_17  # 4.13
    D_2 = _c1_19*(L22*Y1_2 - L22*c_star*nu3 - Y2_2*nu2 + c_star*nu2*nu6)  # b22
    detT_1 = _c1_16
    detT_2 = -_c1_14
    det0_2 = _c1_18
    _c1_20 = (1/4)*_c1_1
    decay_1 = D0_1*_c1_20  # 6.7
    decay_2 = D0_2*_c1_20  # 6.7
    _c1_21 = D0_2**(-1.0)
    _c1_22 = D0_2 + D_2
    Lambda_2 = _c1_21*(DT_2 - _c1_22)  # 8.3
    Lambda_g_2 = -_c1_21*_c1_22  # 8.3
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
        'Phi': zeta,
        'detT_1': detT_1,
        'detT_2': detT_2,
        'det0_2': det0_2,
        'decay_1': decay_1,
        'decay_2': decay_2,
        'pstar': 1,
        'xi': 1,
        'Lambda_1': 0,
        'Lambda_g_1': 0,
        'Lambda_2': Lambda_2,
        'Lambda_g_2': Lambda_g_2,
    }
