# ----------------------------------------------------------------------------
# GENERATED FILE - DO NOT EDIT.
# Produced by derivations/build.py (sonine_gen.codegen, sonine_gen.ccodegen, sonine_gen.sheet) from the scene "limits_dilute_equivalent_d3" with SymPy 1.14.0.
# Regenerate with `make`; CI fails when this file differs from a regeneration.
# ----------------------------------------------------------------------------

"""Dilute limit for a mechanically equivalent tracer (mu = omega = 1, alpha0 = alpha), d = 3:
tau0 = 1, gamma0* = gamma*; 4.16 and 4.17 in closed form.

Inputs (valid ranges):

* ``alpha`` in (0.0, 1.0]: grain-grain coefficient of restitution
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

from ._runtime import _chunked, _monotone_newton, _prepare  # noqa: F401

SCENE = 'limits_dilute_equivalent_d3'
OUTPUT_KEYS = ('theta', 'tau0', 'gamma', 'gamma0', 'zeta', 'zeta0', 'nu1', 'nu2', 'nu3', 'nu4', 'nu5', 'nu6', 'D0_1', 'D0_2', 'D_1', 'D_2', 'DT_1', 'DT_2', 'DU_1', 'DU_2', 'relax_ratio', 'Phi', 'detT_1', 'detT_2', 'det0_2', 'decay_1', 'decay_2', 'pstar', 'xi', 'Lambda_1', 'Lambda_g_1', 'Lambda_2', 'Lambda_g_2')
OPERATION_COUNT = 260  # SymPy count_ops of the emitted steps

#: name -> (lo, hi, lo_open, hi_open, interval text)
_PARAMS = {
    'alpha': (0.0, 1.0, True, False, '(0.0, 1.0]'),
    'lam': (0.0, float('inf'), True, True, '(0.0, inf)'),
}


def evaluate(alpha, lam):
    """All outputs of the scene 'limits_dilute_equivalent_d3' at the given parameters (numpy broadcasting).

    Raises ValueError naming the parameter when an input is outside its valid range,
    is NaN, or when the shapes do not broadcast.  Evaluated in cache-sized blocks
    (``_runtime.CHUNK`` points).
    """
    _args, _shape = _prepare(_PARAMS, {'alpha': alpha, 'lam': lam})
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
    u_theta = _monotone_newton(_residual_u_theta, numpy.minimum(eps**(1/3), (1/2)*eps) + 0.0 * alpha, guess=eps/(v_theta_guess*(v_theta_guess + 1)) + 0.0 * alpha)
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


def theta(alpha, lam):
    """Output ``theta`` of :func:`evaluate` (same arguments; computes all outputs)."""
    return evaluate(alpha, lam)['theta']


def tau0(alpha, lam):
    """Output ``tau0`` of :func:`evaluate` (same arguments; computes all outputs)."""
    return evaluate(alpha, lam)['tau0']


def gamma(alpha, lam):
    """Output ``gamma`` of :func:`evaluate` (same arguments; computes all outputs)."""
    return evaluate(alpha, lam)['gamma']


def gamma0(alpha, lam):
    """Output ``gamma0`` of :func:`evaluate` (same arguments; computes all outputs)."""
    return evaluate(alpha, lam)['gamma0']


def zeta(alpha, lam):
    """Output ``zeta`` of :func:`evaluate` (same arguments; computes all outputs)."""
    return evaluate(alpha, lam)['zeta']


def zeta0(alpha, lam):
    """Output ``zeta0`` of :func:`evaluate` (same arguments; computes all outputs)."""
    return evaluate(alpha, lam)['zeta0']


def nu1(alpha, lam):
    """Output ``nu1`` of :func:`evaluate` (same arguments; computes all outputs)."""
    return evaluate(alpha, lam)['nu1']


def nu2(alpha, lam):
    """Output ``nu2`` of :func:`evaluate` (same arguments; computes all outputs)."""
    return evaluate(alpha, lam)['nu2']


def nu3(alpha, lam):
    """Output ``nu3`` of :func:`evaluate` (same arguments; computes all outputs)."""
    return evaluate(alpha, lam)['nu3']


def nu4(alpha, lam):
    """Output ``nu4`` of :func:`evaluate` (same arguments; computes all outputs)."""
    return evaluate(alpha, lam)['nu4']


def nu5(alpha, lam):
    """Output ``nu5`` of :func:`evaluate` (same arguments; computes all outputs)."""
    return evaluate(alpha, lam)['nu5']


def nu6(alpha, lam):
    """Output ``nu6`` of :func:`evaluate` (same arguments; computes all outputs)."""
    return evaluate(alpha, lam)['nu6']


def D0_1(alpha, lam):
    """Output ``D0_1`` of :func:`evaluate` (same arguments; computes all outputs)."""
    return evaluate(alpha, lam)['D0_1']


def D0_2(alpha, lam):
    """Output ``D0_2`` of :func:`evaluate` (same arguments; computes all outputs)."""
    return evaluate(alpha, lam)['D0_2']


def D_1(alpha, lam):
    """Output ``D_1`` of :func:`evaluate` (same arguments; computes all outputs)."""
    return evaluate(alpha, lam)['D_1']


def D_2(alpha, lam):
    """Output ``D_2`` of :func:`evaluate` (same arguments; computes all outputs)."""
    return evaluate(alpha, lam)['D_2']


def DT_1(alpha, lam):
    """Output ``DT_1`` of :func:`evaluate` (same arguments; computes all outputs)."""
    return evaluate(alpha, lam)['DT_1']


def DT_2(alpha, lam):
    """Output ``DT_2`` of :func:`evaluate` (same arguments; computes all outputs)."""
    return evaluate(alpha, lam)['DT_2']


def DU_1(alpha, lam):
    """Output ``DU_1`` of :func:`evaluate` (same arguments; computes all outputs)."""
    return evaluate(alpha, lam)['DU_1']


def DU_2(alpha, lam):
    """Output ``DU_2`` of :func:`evaluate` (same arguments; computes all outputs)."""
    return evaluate(alpha, lam)['DU_2']


def relax_ratio(alpha, lam):
    """Output ``relax_ratio`` of :func:`evaluate` (same arguments; computes all outputs)."""
    return evaluate(alpha, lam)['relax_ratio']


def Phi(alpha, lam):
    """Output ``Phi`` of :func:`evaluate` (same arguments; computes all outputs)."""
    return evaluate(alpha, lam)['Phi']


def detT_1(alpha, lam):
    """Output ``detT_1`` of :func:`evaluate` (same arguments; computes all outputs)."""
    return evaluate(alpha, lam)['detT_1']


def detT_2(alpha, lam):
    """Output ``detT_2`` of :func:`evaluate` (same arguments; computes all outputs)."""
    return evaluate(alpha, lam)['detT_2']


def det0_2(alpha, lam):
    """Output ``det0_2`` of :func:`evaluate` (same arguments; computes all outputs)."""
    return evaluate(alpha, lam)['det0_2']


def decay_1(alpha, lam):
    """Output ``decay_1`` of :func:`evaluate` (same arguments; computes all outputs)."""
    return evaluate(alpha, lam)['decay_1']


def decay_2(alpha, lam):
    """Output ``decay_2`` of :func:`evaluate` (same arguments; computes all outputs)."""
    return evaluate(alpha, lam)['decay_2']


def pstar(alpha, lam):
    """Output ``pstar`` of :func:`evaluate` (same arguments; computes all outputs)."""
    return evaluate(alpha, lam)['pstar']


def xi(alpha, lam):
    """Output ``xi`` of :func:`evaluate` (same arguments; computes all outputs)."""
    return evaluate(alpha, lam)['xi']


def Lambda_1(alpha, lam):
    """Output ``Lambda_1`` of :func:`evaluate` (same arguments; computes all outputs)."""
    return evaluate(alpha, lam)['Lambda_1']


def Lambda_g_1(alpha, lam):
    """Output ``Lambda_g_1`` of :func:`evaluate` (same arguments; computes all outputs)."""
    return evaluate(alpha, lam)['Lambda_g_1']


def Lambda_2(alpha, lam):
    """Output ``Lambda_2`` of :func:`evaluate` (same arguments; computes all outputs)."""
    return evaluate(alpha, lam)['Lambda_2']


def Lambda_g_2(alpha, lam):
    """Output ``Lambda_g_2`` of :func:`evaluate` (same arguments; computes all outputs)."""
    return evaluate(alpha, lam)['Lambda_g_2']
