"""Are the energy-balance estimators' errors right, and do they drift with the time step?
(issue 17, step 8)

Two seeded run sets, kept in docs/dsmc/ as they finish (resumable, like `make dsmc`):

* ``balance_seeds.json``: 20 runs of the campaign point mu = omega = 0.5, alpha = 0.9,
  alpha0 = 0.8 (phi = 0.2, T_ex* = 1), the campaign's configuration, seeds 700-719.  If the
  blocks are independent and Gaussian, the runs' means scatter as their block errors say, and
  the block errors themselves scatter by 1/sqrt(2(n - 1)) = 0.16.  The campaign's balance theta
  errors ranged 0.43-1.36 of their pooled value, and its D0* reads -3.1 sigma here against
  the 8th Sonine order: this tells whether that is the estimators or chance.
* ``balance_steps.json``: the campaign's check point (mu = omega = 0.5, alpha0 = 0.7) at
  dt = 0.01, 0.02, 0.04, 0.08 tau_c with 48 blocks each, seeds 800-803: the balance tau0 of
  checks.json fell by 2.6 sigma from dt = 0.04 to 0.01, where the symmetric step's O(dt^2)
  error predicts nothing visible.

Prints both tables and writes docs/dsmc/balance_check.md (about 17 minutes on two cores).

    python -m reports.dsmc_balance_check
"""

from __future__ import annotations

import math

import numpy as np

from reports import markdown
from reports.dsmc_campaign import CONFIG, OUT, run_all
from sonine_gen.simulation import dsmc
from sonine_gen.simulation.estimators import measured

SEED_POINT = dsmc.Params(0.5, 0.5, 0.9, 0.8, 0.2, 1.0)  # a campaign point (dsmc_campaign.campaign_points)
SEEDS = range(700, 720)
STEP_POINT = dsmc.Params(0.5, 0.5, 0.9, 0.7, 0.2, 1.0)  # dsmc_campaign.check_points'
STEPS = (0.01, 0.02, 0.04, 0.08)
DOC = OUT / "balance_check.md"


def _where(p: dsmc.Params) -> str:
    return f"μ = {p.mu:g}, ω = {p.omega:g}, α = {p.alpha:g}, α0 = {p.alpha0:g}, φ = {p.phi:g}, T_ex* = {p.tex:g}"


def seed_points():
    return [(SEED_POINT, dsmc.Config(**CONFIG, seed=s), f"seed {s}") for s in SEEDS]


def step_points():
    return [(STEP_POINT, dsmc.Config(**{**CONFIG, "dt": dt, "n_blocks": 48}, seed=800 + i), f"dt = {dt}")
            for i, dt in enumerate(STEPS)]


def error_scatter(records: list[dict], key: str) -> dict:
    """How the runs' means and block errors of ``key`` scatter, against independent Gaussian
    blocks: ``means``, the scatter of the run means over their rms block error (1 expected,
    within +-1/sqrt(2(runs - 1))); ``spread``, the relative sd of the block errors (expected
    1/sqrt(2(blocks - 1))); the grand mean (``measured``: the kurtosis estimators' bias removed)
    and its error from the scatter of the run means."""
    x = np.array([measured(r, key) for r in records])
    e = np.array([r[f"{key}_err"] for r in records])
    rms = math.sqrt((e**2).mean())
    n_blocks = records[0]["n_blocks"]
    return {"means": float(x.std(ddof=1) / rms), "means_expected_sd": 1 / math.sqrt(2 * (len(x) - 1)),
            "spread": float((e / rms).std(ddof=1)), "spread_expected": 1 / math.sqrt(2 * (n_blocks - 1)),
            "min": float(e.min() / rms), "max": float(e.max() / rms),
            "mean": float(x.mean()), "mean_err": float(x.std(ddof=1) / math.sqrt(len(x)))}


def slope(records: list[dict], key: str) -> tuple[float, float]:
    """Weighted least-squares slope of ``key`` against dt (per tau_c) and its error."""
    h = np.array([r["dt_tau_c"] for r in records])
    y = np.array([r[key] for r in records])
    w = 1 / np.array([r[f"{key}_err"] for r in records]) ** 2
    hb = (w * h).sum() / w.sum()
    s = (w * (h - hb) * y).sum() / (w * (h - hb) ** 2).sum()
    return float(s), float(1 / math.sqrt((w * (h - hb) ** 2).sum()))


#: the seed set's estimators, each with the theory it measures ("D0": the 8th Sonine order)
SEED_KEYS = {"theta": "θ direct", "theta_balance": "θ balance", "tau0": "τ0 direct", "tau0_balance": "τ0 balance",
             "a2": "a2", "a2_0": "a2,0", "D0": "D0* (Einstein)"}


def seed_theory(record: dict) -> dict:
    """{key: (Sonine, Gaussian)} of the simulated system at ``record``'s point, D0* at the 8th order."""
    from reports.nongaussian import d0_theory, simulated

    th, d0 = simulated(record), d0_theory(record)
    out = {k: (float(th["sonine"][k.split("_balance")[0]]), float(th["gaussian"][k.split("_balance")[0]]))
           for k in SEED_KEYS if k != "D0"}
    return {**out, "D0": (d0["S[8]"], d0["G[8]"])}


def seed_rows(records: list[dict], theory: dict) -> list[str]:
    rows = []
    for key, label in SEED_KEYS.items():
        s, (son, gau) = error_scatter(records, key), theory[key]
        rows.append([label, f"{s['means']:.2f} (1 ± {s['means_expected_sd']:.2f})",
                     f"{s['spread']:.2f} ({s['spread_expected']:.2f})", f"{s['min']:.2f}–{s['max']:.2f}",
                     f"{s['mean']:.6f} ± {s['mean_err']:.6f}", f"{son:.6f}",
                     f"{(s['mean'] - son) / s['mean_err']:+.1f}", f"{(s['mean'] - gau) / s['mean_err']:+.1f}"])
    return markdown.table(["estimator", "scatter of run means / rms block error", "relative sd of block errors (expected)",
                           "block errors / rms", "mean of the runs", "Sonine", "z Sonine", "z Gaussian"], rows)


def step_rows(records: list[dict]) -> list[str]:
    from reports.nongaussian import simulated

    rows = []
    for r in records:
        th = simulated(r)["sonine"]
        cells = [f"{r['dt_tau_c']:g}"]
        for key in ("theta", "theta_balance", "tau0", "tau0_balance"):
            t = float(th[key.split("_")[0]])
            cells.append(f"{r[key]:.5f} ± {r[key + '_err']:.5f} ({(r[key] - t) / r[key + '_err']:+.1f})")
        rows.append(cells)
    th = simulated(records[0])["sonine"]
    rows.append(["Sonine state", *(f"{float(th[k]):.5f}" for k in ("theta", "theta", "tau0", "tau0"))])
    rows.append(["slope d/dΔt (z)", *(f"{s:+.4f} ± {e:.4f} ({s / e:+.1f})" for s, e in
                                      (slope(records, k) for k in ("theta", "theta_balance", "tau0", "tau0_balance")))])
    return markdown.table(["Δt/τ_c", "θ direct (z)", "θ balance (z)", "τ0 direct (z)", "τ0 balance (z)"], rows)


def main() -> None:
    seeds = run_all(seed_points(), OUT / "balance_seeds.json")
    steps = run_all(step_points(), OUT / "balance_steps.json")
    theory = seed_theory(seeds[0])
    md = ["# The energy-balance estimators: their errors and the time step (issue 17, step 8)", "",
          "Printed by `python -m reports.dsmc_balance_check` from `docs/dsmc/balance_seeds.json` and "
          "`balance_steps.json` (seeded; see the module docstring).", "",
          f"## {len(seeds)} seeds of one campaign point ({_where(SEED_POINT)}; "
          f"N = {seeds[0]['N']}, N0 = {seeds[0]['N0']}, {seeds[0]['n_blocks']} blocks of "
          f"{seeds[0]['block_length_tau_c']:.1f} τ_c)", "",
          "Theory: the simulated system's (`reports.nongaussian.simulated`; D0*: `d0_theory`'s 8th order). "
          "The means' z use the error from the scatter of the run means.", "",
          *seed_rows(seeds, theory), "",
          f"## The time step at the check point ({_where(STEP_POINT)}; {steps[0]['n_blocks']} blocks)", "",
          "z against the Sonine state of the simulated system; the slope is a weighted linear fit in Δt.", "",
          *step_rows(steps)]
    DOC.write_text("\n".join(md) + "\n")
    print("\n".join(md))


if __name__ == "__main__":
    main()
