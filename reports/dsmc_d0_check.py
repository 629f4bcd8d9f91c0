"""Is the light tracer's D0* at alpha = 0.5 biased in the DSMC, or was it chance? (issue 17)

At mu = omega = 0.5, alpha = alpha0 = 0.5, phi = 0.2, T_ex* = 10 docs/dsmc/strong.json gives
D0* = 0.18205 +- 0.00053, 2.8 sigma below the converged Sonine series on the Sonine state
(0.18356; docs/non_gaussian_state.md).  This reruns the point with strong.json's own configuration
and three new seeds, and once with a quarter of the time step; seeded, writes
docs/dsmc/d0_check.json (about 10 minutes on two cores).

    python -m reports.dsmc_d0_check
"""

from __future__ import annotations

import json
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

from sonine_gen.simulation import dsmc

ROOT = Path(__file__).resolve().parents[1]
OUT = ROOT / "docs" / "dsmc" / "d0_check.json"
POINT = dsmc.Params(mu=0.5, omega=0.5, alpha=0.5, alpha0=0.5, phi=0.2, tex=10.0)
CONFIG = dict(n_grains=2000, n_tracers=10000, n_blocks=20)  # strong.json's
RUNS = [dict(CONFIG, dt=0.02, seed=s) for s in (41, 42, 43)] + [dict(CONFIG, dt=0.005, seed=44)]
KEYS = ("theta", "tau0", "a2_0", "D0", "D0_green_kubo")


def _run(cfg):
    r = dsmc.run(POINT, dsmc.Config(**cfg), progress=False)
    return {**cfg, "wall_s": r["wall_s"], **{k: r[k] for k in KEYS}, **{f"{k}_err": r[f"{k}_err"] for k in KEYS}}


def main() -> list[dict]:
    with ProcessPoolExecutor(2) as ex:
        runs = list(ex.map(_run, RUNS))
    OUT.write_text(json.dumps(runs, indent=1) + "\n")
    for r in runs:
        print(f"dt = {r['dt']:<5g} seed {r['seed']}: " + ", ".join(f"{k} {r[k]:.5f} ± {r[k + '_err']:.5f}" for k in KEYS))
    return runs


if __name__ == "__main__":
    main()
