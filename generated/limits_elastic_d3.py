# ----------------------------------------------------------------------------
# GENERATED FILE - DO NOT EDIT.
# Produced by sonine_gen.build (sonine_gen.engine.printers) from the scene "limits_elastic_d3" with SymPy 1.14.0.
# Regenerate with `make`; CI fails when this file differs from a regeneration.
# ----------------------------------------------------------------------------

"""Elastic suspension at finite density (alpha = alpha0 = 1), d = 3: theta = tau0 = 1;
Delta_theta0 finite.

Inputs (``PARAMS``: name -> (low, high, doc); ``INTERVALS``: which ends are admitted):

* ``mu`` in (0.0, inf): mass ratio m0/m
* ``omega`` in (0.0, inf): diameter ratio sigma0/sigma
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

SCENE = 'limits_elastic_d3'
OPERATION_COUNT = 469  # SymPy count_ops of the emitted steps

#: input name -> (low, high, meaning)
PARAMS = {
    'mu': (0.0, float('inf'), 'mass ratio m0/m'),
    'omega': (0.0, float('inf'), 'diameter ratio sigma0/sigma'),
    'phi': (0.0, 0.6, 'solid volume fraction (2.9)'),
    'tex': (0.0, float('inf'), 'reduced bath temperature T_ex* (2.20)'),
}
#: input name -> valid interval; a round bracket excludes that end
INTERVALS = {'mu': '(0.0, inf)', 'omega': '(0.0, inf)', 'phi': '(0.0, 0.6)', 'tex': '(0.0, inf)'}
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


def evaluate(mu, omega, phi, tex):
    """All outputs of the scene 'limits_elastic_d3' at the given parameters (numpy broadcasting).

    Raises ValueError naming the parameter when an input is outside its valid range,
    is NaN, or when the shapes do not broadcast.  Evaluated in cache-sized blocks
    (``_runtime.CHUNK`` points).
    """
    _args, _shape = _prepare(PARAMS, INTERVALS, {'mu': mu, 'omega': omega, 'phi': phi, 'tex': tex})
    return _chunked(_block, [_args[a] for a in ('mu', 'omega', 'phi', 'tex')], _shape, OUTPUT_KEYS)


def _block(mu, omega, phi, tex):
    """The formulas of the scene on 1-d arrays of valid inputs (one block of :func:`evaluate`)."""
    _c0_0 = mu + 1
    _c0_1 = _c0_0**(-1.0)
    M = _c0_1
    M0 = _c0_1*mu
    _c0_2 = phi - 2
    _c0_3 = phi - 1
    _c0_4 = (_c0_3*_c0_3*_c0_3)
    _c0_5 = _c0_4**(-1.0)
    chi = (1/2)*_c0_2*_c0_5  # 5.1
    _c0_6 = omega + 1
    _c0_7 = _c0_6**2
    _c0_8 = phi**2
    _c0_9 = omega**2
    _c0_10 = _c0_8*_c0_9
    _c0_11 = _c0_3**2
    chi0 = _c0_5*(-2*_c0_10 - _c0_11*_c0_7 + 3*_c0_3*_c0_6*omega*phi)/_c0_7  # 5.2
    _c0_12 = (_c0_3*_c0_3*_c0_3*_c0_3)
    R = (1/2)*(_c0_12*(-3*numpy.sqrt(phi) - 2) - 20*phi)/_c0_3  # 2.10
    _c0_13 = omega*phi
    _c0_14 = (R - 1)*(omega - 1)*(_c0_13*(5669*_c0_8 - 4548*phi + 1330) + 500)
    R0 = R + (1/500)*_c0_14  # 2.21
    _c0_15 = 2*phi
    _c0_16 = _c0_15*_c0_2
    pstar = _c0_5*(_c0_16 + _c0_4)  # 3.15
    _c0_17 = 3*phi
    dpstar = (_c0_12 + _c0_15*(2*_c0_11 - _c0_17*_c0_2) + _c0_16*_c0_3)/_c0_12
    _c0_18 = 4*phi
    _c0_19 = (phi*phi*phi)
    _c0_20 = 3*omega
    _c0_21 = (omega*omega*omega)
    _c0_22 = 3*_c0_9
    _c0_23 = 3*_c0_8
    phi_dmu0 = phi*(-9*_c0_10 - 6*_c0_13 + _c0_17*_c0_9 - _c0_17 + _c0_18*_c0_21 - 2*_c0_19*_c0_21 + _c0_19*_c0_22 - _c0_19 + _c0_20*_c0_8 + _c0_20 + _c0_21*_c0_23 + _c0_21 + _c0_22 + _c0_23 + 1)/(-_c0_18 - 4*_c0_19 + 6*_c0_8 + (phi*phi*phi*phi) + 1)  # 5.3
    _c0_24 = numpy.sqrt(2)
    lambda_ = (1/12)*numpy.pi*R*_c0_24/(phi*numpy.sqrt(tex))  # 2.20
    _c0_25 = mu**(-1.0)
    _c0_26 = _c0_25*lambda_/R
    lambda0 = R0*_c0_26*omega  # 3.10b
    _c0_27 = numpy.sqrt(_c0_0)
    _c0_28 = numpy.sqrt(numpy.pi)
    _c0_29 = _c0_28*_c0_7*chi0
    _c0_30 = numpy.sqrt(mu)
    _c0_31 = M/_c0_30
    _c0_32 = _c0_29*_c0_31
    P_start = (2/3)*_c0_27*_c0_32
    _c0_33 = _c0_29/(_c0_0*numpy.sqrt(_c0_0))
    beta_dzeta0 = -4/3*_c0_30*_c0_33
    _c0_34 = _c0_27**(-1.0)
    _c0_35 = _c0_32*_c0_34
    nu2 = (1/3)*_c0_35  # b4
    _c0_36 = M**2
    _c0_37 = _c0_36*(mu*mu*numpy.sqrt(mu))/M0
    nu3 = -1/3*_c0_29*_c0_34*_c0_37  # b5
    nu4 = (1/15)*_c0_31*_c0_33*(30*mu**2 + 16*mu + 13)  # b11
    nu5 = (2/15)*_c0_35  # b12
    nu6 = -9/5*_c0_33*_c0_37  # b13
    _c0_38 = 2*lambda_
    _c0_39 = beta_dzeta0 - 2*lambda0
    Delta_theta0 = 2*(lambda0 - lambda_)/(_c0_38 + _c0_39)  # d4
    relax_A = -_c0_38
    relax_C = _c0_39
    relax_ratio = relax_C/relax_A
    nu_kappa = (16/15)*_c0_24*_c0_28*chi  # a7
    a_star = ((12/5)*chi*phi + 1)/(lambda_ + nu_kappa)  # a5
    L11 = P_start + lambda0
    L22 = 3*lambda0 + nu4
    shift_T = _c0_38
    _c0_40 = M0*(_c0_6*_c0_6*_c0_6)*chi0*phi
    X1 = Delta_theta0 - _c0_25 + _c0_40 - mu*pstar + _c0_25/M  # b16
    _c0_41 = 5*M
    _c0_42 = 4*M
    X2 = (1/5)*M*mu*(Delta_theta0*_c0_41*mu + 6*_c0_36*_c0_40*mu*(_c0_42*mu + _c0_42 - 3) - _c0_41 + 5)/M0**2  # b17
    gamma0_m_gamma = -1/500*_c0_26*(500*R*(mu - omega) - _c0_14*omega)  # 3.9
    _c0_43 = L11 - shift_T
    DT_1 = X1/_c0_43  # 4.11
    _c0_44 = nu2*nu5
    _c0_45 = L11*L22
    _c0_46 = L11*shift_T + L22*shift_T + _c0_44 - _c0_45 - shift_T**2
    DT_2 = (-L22*X1 + L22*a_star*nu3 + X1*shift_T + X2*nu2 - a_star*nu2*nu6 - a_star*nu3*shift_T)/_c0_46  # b18
    _c0_47 = L11**(-1.0)
    D0_1 = _c0_47  # 4.12
    _c0_48 = -_c0_44 + _c0_45
    _c0_49 = L22/_c0_48
    D0_2 = _c0_49  # b20
    DU_1 = _c0_47*gamma0_m_gamma  # 4.14
    DU_2 = _c0_49*gamma0_m_gamma  # b25
    _c0_50 = M0*phi_dmu0
    Y1_1 = _c0_25*_c0_50 + _c0_50 - dpstar*mu  # b21
    D_1 = Y1_1*_c0_47  # 4.13
    D_2 = Y1_1*_c0_49  # b22
    detT_1 = _c0_43
    detT_2 = -_c0_46
    det0_2 = _c0_48
    _c0_51 = (1/4)*_c0_24*_c0_25
    decay_1 = D0_1*_c0_51  # 6.7
    decay_2 = D0_2*_c0_51  # 6.7
    _c0_52 = D0_1 + D_1
    _c0_53 = dpstar**(-1.0)
    _c0_54 = _c0_53/D0_1
    Lambda_1 = _c0_54*(DT_1*dpstar - _c0_52*pstar)  # 8.3
    Lambda_g_1 = -_c0_52*_c0_54  # 8.3
    _c0_55 = D0_2 + D_2
    _c0_56 = _c0_53/D0_2
    Lambda_2 = _c0_56*(DT_2*dpstar - _c0_55*pstar)  # 8.3
    Lambda_g_2 = -_c0_55*_c0_56  # 8.3
    return {
        'theta': 1,
        'tau0': 1,
        'gamma': lambda_,
        'gamma0': lambda0,
        'zeta': 0,
        'zeta0': 0,
        'nu1': P_start,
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
        'Phi': 0,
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
