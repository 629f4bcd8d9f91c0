# ----------------------------------------------------------------------------
# GENERATED FILE - DO NOT EDIT.
# Produced by sonine_gen.build (sonine_gen.engine.printers) from the scene "host_dilute_d3" with SymPy 1.14.0.
# Regenerate with `make`; CI fails when this file differs from a regeneration.
# ----------------------------------------------------------------------------

"""The grains alone (the host) in the dilute limit (phi -> 0 at fixed lambda), d = 3: steady
state, nu_kappa*, Phi and the second-Sonine a* (a5), c* (a6) (sonine_gen.host_dilute).
chi = 1 and no collisional transfer.  Same values as tracer_dilute_d3.

Inputs (``PARAMS``: name -> (low, high, doc); ``INTERVALS``: which ends are admitted):

* ``alpha`` in (0.0, 1.0]: grain-grain coefficient of restitution
* ``lam`` in (0.0, inf): lambda of 2.20, the reduced drag at theta = 1 (gamma* = lambda theta^(-1/2))

Outputs of :func:`evaluate` (``OUTPUTS``: key -> meaning; dict of float64 arrays):

* ``theta``: theta = T/T_ex, granular temperature over bath temperature (2.18)
* ``gamma``: gamma* = lambda theta^(-1/2), reduced drag of the grains (2.20)
* ``zeta``: zeta*, reduced cooling rate of the grains (2.17)
* ``Phi``: Phi, the coupling of D* to D^T* (b21)
* ``nu_kappa``: nu_kappa*, reduced collision frequency of the grains' heat flux (a7)
* ``a_star``: a* = nu T^2 a, the grains' thermal Sonine coefficient, 2nd Sonine (a5)
* ``c_star``: c* = nu n T c, the grains' density Sonine coefficient, 2nd Sonine (a6)
"""

import numpy

from ._runtime import _chunked, _monotone_newton, _prepare  # noqa: F401

SCENE = 'host_dilute_d3'
OPERATION_COUNT = 69  # SymPy count_ops of the emitted steps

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
    'gamma': 'gamma* = lambda theta^(-1/2), reduced drag of the grains (2.20)',
    'zeta': 'zeta*, reduced cooling rate of the grains (2.17)',
    'Phi': 'Phi, the coupling of D* to D^T* (b21)',
    'nu_kappa': "nu_kappa*, reduced collision frequency of the grains' heat flux (a7)",
    'a_star': "a* = nu T^2 a, the grains' thermal Sonine coefficient, 2nd Sonine (a5)",
    'c_star': "c* = nu n T c, the grains' density Sonine coefficient, 2nd Sonine (a6)",
}
OUTPUT_KEYS = tuple(OUTPUTS)


def evaluate(alpha, lam):
    """All outputs of the scene 'host_dilute_d3' at the given parameters (numpy broadcasting).

    Raises ValueError naming the parameter when an input is outside its valid range,
    is NaN, or when the shapes do not broadcast.  Evaluated in cache-sized blocks
    (``_runtime.CHUNK`` points).
    """
    _args, _shape = _prepare(PARAMS, INTERVALS, {'alpha': alpha, 'lam': lam})
    return _chunked(_block, [_args[a] for a in ('alpha', 'lam')], _shape, OUTPUT_KEYS)


def _block(alpha, lam):
    """The formulas of the scene on 1-d arrays of valid inputs (one block of :func:`evaluate`)."""
    zeta = (2/3)*numpy.sqrt(2)*numpy.sqrt(numpy.pi)*(1 - alpha)*(alpha + 1)  # 2.17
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
    gamma = lam/numpy.sqrt(theta)
    nu_kappa = (8/15)*numpy.sqrt(2)*numpy.sqrt(numpy.pi)*(49/16 - 33/16*alpha)*(alpha + 1)  # a7
    a_star = (gamma + nu_kappa - 3/2*zeta)**(-1.0)  # a5
    c_star = a_star*zeta/(3*gamma + nu_kappa)  # a6
    return {
        'theta': theta,
        'gamma': gamma,
        'zeta': zeta,
        'Phi': zeta,
        'nu_kappa': nu_kappa,
        'a_star': a_star,
        'c_star': c_star,
    }
