"""Are the dropped products of the cumulants what the strong DSMC set still sees? (issue 17)

The first-order theory keeps a2 and a2_0 linearly in the collision moments (van Noije & Ernst).
The truncated distributions fM (1 + a2 S2) and f0M (1 + a2_0 S2) also give, in the bilinear
collision integrals, a term a2^2 S2(c1) S2(c2) for the grains and a2 a2_0 S2(c0) S2(c) for
the tracer: the whole collision integral of the truncated distributions.  This solves the
steady state with them (``derivations.nongaussian.steady_residuals(3, bilinear=True)``, by
the same 30-digit reference) at the eleven strong points of docs/dsmc/strong.json and prints
the chi^2/n of theta, tau0, a2, a2_0 for both (``python -m reports.nongaussian_bilinear``,
about 3 minutes: the tracer's bilinear moments take 2 of them).
"""

from __future__ import annotations

import json

from derivations import nongaussian
from sonine_gen.simulation.estimators import measured
from sonine_gen.validation import nongaussian_mp
from reports.nongaussian import STRONG

KEYS = nongaussian_mp.KEYS


def main() -> dict:
    models = {b: nongaussian_mp.compile_model(nongaussian.steady_residuals(3, bilinear=b)) for b in (False, True)}
    points = json.loads(STRONG.read_text())
    chi2 = {b: {k: 0.0 for k in KEYS} for b in models}
    shift = {k: 0.0 for k in KEYS}
    print("| m0/m | alpha | alpha0 | phi | T_ex* | " + " | ".join(f"{k}: DSMC, linear, bilinear" for k in KEYS) + " |")
    print("|---" * (5 + len(KEYS)) + "|")
    for p in points:
        res = {b: nongaussian_mp.solve(p, m)["sonine"] for b, m in models.items()}
        cells = []
        for k in KEYS:
            for b in models:
                chi2[b][k] += ((measured(p, k) - float(res[b][k])) / p[f"{k}_err"]) ** 2 / len(points)
            shift[k] = max(shift[k], abs(float(res[True][k] - res[False][k])) / p[f"{k}_err"])
            cells.append(f"{measured(p, k):.5f} ± {p[f'{k}_err']:.5f}, {float(res[False][k]):.5f}, {float(res[True][k]):.5f}")
        print(f"| {p['mu']:g} | {p['alpha']:g} | {p['alpha0']:g} | {p['phi']:g} | {p['tex']:g} | " + " | ".join(cells) + " |")
    for b, name in ((False, "linear"), (True, "bilinear")):
        print(f"chi^2/n {name}: " + ", ".join(f"{k} {v:.3f}" for k, v in chi2[b].items()))
    print("largest |bilinear - linear| / DSMC error: " + ", ".join(f"{k} {v:.1e}" for k, v in shift.items()))
    return {"chi2": chi2, "shift": shift}


if __name__ == "__main__":
    main()
