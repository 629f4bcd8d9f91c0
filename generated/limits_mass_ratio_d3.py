# ----------------------------------------------------------------------------
# GENERATED FILE - DO NOT EDIT.
# Produced by sonine_gen.build (sonine_gen.engine.printers) from the scene "limits_mass_ratio_d3" with SymPy 1.14.0.
# Regenerate with `make`; CI fails when this file differs from a regeneration.
# ----------------------------------------------------------------------------

"""Elastic suspension at finite density, d = 3: leading order of each coefficient as mu -> 0
(suffix _lorentz) and mu -> oo (suffix _brownian); the coefficient of mu^k in the other quantities.

Inputs (``PARAMS``: name -> (low, high, doc); ``INTERVALS``: which ends are admitted):

* ``mu`` in (0.0, inf): mass ratio m0/m
* ``omega`` in (0.0, inf): diameter ratio sigma0/sigma
* ``phi`` in (0.0, 0.6): solid volume fraction (2.9)
* ``tex`` in (0.0, inf): reduced bath temperature T_ex* (2.20)

Outputs of :func:`evaluate` (``OUTPUTS``: key -> meaning; dict of float64 arrays):

* ``D0_1_lorentz``: D0*, reduced tracer diffusion coefficient (4.8), 1st Sonine: leading term as mu -> 0
* ``D0_2_lorentz``: D0*, reduced tracer diffusion coefficient (4.8), 2nd Sonine: leading term as mu -> 0
* ``D_1_lorentz``: D*, reduced mutual diffusion coefficient (4.8), 1st Sonine: leading term as mu -> 0
* ``D_2_lorentz``: D*, reduced mutual diffusion coefficient (4.8), 2nd Sonine: leading term as mu -> 0
* ``DT_1_lorentz``: D^T*, reduced thermal diffusion coefficient (4.8), 1st Sonine: leading term as mu -> 0
* ``DT_2_lorentz``: D^T*, reduced thermal diffusion coefficient (4.8), 2nd Sonine: leading term as mu -> 0
* ``DU_1_lorentz``: D_U*, reduced velocity diffusion coefficient (4.9), 1st Sonine: leading term as mu -> 0
* ``DU_2_lorentz``: D_U*, reduced velocity diffusion coefficient (4.9), 2nd Sonine: leading term as mu -> 0
* ``D0_1_brownian``: D0*, reduced tracer diffusion coefficient (4.8), 1st Sonine: leading term as mu -> oo
* ``D0_2_brownian``: D0*, reduced tracer diffusion coefficient (4.8), 2nd Sonine: leading term as mu -> oo
* ``D_1_brownian``: D*, reduced mutual diffusion coefficient (4.8), 1st Sonine: leading term as mu -> oo
* ``D_2_brownian``: D*, reduced mutual diffusion coefficient (4.8), 2nd Sonine: leading term as mu -> oo
* ``DT_1_brownian``: D^T*, reduced thermal diffusion coefficient (4.8), 1st Sonine: leading term as mu -> oo
* ``DT_2_brownian``: D^T*, reduced thermal diffusion coefficient (4.8), 2nd Sonine: leading term as mu -> oo
* ``DU_1_brownian``: D_U*, reduced velocity diffusion coefficient (4.9), 1st Sonine: leading term as mu -> oo
* ``DU_2_brownian``: D_U*, reduced velocity diffusion coefficient (4.9), 2nd Sonine: leading term as mu -> oo
"""

import numpy

from ._runtime import _chunked, _monotone_newton, _prepare  # noqa: F401

SCENE = 'limits_mass_ratio_d3'
OPERATION_COUNT = 151  # SymPy count_ops of the emitted steps

#: input name -> (low, high, meaning)
PARAMS = {
    'mu': (0.0, float('inf'), 'mass ratio m0/m'),
    'omega': (0.0, float('inf'), 'diameter ratio sigma0/sigma'),
    'phi': (0.0, 0.6, 'solid volume fraction (2.9)'),
    'tex': (0.0, float('inf'), 'reduced bath temperature T_ex* (2.20)'),
}
#: input name -> valid interval; a round bracket excludes that end
INTERVALS = {'mu': '(0.0, inf)', 'omega': '(0.0, inf)', 'phi': '(0.0, 0.6)', 'tex': '(0.0, inf)'}
#: output key -> meaning (equation labels of the paper)
OUTPUTS = {
    'D0_1_lorentz': 'D0*, reduced tracer diffusion coefficient (4.8), 1st Sonine: leading term as mu -> 0',
    'D0_2_lorentz': 'D0*, reduced tracer diffusion coefficient (4.8), 2nd Sonine: leading term as mu -> 0',
    'D_1_lorentz': 'D*, reduced mutual diffusion coefficient (4.8), 1st Sonine: leading term as mu -> 0',
    'D_2_lorentz': 'D*, reduced mutual diffusion coefficient (4.8), 2nd Sonine: leading term as mu -> 0',
    'DT_1_lorentz': 'D^T*, reduced thermal diffusion coefficient (4.8), 1st Sonine: leading term as mu -> 0',
    'DT_2_lorentz': 'D^T*, reduced thermal diffusion coefficient (4.8), 2nd Sonine: leading term as mu -> 0',
    'DU_1_lorentz': 'D_U*, reduced velocity diffusion coefficient (4.9), 1st Sonine: leading term as mu -> 0',
    'DU_2_lorentz': 'D_U*, reduced velocity diffusion coefficient (4.9), 2nd Sonine: leading term as mu -> 0',
    'D0_1_brownian': 'D0*, reduced tracer diffusion coefficient (4.8), 1st Sonine: leading term as mu -> oo',
    'D0_2_brownian': 'D0*, reduced tracer diffusion coefficient (4.8), 2nd Sonine: leading term as mu -> oo',
    'D_1_brownian': 'D*, reduced mutual diffusion coefficient (4.8), 1st Sonine: leading term as mu -> oo',
    'D_2_brownian': 'D*, reduced mutual diffusion coefficient (4.8), 2nd Sonine: leading term as mu -> oo',
    'DT_1_brownian': 'D^T*, reduced thermal diffusion coefficient (4.8), 1st Sonine: leading term as mu -> oo',
    'DT_2_brownian': 'D^T*, reduced thermal diffusion coefficient (4.8), 2nd Sonine: leading term as mu -> oo',
    'DU_1_brownian': 'D_U*, reduced velocity diffusion coefficient (4.9), 1st Sonine: leading term as mu -> oo',
    'DU_2_brownian': 'D_U*, reduced velocity diffusion coefficient (4.9), 2nd Sonine: leading term as mu -> oo',
}
OUTPUT_KEYS = tuple(OUTPUTS)


def evaluate(mu, omega, phi, tex):
    """All outputs of the scene 'limits_mass_ratio_d3' at the given parameters (numpy broadcasting).

    Raises ValueError naming the parameter when an input is outside its valid range,
    is NaN, or when the shapes do not broadcast.  Evaluated in cache-sized blocks
    (``_runtime.CHUNK`` points).
    """
    _args, _shape = _prepare(PARAMS, INTERVALS, {'mu': mu, 'omega': omega, 'phi': phi, 'tex': tex})
    return _chunked(_block, [_args[a] for a in ('mu', 'omega', 'phi', 'tex')], _shape, OUTPUT_KEYS)


def _block(mu, omega, phi, tex):
    """The formulas of the scene on 1-d arrays of valid inputs (one block of :func:`evaluate`)."""
    _c0_0 = omega + 1
    _c0_1 = _c0_0**2
    _c0_2 = phi - 1
    _c0_3 = (_c0_2*_c0_2*_c0_2)
    _c0_4 = _c0_3**(-1.0)
    _c0_5 = phi**2
    _c0_6 = omega**2
    _c0_7 = _c0_5*_c0_6
    _c0_8 = _c0_2**2
    chi0 = _c0_4*(3*_c0_0*_c0_2*omega*phi - _c0_1*_c0_8 - 2*_c0_7)/_c0_1  # 5.2
    _c0_9 = (_c0_2*_c0_2*_c0_2*_c0_2)
    R = (1/2)*(_c0_9*(-3*numpy.sqrt(phi) - 2) - 20*phi)/_c0_2  # 2.10
    _c0_10 = omega*phi
    R0 = R + (1/500)*(R - 1)*(omega - 1)*(_c0_10*(5669*_c0_5 - 4548*phi + 1330) + 500)  # 2.21
    _c0_11 = phi - 2
    _c0_12 = 2*phi
    _c0_13 = _c0_11*_c0_12
    pstar = _c0_4*(_c0_13 + _c0_3)  # 3.15
    _c0_14 = 3*phi
    dpstar = (_c0_12*(-_c0_11*_c0_14 + 2*_c0_8) + _c0_13*_c0_2 + _c0_9)/_c0_9
    _c0_15 = 4*phi
    _c0_16 = (phi*phi*phi)
    _c0_17 = 3*omega
    _c0_18 = (omega*omega*omega)
    _c0_19 = 3*_c0_6
    _c0_20 = 3*_c0_5
    phi_dmu0 = phi*(-6*_c0_10 + _c0_14*_c0_6 - _c0_14 + _c0_15*_c0_18 - 2*_c0_16*_c0_18 + _c0_16*_c0_19 - _c0_16 + _c0_17*_c0_5 + _c0_17 + _c0_18*_c0_20 + _c0_18 + _c0_19 + _c0_20 - 9*_c0_7 + 1)/(-_c0_15 - 4*_c0_16 + 6*_c0_5 + (phi*phi*phi*phi) + 1)  # 5.3
    lambda_ = (1/12)*numpy.sqrt(2)*numpy.pi*R/(phi*numpy.sqrt(tex))  # 2.20
    shift_T = 2*lambda_
    return {
        'D0_1_lorentz': R*mu/(R0*lambda_*omega),
        'D0_2_lorentz': R*mu/(R0*lambda_*omega),
        'D_1_lorentz': R*mu*phi_dmu0/(R0*lambda_*omega),
        'D_2_lorentz': R*mu*phi_dmu0/(R0*lambda_*omega),
        'DT_1_lorentz': R*mu**2*(chi0*(omega*omega*omega)*phi + 3*chi0*omega**2*phi + 3*chi0*omega*phi + chi0*phi - pstar)/(R0*lambda_*omega),
        'DT_2_lorentz': R*mu**2*(chi0*(omega*omega*omega)*phi + 3*chi0*omega**2*phi + 3*chi0*omega*phi + chi0*phi - pstar)/(R0*lambda_*omega),
        'DU_1_lorentz': (1/500)*(5669*R*omega**2*(phi*phi*phi) - 4548*R*omega**2*phi**2 + 1330*R*omega**2*phi - 5669*R*omega*(phi*phi*phi) + 4548*R*omega*phi**2 - 1330*R*omega*phi + 500*R*omega - 5669*omega**2*(phi*phi*phi) + 4548*omega**2*phi**2 - 1330*omega**2*phi + 5669*omega*(phi*phi*phi) - 4548*omega*phi**2 + 1330*omega*phi - 500*omega + 500)/R0,
        'DU_2_lorentz': (1/500)*(5669*R*omega**2*(phi*phi*phi) - 4548*R*omega**2*phi**2 + 1330*R*omega**2*phi - 5669*R*omega*(phi*phi*phi) + 4548*R*omega*phi**2 - 1330*R*omega*phi + 500*R*omega - 5669*omega**2*(phi*phi*phi) + 4548*omega**2*phi**2 - 1330*omega**2*phi + 5669*omega*(phi*phi*phi) - 4548*omega*phi**2 + 1330*omega*phi - 500*omega + 500)/R0,
        'D0_1_brownian': 3*R*mu/(2*numpy.sqrt(numpy.pi)*R*chi0*(omega + 1)**2 + 3*R0*lambda_*omega),
        'D0_2_brownian': 3*R*mu*(2*numpy.sqrt(numpy.pi)*R*chi0*(omega + 1)**2 + 3*R0*lambda_*omega)/(4*numpy.pi*R**2*chi0**2*((omega + 1)*(omega + 1)*(omega + 1)*(omega + 1)) + 12*numpy.sqrt(numpy.pi)*R*R0*chi0*lambda_*omega*(omega + 1)**2 + 9*R0**2*lambda_**2*omega**2),
        'D_1_brownian': -3*R*dpstar*mu**2/(2*numpy.sqrt(numpy.pi)*R*chi0*(omega + 1)**2 + 3*R0*lambda_*omega),
        'D_2_brownian': -3*R*dpstar*mu**2*(2*numpy.sqrt(numpy.pi)*R*chi0*(omega + 1)**2 + 3*R0*lambda_*omega)/(4*numpy.pi*R**2*chi0**2*((omega + 1)*(omega + 1)*(omega + 1)*(omega + 1)) + 12*numpy.sqrt(numpy.pi)*R*R0*chi0*lambda_*omega*(omega + 1)**2 + 9*R0**2*lambda_**2*omega**2),
        'DT_1_brownian': mu*pstar/shift_T,
        'DT_2_brownian': mu*pstar/shift_T,
        'DU_1_brownian': -3*R*lambda_*mu/(2*numpy.sqrt(numpy.pi)*R*chi0*(omega + 1)**2 + 3*R0*lambda_*omega),
        'DU_2_brownian': -3*R*lambda_*mu*(2*numpy.sqrt(numpy.pi)*R*chi0*(omega + 1)**2 + 3*R0*lambda_*omega)/(4*numpy.pi*R**2*chi0**2*((omega + 1)*(omega + 1)*(omega + 1)*(omega + 1)) + 12*numpy.sqrt(numpy.pi)*R*R0*chi0*lambda_*omega*(omega + 1)**2 + 9*R0**2*lambda_**2*omega**2),
    }
