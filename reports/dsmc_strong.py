"""DSMC where the non-Gaussian corrections are large: alpha = 0.5 (issue 17).

The campaign (docs/dsmc/campaign.json) has alpha = 0.9 only, where a2 ~ -0.002 and the Sonine
state moves tau0 by 0.04 %.  At alpha = 0.5 and T_ex* = 10 the theory moves tau0 by up to
0.3 % (docs/non_gaussian_state.md).  Heavy (m0/m = 8) and light (0.5) tracers at the points of
:data:`POINTS`, with the campaign's resolution (2000 grains, 10^4 tracers, dt = 0.02 tau_c,
20 blocks, seeded).  Writes docs/dsmc/strong.json (``python -m reports.dsmc_strong``, about a
minute per point on one core, two at a time; resumable); ``make nongaussian`` adds them to its
table.
"""

from __future__ import annotations

import json
from pathlib import Path

from tqdm import tqdm

from sonine_gen.simulation.dsmc import Config, Params, run

ROOT = Path(__file__).resolve().parents[1]
OUT = ROOT / "docs" / "dsmc" / "strong.json"
TRACERS = ((8.0, 2.0), (0.5, 0.5))
#: the issue's grid cut to where the cumulants are resolved: alpha = 0.5 at T_ex* = 1, 10, 100
#: (a2 grows with T_ex* towards its white-noise value); alpha = 0.7 at T_ex* = 10 (the grains'
#: a2 ~ 1 - 2 alpha^2 nearly vanishes, the tracers' a2_0 does not); the density at phi = 0.05
#: and 0.3 and a more elastic tracer (alpha0 = 0.9) at alpha = 0.5, T_ex* = 10.  Appended in this
#: order, seed 200 + index, so that earlier points keep their seeds.
POINTS = ([dict(mu=mu, omega=om, alpha=0.5, alpha0=0.5, phi=0.2, tex=tex) for mu, om in TRACERS for tex in (1.0, 10.0)]
          + [dict(mu=mu, omega=om, alpha=0.5, alpha0=0.5, phi=0.2, tex=100.0) for mu, om in TRACERS]
          + [dict(mu=mu, omega=om, alpha=0.7, alpha0=0.7, phi=0.2, tex=10.0) for mu, om in TRACERS]
          + [dict(mu=8.0, omega=2.0, alpha=0.5, alpha0=0.5, phi=phi, tex=10.0) for phi in (0.05, 0.3)]
          + [dict(mu=0.5, omega=0.5, alpha=0.5, alpha0=0.9, phi=0.2, tex=10.0)])
KEYS = ("mu", "omega", "alpha", "alpha0", "phi", "tex")


def _key(p: dict) -> tuple:
    return tuple(float(p[k]) for k in KEYS)


def main() -> None:
    """Runs the points not yet in docs/dsmc/strong.json, two at a time, and rewrites the file as
    each one finishes (resumable: an interrupted campaign keeps its finished points)."""
    from concurrent.futures import ProcessPoolExecutor, as_completed

    done = {_key(r): r for r in json.loads(OUT.read_text())} if OUT.exists() else {}
    todo = [(i, p) for i, p in enumerate(POINTS) if _key(p) not in done]
    with ProcessPoolExecutor(2) as ex:
        futures = [ex.submit(run, Params(**p), Config(n_grains=2000, n_tracers=10000, dt=0.02, n_blocks=20,
                                                       seed=200 + i), progress=False) for i, p in todo]
        for f in tqdm(as_completed(futures), total=len(futures), desc="dsmc runs", unit="run"):
            r = f.result()
            done[_key(r)] = r
            OUT.write_text(json.dumps([done[_key(p)] for p in POINTS if _key(p) in done], indent=1) + "\n")
            print({k: r[k] for k in ("mu", "alpha", "alpha0", "phi", "tex", "theta", "tau0", "a2", "a2_0", "wall_s")},
                  flush=True)


if __name__ == "__main__":
    main()
