# ----------------------------------------------------------------------------
# GENERATED FILE - DO NOT EDIT.
# Produced by sonine_gen.build (sonine_gen.engine.printers) from the scene "limits_weakly_inelastic_d3" with SymPy 1.14.0.
# Regenerate with `make`; CI fails when this file differs from a regeneration.
# ----------------------------------------------------------------------------

"""Dilute, mechanically equivalent tracer, d = 3, to first order in 1 - alpha: value at alpha = 1
plus (alpha - 1) * slope (outputs <key> and <key>_slope).

Inputs (``PARAMS``: name -> (low, high, doc); ``INTERVALS``: which ends are admitted):

* ``alpha`` in (0.0, 1.0]: grain-grain coefficient of restitution
* ``lam`` in (0.0, inf): lambda of 2.20, the reduced drag at theta = 1 (gamma* = lambda theta^(-1/2))

Outputs of :func:`evaluate` (``OUTPUTS``: key -> meaning; dict of float64 arrays):

* ``theta``: theta = T/T_ex, granular temperature over bath temperature (2.18): to first order in alpha - 1
* ``theta_slope``: d/dalpha of theta at alpha = 1
* ``D0_1``: D0*, reduced tracer diffusion coefficient (4.8), 1st Sonine: to first order in alpha - 1
* ``D0_1_slope``: d/dalpha of D0_1 at alpha = 1
* ``D0_2``: D0*, reduced tracer diffusion coefficient (4.8), 2nd Sonine: to first order in alpha - 1
* ``D0_2_slope``: d/dalpha of D0_2 at alpha = 1
* ``D_1``: D*, reduced mutual diffusion coefficient (4.8), 1st Sonine: to first order in alpha - 1
* ``D_1_slope``: d/dalpha of D_1 at alpha = 1
* ``D_2``: D*, reduced mutual diffusion coefficient (4.8), 2nd Sonine: to first order in alpha - 1
* ``D_2_slope``: d/dalpha of D_2 at alpha = 1
"""

import numpy

from ._runtime import _chunked, _monotone_newton, _prepare  # noqa: F401

SCENE = 'limits_weakly_inelastic_d3'
OPERATION_COUNT = 0  # SymPy count_ops of the emitted steps

#: input name -> (low, high, meaning)
PARAMS = {
    'alpha': (0.0, 1.0, 'grain-grain coefficient of restitution'),
    'lam': (0.0, float('inf'), 'lambda of 2.20, the reduced drag at theta = 1 (gamma* = lambda theta^(-1/2))'),
}
#: input name -> valid interval; a round bracket excludes that end
INTERVALS = {'alpha': '(0.0, 1.0]', 'lam': '(0.0, inf)'}
#: output key -> meaning (equation labels of the paper)
OUTPUTS = {
    'theta': 'theta = T/T_ex, granular temperature over bath temperature (2.18): to first order in alpha - 1',
    'theta_slope': 'd/dalpha of theta at alpha = 1',
    'D0_1': 'D0*, reduced tracer diffusion coefficient (4.8), 1st Sonine: to first order in alpha - 1',
    'D0_1_slope': 'd/dalpha of D0_1 at alpha = 1',
    'D0_2': 'D0*, reduced tracer diffusion coefficient (4.8), 2nd Sonine: to first order in alpha - 1',
    'D0_2_slope': 'd/dalpha of D0_2 at alpha = 1',
    'D_1': 'D*, reduced mutual diffusion coefficient (4.8), 1st Sonine: to first order in alpha - 1',
    'D_1_slope': 'd/dalpha of D_1 at alpha = 1',
    'D_2': 'D*, reduced mutual diffusion coefficient (4.8), 2nd Sonine: to first order in alpha - 1',
    'D_2_slope': 'd/dalpha of D_2 at alpha = 1',
}
OUTPUT_KEYS = tuple(OUTPUTS)


def evaluate(alpha, lam):
    """All outputs of the scene 'limits_weakly_inelastic_d3' at the given parameters (numpy broadcasting).

    Raises ValueError naming the parameter when an input is outside its valid range,
    is NaN, or when the shapes do not broadcast.  Evaluated in cache-sized blocks
    (``_runtime.CHUNK`` points).
    """
    _args, _shape = _prepare(PARAMS, INTERVALS, {'alpha': alpha, 'lam': lam})
    return _chunked(_block, [_args[a] for a in ('alpha', 'lam')], _shape, OUTPUT_KEYS)


def _block(alpha, lam):
    """The formulas of the scene on 1-d arrays of valid inputs (one block of :func:`evaluate`)."""
    return {
        'theta': 1 + (2/3)*numpy.sqrt(2)*numpy.sqrt(numpy.pi)*(alpha - 1)/lam,
        'theta_slope': (2/3)*numpy.sqrt(2)*numpy.sqrt(numpy.pi)/lam,
        'D0_1': -3*numpy.sqrt(2)*numpy.sqrt(numpy.pi)*(alpha - 1)/(3*lam + 4*numpy.sqrt(2)*numpy.sqrt(numpy.pi))**2 + 3/(3*lam + 4*numpy.sqrt(2)*numpy.sqrt(numpy.pi)),
        'D0_1_slope': -3*numpy.sqrt(2)*numpy.sqrt(numpy.pi)/(3*lam + 4*numpy.sqrt(2)*numpy.sqrt(numpy.pi))**2,
        'D0_2': 3*(alpha - 1)*(-4050*numpy.sqrt(2)*numpy.sqrt(numpy.pi)*lam**2 - 7740*numpy.pi*lam - 1483*numpy.sqrt(2)*(numpy.pi*numpy.sqrt(numpy.pi)))/(36450*(lam*lam*lam*lam) + 144990*numpy.sqrt(2)*numpy.sqrt(numpy.pi)*(lam*lam*lam) + 413649*numpy.pi*lam**2 + 249168*numpy.sqrt(2)*(numpy.pi*numpy.sqrt(numpy.pi))*lam + 107648*numpy.pi**2) + 3*(90*lam + 59*numpy.sqrt(2)*numpy.sqrt(numpy.pi))/(270*lam**2 + 537*numpy.sqrt(2)*numpy.sqrt(numpy.pi)*lam + 464*numpy.pi),
        'D0_2_slope': 3*(-4050*numpy.sqrt(2)*numpy.sqrt(numpy.pi)*lam**2 - 7740*numpy.pi*lam - 1483*numpy.sqrt(2)*(numpy.pi*numpy.sqrt(numpy.pi)))/(36450*(lam*lam*lam*lam) + 144990*numpy.sqrt(2)*numpy.sqrt(numpy.pi)*(lam*lam*lam) + 413649*numpy.pi*lam**2 + 249168*numpy.sqrt(2)*(numpy.pi*numpy.sqrt(numpy.pi))*lam + 107648*numpy.pi**2),
        'D_1': 3*numpy.sqrt(2)*numpy.sqrt(numpy.pi)*(alpha - 1)/(3*lam + 4*numpy.sqrt(2)*numpy.sqrt(numpy.pi))**2 - 3/(3*lam + 4*numpy.sqrt(2)*numpy.sqrt(numpy.pi)),
        'D_1_slope': 3*numpy.sqrt(2)*numpy.sqrt(numpy.pi)/(3*lam + 4*numpy.sqrt(2)*numpy.sqrt(numpy.pi))**2,
        'D_2': 6*(alpha - 1)*(123018750*numpy.sqrt(2)*numpy.sqrt(numpy.pi)*(lam*lam*lam*lam*lam*lam) + 740846250*numpy.pi*(lam*lam*lam*lam*lam) + 209010375*numpy.sqrt(2)*(numpy.pi*numpy.sqrt(numpy.pi))*(lam*lam*lam*lam) - 2110868775*numpy.pi**2*(lam*lam*lam) - 2208905640*numpy.sqrt(2)*(numpy.pi*numpy.pi*numpy.sqrt(numpy.pi))*lam**2 - 1536695808*(numpy.pi*numpy.pi*numpy.pi)*lam - 176156672*numpy.sqrt(2)*(numpy.pi*numpy.pi*numpy.pi*numpy.sqrt(numpy.pi)))/(2214337500*lam**8 + 13359836250*numpy.sqrt(2)*numpy.sqrt(numpy.pi)*lam**7 + 55592993250*numpy.pi*(lam*lam*lam*lam*lam*lam) + 28756820475*numpy.sqrt(2)*(numpy.pi*numpy.sqrt(numpy.pi))*(lam*lam*lam*lam*lam) - 125820118800*numpy.pi**2*(lam*lam*lam*lam) - 232475128704*numpy.sqrt(2)*(numpy.pi*numpy.pi*numpy.sqrt(numpy.pi))*(lam*lam*lam) - 322679052288*(numpy.pi*numpy.pi*numpy.pi)*lam**2 - 104003469312*numpy.sqrt(2)*(numpy.pi*numpy.pi*numpy.pi*numpy.sqrt(numpy.pi))*lam - 25573720064*(numpy.pi*numpy.pi*numpy.pi*numpy.pi)) + 3*(-90*lam - 59*numpy.sqrt(2)*numpy.sqrt(numpy.pi))/(270*lam**2 + 537*numpy.sqrt(2)*numpy.sqrt(numpy.pi)*lam + 464*numpy.pi),
        'D_2_slope': 6*(123018750*numpy.sqrt(2)*numpy.sqrt(numpy.pi)*(lam*lam*lam*lam*lam*lam) + 740846250*numpy.pi*(lam*lam*lam*lam*lam) + 209010375*numpy.sqrt(2)*(numpy.pi*numpy.sqrt(numpy.pi))*(lam*lam*lam*lam) - 2110868775*numpy.pi**2*(lam*lam*lam) - 2208905640*numpy.sqrt(2)*(numpy.pi*numpy.pi*numpy.sqrt(numpy.pi))*lam**2 - 1536695808*(numpy.pi*numpy.pi*numpy.pi)*lam - 176156672*numpy.sqrt(2)*(numpy.pi*numpy.pi*numpy.pi*numpy.sqrt(numpy.pi)))/(2214337500*lam**8 + 13359836250*numpy.sqrt(2)*numpy.sqrt(numpy.pi)*lam**7 + 55592993250*numpy.pi*(lam*lam*lam*lam*lam*lam) + 28756820475*numpy.sqrt(2)*(numpy.pi*numpy.sqrt(numpy.pi))*(lam*lam*lam*lam*lam) - 125820118800*numpy.pi**2*(lam*lam*lam*lam) - 232475128704*numpy.sqrt(2)*(numpy.pi*numpy.pi*numpy.sqrt(numpy.pi))*(lam*lam*lam) - 322679052288*(numpy.pi*numpy.pi*numpy.pi)*lam**2 - 104003469312*numpy.sqrt(2)*(numpy.pi*numpy.pi*numpy.pi*numpy.sqrt(numpy.pi))*lam - 25573720064*(numpy.pi*numpy.pi*numpy.pi*numpy.pi)),
    }
