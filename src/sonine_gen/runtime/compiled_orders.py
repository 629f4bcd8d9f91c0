"""``evaluate(order=N, method="compiled")``: the N-th Sonine orders from the compiled C scene
``generated/tracer_orders_d3.c`` (engine/printers/orders_full_c.py; the same exact tables
and formulas as the numpy scenes, the host's solves included), built with the system C
compiler on first use and cached (:mod:`sonine_gen.runtime.compiled`).

Where the C slowest-rate routine cannot certify its root (a complex pair further left; not
seen on the admitted box), those points' ``rateT_n`` come from the numpy Lambda-only scene,
which asks LAPACK.  The suspension only: the dry scene stays numpy.
"""

from __future__ import annotations

import numpy as np

from sonine_gen.generated import lambda_orders_d3
from sonine_gen.runtime import host

SCENE = "tracer_orders_d3"
QUANTITIES = ("D0", "DT", "D", "detT", "rateT")
_LOADED = {}


def scene():
    """The compiled evaluator (compiled once per process, then from the cache)."""
    if SCENE not in _LOADED:
        from sonine_gen.runtime import compiled

        _LOADED[SCENE] = compiled.load(SCENE)
    return _LOADED[SCENE]


def transport(order: int, full: dict, state: dict, host_state: dict, all_orders: bool = True) -> dict:
    """{quantity: {n: array}} (``QUANTITIES``) for n = 1..order (``all_orders``) or n = order
    alone, from the tracer inputs ``full`` (mu, omega, alpha, alpha0, phi), the steady state
    ``state`` (higher_order.STATE_KEYS) and the host's ``host_state`` (host.STATE_KEYS), all
    of one shape."""
    ev = scene()
    args = {**{k: full[k] for k in ("mu", "omega", "alpha", "alpha0", "phi")},
            **{k: state[k] for k in ev.PARAMS if k in state},
            **{k: host_state[k] for k in ("chi", "n_sigma_d", "phi_dlnchi")},
            "order": float(order), "all_orders": 1.0 if all_orders else 0.0}
    got = ev.unchecked(**args)
    orders = range(1, order + 1) if all_orders else (order,)
    out = {q: {n: got[f"{q}_{n}"] for n in orders} for q in QUANTITIES}
    for n in orders:
        doubt = got[f"certT_{n}"] == 0.0
        if doubt.any():
            out["rateT"][n] = out["rateT"][n].copy()
            out["rateT"][n][doubt] = _lapack_rate(n, {k: v[doubt] for k, v in full.items()},
                                                  {k: v[doubt] for k, v in state.items()},
                                                  {k: v[doubt] for k, v in host_state.items()})
    return out


def _lapack_rate(n: int, full: dict, state: dict, host_state: dict):
    """rateT_n of the numpy Lambda-only scene (LAPACK where its own routine cannot certify)."""
    vectors = host.solve_orders((n,), alpha=full["alpha"], **host_state) if n > 1 else {}
    st = {k: state[k] for k in lambda_orders_d3.PARAMS if k in state}
    gen = lambda_orders_d3.evaluate_unchecked(**{k: full[k] for k in ("mu", "omega", "alpha0", "phi")}, **st,
                                              host=vectors, order=n)
    return np.asarray(gen[f"rateT_{n}"])
