"""Is the campaign's tau0 at the disputed point biased by N or by the time step? (issue 17)

The point mu = 8, omega = 2, alpha = 0.9, alpha0 = 1, phi = 0.2, T_ex* = 1: the campaign
(N = 2000 grains, dt = 0.02 tau_c) gives tau0 = 1.02512 +- 0.00043 and an independent code
(N = N0 = 10^4, dt = 0.005 sigma (m/T_ex)^1/2, which is 0.024 tau_c here) 1.02700 +- 0.00020.
This reruns ``simulation.dsmc`` with five times the grains and with a quarter of the time step,
and checks the block errors by batch means: the standard error of the means of 1, 2 and 4
consecutive blocks (a plateau if the blocks are independent) and the lag-1 correlation of the
block means.  Writes docs/dsmc/bias.json (``python -m reports.dsmc_bias``, about 10 minutes on
two cores; seeded, so the numbers are reproduced).

``--a2``: the same check for the grains' a2 at alpha = 0.5 (mu = 8, omega = 2, alpha0 = 0.5,
phi = 0.3, T_ex* = 10, where docs/dsmc/strong.json's a2 = 0.0123 +- 0.0007 is 2.5 sigma below
the theory's 0.0141 with or without a3, docs/nongaussian_a3.md): five times the grains, a
quarter of the time step; writes docs/dsmc/bias_a2.json (about 13 minutes on two cores).

``--rerun``: the disputed point again with the grains' drift removed (the runs above kept it)
and blocks of the steady state's relaxation times: two seeds at N = 2000 and one at N = 10^4;
writes docs/dsmc/bias_rerun.json (about 8 minutes on two cores).
"""

from __future__ import annotations

import json
import sys
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

import numpy as np

from sonine_gen.simulation.dsmc import Config, Params, Simulation, _block_steps
from sonine_gen.simulation.estimators import batch_stats

ROOT = Path(__file__).resolve().parents[1]
OUT = ROOT / "docs" / "dsmc" / "bias.json"
POINT = Params(mu=8.0, omega=2.0, alpha=0.9, alpha0=1.0, phi=0.2, tex=1.0)
RUNS = [(10000, 0.02, 7, 20), (2000, 0.005, 8, 20), (2000, 0.02, 9, 40)]  # (grains, dt / tau_c, seed, blocks)
POINT_A2 = Params(mu=8.0, omega=2.0, alpha=0.5, alpha0=0.5, phi=0.3, tex=10.0)
RUNS_A2 = [(10000, 0.02, 11, 20), (2000, 0.005, 12, 20)]
OUT_A2 = ROOT / "docs" / "dsmc" / "bias_a2.json"
RUNS_RERUN = [(2000, 0.02, 10, 20), (2000, 0.02, 11, 20), (10000, 0.02, 12, 20)]
OUT_RERUN = ROOT / "docs" / "dsmc" / "bias_rerun.json"
KEYS = ("theta", "tau0", "a2", "a2_0")


def one(run, point=POINT) -> dict:
    n, dt, seed, nb = run
    sim = Simulation(point, Config(n_grains=n, n_tracers=10000, dt=dt, n_blocks=nb, seed=seed))
    steps = _block_steps(sim)
    sim.burn_in()
    blocks = [sim.block(steps) for _ in range(nb)]
    out = {"N": n, "dt_tau_c": dt, "seed": seed, "n_blocks": nb, "h_sigma_units": sim.h,
           "remove_drift": sim.c.remove_drift, "block_length_tau_c": steps * dt}
    for k in KEYS:
        x = np.array([b[k] for b in blocks])
        out[k], out[f"{k}_err"] = float(x.mean()), float(x.std(ddof=1) / np.sqrt(len(x)))
        out.update({f"{k}_{name}": v for name, v in batch_stats(x).items()})
    return out


def main(argv=None) -> None:
    argv = sys.argv[1:] if argv is None else argv
    point, runs, out = ((POINT_A2, RUNS_A2, OUT_A2) if "--a2" in argv else (POINT, RUNS_RERUN, OUT_RERUN)
                        if "--rerun" in argv else (POINT, RUNS, OUT))
    with ProcessPoolExecutor(2) as ex:
        res = list(ex.map(one, runs, [point] * len(runs)))
    out.write_text(json.dumps(res, indent=1) + "\n")
    for r in res:
        print({k: r[k] for k in ("N", "dt_tau_c", "seed", "theta", "theta_err", "tau0", "tau0_err", "a2", "a2_err")})


if __name__ == "__main__":
    main()
