# ----------------------------------------------------------------------------
# GENERATED FILE - DO NOT EDIT.
# Produced by derivations/build.py (sonine_gen.codegen, sonine_gen.ccodegen, sonine_gen.sheet) from the scene "limits_equivalent_d3" with SymPy 1.14.0.
# Regenerate with `make`; CI fails when this file differs from a regeneration.
# ----------------------------------------------------------------------------

"""Mechanically equivalent tracer at finite density (mu = omega = 1, alpha0 = alpha), d = 3:
tau0 = 1; D^T* = D_U* = 0 and D0* = -D* (4.15, Sec. VIII A).

Inputs (valid ranges):

* ``alpha`` in (0.0, 1.0]: grain-grain coefficient of restitution
* ``phi`` in (0.0, 0.6): solid volume fraction (2.9)
* ``tex`` in (0.0, inf): reduced bath temperature T_ex* (2.20)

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

SCENE = 'limits_equivalent_d3'
OUTPUT_KEYS = ('theta', 'tau0', 'gamma', 'gamma0', 'zeta', 'zeta0', 'nu1', 'nu2', 'nu3', 'nu4', 'nu5', 'nu6', 'D0_1', 'D0_2', 'D_1', 'D_2', 'DT_1', 'DT_2', 'DU_1', 'DU_2', 'relax_ratio', 'Phi', 'detT_1', 'detT_2', 'det0_2', 'decay_1', 'decay_2', 'pstar', 'xi', 'Lambda_1', 'Lambda_g_1', 'Lambda_2', 'Lambda_g_2')
OPERATION_COUNT = 442  # SymPy count_ops of the emitted steps

#: name -> (lo, hi, lo_open, hi_open, interval text)
_PARAMS = {
    'alpha': (0.0, 1.0, True, False, '(0.0, 1.0]'),
    'phi': (0.0, 0.6, True, True, '(0.0, 0.6)'),
    'tex': (0.0, float('inf'), True, True, '(0.0, inf)'),
}


def evaluate(alpha, phi, tex):
    """All outputs of the scene 'limits_equivalent_d3' at the given parameters (numpy broadcasting).

    Raises ValueError naming the parameter when an input is outside its valid range,
    is NaN, or when the shapes do not broadcast.  Evaluated in cache-sized blocks
    (``_runtime.CHUNK`` points).
    """
    _args, _shape = _prepare(_PARAMS, {'alpha': alpha, 'phi': phi, 'tex': tex})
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
    u_theta = _monotone_newton(_residual_u_theta, numpy.minimum(eps**(1/3), (1/2)*eps) + 0.0 * alpha, guess=eps/(v_theta_guess*(v_theta_guess + 1)) + 0.0 * alpha)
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


def theta(alpha, phi, tex):
    """Output ``theta`` of :func:`evaluate` (same arguments; computes all outputs)."""
    return evaluate(alpha, phi, tex)['theta']


def tau0(alpha, phi, tex):
    """Output ``tau0`` of :func:`evaluate` (same arguments; computes all outputs)."""
    return evaluate(alpha, phi, tex)['tau0']


def gamma(alpha, phi, tex):
    """Output ``gamma`` of :func:`evaluate` (same arguments; computes all outputs)."""
    return evaluate(alpha, phi, tex)['gamma']


def gamma0(alpha, phi, tex):
    """Output ``gamma0`` of :func:`evaluate` (same arguments; computes all outputs)."""
    return evaluate(alpha, phi, tex)['gamma0']


def zeta(alpha, phi, tex):
    """Output ``zeta`` of :func:`evaluate` (same arguments; computes all outputs)."""
    return evaluate(alpha, phi, tex)['zeta']


def zeta0(alpha, phi, tex):
    """Output ``zeta0`` of :func:`evaluate` (same arguments; computes all outputs)."""
    return evaluate(alpha, phi, tex)['zeta0']


def nu1(alpha, phi, tex):
    """Output ``nu1`` of :func:`evaluate` (same arguments; computes all outputs)."""
    return evaluate(alpha, phi, tex)['nu1']


def nu2(alpha, phi, tex):
    """Output ``nu2`` of :func:`evaluate` (same arguments; computes all outputs)."""
    return evaluate(alpha, phi, tex)['nu2']


def nu3(alpha, phi, tex):
    """Output ``nu3`` of :func:`evaluate` (same arguments; computes all outputs)."""
    return evaluate(alpha, phi, tex)['nu3']


def nu4(alpha, phi, tex):
    """Output ``nu4`` of :func:`evaluate` (same arguments; computes all outputs)."""
    return evaluate(alpha, phi, tex)['nu4']


def nu5(alpha, phi, tex):
    """Output ``nu5`` of :func:`evaluate` (same arguments; computes all outputs)."""
    return evaluate(alpha, phi, tex)['nu5']


def nu6(alpha, phi, tex):
    """Output ``nu6`` of :func:`evaluate` (same arguments; computes all outputs)."""
    return evaluate(alpha, phi, tex)['nu6']


def D0_1(alpha, phi, tex):
    """Output ``D0_1`` of :func:`evaluate` (same arguments; computes all outputs)."""
    return evaluate(alpha, phi, tex)['D0_1']


def D0_2(alpha, phi, tex):
    """Output ``D0_2`` of :func:`evaluate` (same arguments; computes all outputs)."""
    return evaluate(alpha, phi, tex)['D0_2']


def D_1(alpha, phi, tex):
    """Output ``D_1`` of :func:`evaluate` (same arguments; computes all outputs)."""
    return evaluate(alpha, phi, tex)['D_1']


def D_2(alpha, phi, tex):
    """Output ``D_2`` of :func:`evaluate` (same arguments; computes all outputs)."""
    return evaluate(alpha, phi, tex)['D_2']


def DT_1(alpha, phi, tex):
    """Output ``DT_1`` of :func:`evaluate` (same arguments; computes all outputs)."""
    return evaluate(alpha, phi, tex)['DT_1']


def DT_2(alpha, phi, tex):
    """Output ``DT_2`` of :func:`evaluate` (same arguments; computes all outputs)."""
    return evaluate(alpha, phi, tex)['DT_2']


def DU_1(alpha, phi, tex):
    """Output ``DU_1`` of :func:`evaluate` (same arguments; computes all outputs)."""
    return evaluate(alpha, phi, tex)['DU_1']


def DU_2(alpha, phi, tex):
    """Output ``DU_2`` of :func:`evaluate` (same arguments; computes all outputs)."""
    return evaluate(alpha, phi, tex)['DU_2']


def relax_ratio(alpha, phi, tex):
    """Output ``relax_ratio`` of :func:`evaluate` (same arguments; computes all outputs)."""
    return evaluate(alpha, phi, tex)['relax_ratio']


def Phi(alpha, phi, tex):
    """Output ``Phi`` of :func:`evaluate` (same arguments; computes all outputs)."""
    return evaluate(alpha, phi, tex)['Phi']


def detT_1(alpha, phi, tex):
    """Output ``detT_1`` of :func:`evaluate` (same arguments; computes all outputs)."""
    return evaluate(alpha, phi, tex)['detT_1']


def detT_2(alpha, phi, tex):
    """Output ``detT_2`` of :func:`evaluate` (same arguments; computes all outputs)."""
    return evaluate(alpha, phi, tex)['detT_2']


def det0_2(alpha, phi, tex):
    """Output ``det0_2`` of :func:`evaluate` (same arguments; computes all outputs)."""
    return evaluate(alpha, phi, tex)['det0_2']


def decay_1(alpha, phi, tex):
    """Output ``decay_1`` of :func:`evaluate` (same arguments; computes all outputs)."""
    return evaluate(alpha, phi, tex)['decay_1']


def decay_2(alpha, phi, tex):
    """Output ``decay_2`` of :func:`evaluate` (same arguments; computes all outputs)."""
    return evaluate(alpha, phi, tex)['decay_2']


def pstar(alpha, phi, tex):
    """Output ``pstar`` of :func:`evaluate` (same arguments; computes all outputs)."""
    return evaluate(alpha, phi, tex)['pstar']


def xi(alpha, phi, tex):
    """Output ``xi`` of :func:`evaluate` (same arguments; computes all outputs)."""
    return evaluate(alpha, phi, tex)['xi']


def Lambda_1(alpha, phi, tex):
    """Output ``Lambda_1`` of :func:`evaluate` (same arguments; computes all outputs)."""
    return evaluate(alpha, phi, tex)['Lambda_1']


def Lambda_g_1(alpha, phi, tex):
    """Output ``Lambda_g_1`` of :func:`evaluate` (same arguments; computes all outputs)."""
    return evaluate(alpha, phi, tex)['Lambda_g_1']


def Lambda_2(alpha, phi, tex):
    """Output ``Lambda_2`` of :func:`evaluate` (same arguments; computes all outputs)."""
    return evaluate(alpha, phi, tex)['Lambda_2']


def Lambda_g_2(alpha, phi, tex):
    """Output ``Lambda_g_2`` of :func:`evaluate` (same arguments; computes all outputs)."""
    return evaluate(alpha, phi, tex)['Lambda_g_2']
