"""Do the third cumulants a3, a3_0 close the gap left at strong inelasticity? (issue 17, step 3)

Solves the six-equation steady state of ``derivations.nongaussian_a3`` (theta, a2, a3, tau0,
a2_0, a3_0, by the 30-digit reference ``validation.nongaussian_mp``) next to step 1's four
equations at every point of docs/dsmc/strong.json (alpha = 0.5, 0.7) and docs/dsmc/campaign.json
(alpha = 0.9), and prints per point the DSMC value, both theories and z = (DSMC - theory)/sigma
for a2 and a2_0, the predicted a3 and a3_0, and chi^2/n of theta, a2, tau0, a2_0 for each set
and model (``python -m reports.nongaussian_a3``: the eleven strong points, about 30 s each,
the tracer's moments at each secant step; ``--all`` adds the campaign).  The DSMC does not measure a3: only its effect on the others is
compared.
"""

from __future__ import annotations

import json
import sys

import mpmath as mp
import sympy as sp
from tqdm import tqdm

from derivations import nongaussian_a3 as n3
from reports.nongaussian import CAMPAIGN, STRONG, grains_first_step, host_n, simulated
from sonine_gen.simulation.estimators import measured
from sonine_gen.validation import nongaussian_mp, reference as ref

COMPARED = ("theta", "a2", "tau0", "a2_0")


def _host_model():
    m = n3.host_residuals()
    args = tuple(m["unknowns"]) + tuple(m["params"])
    return [sp.lambdify(args, m[k], modules="mpmath") for k in ("theta", "a2", "a3")]


def solve(point: dict, host_model, start: dict, n_grains: int | None = None,
          grains_first_step: float | None = None) -> dict:
    """theta, a2, a3, tau0, a2_0, a3_0 at ``point``: the grains' three equations by findroot
    from step 1's state ``start``, then the tracer's by the secant method in tau0, its two
    cumulants solved from their linear equations at each tau0 (the tracer's moments at exact
    numbers, :func:`derivations.nongaussian_a3.tracer_rates`).  ``n_grains``,
    ``grains_first_step``: the tracer's quantities as that DSMC measures them, in the host it
    meets (``validation.nongaussian_mp.host_met``, as ``nongaussian_mp.solve``)."""
    mu, al, al0, phi, tex, om = (mp.mpf(point[k]) for k in ("mu", "alpha", "alpha0", "phi", "tex", "omega"))
    st = ref._State(mu, om, al, al0, phi, tex)
    lam, lam0, chi, c = st.lam(), st.lam0(), ref.chi(phi), ref.chi0(phi, om) * ((1 + om) / 2) ** 2
    th, a2, a3 = mp.findroot(lambda *u: [f(*u, al, lam, chi) for f in host_model],
                             [start["theta"], start["a2"], mp.mpf(0)])
    host, shrink = (nongaussian_mp.host_met(st, th, n_grains, g) for g in (grains_first_step, None))
    th_met = th * host  # the host's temperature the tracer meets
    g0 = lam0 / mp.sqrt(th_met)
    exact = lambda x: sp.Rational(mp.nstr(x, 25))  # noqa: E731  the engine takes exact numbers
    cache = {}

    def tracer(t0):
        r = n3.tracer_rates(exact(mu), exact(t0), exact(al0))
        lin = {k: [c * (mp.mpf(str(v[1])) + mp.mpf(str(v[n3.a2])) * a2
                   + mp.mpf(str(v[n3.a3])) * a3), c * mp.mpf(str(v[n3.a2_0])), c * mp.mpf(str(v[n3.a3_0]))]
               for k, v in r.items()}
        z, C4, C6 = lin["zeta0"], lin["C40"], lin["C60"]
        A = mp.matrix([[-4 * g0 + 2 * z[1] + C4[1], 2 * z[2] + C4[2]],
                       [-18 * g0 + 6 * g0 / (th_met * t0) + C6[1], 6 * g0 + C6[2]]])
        b = mp.matrix([-(2 * z[0] + C4[0]), -(-6 * g0 + 6 * g0 / (th_met * t0) + C6[0])])
        x = mp.lu_solve(A, b)
        zeta0 = z[0] + z[1] * x[0] + z[2] * x[1]
        cache[t0] = (x[0], x[1])
        return t0 * zeta0 + 2 * g0 * (t0 - 1 / th_met)

    t0 = mp.findroot(tracer, (start["tau0"], start["tau0"] * (1 + mp.mpf("1e-4"))), solver="secant",
                     tol=mp.mpf("1e-24"))
    tracer(t0)
    return {"theta": th, "a2": a2, "a3": a3, "tau0": t0 * host / shrink, "a2_0": cache[t0][0], "a3_0": cache[t0][1]}


def main(argv=None) -> dict:
    argv = sys.argv[1:] if argv is None else argv
    sets = (("strong", STRONG), ("campaign", CAMPAIGN)) if "--all" in argv else (("strong", STRONG),)
    host_model = _host_model()
    out = {}
    for name, path in sets:
        points = [p for p in json.loads(path.read_text()) if p["alpha"] < 1]
        chi2 = {m: {k: 0.0 for k in COMPARED} for m in ("a2", "a3")}
        rows = []
        for p in tqdm(points, desc=name, unit="point"):
            with mp.workdps(30):
                one = simulated(p)["sonine"]  # the theory of the simulated system, as nongaussian.md
                res = {"a2": one, "a3": solve(p, host_model, one, host_n(p), grains_first_step(p))}
            for m in res:
                for k in COMPARED:
                    chi2[m][k] += ((measured(p, k) - float(res[m][k])) / p[f"{k}_err"]) ** 2 / len(points)
            rows.append((p, res))
        print(f"\n{name} ({path.name}, {len(points)} points)")
        print("| m0/m | ω | α | α0 | φ | T_ex* | a2 DSMC | a2 [a2] | a2 [a3] | z [a2] | z [a3] | a2_0 DSMC | a2_0 [a2] "
              "| a2_0 [a3] | z [a2] | z [a3] | a3 | a3_0 |")
        print("|---" * 18 + "|")
        for p, res in rows:
            cells = []
            for k in ("a2", "a2_0"):
                z = [(measured(p, k) - float(res[m][k])) / p[f"{k}_err"] for m in ("a2", "a3")]
                cells += [f"{measured(p, k):.5f} ± {p[f'{k}_err']:.5f}", f"{float(res['a2'][k]):.5f}",
                          f"{float(res['a3'][k]):.5f}", f"{z[0]:+.1f}", f"{z[1]:+.1f}"]
            cells += [f"{float(res['a3']['a3']):+.5f}", f"{float(res['a3']['a3_0']):+.5f}"]
            print(f"| {p['mu']:g} | {p['omega']:g} | {p['alpha']:g} | {p['alpha0']:g} | {p['phi']:g} | {p['tex']:g} | "
                  + " | ".join(cells) + " |")
        print("\n| χ²/n | " + " | ".join(COMPARED) + " |\n|---" + "|---" * len(COMPARED) + "|")
        for m, label in (("a2", "a2, a2_0 (step 1)"), ("a3", "with a3, a3_0")):
            print(f"| {label} | " + " | ".join(f"{chi2[m][k]:.2f}" for k in COMPARED) + " |")
        out[name] = chi2
    return out


if __name__ == "__main__":
    main()
