"""Is the light tracer's D0* at alpha = 0.5 biased in the DSMC, or was it chance? (issue 17)

At mu = omega = 0.5, alpha = alpha0 = 0.5, phi = 0.2, T_ex* = 10 docs/dsmc/strong.json gives
D0* = 0.18205 +- 0.00053, 2.8 sigma below the converged Sonine series on the Sonine state
(0.18356; docs/non_gaussian_state.md).  This reruns the point with strong.json's own configuration
and three new seeds, and once with a quarter of the time step.  The heavy tracers (mu = 8,
omega = 2) at T_ex* = 10 and 100 (alpha = 0.5) and at alpha = 0.7 sit 1.9-2.2 sigma above the
theory there; each gets two new seeds.  At T_ex* = 100 the light tracer gets one more, and both get a run
with blocks three times as long.  Seeded and resumable (runs already in the file are kept):
writes docs/dsmc/d0_check.json (about 7 minutes on two cores per four runs).

    python -m reports.dsmc_d0_check
"""

from __future__ import annotations

import json
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

from sonine_gen.simulation import dsmc

ROOT = Path(__file__).resolve().parents[1]
OUT = ROOT / "docs" / "dsmc" / "d0_check.json"
LIGHT = dict(mu=0.5, omega=0.5, alpha=0.5, alpha0=0.5, phi=0.2, tex=10.0)
HEAVY = [dict(mu=8.0, omega=2.0, alpha=a, alpha0=a, phi=0.2, tex=t) for a, t in ((0.5, 10.0), (0.5, 100.0), (0.7, 10.0))]
CONFIG = dict(n_grains=2000, n_tracers=10000, n_blocks=20)  # strong.json's
#: T_ex* = 100, where strong.json's rerun without the drift lies 4.5 sigma below the theory for both tracers
#: and the automatic blocks are only 7-8 velocity relaxation times (step 5): the light tracer with them, and
#: both tracers with blocks three times as long (``block`` in tau_c)
LIGHT_100 = dict(LIGHT, tex=100.0)
RUNS = ([(LIGHT, dict(CONFIG, dt=0.02, seed=s)) for s in (41, 42, 43)] + [(LIGHT, dict(CONFIG, dt=0.005, seed=44))]
        + [(p, dict(CONFIG, dt=0.02, seed=51 + 2 * i + j)) for i, p in enumerate(HEAVY) for j in range(2)]
        + [(LIGHT_100, dict(CONFIG, dt=0.02, seed=61)), (LIGHT_100, dict(CONFIG, dt=0.02, seed=62, block=69.0)),
           (HEAVY[1], dict(CONFIG, dt=0.02, seed=63, block=132.6))])
KEYS = ("theta", "tau0", "a2_0", "D0", "D0_green_kubo")
POINT_KEYS = tuple(LIGHT)


def _run(job):
    point, cfg = job
    r = dsmc.run(dsmc.Params(**point), dsmc.Config(**cfg), progress=False)
    return {**point, **cfg, "wall_s": r["wall_s"], "remove_drift": r["remove_drift"], **{k: r[k] for k in KEYS}, **{f"{k}_err": r[f"{k}_err"] for k in KEYS}}


def _key(point, cfg):
    return tuple(point[k] for k in POINT_KEYS) + (cfg["dt"], cfg["seed"])


def main() -> list[dict]:
    done = json.loads(OUT.read_text()) if OUT.exists() else []
    have = {_key(r, r) for r in done}
    todo = [j for j in RUNS if _key(*j) not in have]
    with ProcessPoolExecutor(2) as ex:
        for r in ex.map(_run, todo):
            done.append(r)
            OUT.write_text(json.dumps(done, indent=1) + "\n")  # each run kept as it finishes
    for r in done:
        print(f"mu = {r['mu']:g}, alpha = {r['alpha']:g}, T_ex* = {r['tex']:g}, dt = {r['dt']:<5g} seed {r['seed']}: "
              + ", ".join(f"{k} {r[k]:.5f} ± {r[k + '_err']:.5f}" for k in KEYS))
    return done


if __name__ == "__main__":
    main()
