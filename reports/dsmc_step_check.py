"""The O(dt) bias of the grains-first collision step, shown and removed (issue 17, step 7).

Until 2026-12-25 the DSMC's collision step ran all the grains' pairs over dt and then the
tracers': the tracers met grains cooled by zeta dt/2 below the temperature measured at the end
of the step, which lowers T0 by about c' zeta dt/2 (c', the collisions' share of the tracer's
energy coupling).  At the heavy tracer's point mu = 8, alpha = alpha0 = 0.5, phi = 0.2,
T_ex* = 100 this run pits both steps at dt = 0.08 and 0.16 tau_c, where the bias is four and
eight times that of the records' dt = 0.02, against the theory of the simulated system
(``reports.nongaussian.simulated``: the grains-first step's host temperature included).  Seeded;
writes docs/dsmc/step_check.json (about 8 minutes on two cores).

    python -m reports.dsmc_step_check
"""

from __future__ import annotations

import json
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

from sonine_gen.simulation import dsmc

ROOT = Path(__file__).resolve().parents[1]
OUT = ROOT / "docs" / "dsmc" / "step_check.json"
POINT = dict(mu=8.0, omega=2.0, alpha=0.5, alpha0=0.5, phi=0.2, tex=100.0)
CONFIG = dict(n_grains=2000, n_tracers=10000, n_blocks=20)  # strong.json's
RUNS = [dict(CONFIG, dt=dt, symmetric_collisions=sym, seed=seed)
        for (dt, sym), seed in zip(((0.08, False), (0.08, True), (0.16, False), (0.16, True)), range(401, 405))]


def _run(cfg: dict) -> dict:
    return dsmc.run(dsmc.Params(**POINT), dsmc.Config(**cfg), progress=False)


def rows(records: list[dict]) -> list[str]:
    """One line per run: tau0 and the tracers' collision rate against their theories."""
    from reports.nongaussian import simulated

    out = ["| dt/τ_c | collision step | τ0 DSMC | Sonine, simulated system | z | Gaussian | ν_g0/Enskog − 1 (per block) |",
           "|---|---|---|---|---|---|---|"]
    for r in records:
        th = simulated(r)
        t0 = float(th["sonine"]["tau0"])
        out.append(f"| {r['dt_tau_c']:g} | {'symmetric' if r['symmetric_collisions'] else 'grains first'} | "
                   f"{r['tau0']:.5f} ± {r['tau0_err']:.5f} | {t0:.5f} | {(r['tau0'] - t0) / r['tau0_err']:+.1f} | "
                   f"{float(th['gaussian']['tau0']):.5f} | "
                   f"{100 * r['nu_g0_excess']:+.3f} ± {100 * r['nu_g0_excess_err']:.3f} % |")
    return out


def main() -> list[dict]:
    done = json.loads(OUT.read_text()) if OUT.exists() else []
    have = {(r["dt_tau_c"], r["symmetric_collisions"], r["seed"]) for r in done}
    todo = [c for c in RUNS if (c["dt"], c["symmetric_collisions"], c["seed"]) not in have]
    with ProcessPoolExecutor(2) as ex:
        for r in ex.map(_run, todo):
            done.append(r)
            OUT.write_text(json.dumps(done, indent=1) + "\n")  # each run kept as it finishes
    print("\n".join(rows(done)))
    return done


if __name__ == "__main__":
    main()
