# ----------------------------------------------------------------------------
# GENERATED FILE - DO NOT EDIT.
# Produced by sonine_gen.build (sonine_gen.engine.printers) from the scene "host_d3" with SymPy 1.14.0.
# Regenerate with `make`; CI fails when this file differs from a regeneration.
# ----------------------------------------------------------------------------

"""The grains alone (the host) of the general d = 3 suspension: their steady state, the inputs
of their first-order Chapman-Enskog problem at Sonine order N (derivations/host_sonine.py,
sonine_gen.host) and its second-Sonine solution a* (a5), c* (a6).  Inputs alpha, phi, tex;
same values as tracer_d3.

Inputs (``PARAMS``: name -> (low, high, doc); ``INTERVALS``: which ends are admitted):

* ``alpha`` in (0.0, 1.0]: grain-grain coefficient of restitution
* ``phi`` in (0.0, 0.6): solid volume fraction (2.9)
* ``tex`` in (0.0, inf): reduced bath temperature T_ex* (2.20)

Outputs of :func:`evaluate` (``OUTPUTS``: key -> meaning; dict of float64 arrays):

* ``theta``: theta = T/T_ex, granular temperature over bath temperature (2.18)
* ``gamma``: gamma* = lambda theta^(-1/2), reduced drag of the grains (2.20)
* ``zeta``: zeta*, reduced cooling rate of the grains (2.17)
* ``chi``: chi, contact value of the grains' pair distribution (5.1)
* ``phi_dlnchi``: phi dln chi/dphi, density derivative of the grains' contact value (5.1)
* ``Phi``: Phi, the coupling of D* to D^T* (b21)
* ``n_sigma_d``: n sigma^d = 6 phi/pi, reduced density of the grains (2.9)
* ``nu_kappa``: nu_kappa*, reduced collision frequency of the grains' heat flux (a7)
* ``a_star``: a* = nu T^2 a, the grains' thermal Sonine coefficient, 2nd Sonine (a5)
* ``c_star``: c* = nu n T c, the grains' density Sonine coefficient, 2nd Sonine (a6)
"""

import numpy

from ._runtime import _chunked, _monotone_newton, _prepare  # noqa: F401

SCENE = 'host_d3'
OPERATION_COUNT = 155  # SymPy count_ops of the emitted steps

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
    'gamma': 'gamma* = lambda theta^(-1/2), reduced drag of the grains (2.20)',
    'zeta': 'zeta*, reduced cooling rate of the grains (2.17)',
    'chi': "chi, contact value of the grains' pair distribution (5.1)",
    'phi_dlnchi': "phi dln chi/dphi, density derivative of the grains' contact value (5.1)",
    'Phi': 'Phi, the coupling of D* to D^T* (b21)',
    'n_sigma_d': 'n sigma^d = 6 phi/pi, reduced density of the grains (2.9)',
    'nu_kappa': "nu_kappa*, reduced collision frequency of the grains' heat flux (a7)",
    'a_star': "a* = nu T^2 a, the grains' thermal Sonine coefficient, 2nd Sonine (a5)",
    'c_star': "c* = nu n T c, the grains' density Sonine coefficient, 2nd Sonine (a6)",
}
OUTPUT_KEYS = tuple(OUTPUTS)


def evaluate(alpha, phi, tex):
    """All outputs of the scene 'host_d3' at the given parameters (numpy broadcasting).

    Raises ValueError naming the parameter when an input is outside its valid range,
    is NaN, or when the shapes do not broadcast.  Evaluated in cache-sized blocks
    (``_runtime.CHUNK`` points).
    """
    _args, _shape = _prepare(PARAMS, INTERVALS, {'alpha': alpha, 'phi': phi, 'tex': tex})
    return _chunked(_block, [_args[a] for a in ('alpha', 'phi', 'tex')], _shape, OUTPUT_KEYS)


def _block(alpha, phi, tex):
    """The formulas of the scene on 1-d arrays of valid inputs (one block of :func:`evaluate`)."""
    _c0_0 = (1/2)*phi
    _c0_1 = 1 - _c0_0
    _c0_2 = 1 - phi
    _c0_3 = (_c0_2*_c0_2*_c0_2)
    chi = _c0_1/_c0_3  # 5.1
    _c0_4 = _c0_2**(-1.0)
    _c0_5 = 10*_c0_4
    _c0_6 = numpy.sqrt(phi)
    _c0_7 = (3/2)*_c0_6 + 1
    R = _c0_3*_c0_7 + _c0_5*phi  # 2.10
    _c0_8 = _c0_2**2
    phi_dR = phi*((3/4)*_c0_3/_c0_6 + _c0_5 - 3*_c0_7*_c0_8 + 10*phi/_c0_8)
    phi_dlnchi = -_c0_0/_c0_1 + 3*_c0_4*phi
    _c0_9 = numpy.sqrt(2)
    lambda_ = (1/12)*numpy.pi*R*_c0_9/(phi*numpy.sqrt(tex))  # 2.20
    phi_dlnR = phi_dR/R
    zeta = (2/3)*numpy.sqrt(numpy.pi)*_c0_9*chi*(1 - alpha)*(alpha + 1)  # 2.17
    eps = (1/2)*zeta/lambda_  # 2.20.1
    _c0_10 = numpy.sqrt(3)
    z_theta = (3/2)*_c0_10*eps
    v_theta_guess = (2/3)*_c0_10*(numpy.cos((1/3)*numpy.arccos(numpy.minimum(1, z_theta))) + numpy.cosh((1/3)*numpy.arccosh(numpy.maximum(1, z_theta))) - 1)
    _h0_0 = -eps
    # u_theta: root of its residual (2.18); theta = (1+u)^-2 solves 2.18
    def _residual_u_theta(u_theta):
        _r1_0 = 3*u_theta**2
        return _h0_0 + _r1_0 + (u_theta*u_theta*u_theta) + 2*u_theta, _r1_0 + 6*u_theta + 2
    u_theta = _monotone_newton(_residual_u_theta, numpy.minimum(eps**(1/3), (1/2)*eps), guess=eps/(v_theta_guess*(v_theta_guess + 1)))
    theta = (1/((u_theta + 1)*(u_theta + 1)))  # 2.18
    gamma = lambda_/numpy.sqrt(theta)
    _c1_0 = alpha + 1
    nu_kappa = (8/15)*numpy.sqrt(2)*numpy.sqrt(numpy.pi)*_c1_0*chi*(49/16 - 33/16*alpha)  # a7
    _c1_1 = chi*phi
    a_star = ((3/5)*_c1_0**2*_c1_1*(2*alpha - 1) + 1)/(gamma + nu_kappa - 3/2*zeta)  # a5
    Phi_n = zeta*(-phi_dlnR + phi_dlnchi + 1)
    c_star = (Phi_n*a_star + (6/5)*_c1_0*_c1_1*alpha*(alpha - 1)*((1/2)*phi_dlnchi + 1))/(3*gamma + nu_kappa)  # a6
    return {
        'theta': theta,
        'gamma': gamma,
        'zeta': zeta,
        'chi': chi,
        'phi_dlnchi': phi_dlnchi,
        'Phi': Phi_n,
        'n_sigma_d': 6*phi/numpy.pi,
        'nu_kappa': nu_kappa,
        'a_star': a_star,
        'c_star': c_star,
    }
