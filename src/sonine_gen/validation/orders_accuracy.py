"""The float64 error of the generated N-th order scenes against the 40-digit exact engine at
the hard corners of issue 16 (tests/runtime/test_generated_orders.py asserts it;
``python -m sonine_gen.validation.orders_accuracy`` prints the table of docs/nth_order_scenes.md).

Measures (the term sizes where a coefficient changes sign): D0* relative; D^T* relative to
its first source term tau0 + theta Delta_theta0 plus mu p* (the two cancel for mechanically
equivalent particles, where D^T* = 0); D* relative to |D*| + |Phi D^T*|; Lambda relative to
its two terms (|xi| scale_T + |(D0* + D*) p*|)/|xi D0*| (8.3).
"""

from __future__ import annotations

import functools

import mpmath as mp

import sonine_gen
from sonine_gen.generated import host_d3, state_d3
from sonine_gen.runtime import higher_order, host
from sonine_gen.validation.higher_order_mp import transport_orders_mp

#: extreme mass ratios, 1 - alpha = 1e-12, mechanically equivalent, and a generic point
CORNERS = {
    "light": dict(mu=1e-4, omega=1.3, alpha=0.8, alpha0=0.9, phi=0.2, tex=1.0),
    "heavy": dict(mu=1e4, omega=2.0, alpha=0.9, alpha0=0.7, phi=0.1, tex=3.0),
    "weakly inelastic": dict(mu=2.0, omega=1.5, alpha=1 - 1e-12, alpha0=1 - 1e-12, phi=0.3, tex=0.5),
    "equivalent": dict(mu=1.0, omega=1.0, alpha=0.85, alpha0=0.85, phi=0.25, tex=2.0),
    "generic": dict(mu=3.7, omega=0.6, alpha=0.6, alpha0=0.75, phi=0.35, tex=10.0),
}


def corner_errors(p: dict, N: int, method: str = "auto") -> dict:
    """{quantity: [error at order n for n = 1..N]} of ``evaluate(**p, order=N, method=method)``
    (the generated scenes, or with "compiled" their C version) in the measures of the module
    docstring."""
    st, m = _reference(tuple(p.items()), N)
    out = sonine_gen.evaluate(**p, order=N, method=method)
    scale_T = abs(st["tau0"] + st["theta"] * st["Delta_theta0"]) + p["mu"] * st["pstar"]
    err = {k: [] for k in ("D0", "DT", "D", "Lambda")}
    with mp.workdps(40):
        for n in range(1, N + 1):
            D0, DT, D = (m[k][n - 1] for k in ("D0", "DT", "D"))
            got = {k: mp.mpf(float(out[f"{k}_{n}"])) for k in err}
            lam = (st["xi"] * DT - (D0 + D) * st["pstar"]) / (st["xi"] * D0)
            terms = (abs(st["xi"]) * scale_T + abs((D0 + D) * st["pstar"])) / abs(st["xi"] * D0)
            err["D0"].append(float(abs(got["D0"] / D0 - 1)))
            err["DT"].append(float(abs(got["DT"] - DT) / scale_T))
            err["D"].append(float(abs(got["D"] - D) / (abs(D) + abs(st["Phi"] * DT))))
            err["Lambda"].append(float(abs(got["Lambda"] - lam) / terms))
    return err


@functools.lru_cache(maxsize=None)
def _reference(items: tuple, N: int):
    """(the float64 steady state, the 40-digit orders 1..N of transport_orders_mp) at a corner
    (cached: every method is measured against the same reference)."""
    p = dict(items)
    s = state_d3.evaluate(**p)
    h = host_d3.evaluate(alpha=p["alpha"], phi=p["phi"], tex=p["tex"])
    st, hst = {k: float(s[k]) for k in higher_order.STATE_KEYS}, {k: float(h[k]) for k in host.STATE_KEYS}
    m = transport_orders_mp(N, hst, mu=p["mu"], omega=p["omega"], alpha=p["alpha"], alpha0=p["alpha0"], phi=p["phi"],
                            **st)
    return st, m


def main() -> None:
    from sonine_gen.runtime.evaluate import GENERATED_ORDER as N

    for method in ("auto", "compiled"):
        print(f"\nmethod={method!r}\n| corner | D0* | D^T* | D* | Lambda |  (largest error over orders 1..{N})")
        print("|---|---|---|---|---|")
        for name, p in CORNERS.items():
            e = corner_errors(p, N, method)
            print(f"| {name} | " + " | ".join(f"{max(e[k]):.1e}" for k in ("D0", "DT", "D", "Lambda")) + " |")


if __name__ == "__main__":
    main()
