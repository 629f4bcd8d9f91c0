# ----------------------------------------------------------------------------
# GENERATED FILE - DO NOT EDIT.
# Produced by sonine_gen.build (sonine_gen.engine.printers) from the scene "nongaussian_d3" with SymPy 1.14.0.
# Regenerate with `make`; CI fails when this file differs from a regeneration.
# ----------------------------------------------------------------------------

"""The rates of the non-Gaussian steady state, d = 3 (issue 17; derivations/nongaussian.py):
zeta*, C4* of the grains and zeta0*, C40*, nu1* of the tracer as coefficients of 1, a2 and
a2_0 (first order in the fourth cumulants), with the tau0-derivatives that Newton's method
needs.  Inputs mu, alpha, alpha0 and tau0_m1 = tau0 - 1; sonine_gen.runtime.nongaussian solves
the steady state with them.  Host coefficients are per chi, tracer ones per chi0 sbar^2.

Inputs (``PARAMS``: name -> (low, high, doc); ``INTERVALS``: which ends are admitted):

* ``mu`` in (0.0, inf): mass ratio m0/m
* ``alpha`` in (0.0, 1.0]: grain-grain coefficient of restitution
* ``alpha0`` in (0.0, 1.0]: tracer-grain coefficient of restitution
* ``tau0_m1`` in (-1.0, inf): tau0 - 1, tau0 = T0/T the temperature ratio (2.29)

Outputs of :func:`evaluate` (``OUTPUTS``: key -> meaning; dict of float64 arrays):

* ``zeta_g``: zeta* per chi at a2 = 0 (2.17)
* ``zeta_a2``: d zeta*/d a2 per chi
* ``a2eq_g``: 2 zeta* + C4* per chi at a2 = 0: the collisional part of the grains' a2 equation
* ``a2eq_a2``: d(2 zeta* + C4*)/d a2 per chi
* ``zeta0_g``: zeta0* per chi0 sbar^2 at a2 = a2_0 = 0 (2.25)
* ``zeta0_a2``: d zeta0*/d a2 per chi0 sbar^2
* ``zeta0_a20``: d zeta0*/d a2_0 per chi0 sbar^2
* ``a20eq_g``: 2 zeta0* + C40* per chi0 sbar^2 at a2 = a2_0 = 0: the collisional part of the tracer's a2_0 equation
* ``a20eq_a2``: d(2 zeta0* + C40*)/d a2 per chi0 sbar^2
* ``a20eq_a20``: d(2 zeta0* + C40*)/d a2_0 per chi0 sbar^2
* ``nu1_g``: nu1* per chi0 sbar^2 at a2 = 0 (b3)
* ``nu1_a2``: d nu1*/d a2 per chi0 sbar^2
* ``zeta0_g_x``: d/d tau0 of zeta0_g: zeta0* per chi0 sbar^2 at a2 = a2_0 = 0 (2.25)
* ``zeta0_a2_x``: d/d tau0 of zeta0_a2: d zeta0*/d a2 per chi0 sbar^2
* ``zeta0_a20_x``: d/d tau0 of zeta0_a20: d zeta0*/d a2_0 per chi0 sbar^2
* ``a20eq_g_x``: d/d tau0 of a20eq_g: 2 zeta0* + C40* per chi0 sbar^2 at a2 = a2_0 = 0: the collisional part of the tracer's a2_0 equation
* ``a20eq_a2_x``: d/d tau0 of a20eq_a2: d(2 zeta0* + C40*)/d a2 per chi0 sbar^2
* ``a20eq_a20_x``: d/d tau0 of a20eq_a20: d(2 zeta0* + C40*)/d a2_0 per chi0 sbar^2
"""

import numpy

from ._runtime import _chunked, _monotone_newton, _prepare  # noqa: F401

SCENE = 'nongaussian_d3'
OPERATION_COUNT = 5  # SymPy count_ops of the emitted steps

#: input name -> (low, high, meaning)
PARAMS = {
    'mu': (0.0, float('inf'), 'mass ratio m0/m'),
    'alpha': (0.0, 1.0, 'grain-grain coefficient of restitution'),
    'alpha0': (0.0, 1.0, 'tracer-grain coefficient of restitution'),
    'tau0_m1': (-1.0, float('inf'), 'tau0 - 1, tau0 = T0/T the temperature ratio (2.29)'),
}
#: input name -> valid interval; a round bracket excludes that end
INTERVALS = {'mu': '(0.0, inf)', 'alpha': '(0.0, 1.0]', 'alpha0': '(0.0, 1.0]', 'tau0_m1': '(-1.0, inf)'}
#: output key -> meaning (equation labels of the paper)
OUTPUTS = {
    'zeta_g': 'zeta* per chi at a2 = 0 (2.17)',
    'zeta_a2': 'd zeta*/d a2 per chi',
    'a2eq_g': "2 zeta* + C4* per chi at a2 = 0: the collisional part of the grains' a2 equation",
    'a2eq_a2': 'd(2 zeta* + C4*)/d a2 per chi',
    'zeta0_g': 'zeta0* per chi0 sbar^2 at a2 = a2_0 = 0 (2.25)',
    'zeta0_a2': 'd zeta0*/d a2 per chi0 sbar^2',
    'zeta0_a20': 'd zeta0*/d a2_0 per chi0 sbar^2',
    'a20eq_g': "2 zeta0* + C40* per chi0 sbar^2 at a2 = a2_0 = 0: the collisional part of the tracer's a2_0 equation",
    'a20eq_a2': 'd(2 zeta0* + C40*)/d a2 per chi0 sbar^2',
    'a20eq_a20': 'd(2 zeta0* + C40*)/d a2_0 per chi0 sbar^2',
    'nu1_g': 'nu1* per chi0 sbar^2 at a2 = 0 (b3)',
    'nu1_a2': 'd nu1*/d a2 per chi0 sbar^2',
    'zeta0_g_x': 'd/d tau0 of zeta0_g: zeta0* per chi0 sbar^2 at a2 = a2_0 = 0 (2.25)',
    'zeta0_a2_x': 'd/d tau0 of zeta0_a2: d zeta0*/d a2 per chi0 sbar^2',
    'zeta0_a20_x': 'd/d tau0 of zeta0_a20: d zeta0*/d a2_0 per chi0 sbar^2',
    'a20eq_g_x': "d/d tau0 of a20eq_g: 2 zeta0* + C40* per chi0 sbar^2 at a2 = a2_0 = 0: the collisional part of the tracer's a2_0 equation",
    'a20eq_a2_x': 'd/d tau0 of a20eq_a2: d(2 zeta0* + C40*)/d a2 per chi0 sbar^2',
    'a20eq_a20_x': 'd/d tau0 of a20eq_a20: d(2 zeta0* + C40*)/d a2_0 per chi0 sbar^2',
}
OUTPUT_KEYS = tuple(OUTPUTS)


def evaluate(mu, alpha, alpha0, tau0_m1):
    """All outputs of the scene 'nongaussian_d3' at the given parameters (numpy broadcasting).

    Raises ValueError naming the parameter when an input is outside its valid range,
    is NaN, or when the shapes do not broadcast.  Evaluated in cache-sized blocks
    (``_runtime.CHUNK`` points).
    """
    _args, _shape = _prepare(PARAMS, INTERVALS, {'mu': mu, 'alpha': alpha, 'alpha0': alpha0, 'tau0_m1': tau0_m1})
    return _chunked(_block, [_args[a] for a in ('mu', 'alpha', 'alpha0', 'tau0_m1')], _shape, OUTPUT_KEYS)


def _block(mu, alpha, alpha0, tau0_m1):
    """The formulas of the scene on 1-d arrays of valid inputs (one block of :func:`evaluate`)."""
    _c0_0 = (mu + 1)**(-1.0)
    M = _c0_0
    M0 = _c0_0*mu
    one_m_alpha0 = 1 - alpha0
    return {
        'zeta_g': -2/3*numpy.sqrt(2)*numpy.sqrt(numpy.pi)*(alpha - 1)*(alpha + 1),
        'zeta_a2': -1/8*numpy.sqrt(2)*numpy.sqrt(numpy.pi)*(alpha - 1)*(alpha + 1),
        'a2eq_g': (2/15)*numpy.sqrt(2)*numpy.sqrt(numpy.pi)*(alpha - 1)*(alpha + 1)*(2*alpha**2 - 1),
        'a2eq_a2': (1/120)*numpy.sqrt(2)*numpy.sqrt(numpy.pi)*(alpha + 1)*(30*(alpha*alpha*alpha) - 30*alpha**2 + 177*alpha - 241),
        'zeta0_g': -4/3*numpy.sqrt(numpy.pi)*(2 - one_m_alpha0)*numpy.sqrt(M*tau0_m1 + 1)*(-M**2*one_m_alpha0*tau0_m1 - 2*M*M0*tau0_m1 - M*one_m_alpha0)/(numpy.sqrt(M0)*(tau0_m1 + 1)),
        'zeta0_a2': -1/6*numpy.sqrt(numpy.pi)*(M0*numpy.sqrt(M0))*(2 - one_m_alpha0)*(-3*M**2*one_m_alpha0*tau0_m1 - 3*M*one_m_alpha0 + 2*M*tau0_m1*(3*M + 1) + 8*M)/((tau0_m1 + 1)*((M*tau0_m1 + 1)*numpy.sqrt(M*tau0_m1 + 1))),
        'zeta0_a20': -1/6*numpy.sqrt(numpy.pi)*M**2*(2 - one_m_alpha0)*(tau0_m1 + 1)*(-3*M**2*one_m_alpha0*tau0_m1 - 6*M*M0*tau0_m1 - 3*M*one_m_alpha0 - 8*M0)/(numpy.sqrt(M0)*((M*tau0_m1 + 1)*numpy.sqrt(M*tau0_m1 + 1))),
        'a20eq_g': (8/15)*numpy.sqrt(numpy.pi)*(2 - one_m_alpha0)*(-2*(M*M*M*M*M*M)*(one_m_alpha0*one_m_alpha0*one_m_alpha0)*(tau0_m1*tau0_m1*tau0_m1) - 6*(M*M*M*M*M)*(one_m_alpha0*one_m_alpha0*one_m_alpha0)*tau0_m1**2 + 4*(M*M*M*M*M)*one_m_alpha0**2*(tau0_m1*tau0_m1*tau0_m1)*(3*M - 2) - 6*(M*M*M*M)*(one_m_alpha0*one_m_alpha0*one_m_alpha0)*tau0_m1 + 4*(M*M*M*M)*one_m_alpha0**2*tau0_m1**2*(7*M - 4) - (M*M*M*M)*one_m_alpha0*(tau0_m1*tau0_m1*tau0_m1)*(24*M**2 - 32*M + 9) - 2*(M*M*M)*M0*(tau0_m1*tau0_m1*tau0_m1)*(8*M**2 - 8*M + 1) - 4*(M*M*M)*M0*tau0_m1**2*(4*M - 3) - 2*(M*M*M)*M0*tau0_m1 - 2*(M*M*M)*(one_m_alpha0*one_m_alpha0*one_m_alpha0) + 4*(M*M*M)*one_m_alpha0**2*tau0_m1*(5*M - 2) + 4*(M*M*M)*one_m_alpha0**2 - (M*M*M)*one_m_alpha0*tau0_m1**2*(4*M - 1)*(10*M - 9) - (M*M*M)*one_m_alpha0*tau0_m1*(17*M - 14) - (M*M*M)*one_m_alpha0)/(M*numpy.sqrt(M0)*(tau0_m1 + 1)**2*numpy.sqrt(M*tau0_m1 + 1)),
        'a20eq_a2': (1/5)*numpy.sqrt(numpy.pi)*(M0*numpy.sqrt(M0))*(2 - one_m_alpha0)*(-10*(M*M*M*M*M*M)*(one_m_alpha0*one_m_alpha0*one_m_alpha0)*(tau0_m1*tau0_m1*tau0_m1) - 30*(M*M*M*M*M)*(one_m_alpha0*one_m_alpha0*one_m_alpha0)*tau0_m1**2 + 4*(M*M*M*M*M)*one_m_alpha0**2*(tau0_m1*tau0_m1*tau0_m1)*(15*M - 2) - 30*(M*M*M*M)*(one_m_alpha0*one_m_alpha0*one_m_alpha0)*tau0_m1 + 4*(M*M*M*M)*one_m_alpha0**2*tau0_m1**2*(43*M - 4) - (M*M*M*M)*one_m_alpha0*(tau0_m1*tau0_m1*tau0_m1)*(120*M**2 - 32*M - 3) - 10*(M*M*M)*(one_m_alpha0*one_m_alpha0*one_m_alpha0) + 4*(M*M*M)*one_m_alpha0**2*tau0_m1*(41*M - 2) + 52*(M*M*M)*one_m_alpha0**2 - (M*M*M)*one_m_alpha0*tau0_m1**2*(4*M - 1)*(82*M + 3) - (M*M*M)*one_m_alpha0*tau0_m1*(293*M - 38) - 85*(M*M*M)*one_m_alpha0 + 2*(M*M*M)*(tau0_m1*tau0_m1*tau0_m1)*(40*(M*M*M) - 16*M**2 - 3*M - 1) + 4*(M*M*M)*tau0_m1**2*(52*M**2 - 19*M - 3) + 10*(M*M*M)*tau0_m1*(17*M - 5) + 40*(M*M*M))/(M*(tau0_m1 + 1)**2*((M*tau0_m1 + 1)*(M*tau0_m1 + 1)*numpy.sqrt(M*tau0_m1 + 1))),
        'a20eq_a20': (1/15)*numpy.sqrt(numpy.pi)*M*(2 - one_m_alpha0)*(-30*(M*M*M*M*M*M)*(one_m_alpha0*one_m_alpha0*one_m_alpha0)*(tau0_m1*tau0_m1*tau0_m1) - 90*(M*M*M*M*M)*(one_m_alpha0*one_m_alpha0*one_m_alpha0)*tau0_m1**2 + 60*(M*M*M*M*M)*one_m_alpha0**2*(tau0_m1*tau0_m1*tau0_m1)*(3*M - 2) - 90*(M*M*M*M)*(one_m_alpha0*one_m_alpha0*one_m_alpha0)*tau0_m1 + 12*(M*M*M*M)*one_m_alpha0**2*tau0_m1**2*(43*M - 28) - 15*(M*M*M*M)*one_m_alpha0*(tau0_m1*tau0_m1*tau0_m1)*(24*M**2 - 32*M + 13) - 30*(M*M*M)*M0*(tau0_m1*tau0_m1*tau0_m1)*(8*M**2 - 8*M + 5) - 30*(M*M*M)*(one_m_alpha0*one_m_alpha0*one_m_alpha0) + 12*(M*M*M)*one_m_alpha0**2*tau0_m1*(41*M - 26) - 3*(M*M*M)*one_m_alpha0*tau0_m1**2*(328*M**2 - 430*M + 177) - 4*M**2*M0*tau0_m1**2*(156*M**2 - 153*M + 98) + 12*M**2*one_m_alpha0**2*(13*M - 8) - 3*M**2*one_m_alpha0*tau0_m1*(293*M**2 - 374*M + 156) - 2*M*M0*tau0_m1*(255*M**2 - 240*M + 164) - 3*M*one_m_alpha0*(85*M**2 - 104*M + 44) - 8*M0*(15*M**2 - 12*M + 10))/(numpy.sqrt(M0)*((M*tau0_m1 + 1)*(M*tau0_m1 + 1)*numpy.sqrt(M*tau0_m1 + 1))),
        'nu1_g': (4/3)*numpy.sqrt(numpy.pi)*M*(2 - one_m_alpha0)*numpy.sqrt(M*tau0_m1 + 1)/numpy.sqrt(M0),
        'nu1_a2': -1/6*numpy.sqrt(numpy.pi)*M*(M0*numpy.sqrt(M0))*(2 - one_m_alpha0)/((M*tau0_m1 + 1)*numpy.sqrt(M*tau0_m1 + 1)),
        'zeta0_g_x': -2/3*numpy.sqrt(numpy.pi)*M*(2 - one_m_alpha0)*(-M**2*one_m_alpha0*tau0_m1 - 2*M*M0*tau0_m1 - M*one_m_alpha0)/(numpy.sqrt(M0)*(tau0_m1 + 1)*numpy.sqrt(M*tau0_m1 + 1)) - 4/3*numpy.sqrt(numpy.pi)*(2 - one_m_alpha0)*numpy.sqrt(M*tau0_m1 + 1)*(-M**2*one_m_alpha0 - 2*M*M0)/(numpy.sqrt(M0)*(tau0_m1 + 1)) + (4/3)*numpy.sqrt(numpy.pi)*(2 - one_m_alpha0)*numpy.sqrt(M*tau0_m1 + 1)*(-M**2*one_m_alpha0*tau0_m1 - 2*M*M0*tau0_m1 - M*one_m_alpha0)/(numpy.sqrt(M0)*(tau0_m1 + 1)**2),
        'zeta0_a2_x': (1/4)*numpy.sqrt(numpy.pi)*M*(M0*numpy.sqrt(M0))*(2 - one_m_alpha0)*(-3*M**2*one_m_alpha0*tau0_m1 - 3*M*one_m_alpha0 + 2*M*tau0_m1*(3*M + 1) + 8*M)/((tau0_m1 + 1)*((M*tau0_m1 + 1)*(M*tau0_m1 + 1)*numpy.sqrt(M*tau0_m1 + 1))) - 1/6*numpy.sqrt(numpy.pi)*(M0*numpy.sqrt(M0))*(2 - one_m_alpha0)*(-3*M**2*one_m_alpha0 + 2*M*(3*M + 1))/((tau0_m1 + 1)*((M*tau0_m1 + 1)*numpy.sqrt(M*tau0_m1 + 1))) + (1/6)*numpy.sqrt(numpy.pi)*(M0*numpy.sqrt(M0))*(2 - one_m_alpha0)*(-3*M**2*one_m_alpha0*tau0_m1 - 3*M*one_m_alpha0 + 2*M*tau0_m1*(3*M + 1) + 8*M)/((tau0_m1 + 1)**2*((M*tau0_m1 + 1)*numpy.sqrt(M*tau0_m1 + 1))),
        'zeta0_a20_x': (1/4)*numpy.sqrt(numpy.pi)*(M*M*M)*(2 - one_m_alpha0)*(tau0_m1 + 1)*(-3*M**2*one_m_alpha0*tau0_m1 - 6*M*M0*tau0_m1 - 3*M*one_m_alpha0 - 8*M0)/(numpy.sqrt(M0)*((M*tau0_m1 + 1)*(M*tau0_m1 + 1)*numpy.sqrt(M*tau0_m1 + 1))) - 1/6*numpy.sqrt(numpy.pi)*M**2*(2 - one_m_alpha0)*(tau0_m1 + 1)*(-3*M**2*one_m_alpha0 - 6*M*M0)/(numpy.sqrt(M0)*((M*tau0_m1 + 1)*numpy.sqrt(M*tau0_m1 + 1))) - 1/6*numpy.sqrt(numpy.pi)*M**2*(2 - one_m_alpha0)*(-3*M**2*one_m_alpha0*tau0_m1 - 6*M*M0*tau0_m1 - 3*M*one_m_alpha0 - 8*M0)/(numpy.sqrt(M0)*((M*tau0_m1 + 1)*numpy.sqrt(M*tau0_m1 + 1))),
        'a20eq_g_x': -4/15*numpy.sqrt(numpy.pi)*(2 - one_m_alpha0)*(-2*(M*M*M*M*M*M)*(one_m_alpha0*one_m_alpha0*one_m_alpha0)*(tau0_m1*tau0_m1*tau0_m1) - 6*(M*M*M*M*M)*(one_m_alpha0*one_m_alpha0*one_m_alpha0)*tau0_m1**2 + 4*(M*M*M*M*M)*one_m_alpha0**2*(tau0_m1*tau0_m1*tau0_m1)*(3*M - 2) - 6*(M*M*M*M)*(one_m_alpha0*one_m_alpha0*one_m_alpha0)*tau0_m1 + 4*(M*M*M*M)*one_m_alpha0**2*tau0_m1**2*(7*M - 4) - (M*M*M*M)*one_m_alpha0*(tau0_m1*tau0_m1*tau0_m1)*(24*M**2 - 32*M + 9) - 2*(M*M*M)*M0*(tau0_m1*tau0_m1*tau0_m1)*(8*M**2 - 8*M + 1) - 4*(M*M*M)*M0*tau0_m1**2*(4*M - 3) - 2*(M*M*M)*M0*tau0_m1 - 2*(M*M*M)*(one_m_alpha0*one_m_alpha0*one_m_alpha0) + 4*(M*M*M)*one_m_alpha0**2*tau0_m1*(5*M - 2) + 4*(M*M*M)*one_m_alpha0**2 - (M*M*M)*one_m_alpha0*tau0_m1**2*(4*M - 1)*(10*M - 9) - (M*M*M)*one_m_alpha0*tau0_m1*(17*M - 14) - (M*M*M)*one_m_alpha0)/(numpy.sqrt(M0)*(tau0_m1 + 1)**2*((M*tau0_m1 + 1)*numpy.sqrt(M*tau0_m1 + 1))) + (8/15)*numpy.sqrt(numpy.pi)*(2 - one_m_alpha0)*(-6*(M*M*M*M*M*M)*(one_m_alpha0*one_m_alpha0*one_m_alpha0)*tau0_m1**2 - 12*(M*M*M*M*M)*(one_m_alpha0*one_m_alpha0*one_m_alpha0)*tau0_m1 + 12*(M*M*M*M*M)*one_m_alpha0**2*tau0_m1**2*(3*M - 2) - 6*(M*M*M*M)*(one_m_alpha0*one_m_alpha0*one_m_alpha0) + 8*(M*M*M*M)*one_m_alpha0**2*tau0_m1*(7*M - 4) - 3*(M*M*M*M)*one_m_alpha0*tau0_m1**2*(24*M**2 - 32*M + 9) - 6*(M*M*M)*M0*tau0_m1**2*(8*M**2 - 8*M + 1) - 8*(M*M*M)*M0*tau0_m1*(4*M - 3) - 2*(M*M*M)*M0 + 4*(M*M*M)*one_m_alpha0**2*(5*M - 2) - 2*(M*M*M)*one_m_alpha0*tau0_m1*(4*M - 1)*(10*M - 9) - (M*M*M)*one_m_alpha0*(17*M - 14))/(M*numpy.sqrt(M0)*(tau0_m1 + 1)**2*numpy.sqrt(M*tau0_m1 + 1)) - 16/15*numpy.sqrt(numpy.pi)*(2 - one_m_alpha0)*(-2*(M*M*M*M*M*M)*(one_m_alpha0*one_m_alpha0*one_m_alpha0)*(tau0_m1*tau0_m1*tau0_m1) - 6*(M*M*M*M*M)*(one_m_alpha0*one_m_alpha0*one_m_alpha0)*tau0_m1**2 + 4*(M*M*M*M*M)*one_m_alpha0**2*(tau0_m1*tau0_m1*tau0_m1)*(3*M - 2) - 6*(M*M*M*M)*(one_m_alpha0*one_m_alpha0*one_m_alpha0)*tau0_m1 + 4*(M*M*M*M)*one_m_alpha0**2*tau0_m1**2*(7*M - 4) - (M*M*M*M)*one_m_alpha0*(tau0_m1*tau0_m1*tau0_m1)*(24*M**2 - 32*M + 9) - 2*(M*M*M)*M0*(tau0_m1*tau0_m1*tau0_m1)*(8*M**2 - 8*M + 1) - 4*(M*M*M)*M0*tau0_m1**2*(4*M - 3) - 2*(M*M*M)*M0*tau0_m1 - 2*(M*M*M)*(one_m_alpha0*one_m_alpha0*one_m_alpha0) + 4*(M*M*M)*one_m_alpha0**2*tau0_m1*(5*M - 2) + 4*(M*M*M)*one_m_alpha0**2 - (M*M*M)*one_m_alpha0*tau0_m1**2*(4*M - 1)*(10*M - 9) - (M*M*M)*one_m_alpha0*tau0_m1*(17*M - 14) - (M*M*M)*one_m_alpha0)/(M*numpy.sqrt(M0)*((tau0_m1 + 1)*(tau0_m1 + 1)*(tau0_m1 + 1))*numpy.sqrt(M*tau0_m1 + 1)),
        'a20eq_a2_x': -1/2*numpy.sqrt(numpy.pi)*(M0*numpy.sqrt(M0))*(2 - one_m_alpha0)*(-10*(M*M*M*M*M*M)*(one_m_alpha0*one_m_alpha0*one_m_alpha0)*(tau0_m1*tau0_m1*tau0_m1) - 30*(M*M*M*M*M)*(one_m_alpha0*one_m_alpha0*one_m_alpha0)*tau0_m1**2 + 4*(M*M*M*M*M)*one_m_alpha0**2*(tau0_m1*tau0_m1*tau0_m1)*(15*M - 2) - 30*(M*M*M*M)*(one_m_alpha0*one_m_alpha0*one_m_alpha0)*tau0_m1 + 4*(M*M*M*M)*one_m_alpha0**2*tau0_m1**2*(43*M - 4) - (M*M*M*M)*one_m_alpha0*(tau0_m1*tau0_m1*tau0_m1)*(120*M**2 - 32*M - 3) - 10*(M*M*M)*(one_m_alpha0*one_m_alpha0*one_m_alpha0) + 4*(M*M*M)*one_m_alpha0**2*tau0_m1*(41*M - 2) + 52*(M*M*M)*one_m_alpha0**2 - (M*M*M)*one_m_alpha0*tau0_m1**2*(4*M - 1)*(82*M + 3) - (M*M*M)*one_m_alpha0*tau0_m1*(293*M - 38) - 85*(M*M*M)*one_m_alpha0 + 2*(M*M*M)*(tau0_m1*tau0_m1*tau0_m1)*(40*(M*M*M) - 16*M**2 - 3*M - 1) + 4*(M*M*M)*tau0_m1**2*(52*M**2 - 19*M - 3) + 10*(M*M*M)*tau0_m1*(17*M - 5) + 40*(M*M*M))/((tau0_m1 + 1)**2*((M*tau0_m1 + 1)*(M*tau0_m1 + 1)*(M*tau0_m1 + 1)*numpy.sqrt(M*tau0_m1 + 1))) + (1/5)*numpy.sqrt(numpy.pi)*(M0*numpy.sqrt(M0))*(2 - one_m_alpha0)*(-30*(M*M*M*M*M*M)*(one_m_alpha0*one_m_alpha0*one_m_alpha0)*tau0_m1**2 - 60*(M*M*M*M*M)*(one_m_alpha0*one_m_alpha0*one_m_alpha0)*tau0_m1 + 12*(M*M*M*M*M)*one_m_alpha0**2*tau0_m1**2*(15*M - 2) - 30*(M*M*M*M)*(one_m_alpha0*one_m_alpha0*one_m_alpha0) + 8*(M*M*M*M)*one_m_alpha0**2*tau0_m1*(43*M - 4) - 3*(M*M*M*M)*one_m_alpha0*tau0_m1**2*(120*M**2 - 32*M - 3) + 4*(M*M*M)*one_m_alpha0**2*(41*M - 2) - 2*(M*M*M)*one_m_alpha0*tau0_m1*(4*M - 1)*(82*M + 3) - (M*M*M)*one_m_alpha0*(293*M - 38) + 6*(M*M*M)*tau0_m1**2*(40*(M*M*M) - 16*M**2 - 3*M - 1) + 8*(M*M*M)*tau0_m1*(52*M**2 - 19*M - 3) + 10*(M*M*M)*(17*M - 5))/(M*(tau0_m1 + 1)**2*((M*tau0_m1 + 1)*(M*tau0_m1 + 1)*numpy.sqrt(M*tau0_m1 + 1))) - 2/5*numpy.sqrt(numpy.pi)*(M0*numpy.sqrt(M0))*(2 - one_m_alpha0)*(-10*(M*M*M*M*M*M)*(one_m_alpha0*one_m_alpha0*one_m_alpha0)*(tau0_m1*tau0_m1*tau0_m1) - 30*(M*M*M*M*M)*(one_m_alpha0*one_m_alpha0*one_m_alpha0)*tau0_m1**2 + 4*(M*M*M*M*M)*one_m_alpha0**2*(tau0_m1*tau0_m1*tau0_m1)*(15*M - 2) - 30*(M*M*M*M)*(one_m_alpha0*one_m_alpha0*one_m_alpha0)*tau0_m1 + 4*(M*M*M*M)*one_m_alpha0**2*tau0_m1**2*(43*M - 4) - (M*M*M*M)*one_m_alpha0*(tau0_m1*tau0_m1*tau0_m1)*(120*M**2 - 32*M - 3) - 10*(M*M*M)*(one_m_alpha0*one_m_alpha0*one_m_alpha0) + 4*(M*M*M)*one_m_alpha0**2*tau0_m1*(41*M - 2) + 52*(M*M*M)*one_m_alpha0**2 - (M*M*M)*one_m_alpha0*tau0_m1**2*(4*M - 1)*(82*M + 3) - (M*M*M)*one_m_alpha0*tau0_m1*(293*M - 38) - 85*(M*M*M)*one_m_alpha0 + 2*(M*M*M)*(tau0_m1*tau0_m1*tau0_m1)*(40*(M*M*M) - 16*M**2 - 3*M - 1) + 4*(M*M*M)*tau0_m1**2*(52*M**2 - 19*M - 3) + 10*(M*M*M)*tau0_m1*(17*M - 5) + 40*(M*M*M))/(M*((tau0_m1 + 1)*(tau0_m1 + 1)*(tau0_m1 + 1))*((M*tau0_m1 + 1)*(M*tau0_m1 + 1)*numpy.sqrt(M*tau0_m1 + 1))),
        'a20eq_a20_x': -1/6*numpy.sqrt(numpy.pi)*M**2*(2 - one_m_alpha0)*(-30*(M*M*M*M*M*M)*(one_m_alpha0*one_m_alpha0*one_m_alpha0)*(tau0_m1*tau0_m1*tau0_m1) - 90*(M*M*M*M*M)*(one_m_alpha0*one_m_alpha0*one_m_alpha0)*tau0_m1**2 + 60*(M*M*M*M*M)*one_m_alpha0**2*(tau0_m1*tau0_m1*tau0_m1)*(3*M - 2) - 90*(M*M*M*M)*(one_m_alpha0*one_m_alpha0*one_m_alpha0)*tau0_m1 + 12*(M*M*M*M)*one_m_alpha0**2*tau0_m1**2*(43*M - 28) - 15*(M*M*M*M)*one_m_alpha0*(tau0_m1*tau0_m1*tau0_m1)*(24*M**2 - 32*M + 13) - 30*(M*M*M)*M0*(tau0_m1*tau0_m1*tau0_m1)*(8*M**2 - 8*M + 5) - 30*(M*M*M)*(one_m_alpha0*one_m_alpha0*one_m_alpha0) + 12*(M*M*M)*one_m_alpha0**2*tau0_m1*(41*M - 26) - 3*(M*M*M)*one_m_alpha0*tau0_m1**2*(328*M**2 - 430*M + 177) - 4*M**2*M0*tau0_m1**2*(156*M**2 - 153*M + 98) + 12*M**2*one_m_alpha0**2*(13*M - 8) - 3*M**2*one_m_alpha0*tau0_m1*(293*M**2 - 374*M + 156) - 2*M*M0*tau0_m1*(255*M**2 - 240*M + 164) - 3*M*one_m_alpha0*(85*M**2 - 104*M + 44) - 8*M0*(15*M**2 - 12*M + 10))/(numpy.sqrt(M0)*((M*tau0_m1 + 1)*(M*tau0_m1 + 1)*(M*tau0_m1 + 1)*numpy.sqrt(M*tau0_m1 + 1))) + (1/15)*numpy.sqrt(numpy.pi)*M*(2 - one_m_alpha0)*(-90*(M*M*M*M*M*M)*(one_m_alpha0*one_m_alpha0*one_m_alpha0)*tau0_m1**2 - 180*(M*M*M*M*M)*(one_m_alpha0*one_m_alpha0*one_m_alpha0)*tau0_m1 + 180*(M*M*M*M*M)*one_m_alpha0**2*tau0_m1**2*(3*M - 2) - 90*(M*M*M*M)*(one_m_alpha0*one_m_alpha0*one_m_alpha0) + 24*(M*M*M*M)*one_m_alpha0**2*tau0_m1*(43*M - 28) - 45*(M*M*M*M)*one_m_alpha0*tau0_m1**2*(24*M**2 - 32*M + 13) - 90*(M*M*M)*M0*tau0_m1**2*(8*M**2 - 8*M + 5) + 12*(M*M*M)*one_m_alpha0**2*(41*M - 26) - 6*(M*M*M)*one_m_alpha0*tau0_m1*(328*M**2 - 430*M + 177) - 8*M**2*M0*tau0_m1*(156*M**2 - 153*M + 98) - 3*M**2*one_m_alpha0*(293*M**2 - 374*M + 156) - 2*M*M0*(255*M**2 - 240*M + 164))/(numpy.sqrt(M0)*((M*tau0_m1 + 1)*(M*tau0_m1 + 1)*numpy.sqrt(M*tau0_m1 + 1))),
    }
