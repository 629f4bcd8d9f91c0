# ----------------------------------------------------------------------------
# GENERATED FILE - DO NOT EDIT.
# Produced by sonine_gen.build (sonine_gen.engine.printers) from the scene "state_dry_d3" with SymPy 1.14.0.
# Regenerate with `make`; CI fails when this file differs from a regeneration.
# ----------------------------------------------------------------------------

"""State of the dry reference (homogeneous cooling state, d = 3) for its N-th Sonine runtime
(evaluate_dry(order=N)).  Same inputs and values as tracer_dry_d3.

Inputs (``PARAMS``: name -> (low, high, doc); ``INTERVALS``: which ends are admitted):

* ``mu`` in (0.0, inf): mass ratio m0/m
* ``omega`` in (0.0, inf): diameter ratio sigma0/sigma
* ``alpha`` in (0.0, 1.0]: grain-grain coefficient of restitution
* ``alpha0`` in (0.0, 1.0]: tracer-grain coefficient of restitution
* ``phi`` in (0.0, 0.6): solid volume fraction (2.9)

Outputs of :func:`evaluate` (``OUTPUTS``: key -> meaning; dict of float64 arrays):

* ``tau0``: tau0 = T0/T, tracer over granular temperature (2.29)
* ``zeta``: zeta*, reduced cooling rate of the grains (2.17)
* ``chi0``: chi0, contact value of the tracer-grain pair distribution (5.2)
* ``Phi``: Phi, the coupling of D* to D^T* (b21)
* ``phi_Delta_phi0``: phi Delta_phi0 = phi d tau0/d phi at fixed theta (d5)
* ``phi_dmu0``: phi d(mu0/T)/dphi, density derivative of the tracer's chemical potential (5.3)
* ``pstar``: p*, reduced pressure (3.15)
* ``xi``: xi = p* + phi dp*/dphi (Sec. VIII)
"""

import numpy

from ._runtime import _chunked, _monotone_newton, _prepare  # noqa: F401

SCENE = 'state_dry_d3'
OPERATION_COUNT = 362  # SymPy count_ops of the emitted steps

#: input name -> (low, high, meaning)
PARAMS = {
    'mu': (0.0, float('inf'), 'mass ratio m0/m'),
    'omega': (0.0, float('inf'), 'diameter ratio sigma0/sigma'),
    'alpha': (0.0, 1.0, 'grain-grain coefficient of restitution'),
    'alpha0': (0.0, 1.0, 'tracer-grain coefficient of restitution'),
    'phi': (0.0, 0.6, 'solid volume fraction (2.9)'),
}
#: input name -> valid interval; a round bracket excludes that end
INTERVALS = {'mu': '(0.0, inf)', 'omega': '(0.0, inf)', 'alpha': '(0.0, 1.0]', 'alpha0': '(0.0, 1.0]', 'phi': '(0.0, 0.6)'}
#: output key -> meaning (equation labels of the paper)
OUTPUTS = {
    'tau0': 'tau0 = T0/T, tracer over granular temperature (2.29)',
    'zeta': 'zeta*, reduced cooling rate of the grains (2.17)',
    'chi0': 'chi0, contact value of the tracer-grain pair distribution (5.2)',
    'Phi': 'Phi, the coupling of D* to D^T* (b21)',
    'phi_Delta_phi0': 'phi Delta_phi0 = phi d tau0/d phi at fixed theta (d5)',
    'phi_dmu0': "phi d(mu0/T)/dphi, density derivative of the tracer's chemical potential (5.3)",
    'pstar': 'p*, reduced pressure (3.15)',
    'xi': 'xi = p* + phi dp*/dphi (Sec. VIII)',
}
OUTPUT_KEYS = tuple(OUTPUTS)


def evaluate(mu, omega, alpha, alpha0, phi):
    """All outputs of the scene 'state_dry_d3' at the given parameters (numpy broadcasting).

    Raises ValueError naming the parameter when an input is outside its valid range,
    is NaN, or when the shapes do not broadcast.  Evaluated in cache-sized blocks
    (``_runtime.CHUNK`` points).
    """
    _args, _shape = _prepare(PARAMS, INTERVALS, {'mu': mu, 'omega': omega, 'alpha': alpha, 'alpha0': alpha0, 'phi': phi})
    return _chunked(_block, [_args[a] for a in ('mu', 'omega', 'alpha', 'alpha0', 'phi')], _shape, OUTPUT_KEYS)


def _block(mu, omega, alpha, alpha0, phi):
    """The formulas of the scene on 1-d arrays of valid inputs (one block of :func:`evaluate`)."""
    _c0_0 = (mu + 1)**(-1.0)
    M = _c0_0
    M0 = _c0_0*mu
    _c0_1 = (1/2)*phi
    _c0_2 = 1 - _c0_1
    _c0_3 = 1 - phi
    _c0_4 = (1/(_c0_3*_c0_3*_c0_3))
    _c0_5 = _c0_2*_c0_4
    chi = _c0_5  # 5.1
    _c0_6 = _c0_3**(-1.0)
    _c0_7 = (1/(_c0_3*_c0_3))
    _c0_8 = _c0_7*phi
    _c0_9 = omega + 1
    _c0_10 = _c0_9**(-1.0)
    _c0_11 = 3*omega
    _c0_12 = _c0_10*_c0_11
    _c0_13 = phi**2
    _c0_14 = omega**2
    _c0_15 = _c0_14/_c0_9**2
    _c0_16 = _c0_13*_c0_15
    chi0 = _c0_12*_c0_8 + 2*_c0_16*_c0_4 + _c0_6  # 5.2
    phi_dlnchi = -_c0_1/_c0_2 + 3*_c0_6*phi
    _c0_17 = 6*phi
    _c0_18 = _c0_4*phi
    _c0_19 = (1/(_c0_3*_c0_3*_c0_3*_c0_3))
    phi_dlnchi0 = phi*(_c0_10*_c0_17*_c0_4*omega + _c0_12*_c0_7 + 4*_c0_15*_c0_18 + 6*_c0_16*_c0_19 + _c0_7)/chi0
    _c0_20 = alpha + 1
    _c0_21 = 2*_c0_20*_c0_5
    _c0_22 = _c0_21*phi + 1
    pstar = _c0_22  # 3.15
    dpstar = _c0_22 + phi*(_c0_17*_c0_19*_c0_2*_c0_20 - _c0_18*_c0_20 + _c0_21)
    _c0_23 = 2 - phi
    _c0_24 = 3*_c0_13 - _c0_17 + 1
    phi_dmu0 = phi*(_c0_11*_c0_8 + 3*_c0_14*(2*_c0_23*_c0_4*phi + _c0_23*_c0_7 - _c0_6 - _c0_8) + 3*_c0_6*omega + _c0_6 - (omega*omega*omega)*(_c0_18*(_c0_17 - 6) + 3*_c0_19*_c0_24*phi + _c0_24*_c0_4 - 2*_c0_6))  # 5.3
    _c0_25 = numpy.sqrt(numpy.pi)
    _c0_26 = (2/3)*_c0_25
    zeta = numpy.sqrt(2)*_c0_20*_c0_26*chi*(1 - alpha)  # 2.17
    _c0_27 = M*mu
    _h0_0 = _c0_27
    _c0_28 = _c0_27*alpha0
    _h0_1 = _c0_28
    _h0_2 = M*alpha0 + M - 2
    _c0_29 = numpy.sqrt(mu)
    _c0_30 = M*chi0*(alpha0 + 1)*((1/2)*omega + 1/2)**2
    _c0_31 = _c0_30/_c0_29
    _h0_3 = -4/3*_c0_25*_c0_31
    _h0_4 = -zeta
    _h0_5 = -_c0_27
    _h0_6 = -_c0_28
    _h0_7 = -_c0_26*_c0_31
    _h0_8 = _c0_26*_c0_29*_c0_30
    # tau0: root of its residual; T0/T of the homogeneous cooling state (zeta0 = zeta)
    def _residual_tau0(tau0):
        _r1_0 = tau0**(-1.0)
        _r1_1 = numpy.sqrt(_r1_0*mu + 1)
        _r1_2 = _h0_0*_r1_0 + _h0_1*_r1_0 + _h0_2
        _r1_3 = _r1_1*_r1_2
        _r1_4 = numpy.sqrt(tau0)
        _r1_5 = _h0_3*_r1_4
        _r1_6 = _h0_4 + _r1_3*_r1_5
        _r1_7 = (1/(tau0*tau0))
        return _r1_6*tau0, _r1_6 + tau0*(_h0_7*_r1_3/_r1_4 + _h0_8*_r1_2/(_r1_1*(tau0*numpy.sqrt(tau0))) + _r1_1*_r1_5*(_h0_5*_r1_7 + _h0_6*_r1_7))
    tau0 = _monotone_newton(_residual_tau0, numpy.maximum(2*M0*((1/2)*alpha0 + 1/2)/(-M*((1/2)*alpha0 + 1/2) + 1), (9/16)*mu*zeta**2/(numpy.pi*M**2*chi0**2*(alpha0 + 1)**2*(((1/2)*omega + 1/2)*((1/2)*omega + 1/2)*((1/2)*omega + 1/2)*((1/2)*omega + 1/2))*(-M*((1/2)*alpha0 + 1/2) + 1)**2)))
    beta = mu/tau0  # 2.28
    _c1_0 = numpy.sqrt(numpy.pi)
    _c1_1 = 1/numpy.sqrt(beta)
    _c1_2 = ((1/2)*omega + 1/2)**2
    _c1_3 = alpha0 + 1
    _c1_4 = M*alpha0
    _c1_5 = M + _c1_4
    _c1_6 = M*beta + _c1_4*beta + _c1_5 - 2
    _c1_7 = M*_c1_0*_c1_1*_c1_2*_c1_3*_c1_6*chi0
    _c1_8 = numpy.sqrt(beta + 1)
    _c1_9 = (4/3)*_c1_8
    zeta0 = -_c1_7*_c1_9  # 2.25
    beta_dzeta0 = beta*(-M*_c1_0*_c1_1*_c1_2*_c1_3*_c1_5*_c1_9*chi0 + (2/3)*M*_c1_0*_c1_2*_c1_3*_c1_6*_c1_8*chi0/(beta*numpy.sqrt(beta)) - 2/3*_c1_7/_c1_8)
    phi_Delta_phi0 = tau0*(-phi_dlnchi*zeta + phi_dlnchi0*zeta0)/beta_dzeta0
    Phi_n = zeta*(phi_dlnchi + 1)
    return {
        'tau0': tau0,
        'zeta': zeta,
        'chi0': chi0,
        'Phi': Phi_n,
        'phi_Delta_phi0': phi_Delta_phi0,
        'phi_dmu0': phi_dmu0,
        'pstar': pstar,
        'xi': dpstar,
    }
