# ----------------------------------------------------------------------------
# GENERATED FILE - DO NOT EDIT.
# Produced by derivations/build.py (sonine_gen.codegen, sonine_gen.ccodegen, sonine_gen.sheet) from the scene "limits_elastic_bath_free_d3" with SymPy 1.14.0.
# Regenerate with `make`; CI fails when this file differs from a regeneration.
# ----------------------------------------------------------------------------

"""Dilute elastic tracer without bath (lambda -> 0), d = 3: the classical elastic hard-sphere
mixture; D0*[2]/D0*[1] = 1/(1 - 1/(30 mu^2 + 16 mu + 13)) (4.18 at gamma0* = 0).
Undefined in this limit (left out): relax_ratio.

Inputs (valid ranges):

* ``mu`` in (0.0, inf): mass ratio m0/m
* ``omega`` in (0.0, inf): diameter ratio sigma0/sigma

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

SCENE = 'limits_elastic_bath_free_d3'
OUTPUT_KEYS = ('theta', 'tau0', 'gamma', 'gamma0', 'zeta', 'zeta0', 'nu1', 'nu2', 'nu3', 'nu4', 'nu5', 'nu6', 'D0_1', 'D0_2', 'D_1', 'D_2', 'DT_1', 'DT_2', 'DU_1', 'DU_2', 'Phi', 'detT_1', 'detT_2', 'det0_2', 'decay_1', 'decay_2', 'pstar', 'xi', 'Lambda_1', 'Lambda_g_1', 'Lambda_2', 'Lambda_g_2')
OPERATION_COUNT = 172  # SymPy count_ops of the emitted steps

#: name -> (lo, hi, lo_open, hi_open, interval text)
_PARAMS = {
    'mu': (0.0, float('inf'), True, True, '(0.0, inf)'),
    'omega': (0.0, float('inf'), True, True, '(0.0, inf)'),
}


def evaluate(mu, omega):
    """All outputs of the scene 'limits_elastic_bath_free_d3' at the given parameters (numpy broadcasting).

    Raises ValueError naming the parameter when an input is outside its valid range,
    is NaN, or when the shapes do not broadcast.  Evaluated in cache-sized blocks
    (``_runtime.CHUNK`` points).
    """
    _args, _shape = _prepare(_PARAMS, {'mu': mu, 'omega': omega})
    return _chunked(_block, [_args[a] for a in ('mu', 'omega')], _shape, OUTPUT_KEYS)


def _block(mu, omega):
    """The formulas of the scene on 1-d arrays of valid inputs (one block of :func:`evaluate`)."""
    _c0_0 = mu + 1
    _c0_1 = _c0_0**(-1.0)
    M = _c0_1
    M0 = _c0_1*mu
    _c0_2 = numpy.sqrt(_c0_0)
    _c0_3 = numpy.sqrt(numpy.pi)
    _c0_4 = _c0_3*(omega + 1)**2
    _c0_5 = M*_c0_4/numpy.sqrt(mu)
    P_start = (2/3)*_c0_2*_c0_5
    _c0_6 = _c0_2**(-1.0)
    _c0_7 = _c0_5*_c0_6
    nu2 = (1/3)*_c0_7  # b4
    _c0_8 = M**2*_c0_4*(mu*mu*numpy.sqrt(mu))/M0
    nu3 = -1/3*_c0_6*_c0_8  # b5
    _c0_9 = (1/(_c0_0*numpy.sqrt(_c0_0)))
    nu4 = (1/15)*_c0_5*_c0_9*(30*mu**2 + 16*mu + 13)  # b11
    nu5 = (2/15)*_c0_7  # b12
    nu6 = -9/5*_c0_8*_c0_9  # b13
    _c0_10 = mu**(-1.0)
    X1 = -_c0_10 - mu + _c0_10/M  # b16
    X2 = M*mu*(1 - M)/M0**2  # b17
    _c0_11 = P_start**(-1.0)
    DT_1 = X1*_c0_11  # 4.11
    _c0_12 = P_start*nu4 - nu2*nu5
    _c0_13 = _c0_12**(-1.0)
    _c0_14 = numpy.sqrt(2)
    _c0_15 = 15*_c0_14
    DT_2 = (1/32)*_c0_13*(_c0_15*nu2*nu6 - _c0_15*nu3*nu4 + 32*_c0_3*(X1*nu4 - X2*nu2))/_c0_3  # b18
    D0_1 = _c0_11  # 4.12
    _c0_16 = _c0_13*nu4
    D0_2 = _c0_16  # b20
    Y1_1 = -mu  # b21
    D_1 = Y1_1*_c0_11  # 4.13
    D_2 = Y1_1*_c0_16  # b22
    detT_2 = _c0_12
    _c0_17 = (1/4)*_c0_10*_c0_14
    decay_1 = D0_1*_c0_17  # 6.7
    decay_2 = D0_2*_c0_17  # 6.7
    Lambda_g_1 = (-D0_1 - D_1)/D0_1  # 8.3
    Lambda_2 = (-D0_2 + DT_2 - D_2)/D0_2  # 8.3
    return {
        'theta': 1,
        'tau0': 1,
        'gamma': 0,
        'gamma0': 0,
        'zeta': 0,
        'zeta0': 0,
        'nu1': P_start,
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
        'DU_1': 0,
        'DU_2': 0,
        'Phi': 0,
        'detT_1': P_start,
        'detT_2': detT_2,
        'det0_2': detT_2,
        'decay_1': decay_1,
        'decay_2': decay_2,
        'pstar': 1,
        'xi': 1,
        'Lambda_1': 0,
        'Lambda_g_1': Lambda_g_1,
        'Lambda_2': Lambda_2,
        'Lambda_g_2': Lambda_g_1,
    }


def theta(mu, omega):
    """Output ``theta`` of :func:`evaluate` (same arguments; computes all outputs)."""
    return evaluate(mu, omega)['theta']


def tau0(mu, omega):
    """Output ``tau0`` of :func:`evaluate` (same arguments; computes all outputs)."""
    return evaluate(mu, omega)['tau0']


def gamma(mu, omega):
    """Output ``gamma`` of :func:`evaluate` (same arguments; computes all outputs)."""
    return evaluate(mu, omega)['gamma']


def gamma0(mu, omega):
    """Output ``gamma0`` of :func:`evaluate` (same arguments; computes all outputs)."""
    return evaluate(mu, omega)['gamma0']


def zeta(mu, omega):
    """Output ``zeta`` of :func:`evaluate` (same arguments; computes all outputs)."""
    return evaluate(mu, omega)['zeta']


def zeta0(mu, omega):
    """Output ``zeta0`` of :func:`evaluate` (same arguments; computes all outputs)."""
    return evaluate(mu, omega)['zeta0']


def nu1(mu, omega):
    """Output ``nu1`` of :func:`evaluate` (same arguments; computes all outputs)."""
    return evaluate(mu, omega)['nu1']


def nu2(mu, omega):
    """Output ``nu2`` of :func:`evaluate` (same arguments; computes all outputs)."""
    return evaluate(mu, omega)['nu2']


def nu3(mu, omega):
    """Output ``nu3`` of :func:`evaluate` (same arguments; computes all outputs)."""
    return evaluate(mu, omega)['nu3']


def nu4(mu, omega):
    """Output ``nu4`` of :func:`evaluate` (same arguments; computes all outputs)."""
    return evaluate(mu, omega)['nu4']


def nu5(mu, omega):
    """Output ``nu5`` of :func:`evaluate` (same arguments; computes all outputs)."""
    return evaluate(mu, omega)['nu5']


def nu6(mu, omega):
    """Output ``nu6`` of :func:`evaluate` (same arguments; computes all outputs)."""
    return evaluate(mu, omega)['nu6']


def D0_1(mu, omega):
    """Output ``D0_1`` of :func:`evaluate` (same arguments; computes all outputs)."""
    return evaluate(mu, omega)['D0_1']


def D0_2(mu, omega):
    """Output ``D0_2`` of :func:`evaluate` (same arguments; computes all outputs)."""
    return evaluate(mu, omega)['D0_2']


def D_1(mu, omega):
    """Output ``D_1`` of :func:`evaluate` (same arguments; computes all outputs)."""
    return evaluate(mu, omega)['D_1']


def D_2(mu, omega):
    """Output ``D_2`` of :func:`evaluate` (same arguments; computes all outputs)."""
    return evaluate(mu, omega)['D_2']


def DT_1(mu, omega):
    """Output ``DT_1`` of :func:`evaluate` (same arguments; computes all outputs)."""
    return evaluate(mu, omega)['DT_1']


def DT_2(mu, omega):
    """Output ``DT_2`` of :func:`evaluate` (same arguments; computes all outputs)."""
    return evaluate(mu, omega)['DT_2']


def DU_1(mu, omega):
    """Output ``DU_1`` of :func:`evaluate` (same arguments; computes all outputs)."""
    return evaluate(mu, omega)['DU_1']


def DU_2(mu, omega):
    """Output ``DU_2`` of :func:`evaluate` (same arguments; computes all outputs)."""
    return evaluate(mu, omega)['DU_2']


def Phi(mu, omega):
    """Output ``Phi`` of :func:`evaluate` (same arguments; computes all outputs)."""
    return evaluate(mu, omega)['Phi']


def detT_1(mu, omega):
    """Output ``detT_1`` of :func:`evaluate` (same arguments; computes all outputs)."""
    return evaluate(mu, omega)['detT_1']


def detT_2(mu, omega):
    """Output ``detT_2`` of :func:`evaluate` (same arguments; computes all outputs)."""
    return evaluate(mu, omega)['detT_2']


def det0_2(mu, omega):
    """Output ``det0_2`` of :func:`evaluate` (same arguments; computes all outputs)."""
    return evaluate(mu, omega)['det0_2']


def decay_1(mu, omega):
    """Output ``decay_1`` of :func:`evaluate` (same arguments; computes all outputs)."""
    return evaluate(mu, omega)['decay_1']


def decay_2(mu, omega):
    """Output ``decay_2`` of :func:`evaluate` (same arguments; computes all outputs)."""
    return evaluate(mu, omega)['decay_2']


def pstar(mu, omega):
    """Output ``pstar`` of :func:`evaluate` (same arguments; computes all outputs)."""
    return evaluate(mu, omega)['pstar']


def xi(mu, omega):
    """Output ``xi`` of :func:`evaluate` (same arguments; computes all outputs)."""
    return evaluate(mu, omega)['xi']


def Lambda_1(mu, omega):
    """Output ``Lambda_1`` of :func:`evaluate` (same arguments; computes all outputs)."""
    return evaluate(mu, omega)['Lambda_1']


def Lambda_g_1(mu, omega):
    """Output ``Lambda_g_1`` of :func:`evaluate` (same arguments; computes all outputs)."""
    return evaluate(mu, omega)['Lambda_g_1']


def Lambda_2(mu, omega):
    """Output ``Lambda_2`` of :func:`evaluate` (same arguments; computes all outputs)."""
    return evaluate(mu, omega)['Lambda_2']


def Lambda_g_2(mu, omega):
    """Output ``Lambda_g_2`` of :func:`evaluate` (same arguments; computes all outputs)."""
    return evaluate(mu, omega)['Lambda_g_2']
