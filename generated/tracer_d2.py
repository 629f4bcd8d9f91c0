# ----------------------------------------------------------------------------
# GENERATED FILE - DO NOT EDIT.
# Produced by sonine_gen.build (sonine_gen.engine.printers) from the scene "tracer_d2" with SymPy 1.14.0.
# Regenerate with `make`; CI fails when this file differs from a regeneration.
# ----------------------------------------------------------------------------

"""Tracer diffusion coefficients of a moderately dense granular suspension of hard disks, d = 2.

Outputs as the d = 3 scene except D* (no consistent tracer chemical potential for disks is
at hand; see ``disk_closure``).  Inputs ``lam``, ``lam0``: the reduced drags lambda,
lambda0 (gamma* = lam theta^(-1/2), gamma0* = lam0 theta^(-1/2)); R(phi) is not known for
disks.  Contact values: Henderson (chi), Jenkins-Mancini tracer limit (chi0).

Inputs (``PARAMS``: name -> (low, high, doc); ``INTERVALS``: which ends are admitted):

* ``mu`` in (0.0, inf): mass ratio m0/m
* ``omega`` in (0.0, inf): diameter ratio sigma0/sigma
* ``alpha`` in (0.0, 1.0]: grain-grain coefficient of restitution
* ``alpha0`` in (0.0, 1.0]: tracer-grain coefficient of restitution
* ``phi`` in (0.0, 0.8): solid area fraction (2.9, d = 2); the contact values diverge at 1
* ``lam`` in (0.0, inf): lambda of 2.20, the reduced drag at theta = 1 (gamma* = lambda theta^(-1/2))
* ``lam0`` in (0.0, inf): lambda0 of 3.10b, the tracer's reduced drag at theta = 1 (gamma0* = lambda0 theta^(-1/2))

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
* ``DT_1``: D^T*, reduced thermal diffusion coefficient (4.8), 1st Sonine
* ``DT_2``: D^T*, reduced thermal diffusion coefficient (4.8), 2nd Sonine
* ``DU_1``: D_U*, reduced velocity diffusion coefficient (4.9), 1st Sonine
* ``DU_2``: D_U*, reduced velocity diffusion coefficient (4.9), 2nd Sonine
* ``relax_ratio``: C/A, relaxation rate of tau0 over that of theta; D^T*, D*, Lambda have a pole at 1 (docs/resonance.md)
* ``detT_1``: nu1* + gamma0* - 2 gamma*/theta - zeta*/2, the first-Sonine D^T* rate (<= 0: D^T* in doubt)
* ``detT_2``: determinant of the 2x2 D^T* Sonine system (b15)
* ``det0_2``: determinant of the 2x2 D0*, D*, D_U* Sonine system (b18.1)
* ``decay_1``: tracer-mode decay rate per k^2 (6.7), 1st Sonine
* ``decay_2``: tracer-mode decay rate per k^2 (6.7), 2nd Sonine
* ``pstar``: p*, reduced pressure (3.15)
"""

import numpy

from ._runtime import _chunked, _monotone_newton, _prepare  # noqa: F401

SCENE = 'tracer_d2'
OPERATION_COUNT = 630  # SymPy count_ops of the emitted steps

#: input name -> (low, high, meaning)
PARAMS = {
    'mu': (0.0, float('inf'), 'mass ratio m0/m'),
    'omega': (0.0, float('inf'), 'diameter ratio sigma0/sigma'),
    'alpha': (0.0, 1.0, 'grain-grain coefficient of restitution'),
    'alpha0': (0.0, 1.0, 'tracer-grain coefficient of restitution'),
    'phi': (0.0, 0.8, 'solid area fraction (2.9, d = 2); the contact values diverge at 1'),
    'lam': (0.0, float('inf'), 'lambda of 2.20, the reduced drag at theta = 1 (gamma* = lambda theta^(-1/2))'),
    'lam0': (0.0, float('inf'), "lambda0 of 3.10b, the tracer's reduced drag at theta = 1 (gamma0* = lambda0 theta^(-1/2))"),
}
#: input name -> valid interval; a round bracket excludes that end
INTERVALS = {'mu': '(0.0, inf)', 'omega': '(0.0, inf)', 'alpha': '(0.0, 1.0]', 'alpha0': '(0.0, 1.0]', 'phi': '(0.0, 0.8)', 'lam': '(0.0, inf)', 'lam0': '(0.0, inf)'}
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
    'DT_1': 'D^T*, reduced thermal diffusion coefficient (4.8), 1st Sonine',
    'DT_2': 'D^T*, reduced thermal diffusion coefficient (4.8), 2nd Sonine',
    'DU_1': 'D_U*, reduced velocity diffusion coefficient (4.9), 1st Sonine',
    'DU_2': 'D_U*, reduced velocity diffusion coefficient (4.9), 2nd Sonine',
    'relax_ratio': 'C/A, relaxation rate of tau0 over that of theta; D^T*, D*, Lambda have a pole at 1 (docs/resonance.md)',
    'detT_1': 'nu1* + gamma0* - 2 gamma*/theta - zeta*/2, the first-Sonine D^T* rate (<= 0: D^T* in doubt)',
    'detT_2': 'determinant of the 2x2 D^T* Sonine system (b15)',
    'det0_2': 'determinant of the 2x2 D0*, D*, D_U* Sonine system (b18.1)',
    'decay_1': 'tracer-mode decay rate per k^2 (6.7), 1st Sonine',
    'decay_2': 'tracer-mode decay rate per k^2 (6.7), 2nd Sonine',
    'pstar': 'p*, reduced pressure (3.15)',
}
OUTPUT_KEYS = tuple(OUTPUTS)


def evaluate(mu, omega, alpha, alpha0, phi, lam, lam0):
    """All outputs of the scene 'tracer_d2' at the given parameters (numpy broadcasting).

    Raises ValueError naming the parameter when an input is outside its valid range,
    is NaN, or when the shapes do not broadcast.  Evaluated in cache-sized blocks
    (``_runtime.CHUNK`` points).
    """
    _args, _shape = _prepare(PARAMS, INTERVALS, {'mu': mu, 'omega': omega, 'alpha': alpha, 'alpha0': alpha0, 'phi': phi, 'lam': lam, 'lam0': lam0})
    return _chunked(_block, [_args[a] for a in ('mu', 'omega', 'alpha', 'alpha0', 'phi', 'lam', 'lam0')], _shape, OUTPUT_KEYS)


def _block(mu, omega, alpha, alpha0, phi, lam, lam0):
    """The formulas of the scene on 1-d arrays of valid inputs (one block of :func:`evaluate`)."""
    _c0_0 = (mu + 1)**(-1.0)
    M = _c0_0
    M0 = _c0_0*mu
    _c0_1 = 1 - phi
    _c0_2 = (1/(_c0_1*_c0_1))
    _c0_3 = _c0_2*(1 - 7/16*phi)
    chi = _c0_3  # 5.1
    chi0 = (9/8)*_c0_2*omega*phi/(omega + 1) + _c0_1**(-1.0)  # 5.2
    _c0_4 = alpha + 1
    pstar = _c0_3*_c0_4*phi + 1  # 3.15
    zeta = (1/2)*numpy.sqrt(2)*numpy.sqrt(numpy.pi)*_c0_4*chi*(1 - alpha)  # 2.17
    eps = (1/2)*zeta/lam  # 2.20.1
    _c0_5 = numpy.sqrt(3)
    z_theta = (3/2)*_c0_5*eps
    v_theta_guess = (2/3)*_c0_5*(numpy.cos((1/3)*numpy.arccos(numpy.minimum(1, z_theta))) + numpy.cosh((1/3)*numpy.arccosh(numpy.maximum(1, z_theta))) - 1)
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
    _c1_7 = numpy.sqrt(numpy.pi)*M*_c1_6*chi0*(omega + 1)/numpy.sqrt(mu)
    _c1_8 = (1/2)*_c1_7
    P_start = _c1_8*numpy.sqrt(_c1_5 + tau0_m1_start)
    _c1_9 = -2*_c1_0*_c1_3*lam0*u_theta
    _c1_10 = 2*_c1_0*lam0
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
    _h1_6 = (1/4)*_c1_7
    # tau0_m1: root of its residual (2.29); tau0 - 1, tau0 = T0/T the temperature ratio
    def _residual_tau0_m1(tau0_m1):
        _r2_0 = numpy.sqrt(_h1_2 + tau0_m1)
        _r2_1 = _h1_3*tau0_m1 + one_m_alpha0
        return _h1_1*(_h1_0 + tau0_m1) + _h1_4*_r2_0*_r2_1, _h1_1 + _h1_5*_r2_0 + _h1_6*_r2_1/_r2_0
    tau0_m1 = _monotone_newton(_residual_tau0_m1, tau0_m1_start, guess=tau0_m1_guess)
    tau0 = tau0_m1 + 1  # 2.29
    _c2_0 = numpy.sqrt(theta)
    _c2_1 = _c2_0**(-1.0)
    gamma0 = _c2_1*lam0
    _c2_2 = tau0**(-1.0)
    beta = _c2_2*mu  # 2.28
    _c2_3 = alpha0 + 1
    _c2_4 = M0*_c2_3
    s0 = _c2_2*_c2_4*tau0_m1 + one_m_alpha0
    _c2_5 = beta + 1
    _c2_6 = numpy.sqrt(_c2_5)
    _c2_7 = numpy.sqrt(numpy.pi)
    _c2_8 = 1/numpy.sqrt(beta)
    _c2_9 = _c2_7*_c2_8*chi0
    _c2_10 = (1/2)*omega + 1/2
    _c2_11 = _c2_10*_c2_3
    _c2_12 = M*_c2_11
    _c2_13 = _c2_12*_c2_9
    _c2_14 = _c2_13*_c2_6
    zeta0 = _c2_14*s0  # 2.25
    _c2_15 = (1/(_c2_5*numpy.sqrt(_c2_5)))
    _c2_16 = 4*beta
    beta_dzeta0 = -1/4*_c2_15*_c2_9*(omega + 1)*(s0 - 2)*(-_c2_16 + 2*beta*s0 - s0)
    nu1 = _c2_14  # b3
    _c2_17 = _c2_6**(-1.0)
    _c2_18 = (1/2)*_c2_7
    _c2_19 = _c2_17*_c2_18*chi0
    nu2 = _c2_12*_c2_19*_c2_8  # b4
    _c2_20 = M**2
    _c2_21 = M0**(-1.0)
    _c2_22 = _c2_11*_c2_20*_c2_21*(beta*beta*numpy.sqrt(beta))
    nu3 = -_c2_19*_c2_22  # b5
    _c2_23 = beta**2
    _c2_24 = s0**2
    nu4 = (1/8)*_c2_13*_c2_15*(24*_c2_23 + 12*_c2_24 + 30*beta*s0 + 8*beta - 9*s0 + 11)  # b11
    nu5 = (1/4)*_c2_13*_c2_17*(_c2_16*s0 + 4*_c2_24 - 3*s0 + 1)  # b12
    nu6 = -3/8*_c2_15*_c2_22*_c2_7*chi0*(1 - s0)*(9 - 4*s0)  # b13
    _c2_25 = tau0*theta
    _c2_26 = (theta*theta*theta*theta*theta)
    _c2_27 = (theta*theta*theta*theta*theta*numpy.sqrt(theta))
    _c2_28 = 2*lam0
    Delta_theta0 = -(theta*theta*theta)*(-_c2_25*lam + 3*lam*tau0 + lam0*tau0*theta - 3*lam0)/(-_c2_26*_c2_28 - _c2_26*lam + _c2_27*beta_dzeta0 - _c2_27*zeta0 + 3*lam*(theta*theta*theta*theta))  # d4
    relax_A = lam*(theta - 3)/(theta*numpy.sqrt(theta))
    relax_C = _c2_1*(_c2_0*beta_dzeta0 - _c2_0*zeta0 - _c2_28)
    relax_ratio = relax_C/relax_A
    _c2_29 = numpy.sqrt(2)
    _c2_30 = alpha + 1
    nu_kappa = _c2_18*_c2_29*_c2_30*chi*(19/8 - 15/8*alpha)  # a7
    a_star = ((3/8)*_c2_30**2*chi*phi*(2*alpha - 1) + 1)/(gamma + nu_kappa - 3/2*zeta)  # a5
    L11 = gamma0 + nu1
    _c2_31 = tau0**2
    L12 = _c2_31*nu2
    _c2_32 = (1/(M0*M0))
    _c2_33 = 2/theta
    L21 = _c2_2*_c2_20*_c2_23*_c2_32*_c2_33*gamma0*(_c2_25 - 1) + nu5/_c2_31  # b15
    L22 = 3*gamma0 + nu4
    shift_T = _c2_33*gamma + (1/2)*zeta
    _c2_34 = _c2_10**2*chi0*phi
    _c2_35 = M*beta
    _c2_36 = Delta_theta0*_c2_35*theta - M + 1
    X1 = 2*_c2_34*_c2_4 - mu*pstar + _c2_36/(M*beta)  # b16
    _c2_37 = 2*M
    _c2_38 = _c2_37*alpha0
    X2 = (3/2)*(M*M*M)*_c2_21*_c2_23*_c2_3**2*_c2_34*(_c2_37*beta + _c2_37 + _c2_38*beta + _c2_38 - 3) + _c2_32*_c2_35*_c2_36  # b17
    gamma0_m_gamma = gamma*(-lam + lam0)/lam  # 3.9
    _c2_39 = L11 - shift_T
    DT_1 = X1/_c2_39  # 4.11
    _c2_40 = L12*L21
    _c2_41 = L11*L22 - L11*shift_T - L22*shift_T - _c2_40 + shift_T**2
    DT_2 = (-L12*X2 + L12*a_star*nu6 + L22*X1 - L22*_c2_31*a_star*nu3 - X1*shift_T + _c2_31*a_star*nu3*shift_T)/_c2_41  # b18
    _c2_42 = L11**(-1.0)
    D0_1 = _c2_42*tau0  # 4.12
    _c2_43 = L11*L22 - _c2_40
    _c2_44 = L22/_c2_43
    D0_2 = _c2_44*tau0  # b20
    DU_1 = _c2_42*gamma0_m_gamma  # 4.14
    DU_2 = _c2_44*gamma0_m_gamma  # b25
    detT_1 = _c2_39
    detT_2 = _c2_41
    det0_2 = _c2_43
    _c2_45 = (1/4)*_c2_29/mu
    decay_1 = D0_1*_c2_45  # 6.7
    decay_2 = D0_2*_c2_45  # 6.7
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
        'DT_1': DT_1,
        'DT_2': DT_2,
        'DU_1': DU_1,
        'DU_2': DU_2,
        'relax_ratio': relax_ratio,
        'detT_1': detT_1,
        'detT_2': detT_2,
        'det0_2': det0_2,
        'decay_1': decay_1,
        'decay_2': decay_2,
        'pstar': pstar,
    }
