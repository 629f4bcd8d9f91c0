# ----------------------------------------------------------------------------
# GENERATED FILE - DO NOT EDIT.
# Produced by derivations/build.py (sonine_gen.codegen) from the scene "tracer_d3" with SymPy 1.14.0.
# Regenerate with `make`; CI fails when this file differs from a regeneration.
# ----------------------------------------------------------------------------

"""Tracer diffusion coefficients of a moderately dense granular suspension, d = 3.

First (``*_1``) and second (``*_2``) Sonine approximations of the reduced coefficients
D0*, D*, D^T*, D_U* (4.8-4.9), with the steady state theta = T/T_ex (2.18), tau0 = T0/T
(2.29), gamma* = lambda theta^(-1/2), gamma0* = lambda0 theta^(-1/2), zeta* (2.17),
zeta0* (2.27) and the collision frequencies nu1*..nu6* (Appendix C).  Closures 5.1-5.3,
2.10, 2.21-2.22.  Paper: ../shared/paper/000_2d0c5526e7e48afd.txt; corrections of its
misprints: docs/errata.md.

Inputs (valid ranges):

* ``mu`` in (0.0, inf): mass ratio m0/m
* ``omega`` in (0.0, inf): diameter ratio sigma0/sigma
* ``alpha`` in (0.0, 1.0]: grain-grain coefficient of restitution
* ``alpha0`` in (0.0, 1.0]: tracer-grain coefficient of restitution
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
"""

import numpy

SCENE = 'tracer_d3'
OUTPUT_KEYS = ('theta', 'tau0', 'gamma', 'gamma0', 'zeta', 'zeta0', 'nu1', 'nu2', 'nu3', 'nu4', 'nu5', 'nu6', 'D0_1', 'D0_2', 'D_1', 'D_2', 'DT_1', 'DT_2', 'DU_1', 'DU_2')
OPERATION_COUNT = 13399  # SymPy count_ops of the emitted steps

#: name -> (lo, hi, lo_open, hi_open, interval text)
_PARAMS = {
    'mu': (0.0, float('inf'), True, True, '(0.0, inf)'),
    'omega': (0.0, float('inf'), True, True, '(0.0, inf)'),
    'alpha': (0.0, 1.0, True, False, '(0.0, 1.0]'),
    'alpha0': (0.0, 1.0, True, False, '(0.0, 1.0]'),
    'phi': (0.0, 0.6, True, True, '(0.0, 0.6)'),
    'tex': (0.0, float('inf'), True, True, '(0.0, inf)'),
}

_EPS = numpy.finfo(numpy.float64).eps


def _as_array(name, value):
    try:
        x = numpy.asarray(value, dtype=numpy.float64)
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be a real number or array of real numbers, got {value!r}") from None
    return x


def _check_range(name, x, lo, hi, lo_open, hi_open, interval):
    if numpy.isnan(x).any():
        raise ValueError(f"{name} contains NaN; valid range is {interval}")
    bad = (x <= lo) if lo_open else (x < lo)
    bad = bad | ((x >= hi) if hi_open else (x > hi))
    if bad.any():
        first = float(x[bad].flat[0]) if x.ndim else float(x)
        raise ValueError(f"{name} must lie in {interval}, got {first!r}")


def _prepare(args):
    """Validate the inputs (name -> value) and broadcast them to a common shape."""
    arrays = {}
    for name, (lo, hi, lo_open, hi_open, interval) in _PARAMS.items():
        x = _as_array(name, args[name])
        _check_range(name, x, lo, hi, lo_open, hi_open, interval)
        arrays[name] = x
    try:
        shape = numpy.broadcast_shapes(*(a.shape for a in arrays.values()))
    except ValueError:
        shapes = ", ".join(f"{k}={a.shape}" for k, a in arrays.items())
        raise ValueError(f"parameter shapes do not broadcast: {shapes}") from None
    return {k: numpy.broadcast_to(a, shape) for k, a in arrays.items()}, shape


def _monotone_newton(fun, x, maxiter=200):
    """Newton's method for f(x) = 0 from a start to the right of the root of a function
    that is convex and increasing there: the iterates decrease monotonically to the root.
    ``fun(x)`` returns (f, f').  An element stops once its step is at rounding level or
    once the step turns non-positive: in exact arithmetic every step is positive, so a
    non-positive one means the rounding noise of f has been reached (without this test an
    element can cycle between two neighbouring floats).  Elements stop independently, so a
    result does not depend on the other elements of the batch."""
    done = numpy.zeros(numpy.shape(x), dtype=bool)
    for _ in range(maxiter):
        f, fp = fun(x)
        step = numpy.where(done, 0.0, f / fp)
        x = x - step
        done = done | (numpy.abs(step) <= 4.0 * _EPS * numpy.abs(x)) | (step <= 0.0)
        if done.all():
            return x
    raise RuntimeError("Newton iteration did not converge")  # pragma: no cover


def evaluate(mu, omega, alpha, alpha0, phi, tex):
    """All outputs of the scene 'tracer_d3' at the given parameters (numpy broadcasting).

    Raises ValueError naming the parameter when an input is outside its valid range,
    is NaN, or when the shapes do not broadcast.
    """
    _args, _shape = _prepare({'mu': mu, 'omega': omega, 'alpha': alpha, 'alpha0': alpha0, 'phi': phi, 'tex': tex})
    mu = _args['mu']
    omega = _args['omega']
    alpha = _args['alpha']
    alpha0 = _args['alpha0']
    phi = _args['phi']
    tex = _args['tex']
    _c0_0 = (mu + 1)**(-1.0)
    M = _c0_0
    M0 = _c0_0*mu
    _c0_1 = 1 - 1/2*phi
    _c0_2 = 1 - phi
    _c0_3 = _c0_2**3
    _c0_4 = _c0_3**(-1.0)
    _c0_5 = _c0_1*_c0_4
    chi = _c0_5  # 5.1
    _c0_6 = _c0_2**(-1.0)
    _c0_7 = omega + 1
    _c0_8 = _c0_2**(-2.0)
    _c0_9 = 3*phi
    _c0_10 = _c0_9*omega
    _c0_11 = _c0_10*_c0_8
    _c0_12 = phi**2
    _c0_13 = omega**2
    _c0_14 = _c0_12*_c0_13
    chi0 = _c0_11/_c0_7 + 2*_c0_14*_c0_4/_c0_7**2 + _c0_6  # 5.2
    _c0_15 = numpy.sqrt(2)
    _c0_16 = 10*phi
    _c0_17 = _c0_16*_c0_6
    _c0_18 = numpy.sqrt(phi)
    _c0_19 = (3/2)*_c0_18
    _c0_20 = _c0_19 + 1
    _c0_21 = _c0_17 + _c0_20*_c0_3
    lambda_ = (1/12)*numpy.pi*_c0_15*_c0_21/(phi*numpy.sqrt(tex))  # 2.20
    _c0_22 = phi**3
    lambda0 = lambda_*omega*(_c0_21 + (_c0_21 - 1)*(omega - 1)*(omega*(-1137/125*_c0_12 + (5669/500)*_c0_22 + (133/50)*phi) + 1))/(_c0_21*mu)  # 3.10b
    _c0_23 = 2 - phi
    _c0_24 = _c0_6*_c0_9
    phi_dlnchi = _c0_24 - phi/_c0_23
    _c0_26 = 2*phi
    _c0_27 = _c0_12*omega
    _c0_28 = _c0_12 - _c0_26
    _c0_29 = (-_c0_26*omega + _c0_27 + _c0_28 + _c0_7)**(-1.0)
    _c0_30 = 6*_c0_27
    _c0_31 = 6*phi
    _c0_32 = 2*omega
    _c0_33 = _c0_13*_c0_9
    _c0_34 = _c0_13*_c0_22
    _c0_35 = (3*_c0_12*_c0_13 + 6*_c0_12*omega + 3*_c0_12 + _c0_13 - _c0_22*_c0_32 - _c0_22 - _c0_31*omega - _c0_33 - _c0_34 - _c0_9 + 2*omega + 1)**(-1.0)
    _c0_36 = _c0_34*_c0_35
    _c0_37 = phi**4
    _c0_38 = _c0_13*_c0_37
    _c0_39 = 2*_c0_35
    _c0_41 = _c0_10*_c0_29 + _c0_14*_c0_39 + _c0_6
    _c0_25 = _c0_12*_c0_6
    _c0_40 = 3*_c0_22
    _c0_42 = _c0_25 - _c0_26*_c0_6 - _c0_29*_c0_30 + _c0_29*_c0_40*omega - 4*_c0_36 + _c0_38*_c0_39 + _c0_41
    _c0_43 = _c0_6*omega
    _c0_44 = _c0_25*omega
    _c0_45 = 6*_c0_12
    _c0_46 = _c0_13*_c0_29
    _c0_47 = 4*_c0_22
    _c0_48 = omega**3
    _c0_49 = _c0_35*_c0_48
    _c0_50 = _c0_39*_c0_48
    _c0_51 = 3*_c0_29
    _c0_52 = _c0_22*_c0_43
    _c0_53 = phi**5
    _c0_54 = 6*_c0_22
    _c0_55 = 9*_c0_29
    _c0_56 = _c0_22*_c0_6
    _c0_57 = _c0_13*_c0_53
    _c0_58 = _c0_37*omega
    _c0_59 = -2*_c0_12*_c0_13*_c0_35 - 3*_c0_12*_c0_6 - 6*_c0_13*_c0_35*_c0_37 - 9*_c0_22*_c0_29*omega + _c0_24 + _c0_27*_c0_55 - 3*_c0_29*omega*phi + 6*_c0_36 + _c0_39*_c0_57 + _c0_51*_c0_58 + _c0_56 - _c0_6
    _c0_60 = _c0_34*_c0_6
    _c0_61 = omega**4
    _c0_62 = _c0_39*_c0_61
    _c0_63 = _c0_13*_c0_6
    _c0_64 = _c0_37*_c0_48
    _c0_65 = 4*_c0_49
    _c0_66 = _c0_35*_c0_61
    _c0_67 = 18*_c0_29
    _c0_68 = _c0_37*_c0_6
    _c0_69 = 4*phi
    _c0_70 = 6*_c0_25
    _c0_71 = 24*_c0_29
    _c0_72 = 16*_c0_49
    _c0_73 = 12*_c0_29
    _c0_74 = 12*_c0_12
    _c0_75 = _c0_29*_c0_48
    _c0_76 = _c0_43*phi
    _c0_77 = 8*_c0_66
    _c0_78 = phi**6
    _c0_79 = _c0_13*_c0_78
    _c0_80 = _c0_53*omega
    _c0_81 = _c0_22*omega
    phi_dlnchi0 = _c0_10/(_c0_12*_c0_50 - _c0_26*_c0_43 + _c0_29*_c0_33 + _c0_34*_c0_51 + _c0_37*_c0_50 + _c0_42 + _c0_43 + _c0_44 - _c0_45*_c0_46 - _c0_47*_c0_49) + 4*_c0_14/(3*_c0_12*_c0_13*_c0_6 + 4*_c0_12*_c0_35*_c0_48 + 2*_c0_12*_c0_35*_c0_61 - _c0_12*_c0_48*_c0_55 + 6*_c0_12*_c0_6*omega + 18*_c0_13*_c0_22*_c0_29 + 6*_c0_13*_c0_29*phi + _c0_13*_c0_6 - _c0_14*_c0_67 + 9*_c0_22*_c0_29*_c0_48 - 12*_c0_22*_c0_49 - 6*_c0_29*_c0_38 + 3*_c0_29*_c0_48*phi - _c0_31*_c0_43 - _c0_32*_c0_56 + 12*_c0_35*_c0_37*_c0_48 + 6*_c0_35*_c0_37*_c0_61 - _c0_51*_c0_64 - _c0_53*_c0_62 - _c0_53*_c0_65 - _c0_54*_c0_66 - _c0_59 + 2*_c0_6*omega - _c0_60 - _c0_63*_c0_9) + _c0_30/(2*_c0_12*_c0_35*_c0_48 + 3*_c0_12*_c0_6*omega + 9*_c0_13*_c0_22*_c0_29 + 3*_c0_13*_c0_29*phi - _c0_14*_c0_55 + 6*_c0_35*_c0_37*_c0_48 - _c0_38*_c0_51 - _c0_43*_c0_9 - _c0_49*_c0_54 - _c0_50*_c0_53 - _c0_52 - _c0_59 + _c0_6*omega) + 6*_c0_34/(_c0_12*_c0_62 + _c0_12*_c0_65 + _c0_13*_c0_70 - _c0_14*_c0_71 + _c0_22*_c0_48*_c0_67 - _c0_22*_c0_72 - _c0_22*_c0_77 - _c0_27*_c0_73 + 36*_c0_29*_c0_34 + 6*_c0_29*_c0_57 + _c0_31*_c0_46 + _c0_32*_c0_6 + _c0_32*_c0_68 + 12*_c0_35*_c0_38 - 8*_c0_35*_c0_57 - 8*_c0_36 + 24*_c0_37*_c0_49 + _c0_37*_c0_63 + 12*_c0_37*_c0_66 - _c0_38*_c0_71 + _c0_39*_c0_79 + _c0_41 + 12*_c0_44 + _c0_48*_c0_51*_c0_53 + _c0_51*_c0_80 - 8*_c0_52 - _c0_53*_c0_72 - _c0_53*_c0_77 - 4*_c0_56 - _c0_58*_c0_73 - _c0_6*_c0_69 - 4*_c0_60 + _c0_62*_c0_78 - _c0_63*_c0_69 + _c0_63 - _c0_64*_c0_73 + _c0_65*_c0_78 + _c0_67*_c0_81 + _c0_68 + _c0_70 - _c0_74*_c0_75 + _c0_75*_c0_9 - 8*_c0_76) + phi/_c0_42
    _c0_85 = phi**(5/2)
    _c0_82 = 3*_c0_12
    _c0_83 = phi**(3/2)
    _c0_84 = phi**(7/2)
    _c0_86 = _c0_17 + _c0_20
    _c0_87 = (-_c0_22 + _c0_82 - 9/2*_c0_83 - 3/2*_c0_84 + (9/2)*_c0_85 + _c0_86 - _c0_9)**(-1.0)
    _c0_88 = _c0_87*_c0_9
    _c0_89 = 12*phi
    _c0_90 = 6*_c0_18
    _c0_91 = 40*phi
    _c0_92 = -_c0_47 - 6*_c0_84
    _c0_93 = (_c0_6*_c0_91 + _c0_74 - 18*_c0_83 + 18*_c0_85 - _c0_89 + _c0_90 + _c0_92 + 4)**(-1.0)
    _c0_94 = 3*_c0_18
    _c0_95 = 27*_c0_83*_c0_93
    _c0_96 = _c0_40*_c0_87
    _c0_97 = 21*_c0_84*_c0_93
    _c0_98 = phi**(9/2)
    _c0_99 = (-10*_c0_25 + _c0_37 + _c0_45 - _c0_69 - 6*_c0_83 + 9*_c0_85 + _c0_86 + _c0_92 + (3/2)*_c0_98)**(-1.0)
    _c0_103 = 10*_c0_12
    _c0_100 = 10*_c0_22
    _c0_101 = 5*phi
    _c0_102 = -_c0_101
    _c0_104 = phi**(11/2)
    _c0_105 = (-_c0_100 + _c0_102 + _c0_103 - 3/2*_c0_104 - 20*_c0_25 + 5*_c0_37 - _c0_53 + 10*_c0_56 - 15/2*_c0_83 - 15*_c0_84 + 15*_c0_85 + _c0_86 + (15/2)*_c0_98)**(-1.0)
    phi_dlnR = _c0_103*_c0_105 + _c0_16*_c0_99 + _c0_45*_c0_87 + 45*_c0_85*_c0_93 - _c0_88 + _c0_93*_c0_94 - _c0_95 - _c0_96 - _c0_97
    phi_dlnlam = 10*_c0_105*_c0_12 + 6*_c0_12*_c0_87 + 3*_c0_18*_c0_93 + 45*_c0_85*_c0_93 - _c0_88 - _c0_95 - _c0_96 - _c0_97 + 10*_c0_99*phi - 1
    _c0_106 = _c0_13*_c0_98
    _c0_107 = _c0_84*omega
    _c0_108 = phi**(13/2)
    _c0_109 = (17007/1000)*_c0_108
    _c0_110 = _c0_104*omega
    _c0_111 = _c0_13*_c0_85
    _c0_112 = (5669/500)*_c0_78
    _c0_113 = _c0_83*omega
    _c0_114 = _c0_104*_c0_13
    _c0_115 = _c0_85*omega
    _c0_116 = _c0_13*_c0_84
    _c0_117 = _c0_98*omega
    _c0_118 = _c0_13*_c0_83
    _c0_119 = 50*phi
    _c0_120 = (50 - _c0_119)**(-1.0)
    _c0_121 = 5669*_c0_120
    _c0_122 = 25*phi
    _c0_123 = (25 - _c0_122)**(-1.0)
    _c0_124 = 2274*_c0_123
    _c0_125 = (5 - _c0_101)**(-1.0)
    _c0_126 = 133*_c0_125
    _c0_127 = -_c0_10 + (399/100)*_c0_118 + _c0_121*_c0_38 - _c0_121*_c0_58 - _c0_124*_c0_34 + _c0_124*_c0_81 + _c0_126*_c0_14 - _c0_126*_c0_27 - 399/50*_c0_14 + _c0_16*_c0_43 + _c0_19*omega + 1
    _c0_128 = (5669/125)*_c0_78
    _c0_129 = (17007/250)*_c0_108
    _c0_130 = 532*_c0_125
    _c0_131 = 9096*_c0_123
    _c0_132 = 22676*_c0_120
    _c0_133 = omega*phi
    _c0_134 = _c0_18*omega
    _c0_135 = (63962/5)*_c0_37
    _c0_136 = (95943/5)*_c0_98
    _c0_137 = 8622*_c0_53
    _c0_138 = 12933*_c0_104
    _c0_139 = (11338/5)*_c0_78
    _c0_140 = (17007/5)*_c0_108
    _c0_141 = 26600*_c0_125
    _c0_142 = 454800*_c0_123
    _c0_143 = 1133800*_c0_120
    _c0_144 = (-71409/5*_c0_107 - 25614/5*_c0_111 - 1698*_c0_113 + (30114/5)*_c0_115 + (69909/5)*_c0_116 + 798*_c0_118 - _c0_13*_c0_135 - _c0_13*_c0_136 + _c0_13*_c0_137 + _c0_13*_c0_138 - _c0_13*_c0_139 - _c0_13*_c0_140 - 600*_c0_133 + 300*_c0_134 + _c0_135*omega + _c0_136*omega - _c0_137*omega - _c0_138*omega + _c0_139*omega + _c0_14*_c0_141 - 1596*_c0_14 + _c0_140*omega - _c0_141*_c0_27 - _c0_142*_c0_34 + _c0_142*_c0_81 + _c0_143*_c0_38 - _c0_143*_c0_58 + 2196*_c0_27 + (35268/5)*_c0_34 + 2000*_c0_76 - 36268/5*_c0_81 + 200)**(-1.0)
    _c0_145 = (17007/40)*_c0_108
    _c0_146 = (5669/20)*_c0_78
    _c0_147 = 141725*_c0_120
    _c0_148 = 56850*_c0_123
    _c0_149 = 3325*_c0_125
    _c0_150 = (399/4)*_c0_118 - 75*_c0_133 + (75/2)*_c0_134 + _c0_14*_c0_149 - 399/2*_c0_14 + _c0_147*_c0_38 - _c0_147*_c0_58 - _c0_148*_c0_34 + _c0_148*_c0_81 - _c0_149*_c0_27 + 250*_c0_76 + 25
    _c0_151 = (-95943/40*_c0_106 - 71409/40*_c0_107 - 12933/8*_c0_110 - 12807/20*_c0_111 - 849/4*_c0_113 + (12933/8)*_c0_114 + (15057/20)*_c0_115 + (69909/40)*_c0_116 + (95943/40)*_c0_117 - _c0_13*_c0_145 - _c0_13*_c0_146 + _c0_145*omega + _c0_146*omega + _c0_150 + (549/2)*_c0_27 + (8817/10)*_c0_34 - 31981/20*_c0_38 + (4311/4)*_c0_57 + (31981/20)*_c0_58 - 4311/4*_c0_80 - 9067/10*_c0_81)**(-1.0)
    _c0_152 = (31981/2)*_c0_37
    _c0_153 = (95943/4)*_c0_98
    _c0_154 = (21555/2)*_c0_53
    _c0_155 = (64665/4)*_c0_104
    _c0_156 = (5669/2)*_c0_78
    _c0_157 = (17007/4)*_c0_108
    _c0_158 = 33250*_c0_125
    _c0_159 = 568500*_c0_123
    _c0_160 = 1417250*_c0_120
    _c0_161 = (-71409/4*_c0_107 - 12807/2*_c0_111 - 4245/2*_c0_113 + (15057/2)*_c0_115 + (69909/4)*_c0_116 + (1995/2)*_c0_118 - _c0_13*_c0_152 - _c0_13*_c0_153 + _c0_13*_c0_154 + _c0_13*_c0_155 - _c0_13*_c0_156 - _c0_13*_c0_157 - 750*_c0_133 + 375*_c0_134 + _c0_14*_c0_158 - 1995*_c0_14 + _c0_152*omega + _c0_153*omega - _c0_154*omega - _c0_155*omega + _c0_156*omega + _c0_157*omega - _c0_158*_c0_27 - _c0_159*_c0_34 + _c0_159*_c0_81 + _c0_160*_c0_38 - _c0_160*_c0_58 + 2745*_c0_27 + 8817*_c0_34 + 2500*_c0_76 - 9067*_c0_81 + 250)**(-1.0)
    _c0_162 = 127924*_c0_37
    _c0_163 = 191886*_c0_98
    _c0_164 = 86220*_c0_53
    _c0_165 = 129330*_c0_104
    _c0_166 = 22676*_c0_78
    _c0_167 = 34014*_c0_108
    _c0_168 = 266000*_c0_125
    _c0_169 = 4548000*_c0_123
    _c0_170 = 11338000*_c0_120
    _c0_171 = (-142818*_c0_107 - 51228*_c0_111 - 16980*_c0_113 + 60228*_c0_115 + 139818*_c0_116 + 7980*_c0_118 - _c0_13*_c0_162 - _c0_13*_c0_163 + _c0_13*_c0_164 + _c0_13*_c0_165 - _c0_13*_c0_166 - _c0_13*_c0_167 - 6000*_c0_133 + 3000*_c0_134 + _c0_14*_c0_168 - 15960*_c0_14 + _c0_162*omega + _c0_163*omega - _c0_164*omega - _c0_165*omega + _c0_166*omega + _c0_167*omega - _c0_168*_c0_27 - _c0_169*_c0_34 + _c0_169*_c0_81 + _c0_170*_c0_38 - _c0_170*_c0_58 + 21960*_c0_27 + 70536*_c0_34 + 20000*_c0_76 - 72536*_c0_81 + 2000)**(-1.0)
    _c0_172 = (31981/4)*_c0_37
    _c0_173 = (95943/8)*_c0_98
    _c0_174 = (21555/4)*_c0_53
    _c0_175 = (64665/8)*_c0_104
    _c0_176 = (5669/4)*_c0_78
    _c0_177 = (17007/8)*_c0_108
    _c0_178 = 16625*_c0_125
    _c0_179 = 284250*_c0_123
    _c0_180 = 708625*_c0_120
    _c0_181 = 31981/(-71409/8*_c0_107 - 12807/4*_c0_111 - 4245/4*_c0_113 + (15057/4)*_c0_115 + (69909/8)*_c0_116 + (1995/4)*_c0_118 - _c0_13*_c0_172 - _c0_13*_c0_173 + _c0_13*_c0_174 + _c0_13*_c0_175 - _c0_13*_c0_176 - _c0_13*_c0_177 - 375*_c0_133 + (375/2)*_c0_134 + _c0_14*_c0_178 - 1995/2*_c0_14 + _c0_172*omega + _c0_173*omega - _c0_174*omega - _c0_175*omega + _c0_176*omega + _c0_177*omega - _c0_178*_c0_27 - _c0_179*_c0_34 + _c0_179*_c0_81 + _c0_180*_c0_38 - _c0_180*_c0_58 + (2745/2)*_c0_27 + (8817/2)*_c0_34 + 1250*_c0_76 - 9067/2*_c0_81 + 125)
    _c0_182 = 863487*_c0_171
    _c0_183 = (5669/25)*_c0_78
    _c0_184 = (17007/50)*_c0_108
    _c0_185 = 2660*_c0_125
    _c0_186 = 45480*_c0_123
    _c0_187 = 113380*_c0_120
    _c0_188 = 4311/(-95943/50*_c0_106 - 71409/50*_c0_107 - 12933/10*_c0_110 - 12807/25*_c0_111 - 849/5*_c0_113 + (12933/10)*_c0_114 + (15057/25)*_c0_115 + (69909/50)*_c0_116 + (95943/50)*_c0_117 + (399/5)*_c0_118 - _c0_13*_c0_183 - _c0_13*_c0_184 - 60*_c0_133 + 30*_c0_134 + _c0_14*_c0_185 - 798/5*_c0_14 + _c0_183*omega + _c0_184*omega - _c0_185*_c0_27 - _c0_186*_c0_34 + _c0_186*_c0_81 + _c0_187*_c0_38 - _c0_187*_c0_58 + (1098/5)*_c0_27 + (17634/25)*_c0_34 - 31981/25*_c0_38 + (4311/5)*_c0_57 + (31981/25)*_c0_58 + 200*_c0_76 - 4311/5*_c0_80 - 18134/25*_c0_81 + 20)
    _c0_189 = (127924/5)*_c0_37
    _c0_190 = (191886/5)*_c0_98
    _c0_191 = 17244*_c0_53
    _c0_192 = 25866*_c0_104
    _c0_193 = (22676/5)*_c0_78
    _c0_194 = (34014/5)*_c0_108
    _c0_195 = 53200*_c0_125
    _c0_196 = 909600*_c0_123
    _c0_197 = 2267600*_c0_120
    _c0_198 = 142263/(-142818/5*_c0_107 - 51228/5*_c0_111 - 3396*_c0_113 + (60228/5)*_c0_115 + (139818/5)*_c0_116 + 1596*_c0_118 - _c0_13*_c0_189 - _c0_13*_c0_190 + _c0_13*_c0_191 + _c0_13*_c0_192 - _c0_13*_c0_193 - _c0_13*_c0_194 - 1200*_c0_133 + 600*_c0_134 + _c0_14*_c0_195 - 3192*_c0_14 + _c0_189*omega + _c0_190*omega - _c0_191*omega - _c0_192*omega + _c0_193*omega + _c0_194*omega - _c0_195*_c0_27 - _c0_196*_c0_34 + _c0_196*_c0_81 + _c0_197*_c0_38 - _c0_197*_c0_58 + 4392*_c0_27 + (70536/5)*_c0_34 + 4000*_c0_76 - 72536/5*_c0_81 + 400)
    _c0_199 = 17007*_c0_161
    _c0_200 = _c0_78*omega
    _c0_201 = 221091*_c0_108*_c0_171
    _c0_202 = 399*_c0_14
    _c0_203 = phi**(15/2)
    _c0_204 = (17007/1000)*_c0_203
    _c0_205 = (10209/125)*_c0_108
    _c0_206 = (6806/125)*_c0_78
    _c0_207 = phi**7
    _c0_208 = (5669/500)*_c0_207
    _c0_209 = 133*_c0_81
    _c0_210 = 2274*_c0_38
    _c0_211 = 5669*_c0_80
    _c0_212 = (17007/200)*_c0_203
    _c0_213 = (10209/25)*_c0_108
    _c0_214 = (6806/25)*_c0_78
    _c0_215 = (5669/100)*_c0_207
    _c0_216 = 28345*_c0_120
    _c0_217 = 11370*_c0_123
    _c0_218 = 665*_c0_125
    _c0_219 = (399/20)*_c0_118 + _c0_119*_c0_43 - 15*_c0_133 + (15/2)*_c0_134 + _c0_14*_c0_218 - 399/10*_c0_14 + _c0_216*_c0_38 - _c0_216*_c0_58 - _c0_217*_c0_34 + _c0_217*_c0_81 - _c0_218*_c0_27 + 5
    _c0_220 = 266/(_c0_102 - 41463/50*_c0_106 - 101523/200*_c0_107 - 20076/25*_c0_110 - 7401/50*_c0_111 - 999/20*_c0_113 + (20076/25)*_c0_114 + (9651/50)*_c0_115 + (95523/200)*_c0_116 + (20919/25)*_c0_117 + _c0_13*_c0_212 - _c0_13*_c0_213 - _c0_13*_c0_214 + _c0_13*_c0_215 - _c0_212*omega + _c0_213*omega + _c0_214*omega - _c0_215*omega - _c0_216*_c0_57 + _c0_216*_c0_80 + _c0_217*_c0_38 - _c0_217*_c0_58 - _c0_218*_c0_34 + _c0_218*_c0_81 + _c0_219 + (699/10)*_c0_27 + (5406/25)*_c0_34 - 9923/20*_c0_38 - 50*_c0_44 + (13384/25)*_c0_57 + (10023/20)*_c0_58 - 13384/25*_c0_80 - 5906/25*_c0_81)
    _c0_221 = (20076/5)*_c0_104
    _c0_222 = (17007/40)*_c0_203
    _c0_223 = (13384/5)*_c0_53
    _c0_224 = (10209/5)*_c0_108
    _c0_225 = (6806/5)*_c0_78
    _c0_226 = (5669/20)*_c0_207
    _c0_227 = (-41463/10*_c0_106 - 101523/40*_c0_107 - 7401/10*_c0_111 - 999/4*_c0_113 + (9651/10)*_c0_115 + (95523/40)*_c0_116 + (20919/5)*_c0_117 - _c0_122 + _c0_13*_c0_221 + _c0_13*_c0_222 + _c0_13*_c0_223 - _c0_13*_c0_224 - _c0_13*_c0_225 + _c0_13*_c0_226 - _c0_147*_c0_57 + _c0_147*_c0_80 + _c0_148*_c0_38 - _c0_148*_c0_58 - _c0_149*_c0_34 + _c0_149*_c0_81 + _c0_150 - _c0_221*omega - _c0_222*omega - _c0_223*omega + _c0_224*omega + _c0_225*omega - _c0_226*omega + (699/2)*_c0_27 + (5406/5)*_c0_34 - 9923/4*_c0_38 - 250*_c0_44 + (10023/4)*_c0_58 - 5906/5*_c0_81)**(-1.0)
    _c0_228 = 6822*_c0_227
    _c0_229 = 11338*_c0_227
    _c0_230 = (98679/1000)*_c0_203
    _c0_231 = (32893/500)*_c0_207
    _c0_232 = phi**(17/2)
    _c0_233 = (17007/1000)*_c0_232
    _c0_234 = (6057/25)*_c0_108
    _c0_235 = phi**8
    _c0_236 = (5669/500)*_c0_235
    _c0_237 = (4038/25)*_c0_78
    _c0_238 = 11338*_c0_120
    _c0_239 = 4548*_c0_123
    _c0_240 = 266*_c0_125
    _c0_241 = (98679/200)*_c0_203
    _c0_242 = (32893/100)*_c0_207
    _c0_243 = (17007/200)*_c0_232
    _c0_244 = (6057/5)*_c0_108
    _c0_245 = (5669/100)*_c0_235
    _c0_246 = (4038/5)*_c0_78
    _c0_247 = 56690*_c0_120
    _c0_248 = 22740*_c0_123
    _c0_249 = 1330*_c0_125
    _c0_250 = (-10455/8*_c0_106 - 140127/200*_c0_107 - 8199/5*_c0_110 - 16797/100*_c0_111 - 1149/20*_c0_113 + (16323/10)*_c0_114 + (24297/100)*_c0_115 + (125127/200)*_c0_116 + (10755/8)*_c0_117 + 5*_c0_12 + _c0_13*_c0_241 + _c0_13*_c0_242 - _c0_13*_c0_243 - _c0_13*_c0_244 - _c0_13*_c0_245 - _c0_13*_c0_246 - _c0_16 - _c0_200*_c0_216 + _c0_216*_c0_79 - _c0_217*_c0_57 + _c0_217*_c0_80 + _c0_218*_c0_38 - _c0_218*_c0_58 + _c0_219 - _c0_241*omega - _c0_242*omega + _c0_243*omega + _c0_244*omega + _c0_245*omega + _c0_246*omega - _c0_247*_c0_57 + _c0_247*_c0_80 + _c0_248*_c0_38 - _c0_248*_c0_58 - _c0_249*_c0_34 + _c0_249*_c0_81 + (849/10)*_c0_27 + (12807/50)*_c0_34 - 71239/100*_c0_38 - 100*_c0_44 + 50*_c0_52 + (103151/100)*_c0_57 + (73739/100)*_c0_58 - 103651/100*_c0_80 - 15307/50*_c0_81)**(-1.0)
    _c0_251 = 6057*_c0_108
    _c0_252 = 4038*_c0_78
    _c0_253 = (98679/40)*_c0_203
    _c0_254 = (32893/20)*_c0_207
    _c0_255 = (17007/40)*_c0_232
    _c0_256 = (5669/20)*_c0_235
    _c0_257 = 283450*_c0_120
    _c0_258 = 113700*_c0_123
    _c0_259 = 6650*_c0_125
    _c0_260 = (-52275/8*_c0_106 - 140127/40*_c0_107 - 8199*_c0_110 - 16797/20*_c0_111 - 1149/4*_c0_113 + (16323/2)*_c0_114 + (24297/20)*_c0_115 + (125127/40)*_c0_116 + (53775/8)*_c0_117 - _c0_119 + 25*_c0_12 - _c0_13*_c0_251 - _c0_13*_c0_252 + _c0_13*_c0_253 + _c0_13*_c0_254 - _c0_13*_c0_255 - _c0_13*_c0_256 - _c0_147*_c0_200 + _c0_147*_c0_79 - _c0_148*_c0_57 + _c0_148*_c0_80 + _c0_149*_c0_38 - _c0_149*_c0_58 + _c0_150 + _c0_251*omega + _c0_252*omega - _c0_253*omega - _c0_254*omega + _c0_255*omega + _c0_256*omega - _c0_257*_c0_57 + _c0_257*_c0_80 + _c0_258*_c0_38 - _c0_258*_c0_58 - _c0_259*_c0_34 + _c0_259*_c0_81 + (849/2)*_c0_27 + (12807/10)*_c0_34 - 71239/20*_c0_38 - 500*_c0_44 + 250*_c0_52 + (103151/20)*_c0_57 + (73739/20)*_c0_58 - 103651/20*_c0_80 - 15307/10*_c0_81)**(-1.0)
    _c0_261 = 8076*_c0_78
    _c0_262 = 12114*_c0_108
    _c0_263 = (32893/10)*_c0_207
    _c0_264 = (98679/20)*_c0_203
    _c0_265 = (5669/10)*_c0_235
    _c0_266 = (17007/20)*_c0_232
    _c0_267 = 13300*_c0_125
    _c0_268 = 227400*_c0_123
    _c0_269 = 566900*_c0_120
    _c0_270 = (-52275/4*_c0_106 - 140127/20*_c0_107 - 16398*_c0_110 - 16797/10*_c0_111 - 1149/2*_c0_113 + 16323*_c0_114 + (24297/10)*_c0_115 + (125127/20)*_c0_116 + (53775/4)*_c0_117 + (399/2)*_c0_118 + 50*_c0_12 - _c0_13*_c0_261 - _c0_13*_c0_262 + _c0_13*_c0_263 + _c0_13*_c0_264 - _c0_13*_c0_265 - _c0_13*_c0_266 - 150*_c0_133 + 75*_c0_134 + _c0_14*_c0_259 - _c0_200*_c0_257 - _c0_202 + _c0_257*_c0_38 - _c0_257*_c0_58 + _c0_257*_c0_79 - _c0_258*_c0_34 - _c0_258*_c0_57 + _c0_258*_c0_80 + _c0_258*_c0_81 - _c0_259*_c0_27 + _c0_259*_c0_38 - _c0_259*_c0_58 + _c0_261*omega + _c0_262*omega - _c0_263*omega - _c0_264*omega + _c0_265*omega + _c0_266*omega - _c0_267*_c0_34 + _c0_267*_c0_81 + _c0_268*_c0_38 - _c0_268*_c0_58 - _c0_269*_c0_57 + _c0_269*_c0_80 + 849*_c0_27 + (12807/5)*_c0_34 - 71239/10*_c0_38 - 1000*_c0_44 + 500*_c0_52 + (103151/10)*_c0_57 + (73739/10)*_c0_58 + 500*_c0_76 - 103651/10*_c0_80 - 15307/5*_c0_81 - 100*phi + 50)**(-1.0)
    phi_dlnlam0 = -_c0_10/(-95943/1000*_c0_106 - 71409/1000*_c0_107 - _c0_109*_c0_13 + _c0_109*omega - 12933/200*_c0_110 - 12807/500*_c0_111 - _c0_112*_c0_13 + _c0_112*omega - 849/100*_c0_113 + (12933/200)*_c0_114 + (15057/500)*_c0_115 + (69909/1000)*_c0_116 + (95943/1000)*_c0_117 + _c0_127 + (549/50)*_c0_27 + (8817/250)*_c0_34 - 31981/500*_c0_38 + (4311/100)*_c0_57 + (31981/500)*_c0_58 - 4311/100*_c0_80 - 9067/250*_c0_81) - _c0_106*_c0_182 - 499863*_c0_107*_c0_171 - _c0_110*_c0_198 - 12807*_c0_111*_c0_144 - 2547*_c0_113*_c0_144 + _c0_114*_c0_198 + 15057*_c0_115*_c0_144 + 489363*_c0_116*_c0_171 + _c0_117*_c0_182 + 1197*_c0_118*_c0_144 - _c0_13*_c0_201 + _c0_14*_c0_220 - _c0_151*_c0_202 + 549*_c0_151*_c0_27 + _c0_16*omega/(-41463/250*_c0_106 - 101523/1000*_c0_107 - 20076/125*_c0_110 - 7401/250*_c0_111 - 999/100*_c0_113 + (20076/125)*_c0_114 + (9651/250)*_c0_115 + (95523/1000)*_c0_116 + (20919/125)*_c0_117 + _c0_120*_c0_211 - _c0_121*_c0_57 + _c0_123*_c0_210 - _c0_124*_c0_58 + _c0_125*_c0_209 - _c0_126*_c0_34 + _c0_127 + _c0_13*_c0_204 - _c0_13*_c0_205 - _c0_13*_c0_206 + _c0_13*_c0_208 - _c0_204*omega + _c0_205*omega + _c0_206*omega - _c0_208*omega + (699/50)*_c0_27 + (5406/125)*_c0_34 - 9923/100*_c0_38 - 10*_c0_44 + (13384/125)*_c0_57 + (10023/100)*_c0_58 - 13384/125*_c0_80 - 5906/125*_c0_81 - phi) + 26451*_c0_161*_c0_34 - 27201*_c0_161*_c0_81 - _c0_181*_c0_38 + _c0_181*_c0_58 + _c0_188*_c0_57 - _c0_188*_c0_80 + _c0_199*_c0_200 - _c0_199*_c0_79 + _c0_201*omega - _c0_209*_c0_250 - _c0_210*_c0_260 - _c0_211*_c0_270 - _c0_220*_c0_27 - _c0_228*_c0_34 + _c0_228*_c0_81 + _c0_229*_c0_38 - _c0_229*_c0_58 + 133*_c0_250*_c0_34 + 2274*_c0_260*_c0_58 + 10*_c0_27/(_c0_100*_c0_43 - 2091/8*_c0_106 - 140127/1000*_c0_107 - 8199/25*_c0_110 - 16797/500*_c0_111 - 1149/100*_c0_113 + (16323/50)*_c0_114 + (24297/500)*_c0_115 + (125127/1000)*_c0_116 + (2151/8)*_c0_117 - _c0_121*_c0_200 + _c0_121*_c0_79 - _c0_124*_c0_57 + _c0_124*_c0_80 + _c0_126*_c0_38 - _c0_126*_c0_58 + _c0_127 + _c0_13*_c0_230 + _c0_13*_c0_231 - _c0_13*_c0_233 - _c0_13*_c0_234 - _c0_13*_c0_236 - _c0_13*_c0_237 - _c0_230*omega - _c0_231*omega + _c0_233*omega + _c0_234*omega + _c0_236*omega + _c0_237*omega - _c0_238*_c0_57 + _c0_238*_c0_80 + _c0_239*_c0_38 - _c0_239*_c0_58 - _c0_240*_c0_34 + _c0_240*_c0_81 + (849/50)*_c0_27 + _c0_28 + (12807/250)*_c0_34 - 71239/500*_c0_38 - 20*_c0_44 + (103151/500)*_c0_57 + (73739/500)*_c0_58 - 103651/500*_c0_80 - 15307/250*_c0_81) + 5669*_c0_270*_c0_57 + _c0_94*omega/(-95943/250*_c0_106 - 71409/250*_c0_107 - 12933/50*_c0_110 - 12807/125*_c0_111 - 849/25*_c0_113 + (12933/50)*_c0_114 + (15057/125)*_c0_115 + (69909/250)*_c0_116 + (95943/250)*_c0_117 + (399/25)*_c0_118 - _c0_128*_c0_13 + _c0_128*omega - _c0_129*_c0_13 + _c0_129*omega + _c0_130*_c0_14 - _c0_130*_c0_27 - _c0_131*_c0_34 + _c0_131*_c0_81 + _c0_132*_c0_38 - _c0_132*_c0_58 - 798/25*_c0_14 + (1098/25)*_c0_27 + (17634/125)*_c0_34 - 31981/125*_c0_38 + _c0_43*_c0_91 + (4311/25)*_c0_57 + (31981/125)*_c0_58 - 4311/25*_c0_80 - 18134/125*_c0_81 - _c0_89*omega + _c0_90*omega + 4) - 1
    _c0_271 = alpha + 1
    _c0_272 = _c0_271*_c0_5
    _c0_273 = _c0_26*_c0_272 + 1
    pstar = _c0_273  # 3.15
    _c0_274 = _c0_4*phi
    _c0_275 = _c0_2**(-4.0)
    dpstar = _c0_273 + phi*(_c0_1*_c0_271*_c0_275*_c0_31 - _c0_271*_c0_274 + 2*_c0_272)
    _c0_276 = -_c0_31 + _c0_82 + 1
    phi_dmu0 = phi*(_c0_11 + 3*_c0_13*(2*_c0_23*_c0_4*phi + _c0_23*_c0_8 - _c0_6 - _c0_8*phi) + 3*_c0_43 - _c0_48*(_c0_274*(_c0_31 - 6) + _c0_275*_c0_276*_c0_9 + _c0_276*_c0_4 - 2*_c0_6) + _c0_6)  # 5.3
    zeta = (2/3)*numpy.sqrt(numpy.pi)*_c0_15*chi*(1 - alpha**2)  # 2.17
    eps = (1/2)*zeta/lambda_  # 2.20.1
    # u_theta: root of its residual (2.18); theta = (1+u)^-2 solves 2.18
    def _residual_u_theta(u_theta):
        _r1_0 = 3*u_theta**2
        return _r1_0 - eps + u_theta**3 + 2*u_theta, _r1_0 + 6*u_theta + 2
    u_theta = _monotone_newton(_residual_u_theta, numpy.minimum(eps**(1/3), (1/2)*eps) + 0.0 * mu)
    theta = (u_theta + 1)**(-2.0)  # 2.18
    gamma = lambda_/numpy.sqrt(theta)
    # tau0: root of its residual (2.29); the temperature ratio T0/T
    def _residual_tau0(tau0):
        _r2_0 = 1/numpy.sqrt(theta)
        _r2_1 = numpy.sqrt(mu)
        _r2_2 = _r2_1**(-1.0)
        _r2_3 = mu/tau0
        _r2_4 = numpy.sqrt(_r2_3 + 1)
        _r2_5 = numpy.sqrt(numpy.pi)
        _r2_6 = ((1/2)*omega + 1/2)**2
        _r2_7 = alpha0 + 1
        _r2_8 = M*alpha0
        _r2_9 = M*_r2_5*_r2_6*_r2_7*chi0*(M*_r2_3 + M + _r2_3*_r2_8 + _r2_8 - 2)
        _r2_10 = _r2_2*_r2_4*_r2_9
        _r2_11 = (4/3)*tau0**(3/2)
        _r2_12 = mu/tau0**2
        _r2_13 = numpy.sqrt(tau0)
        return 2*_r2_0*lambda0*(tau0 - 1/theta) - _r2_10*_r2_11, -M*_r2_11*_r2_2*_r2_4*_r2_5*_r2_6*_r2_7*chi0*(-M*_r2_12 - _r2_12*_r2_8) + 2*_r2_0*lambda0 + (2/3)*_r2_1*_r2_9/(_r2_13*_r2_4) - 2*_r2_10*_r2_13
    tau0 = _monotone_newton(_residual_tau0, numpy.maximum(theta**(-1.0), (1/2)*M*mu*(alpha0 + 1)/(-1/2*M*(alpha0 + 1) + 1)) + 0.0 * mu)
    _c2_0 = tau0**(-1.0)
    beta = _c2_0*mu  # 2.28
    gamma0 = lambda0/numpy.sqrt(theta)
    _c2_1 = M*beta
    _c2_2 = M*alpha0
    _c2_3 = _c2_2*beta
    _c2_4 = M + _c2_2
    _c2_5 = _c2_1 + _c2_3 + _c2_4
    _c2_6 = _c2_5 - 2
    _c2_7 = beta + 1
    _c2_8 = numpy.sqrt(_c2_7)
    _c2_9 = numpy.sqrt(numpy.pi)
    _c2_10 = alpha0 + 1
    _c2_11 = (1/2)*omega + 1/2
    _c2_12 = _c2_11**2
    _c2_13 = _c2_10*_c2_12*_c2_9*chi0
    _c2_14 = M*_c2_13/numpy.sqrt(beta)
    _c2_15 = (4/3)*_c2_14*_c2_8
    zeta0 = -_c2_15*_c2_6  # 2.25
    _c2_16 = _c2_8**(-1.0)
    _c2_17 = (2/3)*_c2_16
    _c2_18 = _c2_14*_c2_17
    beta_dzeta0 = beta*((2/3)*M*_c2_10*_c2_12*_c2_6*_c2_8*_c2_9*chi0/beta**(3/2) - _c2_15*_c2_4 - _c2_18*_c2_6)
    nu1 = _c2_15  # b3
    nu2 = _c2_18  # b4
    _c2_19 = M0**(-1.0)
    _c2_20 = M**2
    _c2_21 = _c2_13*_c2_20*beta**(5/2)
    nu3 = -_c2_17*_c2_19*_c2_21  # b5
    _c2_22 = _c2_7**(-3/2)
    _c2_23 = 12*_c2_20
    _c2_24 = beta**2
    _c2_25 = M*_c2_24
    _c2_26 = 24*_c2_20
    _c2_27 = _c2_26*alpha0
    _c2_28 = _c2_26*beta
    _c2_29 = _c2_2*_c2_24
    _c2_30 = _c2_20*beta
    _c2_31 = _c2_30*alpha0
    _c2_32 = alpha0**2
    _c2_33 = _c2_23*_c2_32
    nu4 = (2/15)*_c2_14*_c2_22*(-42*M - 75*_c2_1 - 42*_c2_2 + _c2_23*_c2_24 + _c2_23 + _c2_24*_c2_27 + _c2_24*_c2_33 + 30*_c2_24 - 33*_c2_25 + _c2_27 + _c2_28*_c2_32 + _c2_28 - 33*_c2_29 - 75*_c2_3 + 48*_c2_31 + _c2_33 + 82*beta + 49)  # b11
    _c2_34 = 4*_c2_20
    _c2_35 = 8*_c2_20
    _c2_36 = _c2_35*alpha0
    _c2_37 = _c2_35*beta
    _c2_38 = _c2_32*_c2_34
    nu5 = (4/15)*_c2_14*_c2_16*(-14*M - 19*_c2_1 - 14*_c2_2 + _c2_24*_c2_34 + _c2_24*_c2_36 + _c2_24*_c2_38 - 5*_c2_25 - 5*_c2_29 - 19*_c2_3 + 16*_c2_31 + _c2_32*_c2_37 + _c2_34 + _c2_36 + _c2_37 + _c2_38 + 10*beta + 13)  # b12
    _c2_39 = _c2_19*(_c2_5 - 1)
    nu6 = -2/5*_c2_21*_c2_22*_c2_39*(4*M + 4*_c2_1 + 4*_c2_2 + 4*_c2_3 + 1)  # b13
    _c2_40 = theta**3
    _c2_41 = tau0*theta
    _c2_42 = theta**5
    _c2_43 = theta**(11/2)
    _c2_44 = 2*lambda0
    _c2_45 = theta**4
    Delta_theta0 = -_c2_40*(_c2_41*lambda0 - _c2_41*lambda_ - 3*lambda0 + 3*lambda_*tau0)/(-_c2_42*_c2_44 - _c2_42*lambda_ + _c2_43*beta_dzeta0 - _c2_43*zeta0 + 3*_c2_45*lambda_)  # d4
    _c2_46 = theta**(7/2)
    _c2_47 = _c2_46*zeta0
    _c2_48 = _c2_40*_c2_44
    _c2_49 = theta**2
    _c2_50 = phi_dlnchi*zeta
    _c2_51 = 2*lambda_*phi_dlnlam
    _c2_52 = Delta_theta0*_c2_51
    _c2_53 = _c2_51*tau0
    phi_Delta_phi0 = -(Delta_theta0*_c2_50*theta**(9/2) - _c2_40*_c2_52 + _c2_40*_c2_53 + _c2_44*_c2_49*phi_dlnlam0 + _c2_45*_c2_52 + _c2_46*_c2_50*tau0 - _c2_47*phi_dlnchi0*tau0 - _c2_48*phi_dlnlam0*tau0 - _c2_49*_c2_53)/(_c2_46*beta_dzeta0 - _c2_47 - _c2_48)  # d5
    _c2_54 = alpha + 1
    nu_kappa = (8/15)*numpy.sqrt(2)*_c2_54*_c2_9*chi*(49/16 - 33/16*alpha)  # a7
    _c2_55 = chi*phi
    a_star = ((3/5)*_c2_54**2*_c2_55*(2*alpha - 1) + 1)/(gamma + nu_kappa - 3/2*zeta)  # a5
    _c2_56 = theta**(-1.0)
    Phi_n = -gamma*phi_dlnR*(2*_c2_56 - 2) + zeta*(phi_dlnchi + 1)
    c_star = (Phi_n*a_star + (6/5)*_c2_54*_c2_55*alpha*(alpha - 1)*((1/2)*phi_dlnchi + 1))/(3*gamma + nu_kappa)  # a6
    L11 = gamma0 + nu1
    _c2_57 = tau0**2
    L12 = _c2_57*nu2
    _c2_58 = 2*_c2_56
    _c2_59 = M0**(-2.0)
    _c2_60 = _c2_20*_c2_24*_c2_59
    L21 = _c2_0*_c2_58*_c2_60*gamma0*(_c2_41 - 1) + nu5/_c2_57  # b15
    L22 = 3*gamma0 + nu4
    shift_T = _c2_58*gamma + (1/2)*zeta
    _c2_61 = M0*_c2_10
    _c2_62 = _c2_11**3*chi0*phi
    _c2_63 = beta**(-1.0)
    _c2_64 = Delta_theta0*_c2_1*theta - M + 1
    X1 = 4*_c2_61*_c2_62 - mu*pstar + _c2_63*_c2_64/M  # b16
    X2 = (12/5)*M**3*_c2_10**2*_c2_19*_c2_24*_c2_62*(2*M + 2*_c2_1 + 2*_c2_2 + 2*_c2_3 - 3) + _c2_1*_c2_59*_c2_64  # b17
    DT_1 = X1/(L11 - shift_T)  # 4.11
    _c2_65 = L12*L21
    _c2_66 = (L11*L22 - L11*shift_T - L22*shift_T - _c2_65 + shift_T**2)**(-1.0)
    _c2_67 = _c2_57*nu3
    _c2_68 = _c2_67*a_star
    DT_2 = _c2_66*(-L12*X2 + L12*a_star*nu6 + L22*X1 - L22*_c2_68 - X1*shift_T + _c2_57*a_star*nu3*shift_T)  # b18
    _c2_69 = a_star*nu6
    a0_2 = _c2_66*(L11*X2 - L11*_c2_69 - L21*X1 + L21*_c2_68 - X2*shift_T + _c2_69*shift_T)  # b22.3
    _c2_70 = L11**(-1.0)
    D0_1 = _c2_70*tau0  # 4.12
    _c2_71 = (L11*L22 - _c2_65)**(-1.0)
    D0_2 = L22*_c2_71*tau0  # b20
    DU_1 = _c2_70*(-gamma + gamma0)  # 4.14
    DU_2 = _c2_71*(-L22*gamma + L22*gamma0)  # b25
    _c2_72 = (1/2)*_c2_61*_c2_63*_c2_7*phi_dmu0 - dpstar*mu + phi_Delta_phi0
    Y1_1 = DT_1*Phi_n + _c2_72  # b21
    Y1_2 = DT_2*Phi_n + _c2_72  # b22.1
    Y2_2 = Phi_n*a0_2 + (3/10)*_c2_10*_c2_30*_c2_39*_c2_6*phi_dmu0 + _c2_60*phi_Delta_phi0  # b22.2
    D_1 = Y1_1*_c2_70  # 4.13
    D_2 = _c2_71*(-L12*Y2_2 + L12*c_star*nu6 + L22*Y1_2 - L22*_c2_67*c_star)  # b22
    _out = {
        'theta': theta,
        'tau0': tau0,
        'gamma': gamma,
        'gamma0': gamma0,
        'zeta': zeta,
        'zeta0': zeta0,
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
        'DT_1': DT_1,
        'DT_2': DT_2,
        'DU_1': DU_1,
        'DU_2': DU_2,
    }
    return {k: numpy.array(numpy.broadcast_to(v, _shape), dtype=numpy.float64) for k, v in _out.items()}


def theta(mu, omega, alpha, alpha0, phi, tex):
    """Output ``theta`` of :func:`evaluate` (same arguments; computes all outputs)."""
    return evaluate(mu, omega, alpha, alpha0, phi, tex)['theta']


def tau0(mu, omega, alpha, alpha0, phi, tex):
    """Output ``tau0`` of :func:`evaluate` (same arguments; computes all outputs)."""
    return evaluate(mu, omega, alpha, alpha0, phi, tex)['tau0']


def gamma(mu, omega, alpha, alpha0, phi, tex):
    """Output ``gamma`` of :func:`evaluate` (same arguments; computes all outputs)."""
    return evaluate(mu, omega, alpha, alpha0, phi, tex)['gamma']


def gamma0(mu, omega, alpha, alpha0, phi, tex):
    """Output ``gamma0`` of :func:`evaluate` (same arguments; computes all outputs)."""
    return evaluate(mu, omega, alpha, alpha0, phi, tex)['gamma0']


def zeta(mu, omega, alpha, alpha0, phi, tex):
    """Output ``zeta`` of :func:`evaluate` (same arguments; computes all outputs)."""
    return evaluate(mu, omega, alpha, alpha0, phi, tex)['zeta']


def zeta0(mu, omega, alpha, alpha0, phi, tex):
    """Output ``zeta0`` of :func:`evaluate` (same arguments; computes all outputs)."""
    return evaluate(mu, omega, alpha, alpha0, phi, tex)['zeta0']


def nu1(mu, omega, alpha, alpha0, phi, tex):
    """Output ``nu1`` of :func:`evaluate` (same arguments; computes all outputs)."""
    return evaluate(mu, omega, alpha, alpha0, phi, tex)['nu1']


def nu2(mu, omega, alpha, alpha0, phi, tex):
    """Output ``nu2`` of :func:`evaluate` (same arguments; computes all outputs)."""
    return evaluate(mu, omega, alpha, alpha0, phi, tex)['nu2']


def nu3(mu, omega, alpha, alpha0, phi, tex):
    """Output ``nu3`` of :func:`evaluate` (same arguments; computes all outputs)."""
    return evaluate(mu, omega, alpha, alpha0, phi, tex)['nu3']


def nu4(mu, omega, alpha, alpha0, phi, tex):
    """Output ``nu4`` of :func:`evaluate` (same arguments; computes all outputs)."""
    return evaluate(mu, omega, alpha, alpha0, phi, tex)['nu4']


def nu5(mu, omega, alpha, alpha0, phi, tex):
    """Output ``nu5`` of :func:`evaluate` (same arguments; computes all outputs)."""
    return evaluate(mu, omega, alpha, alpha0, phi, tex)['nu5']


def nu6(mu, omega, alpha, alpha0, phi, tex):
    """Output ``nu6`` of :func:`evaluate` (same arguments; computes all outputs)."""
    return evaluate(mu, omega, alpha, alpha0, phi, tex)['nu6']


def D0_1(mu, omega, alpha, alpha0, phi, tex):
    """Output ``D0_1`` of :func:`evaluate` (same arguments; computes all outputs)."""
    return evaluate(mu, omega, alpha, alpha0, phi, tex)['D0_1']


def D0_2(mu, omega, alpha, alpha0, phi, tex):
    """Output ``D0_2`` of :func:`evaluate` (same arguments; computes all outputs)."""
    return evaluate(mu, omega, alpha, alpha0, phi, tex)['D0_2']


def D_1(mu, omega, alpha, alpha0, phi, tex):
    """Output ``D_1`` of :func:`evaluate` (same arguments; computes all outputs)."""
    return evaluate(mu, omega, alpha, alpha0, phi, tex)['D_1']


def D_2(mu, omega, alpha, alpha0, phi, tex):
    """Output ``D_2`` of :func:`evaluate` (same arguments; computes all outputs)."""
    return evaluate(mu, omega, alpha, alpha0, phi, tex)['D_2']


def DT_1(mu, omega, alpha, alpha0, phi, tex):
    """Output ``DT_1`` of :func:`evaluate` (same arguments; computes all outputs)."""
    return evaluate(mu, omega, alpha, alpha0, phi, tex)['DT_1']


def DT_2(mu, omega, alpha, alpha0, phi, tex):
    """Output ``DT_2`` of :func:`evaluate` (same arguments; computes all outputs)."""
    return evaluate(mu, omega, alpha, alpha0, phi, tex)['DT_2']


def DU_1(mu, omega, alpha, alpha0, phi, tex):
    """Output ``DU_1`` of :func:`evaluate` (same arguments; computes all outputs)."""
    return evaluate(mu, omega, alpha, alpha0, phi, tex)['DU_1']


def DU_2(mu, omega, alpha, alpha0, phi, tex):
    """Output ``DU_2`` of :func:`evaluate` (same arguments; computes all outputs)."""
    return evaluate(mu, omega, alpha, alpha0, phi, tex)['DU_2']
