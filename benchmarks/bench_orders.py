"""`make bench` (second part): cost of the N-th Sonine orders, generated against quadrature (issue 16).

Contenders, all in this process, on the same box points (``bench_evaluate.sample``):

* ``evaluate(order=N)``: every output at every order 1..N (steady state, host at each order,
  the generated full scene ``tracer_orders_d3``), on 10^5 points;
* ``evaluate(order=N, scene="lambda")``: only what Lambda[N] and its validity need (the
  Lambda-only scene, host at order N);
* both with ``method="compiled"``: the C version of the two scenes
  (``generated/tracer_orders_d3.c``, host solves included; compile excluded);
* the D0*-only scene ``d0_orders_d3`` on the generated steady state, and at the tables'
  highest order its compiled C version (``compiled.load("d0_orders_d3")``, compile excluded);
* ``evaluate(order=N, method="quadrature")``: today's per-point path (float64 quadrature of the
  matrix elements, ``runtime.higher_order``), timed on a few points.

One core: `make bench` runs this with OPENBLAS_NUM_THREADS=1 (numpy's batched solves would
otherwise use both cores).  Medians over repeats after one warm-up call; ratios are against
the quadrature path in the same run.  Also the cost of one full phase diagram
(``marginal_curve`` on Fig. 17's plane, 75 x 400 grid) at order 6 with the Lambda-only scene.
Not a test: nothing fails on timing.
"""

from __future__ import annotations

import argparse
import csv
import statistics
import time
from pathlib import Path

import numpy as np

import sonine_gen
from benchmarks.bench_evaluate import sample
from sonine_gen.generated import d0_orders_d3, state_d3

ROOT = Path(__file__).resolve().parents[1]
ORDERS = (3, 4, 6, 8, 10)


def _median(fn, repeats: int) -> float:
    fn()
    times = []
    for _ in range(repeats):
        t = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t)
    return statistics.median(times)


def _d0_scene(pts, order):
    s = state_d3.evaluate(**pts)
    return d0_orders_d3.evaluate(mu=pts["mu"], omega=pts["omega"], alpha0=pts["alpha0"], tau0=s["tau0"],
                                 theta=s["theta"], gamma0=s["gamma0"], chi0=s["chi0"], zeta=s["zeta"], order=order)


def _d0_compiled(pts):
    from sonine_gen.runtime import compiled

    s = state_d3.evaluate(**pts)
    return compiled.load("d0_orders_d3")(mu=pts["mu"], omega=pts["omega"], alpha0=pts["alpha0"], tau0=s["tau0"],
                                          theta=s["theta"], gamma0=s["gamma0"], chi0=s["chi0"])


def phase_diagram_seconds(order: int, method: str = "auto") -> float:
    """Wall time of ``marginal_curve`` on Fig. 17's plane at ``order`` (one run)."""
    from reports.paper_figures import MU_RANGE, OMEGA, PHASE, PHASE_TEX

    alpha, phis, g = PHASE[17]
    t = time.perf_counter()
    sonine_gen.marginal_curve(OMEGA, alpha=alpha, alpha0=alpha, phi=phis[0], tex=PHASE_TEX, g=g, order=order,
                              mu_range=MU_RANGE, method=method)
    return time.perf_counter() - t


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--points", type=int, default=10**5)
    ap.add_argument("--quad-points", type=int, default=3)
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--csv", type=Path, default=None, help="write the table (make bench: docs/figures/orders_bench.csv)")
    a = ap.parse_args(argv)
    pts, few = sample(a.points), sample(a.quad_points, seed=5)
    rows = []
    for N in ORDERS:
        quad = _median(lambda: sonine_gen.evaluate(**few, order=N, method="quadrature"), 1) / a.quad_points
        for name, fn in (("evaluate(order=N), all orders", lambda: sonine_gen.evaluate(**pts, order=N)),
                         ("evaluate(order=N, scene='lambda')", lambda: sonine_gen.evaluate(**pts, order=N, scene="lambda")),
                         ("all orders, method='compiled'", lambda: sonine_gen.evaluate(**pts, order=N, method="compiled")),
                         ("scene='lambda', method='compiled'",
                          lambda: sonine_gen.evaluate(**pts, order=N, scene="lambda", method="compiled")),
                         ("D0*-only scene (d0_orders_d3)", lambda: _d0_scene(pts, N))):
            t = _median(fn, a.repeats) / a.points
            rows.append((N, name, t, quad / t))
        if N == d0_orders_d3.N_ORDERS:
            t = _median(lambda: _d0_compiled(pts), a.repeats) / a.points
            rows.append((N, "D0*-only scene, compiled C", t, quad / t))
        rows.append((N, "quadrature path (per point)", quad, 1.0))
    t6, t6c = phase_diagram_seconds(6), phase_diagram_seconds(6, "compiled")
    print(f"N-th Sonine orders, {a.points} box points on one core (medians of {a.repeats}); quadrature on "
          f"{a.quad_points} points")
    print(f"  {'N':>2} {'method':<36} {'us/point':>12} {'x faster than quadrature':>26}")
    for N, name, t, r in rows:
        print(f"  {N:>2} {name:<36} {t * 1e6:12.2f} {r:26.0f}")
    print(f"  full phase diagram at N = 6 (marginal_curve, Fig. 17 plane, 75 x 400 grid + bisection): {t6:.2f} s, "
          f"compiled {t6c:.2f} s")
    if a.csv:
        a.csv.parent.mkdir(parents=True, exist_ok=True)
        with open(a.csv, "w", newline="") as fh:
            w = csv.writer(fh)
            w.writerow(["order", "method", "cost_s_per_point", "speedup_vs_quadrature", "points"])
            for N, name, t, r in rows:
                w.writerow([N, name, f"{t:.4e}", f"{r:.1f}", a.quad_points if "quadrature" in name else a.points])
            w.writerow([6, "phase diagram (marginal_curve, Fig. 17 plane)", f"{t6:.4e}", "", 75 * 400])
            w.writerow([6, "phase diagram, method='compiled'", f"{t6c:.4e}", "", 75 * 400])
        print(f"  wrote {a.csv}")
    return rows


if __name__ == "__main__":
    main()
