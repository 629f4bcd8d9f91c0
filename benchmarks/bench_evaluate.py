"""`make bench`: cost of evaluating every output of the general scene at 10^6 points.

Contenders, all in this process and run:

* ``generated``: the generated numpy module (CSE, roots by monotone Newton);
* ``hand-written numpy (paper)``: benchmarks/handwritten.py, the paper's formulas typed into
  vectorised numpy as a researcher would in a notebook (Cardano theta, Newton tau0, errata
  applied; the 24 outputs it transcribes, of the generated module's 33);
* ``lambdify``: what a user writes by hand from the same model: every output inlined into
  one un-simplified SymPy expression (no CSE) and ``sympy.lambdify``'d, with the two roots
  found by the same Newton iteration on lambdified, inlined residuals;
* ``lambdify(cse=True)``: the same, with SymPy's own CSE inside lambdify;
* ``compiled C -O3`` (also with ``-march=native``, and with small powers as products instead
  of ``pow``): the same plan printed to C99 by ``sonine_gen.engine.printers.c_module`` and compiled by
  ``sonine_gen.runtime.compiled`` (compile time excluded from the timing, reported as a note;
  compiled into a fresh cache, so it is a real compile);
* ``mpmath``: the 50-digit reference, timed per point on a sample and extrapolated;
* scene-specialised modules (DESIGN.md, principle 4) on the same points: the segregation
  scene (first-Sonine Lambda only), the dry mixture, and the dilute scene (at fixed lambda).

Times are medians over repeats (after one warm-up call); ratios are against the generated
module in the same run.  Not a test: nothing fails on timing.
"""

from __future__ import annotations

import argparse
import statistics
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
import sympy as sp

ROOT = Path(__file__).resolve().parents[1]
import sonine_gen
from benchmarks import handwritten
from derivations import scenes
from sonine_gen.validation.accuracy import error
from sonine_gen.engine.printers import c_module as ccodegen
from sonine_gen.runtime import compiled, nongaussian



def sample(n, seed=1):
    rng = np.random.default_rng(seed)
    return {
        "mu": 10 ** rng.uniform(-2, 2, n), "omega": rng.uniform(0.2, 5, n),
        "alpha": rng.uniform(0.3, 1, n), "alpha0": rng.uniform(0.3, 1, n),
        "phi": rng.uniform(0.01, 0.45, n), "tex": 10 ** rng.uniform(-3, 2, n),
    }


def median_time(fn, repeats):
    fn()  # warm-up
    times = []
    for _ in range(repeats):
        t = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t)
    return statistics.median(times)


def lambdify_baseline(cse=False):
    scene = scenes.general_scene()
    args = [p.symbol for p in scene.inputs]
    roots = scene.roots()
    u, t0 = roots[0].name, roots[1].name

    def inline(e):
        return scene.inline(e)

    res_u = inline(roots[0].residual)
    start_u = inline(roots[0].start)
    res_t = inline(roots[1].residual)
    start_t = inline(roots[1].start)
    printer_mods = [{"Min": np.minimum, "Max": np.maximum}, "numpy"]
    f_u = sp.lambdify(args + [u], [res_u, sp.diff(res_u, u)], modules=printer_mods, cse=cse)
    s_u = sp.lambdify(args, start_u, modules=printer_mods, cse=cse)
    f_t = sp.lambdify(args + [u, t0], [res_t, sp.diff(res_t, t0)], modules=printer_mods, cse=cse)
    s_t = sp.lambdify(args + [u], start_t, modules=printer_mods, cse=cse)
    outs = [inline(e) for e in scene.outputs.values()]
    f_out = sp.lambdify(args + [u, t0], outs, modules=printer_mods, cse=cse)
    keys = list(scene.outputs)
    eps = np.finfo(float).eps

    def newton(f, x):
        for _ in range(200):
            val, der = f(x)
            step = val / der
            x = x - step
            if not (np.abs(step) > 4 * eps * np.abs(x)).any():
                return x
        return x

    def evaluate(**p):
        a = [p[s.name] for s in args]
        uu = newton(lambda x: f_u(*a, x), s_u(*a) + 0 * a[0])
        tt = newton(lambda x: f_t(*a, uu, x), s_t(*a, uu) + 0 * a[0])
        return dict(zip(keys, f_out(*a, uu, tt)))

    ops = sum(sp.count_ops(e) for e in outs)
    return evaluate, ops


def import_seconds(module: str, repeats: int = 5) -> float:
    """Median wall time of ``import module`` in a fresh interpreter that has imported numpy
    already (numpy's own import, ~0.1 s, is not the module's cost)."""
    import subprocess

    code = f"import numpy, time; t = time.perf_counter(); import {module}; print(time.perf_counter() - t)"
    times = [float(subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout)
             for _ in range(repeats)]
    return statistics.median(times)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--points", type=int, default=10**6)
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--mp-points", type=int, default=40, help="points of the 50-digit comparison and mpmath timing")
    ap.add_argument("--csv", type=Path, default=None,
                    help="write cost per point and float64 error of D0* per method (make bench: docs/figures/speed_accuracy.csv)")
    a = ap.parse_args(argv)
    from sonine_gen.validation import accuracy
    from sonine_gen.generated import segregation_d3, state_d3, tracer_d3, tracer_dilute_d3, tracer_dry_d3

    pts = sample(a.points)
    mp_pts = sample(a.mp_points, seed=2)
    t = time.perf_counter()
    ref = accuracy.reference_arrays(mp_pts)  # 50 digits, with the internals of the error measure
    t_mp = (time.perf_counter() - t) / a.mp_points

    rows, notes, errs = [], [], {}

    def contender(name, fn, repeats=a.repeats):
        rows.append((name, median_time(lambda: fn(**pts), repeats)))
        got = fn(**mp_pts)
        errs[name] = {k: float(np.max(accuracy.error(k, got[k], ref))) for k in ("D0_1", "D0_2") if k in got}
        errs[name]["worst"] = max(float(np.max(accuracy.error(k, got[k], ref))) for k in got if k in ref)
        return got

    contender("generated numpy", sonine_gen.evaluate)
    t_gen = rows[0][1]
    contender("hand-written numpy (paper)", handwritten.evaluate)
    g, h = sonine_gen.evaluate(**pts), handwritten.evaluate(**pts)
    diffs = {k: float(np.max(error(k, h[k], g, pts["mu"] * g["pstar"]))) for k in h}
    worst = max(diffs, key=diffs.get)
    notes.append(f"hand-written: {len(h)} of {len(g)} outputs, max difference to generated {diffs[worst]:.1e} ({worst}; "
                 "relative, D^T* D* D_U* zeta* zeta0* against term size, sonine_gen.validation.accuracy)")
    del g, h
    sub = {k: v[:1000] for k, v in pts.items()}
    g = sonine_gen.evaluate(**sub)
    for cse in (False, True):
        t0 = time.perf_counter()
        lam_eval, ops = lambdify_baseline(cse)
        t_build = time.perf_counter() - t0
        contender(f"lambdify, inlined, cse={cse}", lam_eval, max(1, a.repeats // 2))
        l_ = lam_eval(**sub)
        diff = max(float(np.max(np.abs(g[k] - l_[k]) / np.maximum(np.abs(g[k]), 1e-300))) for k in g)
        notes.append(f"lambdify(cse={cse}): build {t_build:.1f} s, max rel. difference to generated {diff:.1e}")
    with tempfile.TemporaryDirectory() as cache:  # cold cache: the compile is timed for real
        for native, expand in ((False, True), (True, True), (False, False)):
            name = "compiled C -O3" + (" -march=native" if native else "") + (", libm pow" if not expand else "")
            t0 = time.perf_counter()
            c_src = ccodegen.c_source(scenes.general_scene(), "benchmarks/bench_evaluate.py", expand_powers=expand)
            t_src = time.perf_counter() - t0
            c_eval = compiled.load_source(c_src, native=native, cache=cache)
            contender(name, c_eval)
            c_ = c_eval(**sub)
            diff = max(float(np.max(np.abs(g[k] - c_[k]) / np.maximum(np.abs(g[k]), 1e-300))) for k in g)
            notes.append(f"{name}: C source {t_src:.1f} s (scene built above), compile {c_eval.compile_seconds:.1f} s "
                         f"(not timed), generated/compiled {t_gen / rows[-1][1]:.2f}, "
                         f"max rel. difference to generated {diff:.1e}")
    rows.append(("mpmath reference (extrap.)", t_mp * a.points))
    errs["mpmath reference (extrap.)"] = {"D0_1": 0.0, "D0_2": 0.0, "worst": 0.0}
    dry_pts = {k: v for k, v in pts.items() if k != "tex"}
    lam_pts = {**dry_pts, "lam": 10 ** np.random.default_rng(3).uniform(-2, 2, a.points)}
    del lam_pts["phi"]
    rows += [("segregation scene (Lambda_1)", median_time(lambda: segregation_d3.evaluate(**pts), a.repeats)),
             ("dry scene (first Sonine)", median_time(lambda: tracer_dry_d3.evaluate(**dry_pts), a.repeats)),
             ("dilute scene", median_time(lambda: tracer_dilute_d3.evaluate(**lam_pts), a.repeats)),
             ("Gaussian steady state (state_d3)", median_time(lambda: state_d3.evaluate(**pts), a.repeats)),
             ("Sonine steady state (a2, a2_0)", median_time(lambda: nongaussian.state(**pts), a.repeats))]
    imports = {m: import_seconds(m, 3 if a.points < 10**5 else 7)
               for m in ("sonine_gen.generated.tracer_d3", "sonine_gen")}
    print(f"general scene, all {len(g)} outputs, {a.points} points (medians of {a.repeats}); "
          f"float64 error against 50 digits on {a.mp_points} points (sonine_gen.validation.accuracy)")
    print(f"  {'method':<30} {'seconds':>10} {'ns/point':>10} {'x generated':>12} {'err D0_2':>9} {'worst':>9}")
    for name, tt in rows:
        e = errs.get(name, {})
        es = f"{e['D0_2']:9.1e} {e['worst']:9.1e}" if "D0_2" in e else ""
        print(f"  {name:<30} {tt:10.3f} {tt / a.points * 1e9:10.0f} {tt / t_gen:12.2f} {es}")
    print(f"  operations: generated {tracer_d3.OPERATION_COUNT}, segregation {segregation_d3.OPERATION_COUNT}, "
          f"inlined {ops} (sympy.count_ops)")
    for m, tt in imports.items():
        print(f"  import {m}: {tt * 1e3:.1f} ms (median, numpy imported before)")
    for n in notes:
        print(f"  {n}")
    if a.csv:
        import csv

        a.csv.parent.mkdir(parents=True, exist_ok=True)
        with open(a.csv, "w", newline="") as fh:
            w = csv.writer(fh)
            w.writerow(["method", "cost_s_per_point", "ratio_to_generated", "err_D0_1", "err_D0_2", "err_worst",
                        "points", "mp_points"])
            for name, tt in rows:
                e = errs.get(name)
                if e is not None:
                    w.writerow([name, f"{tt / a.points:.4e}", f"{tt / t_gen:.4f}", f"{e.get('D0_1', float('nan')):.3e}",
                                f"{e['D0_2']:.3e}", f"{e['worst']:.3e}", a.points, a.mp_points])
        print(f"  wrote {a.csv}")
    return rows


if __name__ == "__main__":
    main()
