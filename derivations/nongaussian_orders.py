"""The grains' fourth cumulant in the tracer's N-th order collision matrix (issue 17), for the
generated ``nongaussian_orders_tables_d3`` module.

With the grains at f = fM (1 + a2 S2(x2)), x2 = m V2^2/2T (:mod:`derivations.nongaussian`),
the tracer's collision matrix of :mod:`derivations.tracer_orders` becomes J + a2 Ja2 to first
order, with

* ``Ja2[k, l]`` = int L_k(x1) V1 . J0[f0M L_l V, fM S2(x2)], the tracer perturbed and the
  grains weighted by their second Sonine polynomial (unit densities, chi0 = sbar = 1).

The tracer's own a2_0 does not enter the operator (the Chapman-Enskog unknown is linear in
f0's gradient; a2_0 enters the sources, ``derivations.sonine_tables``).  Ja2[0, 0] is the a2
part of nu1* (``derivations.nongaussian.nu1_rate``, a different route: the engine's symbolic
pair moment), and Ja2 vanishes against J in the Lorentz limit mu -> 0, where the grains are
at rest for the tracer (tests/runtime/test_nongaussian_orders.py).  Integrated once by
:func:`sonine_gen.engine.parametric.moment_tables` with the host weight S2, in the form of
``tracer_orders_tables_d3``.
"""

from __future__ import annotations

import sympy as sp

from derivations import nongaussian
from derivations.tracer_orders import N_ORDERS
from sonine_gen.engine import parametric

_x2 = sp.Symbol("x2")
#: coefficients [c0, c1, c2] of S2(x2) = x2^2/2 - 5 x2/2 + 15/8 at d = 3 (ascending powers)
HOST_WEIGHT = tuple(sp.Poly(nongaussian.S2(_x2).subs(nongaussian.d, 3), _x2).all_coeffs()[::-1])


def tables(n: int = N_ORDERS, progress=None) -> dict:
    """{"Ja2": {(k, l): entry}} at order n (``parametric.moment_tables`` entries)."""
    return {"Ja2": parametric.moment_tables(n, "tracer", progress=progress, host_weight=HOST_WEIGHT)}
