# ----------------------------------------------------------------------------
# GENERATED FILE - DO NOT EDIT.
# Produced by sonine_gen.build (sonine_gen.engine.printers) from the scene "state_dilute_d3" with SymPy 1.14.0.
# Regenerate with `make`; CI fails when this file differs from a regeneration.
# ----------------------------------------------------------------------------

"""Steady state of the dilute d = 3 scene for the N-th Sonine runtime (evaluate_dilute(order=N)):
chi0 = 1 and R0/R = 1 there.  Same inputs and values as tracer_dilute_d3.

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
* ``Phi``: Phi, the coupling of D* to D^T* (b21)
* ``Delta_theta0``: Delta_theta0 = d tau0/d theta, the tracer's temperature ratio response (d4)
* ``phi_Delta_phi0``: phi Delta_phi0 = phi d tau0/d phi at fixed theta (d5)
* ``phi_dmu0``: phi d(mu0/T)/dphi, density derivative of the tracer's chemical potential (5.3)
* ``pstar``: p*, reduced pressure (3.15)
* ``xi``: xi = p* + phi dp*/dphi (Sec. VIII)
"""

import numpy

from ._runtime import _chunked, _monotone_newton, _prepare  # noqa: F401

SCENE = 'state_dilute_d3'
OPERATION_COUNT = 308  # SymPy count_ops of the emitted steps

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
    'Phi': 'Phi, the coupling of D* to D^T* (b21)',
    'Delta_theta0': "Delta_theta0 = d tau0/d theta, the tracer's temperature ratio response (d4)",
    'phi_Delta_phi0': 'phi Delta_phi0 = phi d tau0/d phi at fixed theta (d5)',
    'phi_dmu0': "phi d(mu0/T)/dphi, density derivative of the tracer's chemical potential (5.3)",
    'pstar': 'p*, reduced pressure (3.15)',
    'xi': 'xi = p* + phi dp*/dphi (Sec. VIII)',
}
OUTPUT_KEYS = tuple(OUTPUTS)


def evaluate(mu, omega, alpha, alpha0, lam):
    """All outputs of the scene 'state_dilute_d3' at the given parameters (numpy broadcasting).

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
    gamma0 = lambda0/numpy.sqrt(theta)
    _c2_0 = tau0**(-1.0)
    beta = _c2_0*mu  # 2.28
    _c2_1 = alpha0 + 1
    s0 = M0*_c2_0*_c2_1*tau0_m1 + one_m_alpha0
    _c2_2 = beta + 1
    _c2_3 = numpy.sqrt(numpy.pi)/numpy.sqrt(beta)
    zeta0 = (4/3)*M*_c2_1*numpy.sqrt(_c2_2)*_c2_3*s0*((1/2)*omega + 1/2)**2  # 2.25
    beta_dzeta0 = -1/6*_c2_3*(omega + 1)**2*(s0 - 2)*(2*beta*s0 - 4*beta - s0)/(_c2_2*numpy.sqrt(_c2_2))
    _c2_4 = (theta*theta*theta)
    _c2_5 = (theta*theta*theta*theta*theta)
    _c2_6 = (theta*theta*theta*theta*theta*numpy.sqrt(theta))
    _c2_7 = (theta*theta*theta*theta)
    _c2_8 = 2*lambda0
    Delta_theta0 = -_c2_4*(-lam*tau0*theta + 3*lam*tau0 + lambda0*tau0*theta - 3*lambda0)/(-_c2_5*_c2_8 - _c2_5*lam + _c2_6*beta_dzeta0 - _c2_6*zeta0 + 3*_c2_7*lam)  # d4
    _c2_9 = (theta*theta*theta*numpy.sqrt(theta))
    _c2_10 = theta**2
    _c2_11 = 2*lam
    phi_Delta_phi0 = -(-Delta_theta0*_c2_11*_c2_7 + 2*Delta_theta0*_c2_4*lam - _c2_10*_c2_8 + 2*_c2_10*lam*tau0 - _c2_11*_c2_4*tau0 + 2*_c2_4*lambda0*tau0)/(-_c2_4*_c2_8 + _c2_9*beta_dzeta0 - _c2_9*zeta0)  # d5
    return {
        'theta': theta,
        'tau0': tau0,
        'gamma': gamma,
        'gamma0': gamma0,
        'zeta': zeta,
        'Phi': zeta,
        'Delta_theta0': Delta_theta0,
        'phi_Delta_phi0': phi_Delta_phi0,
        'phi_dmu0': 0,
        'pstar': 1,
        'xi': 1,
    }
