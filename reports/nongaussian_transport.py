"""D^T*, D* and Lambda on the Sonine state against the Gaussian one (issue 17): how much the
reference state moves the first-order coefficients, next to how much the Sonine truncation
moves them (the Gaussian state's order 6 against its order 1), on the issue's grid.

``python -m reports.nongaussian_transport`` (``make nongaussian-transport``, about a minute)
writes docs/nongaussian_transport.md.  Everything is the runtime's
(``evaluate(reference_state=...)``); a few grid points are checked against the 30-digit
reference (``validation.nongaussian_mp.first_order``) and the worst difference printed.
"""

from __future__ import annotations

import itertools
from pathlib import Path

import numpy as np

import sonine_gen
from reports.nongaussian import first_order_reference

OUT = Path(__file__).resolve().parents[1] / "docs" / "nongaussian_transport.md"
#: the issue's grid at phi = 0.2 (mu = 8 with omega = 2, mu = 0.5 with omega = 1, as the campaign)
GRID = dict(alpha=(0.5, 0.7, 0.9), alpha0=(0.5, 0.9), tex=(0.1, 1.0, 10.0, 100.0), mu=(0.5, 8.0))
ELASTIC = dict(alpha=(1.0,), alpha0=(1.0,), tex=(0.1, 1.0, 10.0, 100.0), mu=(0.5, 8.0))
KEYS = ("Delta_theta0", "DT_1", "D_1", "Lambda_1")
#: order of the Gaussian series taken as its converged value (docs/convergence.md: D^T* to 1e-3 by 6)
HIGH = 6


def grid(spec: dict, phi: float = 0.2) -> dict:
    """The points of ``spec`` as arrays (mu = 8 takes omega = 2, mu = 0.5 omega = 1)."""
    rows = list(itertools.product(*spec.values()))
    pts = {k: np.array([r[i] for r in rows], dtype=float) for i, k in enumerate(spec)}
    pts["omega"] = np.where(pts["mu"] > 1, 2.0, 1.0)
    pts["phi"] = np.full(len(rows), phi)
    return pts


def shifts(pts: dict) -> dict:
    """Sonine and Gaussian values, the relative shift of the state and of the truncation."""
    s = sonine_gen.evaluate(**pts, order=1, reference_state="sonine")
    g = sonine_gen.evaluate(**pts, order=HIGH)
    from sonine_gen.generated import state_d3

    gs = state_d3.evaluate(**pts)
    g1 = {"Delta_theta0": gs["Delta_theta0"], **{k: g[k] for k in KEYS[1:]}}
    return {"sonine": s, "gaussian": g1, "high": g, "relax_ratio": gs["relax_C"] / gs["relax_A"],
            "state": {k: s[k] / g1[k] - 1 for k in KEYS},
            "truncation": {k: g[k.replace("_1", f"_{HIGH}")] / g[k] - 1 for k in KEYS[1:]}}


def _flag(res, i) -> str:
    out = []
    if res["sonine"]["detT_1"][i] <= 0 or res["high"]["detT_1"][i] <= 0:
        out.append("detT ≤ 0")
    if min(abs(res["relax_ratio"][i] - 1), abs(res["sonine"]["relax_ratio"][i] - 1)) < 0.2:
        out.append("near a pole")  # of either state: the Gaussian C/A or the Sonine relax_ratio
    return ", ".join(out)


def rows(pts: dict, res: dict) -> list[str]:
    head = ("| m0/m | α | α0 | T_ex* | a2 | a2,0 | θ∂a2,0/∂θ | Δθ0 G → S | D^T*[1] G → S (state; truncation) "
            "| D*[1] G → S (state; truncation) | Λ1 G → S | flags |")
    out = [head, "|" + "---|" * (head.count("|") - 1)]
    s, g, st, tr = res["sonine"], res["gaussian"], res["state"], res["truncation"]
    for i in range(len(pts["mu"])):
        out.append(
            f"| {pts['mu'][i]:g} | {pts['alpha'][i]:g} | {pts['alpha0'][i]:g} | {pts['tex'][i]:g} | {s['a2'][i]:.4f} | "
            f"{s['a2_0'][i]:.4f} | {s['theta_da2_0'][i]:.4f} | {g['Delta_theta0'][i]:.4g} → {s['Delta_theta0'][i]:.4g} | "
            f"{g['DT_1'][i]:.4g} → {s['DT_1'][i]:.4g} ({st['DT_1'][i]:+.2%}; {tr['DT_1'][i]:+.2%}) | "
            f"{g['D_1'][i]:.4g} → {s['D_1'][i]:.4g} ({st['D_1'][i]:+.2%}; {tr['D_1'][i]:+.2%}) | "
            f"{g['Lambda_1'][i]:.4g} → {s['Lambda_1'][i]:.4g} | {_flag(res, i)} |")
    return out


def summary(pts: dict, res: dict) -> list[str]:
    """Medians of |shift| by quantity over the trusted points (detT > 0, off the pole)."""
    ok = np.array([_flag(res, i) == "" for i in range(len(pts["mu"]))])
    out = [f"Over the {ok.sum()} of {ok.size} points with detT_1 > 0 and off the poles (|relax_ratio − 1| ≥ 0.2 on "
           "both states):", ""]
    for k in ("DT_1", "D_1"):
        a, b = np.abs(res["state"][k][ok]), np.abs(res["truncation"][k][ok])
        out.append(f"* {k}: state shift median {np.median(a):.2%} (max {a.max():.2%}), truncation (order {HIGH} "
                   f"against 1) median {np.median(b):.2%} (max {b.max():.2%}); the state's is the larger at "
                   f"{int((a > b).sum())} of {ok.sum()}.")
    a = np.abs(res["state"]["Delta_theta0"][ok])
    out.append(f"* Delta_theta0: state shift median {np.median(a):.2%} (max {a.max():.2%}).")
    return out


def reference_check(pts: dict, res: dict, every: int = 8) -> str:
    worst = 0.0
    for i in range(0, len(pts["mu"]), every):
        p = {k: float(v[i]) for k, v in pts.items()}
        ref = first_order_reference(p)
        for k in ("Delta_theta0", "phi_Delta_phi0", "DT_1", "D_1", "Lambda_1"):
            worst = max(worst, abs(res["sonine"][k][i] / float(ref[k]) - 1))
    n = len(range(0, len(pts["mu"]), every))
    return (f"The runtime against the 30-digit reference (`nongaussian_mp.first_order`) at {n} of these points: "
            f"worst relative difference {worst:.1e} over Δθ0, φΔφ0, D^T*[1], D*[1], Λ1.")


def main() -> None:
    pts, el = grid(GRID), grid(ELASTIC)
    res, res_el = shifts(pts), shifts(el)
    lines = ["# D^T*, D* and Λ on the non-Gaussian state (issue 17)", "",
             "Generated by `python -m reports.nongaussian_transport` (`make nongaussian-transport`); the theory is "
             "in [non_gaussian_state.md](non_gaussian_state.md), section \"D^T*, D* and Λ at the first Sonine order\".",
             "", "G: the paper's Gaussian state, S: the Sonine state (`reference_state=\"sonine\"`), both at the "
             f"first Sonine order, φ = 0.2. In brackets the relative shift S/G − 1 (the state) and the Gaussian "
             f"order {HIGH} over order 1 (the truncation). Flags: `detT ≤ 0` where the first-order D^T* rate is not "
             "positive (D^T* in doubt, README), `near a pole` where the tracer's and the grains' relaxation "
             "rates are within 20 % on either state (`relax_ratio`: D^T*, D* diverge there, at slightly different "
             "places on the two).", "",
             *summary(pts, res), "", reference_check(pts, res), "", *rows(pts, res), "",
             "## Elastic collisions", "",
             "a2 = a2,0 = 0 exactly here, yet Δθ0 moves: away from the steady state the tracer's temperature "
             "lags the grains', its collisions with them are not those of equal temperatures, and its cumulant "
             "follows T (θ∂a2,0/∂θ ≠ 0), which feeds back on its energy exchange. The Gaussian state sets that "
             "response to zero.", "", *rows(el, res_el), ""]
    OUT.write_text("\n".join(lines))
    print(f"wrote {OUT}")


if __name__ == "__main__":
    main()
