# ----------------------------------------------------------------------------
# GENERATED FILE - DO NOT EDIT.
# Produced by derivations/build.py (sonine_gen.codegen, sonine_gen.sheet) from the scene "tracer_dilute_d3" with SymPy 1.14.0.
# Regenerate with `make`; CI fails when this file differs from a regeneration.
# ----------------------------------------------------------------------------

"""Dilute limit (phi -> 0 at fixed lambda) of the tracer diffusion coefficients, d = 3.

Same outputs as the general scene.  Input ``lam`` is lambda of 2.20; then
gamma* = lam theta^(-1/2) and gamma0* = (omega/mu) lam theta^(-1/2) (3.10b with
R0/R -> 1), chi = chi0 = 1, p* = 1.  Terms proportional to phi vanish except
phi*Delta_phi0, which stays finite because phi dln(lambda)/dphi -> -1.

Inputs (valid ranges):

* ``mu`` in (0.0, inf): mass ratio m0/m
* ``omega`` in (0.0, inf): diameter ratio sigma0/sigma
* ``alpha`` in (0.0, 1.0]: grain-grain coefficient of restitution
* ``alpha0`` in (0.0, 1.0]: tracer-grain coefficient of restitution
* ``lam`` in (0.0, inf): lambda of 2.20, the reduced drag at theta = 1 (gamma* = lambda theta^(-1/2))

Outputs of :func:`evaluate` (dict of float64 arrays):

* ``theta``
* ``tau0``
* ``gamma``
* ``gamma0``
* ``zeta``
* ``zeta0``
* ``nu1``
* ``nu2``
* ``nu3``
* ``nu4``
* ``nu5``
* ``nu6``
* ``D0_1``
* ``D0_2``
* ``D_1``
* ``D_2``
* ``DT_1``
* ``DT_2``
* ``DU_1``
* ``DU_2``
* ``relax_ratio``
* ``Phi``
* ``detT_1``
* ``detT_2``
* ``det0_2``
* ``decay_1``
* ``decay_2``
* ``pstar``
* ``xi``
* ``Lambda_1``
* ``Lambda_g_1``
* ``Lambda_2``
* ``Lambda_g_2``
"""

import numpy

from ._runtime import _monotone_newton, _prepare  # noqa: F401

SCENE = 'tracer_dilute_d3'
OUTPUT_KEYS = ('theta', 'tau0', 'gamma', 'gamma0', 'zeta', 'zeta0', 'nu1', 'nu2', 'nu3', 'nu4', 'nu5', 'nu6', 'D0_1', 'D0_2', 'D_1', 'D_2', 'DT_1', 'DT_2', 'DU_1', 'DU_2', 'relax_ratio', 'Phi', 'detT_1', 'detT_2', 'det0_2', 'decay_1', 'decay_2', 'pstar', 'xi', 'Lambda_1', 'Lambda_g_1', 'Lambda_2', 'Lambda_g_2')
OPERATION_COUNT = 762  # SymPy count_ops of the emitted steps

#: name -> (lo, hi, lo_open, hi_open, interval text)
_PARAMS = {
    'mu': (0.0, float('inf'), True, True, '(0.0, inf)'),
    'omega': (0.0, float('inf'), True, True, '(0.0, inf)'),
    'alpha': (0.0, 1.0, True, False, '(0.0, 1.0]'),
    'alpha0': (0.0, 1.0, True, False, '(0.0, 1.0]'),
    'lam': (0.0, float('inf'), True, True, '(0.0, inf)'),
}


def evaluate(mu, omega, alpha, alpha0, lam):
    """All outputs of the scene 'tracer_dilute_d3' at the given parameters (numpy broadcasting).

    Raises ValueError naming the parameter when an input is outside its valid range,
    is NaN, or when the shapes do not broadcast.
    """
    _args, _shape = _prepare(_PARAMS, {'mu': mu, 'omega': omega, 'alpha': alpha, 'alpha0': alpha0, 'lam': lam})
    mu = _args['mu']
    omega = _args['omega']
    alpha = _args['alpha']
    alpha0 = _args['alpha0']
    lam = _args['lam']
    _c0_0 = (mu + 1)**(-1.0)
    M = _c0_0
    M0 = _c0_0*mu
    lambda0 = lam*omega/mu  # 3.10b
    zeta = (2/3)*numpy.sqrt(2)*numpy.sqrt(numpy.pi)*(1 - alpha)*(alpha + 1)  # 2.17
    eps = (1/2)*zeta/lam  # 2.20.1
    # u_theta: root of its residual (2.18); theta = (1+u)^-2 solves 2.18
    def _residual_u_theta(u_theta):
        _r1_0 = 3*u_theta**2
        return _r1_0 - eps + u_theta**3 + 2*u_theta, _r1_0 + 6*u_theta + 2
    u_theta = _monotone_newton(_residual_u_theta, numpy.minimum(eps**(1/3), (1/2)*eps) + 0.0 * mu)
    theta = (u_theta + 1)**(-2.0)  # 2.18
    gamma = lam/numpy.sqrt(theta)
    # tau0: root of its residual (2.29); the temperature ratio T0/T
    def _residual_tau0(tau0):
        _r2_0 = 1/numpy.sqrt(theta)
        _r2_1 = numpy.sqrt(mu)
        _r2_2 = _r2_1**(-1.0)
        _r2_3 = mu/tau0
        _r2_4 = numpy.sqrt(_r2_3 + 1)
        _r2_5 = numpy.sqrt(numpy.pi)
        _r2_6 = ((1/2)*omega + 1/2)**2
        _r2_7 = alpha0 + 1
        _r2_8 = M*alpha0
        _r2_9 = M*_r2_5*_r2_6*_r2_7*(M*_r2_3 + M + _r2_3*_r2_8 + _r2_8 - 2)
        _r2_10 = _r2_2*_r2_4*_r2_9
        _r2_11 = (4/3)*tau0**(3/2)
        _r2_12 = mu/tau0**2
        _r2_13 = numpy.sqrt(tau0)
        return 2*_r2_0*lambda0*(tau0 - 1/theta) - _r2_10*_r2_11, -M*_r2_11*_r2_2*_r2_4*_r2_5*_r2_6*_r2_7*(-M*_r2_12 - _r2_12*_r2_8) + 2*_r2_0*lambda0 + (2/3)*_r2_1*_r2_9/(_r2_13*_r2_4) - 2*_r2_10*_r2_13
    tau0 = _monotone_newton(_residual_tau0, numpy.maximum(theta**(-1.0), (1/2)*M*mu*(alpha0 + 1)/(-1/2*M*(alpha0 + 1) + 1)) + 0.0 * mu)
    _c2_0 = numpy.sqrt(theta)
    _c2_1 = _c2_0**(-1.0)
    gamma0 = _c2_1*lambda0
    _c2_2 = tau0**(-1.0)
    beta = _c2_2*mu  # 2.28
    _c2_3 = M*beta
    _c2_4 = M*alpha0
    _c2_5 = _c2_4*beta
    _c2_6 = M + _c2_4
    _c2_7 = _c2_3 + _c2_5 + _c2_6
    _c2_8 = _c2_7 - 2
    _c2_9 = beta + 1
    _c2_10 = numpy.sqrt(_c2_9)
    _c2_11 = numpy.sqrt(numpy.pi)
    _c2_12 = ((1/2)*omega + 1/2)**2
    _c2_13 = alpha0 + 1
    _c2_14 = _c2_11*_c2_12*_c2_13
    _c2_15 = M*_c2_14/numpy.sqrt(beta)
    _c2_16 = (4/3)*_c2_10*_c2_15
    zeta0 = -_c2_16*_c2_8  # 2.25
    _c2_17 = _c2_10**(-1.0)
    _c2_18 = (2/3)*_c2_17
    _c2_19 = _c2_15*_c2_18
    beta_dzeta0 = beta*((2/3)*M*_c2_10*_c2_11*_c2_12*_c2_13*_c2_8/beta**(3/2) - _c2_16*_c2_6 - _c2_19*_c2_8)
    nu1 = _c2_16  # b3
    nu2 = _c2_19  # b4
    _c2_20 = M**2
    _c2_21 = _c2_14*_c2_20*beta**(5/2)/M0
    nu3 = -_c2_18*_c2_21  # b5
    _c2_22 = _c2_9**(-3/2)
    _c2_23 = 12*_c2_20
    _c2_24 = beta**2
    _c2_25 = M*_c2_24
    _c2_26 = 24*_c2_20
    _c2_27 = _c2_26*alpha0
    _c2_28 = _c2_26*beta
    _c2_29 = _c2_24*_c2_4
    _c2_30 = _c2_20*alpha0*beta
    _c2_31 = alpha0**2
    _c2_32 = _c2_23*_c2_31
    nu4 = (2/15)*_c2_15*_c2_22*(-42*M + _c2_23*_c2_24 + _c2_23 + _c2_24*_c2_27 + _c2_24*_c2_32 + 30*_c2_24 - 33*_c2_25 + _c2_27 + _c2_28*_c2_31 + _c2_28 - 33*_c2_29 - 75*_c2_3 + 48*_c2_30 + _c2_32 - 42*_c2_4 - 75*_c2_5 + 82*beta + 49)  # b11
    _c2_33 = 4*_c2_20
    _c2_34 = 8*_c2_20
    _c2_35 = _c2_34*alpha0
    _c2_36 = _c2_34*beta
    _c2_37 = _c2_31*_c2_33
    nu5 = (4/15)*_c2_15*_c2_17*(-14*M + _c2_24*_c2_33 + _c2_24*_c2_35 + _c2_24*_c2_37 - 5*_c2_25 - 5*_c2_29 - 19*_c2_3 + 16*_c2_30 + _c2_31*_c2_36 + _c2_33 + _c2_35 + _c2_36 + _c2_37 - 14*_c2_4 - 19*_c2_5 + 10*beta + 13)  # b12
    nu6 = -2/5*_c2_21*_c2_22*(_c2_7 - 1)*(4*M + 4*_c2_3 + 4*_c2_4 + 4*_c2_5 + 1)  # b13
    _c2_38 = theta**3
    _c2_39 = tau0*theta
    _c2_40 = theta**5
    _c2_41 = theta**(11/2)
    _c2_42 = theta**4
    _c2_43 = 2*lambda0
    Delta_theta0 = -_c2_38*(-_c2_39*lam + 3*lam*tau0 + lambda0*tau0*theta - 3*lambda0)/(-_c2_40*_c2_43 - _c2_40*lam + _c2_41*beta_dzeta0 - _c2_41*zeta0 + 3*_c2_42*lam)  # d4
    relax_A = lam*(theta - 3)/theta**(3/2)
    relax_C = _c2_1*(_c2_0*beta_dzeta0 - _c2_0*zeta0 - _c2_43)
    relax_ratio = relax_C/relax_A
    _c2_44 = theta**(7/2)
    _c2_45 = theta**2
    _c2_46 = 2*lam
    phi_Delta_phi0 = -(2*Delta_theta0*_c2_38*lam - Delta_theta0*_c2_42*_c2_46 - _c2_38*_c2_46*tau0 + 2*_c2_38*lambda0*tau0 - _c2_43*_c2_45 + 2*_c2_45*lam*tau0)/(-_c2_38*_c2_43 + _c2_44*beta_dzeta0 - _c2_44*zeta0)  # d5
    _c2_47 = numpy.sqrt(2)
    nu_kappa = (8/15)*_c2_11*_c2_47*(49/16 - 33/16*alpha)*(alpha + 1)  # a7
    a_star = (gamma + nu_kappa - 3/2*zeta)**(-1.0)  # a5
    c_star = a_star*zeta/(3*gamma + nu_kappa)  # a6
    L11 = gamma0 + nu1
    _c2_48 = tau0**2
    L12 = _c2_48*nu2
    _c2_49 = 2/theta
    _c2_50 = M0**(-2.0)
    _c2_51 = _c2_20*_c2_24*_c2_50
    L21 = _c2_2*_c2_49*_c2_51*gamma0*(_c2_39 - 1) + nu5/_c2_48  # b15
    L22 = 3*gamma0 + nu4
    shift_T = _c2_49*gamma + (1/2)*zeta
    _c2_52 = Delta_theta0*_c2_3*theta - M + 1
    X1 = -mu + _c2_52/(M*beta)  # b16
    X2 = _c2_3*_c2_50*_c2_52  # b17
    _c2_53 = L11 - shift_T
    DT_1 = X1/_c2_53  # 4.11
    _c2_54 = L12*L21
    _c2_55 = L11*L22 - L11*shift_T - L22*shift_T - _c2_54 + shift_T**2
    _c2_56 = _c2_55**(-1.0)
    _c2_57 = _c2_48*nu3
    _c2_58 = _c2_57*a_star
    DT_2 = _c2_56*(-L12*X2 + L12*a_star*nu6 + L22*X1 - L22*_c2_58 - X1*shift_T + _c2_48*a_star*nu3*shift_T)  # b18
    _c2_59 = a_star*nu6
    a0_2 = _c2_56*(L11*X2 - L11*_c2_59 - L21*X1 + L21*_c2_58 - X2*shift_T + _c2_59*shift_T)  # b22.3
    _c2_60 = L11**(-1.0)
    D0_1 = _c2_60*tau0  # 4.12
    _c2_61 = L11*L22 - _c2_54
    _c2_62 = _c2_61**(-1.0)
    D0_2 = L22*_c2_62*tau0  # b20
    DU_1 = _c2_60*(-gamma + gamma0)  # 4.14
    DU_2 = _c2_62*(-L22*gamma + L22*gamma0)  # b25
    _c2_63 = -mu + phi_Delta_phi0
    Y1_1 = DT_1*zeta + _c2_63  # b21
    Y1_2 = DT_2*zeta + _c2_63  # b22.1
    Y2_2 = _c2_51*phi_Delta_phi0 + a0_2*zeta  # b22.2
    D_1 = Y1_1*_c2_60  # 4.13
    D_2 = _c2_62*(-L12*Y2_2 + L12*c_star*nu6 + L22*Y1_2 - L22*_c2_57*c_star)  # b22
    detT_1 = _c2_53
    detT_2 = _c2_55
    det0_2 = _c2_61
    _c2_64 = (1/4)*_c2_47/mu
    decay_1 = D0_1*_c2_64  # 6.7
    decay_2 = D0_2*_c2_64  # 6.7
    _c2_65 = D0_1**(-1.0)
    _c2_66 = D0_1 + D_1
    Lambda_1 = _c2_65*(DT_1 - _c2_66)  # 8.3
    Lambda_g_1 = -_c2_65*_c2_66  # 8.3
    _c2_67 = D0_2**(-1.0)
    _c2_68 = D0_2 + D_2
    Lambda_2 = _c2_67*(DT_2 - _c2_68)  # 8.3
    Lambda_g_2 = -_c2_67*_c2_68  # 8.3
    _out = {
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
    return {k: numpy.array(numpy.broadcast_to(v, _shape), dtype=numpy.float64) for k, v in _out.items()}


def theta(mu, omega, alpha, alpha0, lam):
    """Output ``theta`` of :func:`evaluate` (same arguments; computes all outputs)."""
    return evaluate(mu, omega, alpha, alpha0, lam)['theta']


def tau0(mu, omega, alpha, alpha0, lam):
    """Output ``tau0`` of :func:`evaluate` (same arguments; computes all outputs)."""
    return evaluate(mu, omega, alpha, alpha0, lam)['tau0']


def gamma(mu, omega, alpha, alpha0, lam):
    """Output ``gamma`` of :func:`evaluate` (same arguments; computes all outputs)."""
    return evaluate(mu, omega, alpha, alpha0, lam)['gamma']


def gamma0(mu, omega, alpha, alpha0, lam):
    """Output ``gamma0`` of :func:`evaluate` (same arguments; computes all outputs)."""
    return evaluate(mu, omega, alpha, alpha0, lam)['gamma0']


def zeta(mu, omega, alpha, alpha0, lam):
    """Output ``zeta`` of :func:`evaluate` (same arguments; computes all outputs)."""
    return evaluate(mu, omega, alpha, alpha0, lam)['zeta']


def zeta0(mu, omega, alpha, alpha0, lam):
    """Output ``zeta0`` of :func:`evaluate` (same arguments; computes all outputs)."""
    return evaluate(mu, omega, alpha, alpha0, lam)['zeta0']


def nu1(mu, omega, alpha, alpha0, lam):
    """Output ``nu1`` of :func:`evaluate` (same arguments; computes all outputs)."""
    return evaluate(mu, omega, alpha, alpha0, lam)['nu1']


def nu2(mu, omega, alpha, alpha0, lam):
    """Output ``nu2`` of :func:`evaluate` (same arguments; computes all outputs)."""
    return evaluate(mu, omega, alpha, alpha0, lam)['nu2']


def nu3(mu, omega, alpha, alpha0, lam):
    """Output ``nu3`` of :func:`evaluate` (same arguments; computes all outputs)."""
    return evaluate(mu, omega, alpha, alpha0, lam)['nu3']


def nu4(mu, omega, alpha, alpha0, lam):
    """Output ``nu4`` of :func:`evaluate` (same arguments; computes all outputs)."""
    return evaluate(mu, omega, alpha, alpha0, lam)['nu4']


def nu5(mu, omega, alpha, alpha0, lam):
    """Output ``nu5`` of :func:`evaluate` (same arguments; computes all outputs)."""
    return evaluate(mu, omega, alpha, alpha0, lam)['nu5']


def nu6(mu, omega, alpha, alpha0, lam):
    """Output ``nu6`` of :func:`evaluate` (same arguments; computes all outputs)."""
    return evaluate(mu, omega, alpha, alpha0, lam)['nu6']


def D0_1(mu, omega, alpha, alpha0, lam):
    """Output ``D0_1`` of :func:`evaluate` (same arguments; computes all outputs)."""
    return evaluate(mu, omega, alpha, alpha0, lam)['D0_1']


def D0_2(mu, omega, alpha, alpha0, lam):
    """Output ``D0_2`` of :func:`evaluate` (same arguments; computes all outputs)."""
    return evaluate(mu, omega, alpha, alpha0, lam)['D0_2']


def D_1(mu, omega, alpha, alpha0, lam):
    """Output ``D_1`` of :func:`evaluate` (same arguments; computes all outputs)."""
    return evaluate(mu, omega, alpha, alpha0, lam)['D_1']


def D_2(mu, omega, alpha, alpha0, lam):
    """Output ``D_2`` of :func:`evaluate` (same arguments; computes all outputs)."""
    return evaluate(mu, omega, alpha, alpha0, lam)['D_2']


def DT_1(mu, omega, alpha, alpha0, lam):
    """Output ``DT_1`` of :func:`evaluate` (same arguments; computes all outputs)."""
    return evaluate(mu, omega, alpha, alpha0, lam)['DT_1']


def DT_2(mu, omega, alpha, alpha0, lam):
    """Output ``DT_2`` of :func:`evaluate` (same arguments; computes all outputs)."""
    return evaluate(mu, omega, alpha, alpha0, lam)['DT_2']


def DU_1(mu, omega, alpha, alpha0, lam):
    """Output ``DU_1`` of :func:`evaluate` (same arguments; computes all outputs)."""
    return evaluate(mu, omega, alpha, alpha0, lam)['DU_1']


def DU_2(mu, omega, alpha, alpha0, lam):
    """Output ``DU_2`` of :func:`evaluate` (same arguments; computes all outputs)."""
    return evaluate(mu, omega, alpha, alpha0, lam)['DU_2']


def relax_ratio(mu, omega, alpha, alpha0, lam):
    """Output ``relax_ratio`` of :func:`evaluate` (same arguments; computes all outputs)."""
    return evaluate(mu, omega, alpha, alpha0, lam)['relax_ratio']


def Phi(mu, omega, alpha, alpha0, lam):
    """Output ``Phi`` of :func:`evaluate` (same arguments; computes all outputs)."""
    return evaluate(mu, omega, alpha, alpha0, lam)['Phi']


def detT_1(mu, omega, alpha, alpha0, lam):
    """Output ``detT_1`` of :func:`evaluate` (same arguments; computes all outputs)."""
    return evaluate(mu, omega, alpha, alpha0, lam)['detT_1']


def detT_2(mu, omega, alpha, alpha0, lam):
    """Output ``detT_2`` of :func:`evaluate` (same arguments; computes all outputs)."""
    return evaluate(mu, omega, alpha, alpha0, lam)['detT_2']


def det0_2(mu, omega, alpha, alpha0, lam):
    """Output ``det0_2`` of :func:`evaluate` (same arguments; computes all outputs)."""
    return evaluate(mu, omega, alpha, alpha0, lam)['det0_2']


def decay_1(mu, omega, alpha, alpha0, lam):
    """Output ``decay_1`` of :func:`evaluate` (same arguments; computes all outputs)."""
    return evaluate(mu, omega, alpha, alpha0, lam)['decay_1']


def decay_2(mu, omega, alpha, alpha0, lam):
    """Output ``decay_2`` of :func:`evaluate` (same arguments; computes all outputs)."""
    return evaluate(mu, omega, alpha, alpha0, lam)['decay_2']


def pstar(mu, omega, alpha, alpha0, lam):
    """Output ``pstar`` of :func:`evaluate` (same arguments; computes all outputs)."""
    return evaluate(mu, omega, alpha, alpha0, lam)['pstar']


def xi(mu, omega, alpha, alpha0, lam):
    """Output ``xi`` of :func:`evaluate` (same arguments; computes all outputs)."""
    return evaluate(mu, omega, alpha, alpha0, lam)['xi']


def Lambda_1(mu, omega, alpha, alpha0, lam):
    """Output ``Lambda_1`` of :func:`evaluate` (same arguments; computes all outputs)."""
    return evaluate(mu, omega, alpha, alpha0, lam)['Lambda_1']


def Lambda_g_1(mu, omega, alpha, alpha0, lam):
    """Output ``Lambda_g_1`` of :func:`evaluate` (same arguments; computes all outputs)."""
    return evaluate(mu, omega, alpha, alpha0, lam)['Lambda_g_1']


def Lambda_2(mu, omega, alpha, alpha0, lam):
    """Output ``Lambda_2`` of :func:`evaluate` (same arguments; computes all outputs)."""
    return evaluate(mu, omega, alpha, alpha0, lam)['Lambda_2']


def Lambda_g_2(mu, omega, alpha, alpha0, lam):
    """Output ``Lambda_g_2`` of :func:`evaluate` (same arguments; computes all outputs)."""
    return evaluate(mu, omega, alpha, alpha0, lam)['Lambda_g_2']
