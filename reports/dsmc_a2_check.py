"""Is the grains' a2 at alpha = 0.5 low in the DSMC, or high in the theory? (issue 17)

At mu = 8, omega = 2, alpha = alpha0 = 0.5, phi = 0.3, T_ex* = 10 three DSMC runs (docs/dsmc/
strong.json, bias_a2.json) gave a2 = 0.01305 +- 0.00026, 4 sigma below the first-order theory's
0.0141.  ``validation.host_cumulants`` shows that the Sonine series of the grains converges there
(a2 = 0.014106 from K = 5 on), so this runs the simulations again, longer and by a second method:

* ``simulation.event_driven`` (no time step, grains only) at N = 500 and 2000, two seeds each,
  with the per-sample estimator of the DSMC and the ratio of mean moments;
* ``simulation.dsmc`` for 10 000 mean free times at dt = 0.02 tau_c and 3000 at dt = 0.005 tau_c
  (N = 2000 grains, 20 tracers: the grains do not feel them), and twice with strong.json's own
  configuration and new seeds.

Seeded; writes docs/dsmc/a2_check.json (about 12 minutes on two cores).

    python -m reports.dsmc_a2_check
"""

from __future__ import annotations

import json
import time
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

from sonine_gen.simulation import dsmc, event_driven

ROOT = Path(__file__).resolve().parents[1]
OUT = ROOT / "docs" / "dsmc" / "a2_check.json"
POINT = dsmc.Params(mu=8.0, omega=2.0, alpha=0.5, alpha0=0.5, phi=0.3, tex=10.0)

EVENT = [dict(n_grains=n, t_run=t, seed=s) for n, t in ((500, 40000.0), (2000, 10000.0)) for s in (1, 2)]
DSMC = [dict(n_grains=2000, n_tracers=20, dt=0.02, block=500.0, n_blocks=20, seed=21),
        dict(n_grains=2000, n_tracers=20, dt=0.005, block=150.0, n_blocks=20, seed=22),
        dict(n_grains=2000, n_tracers=10000, dt=0.02, n_blocks=20, seed=31),
        dict(n_grains=2000, n_tracers=10000, dt=0.02, n_blocks=20, seed=32)]
KEYS = ("theta", "theta_err", "a2", "a2_err")


def _event(cfg):
    start = time.perf_counter()
    r = event_driven.run(POINT, cfg["n_grains"], t_burn=50.0, t_run=cfg["t_run"], seed=cfg["seed"])
    return {"method": "event_driven", **cfg, **r, "wall_s": round(time.perf_counter() - start, 1)}


def _dsmc(cfg):
    r = dsmc.run(POINT, dsmc.Config(**cfg), progress=False)
    keep = KEYS + ("wall_s", "block_length_tau_c", "nu_gg", "nu_gg_enskog")
    return {"method": "dsmc", **cfg, "t_run": r["block_length_tau_c"] * cfg["n_blocks"], **{k: r[k] for k in keep}}


def main() -> list[dict]:
    with ProcessPoolExecutor(2) as ex:
        jobs = [ex.submit(_dsmc, c) for c in DSMC] + [ex.submit(_event, c) for c in EVENT]
        runs = [j.result() for j in jobs]
    OUT.write_text(json.dumps(runs, indent=1) + "\n")
    for r in runs:
        rm = f", ratio of means {r['a2_ratio_of_means']:.5f} ± {r['a2_ratio_of_means_err']:.5f}" if "a2_ratio_of_means" in r else ""
        print(f"{r['method']:12s} N = {r['n_grains']:5d} dt = {r.get('dt', 0):<5g} t = {r['t_run']:7.0f} tau_c: "
              f"theta {r['theta']:.5f} ± {r['theta_err']:.5f}, a2 {r['a2']:.5f} ± {r['a2_err']:.5f}{rm}")
    return runs


if __name__ == "__main__":
    main()
