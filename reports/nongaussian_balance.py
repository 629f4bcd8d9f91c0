"""theta and tau0 from the DSMC's energy balance next to the direct estimators (issue 17, step 8):
the balance table of docs/nongaussian.md (``reports.nongaussian``).

``dsmc.Simulation.balance`` estimates theta and T0 from the energy the collisions take; near
theta = 1 its error is a tenth of the direct one's.  Its per-run errors scatter more than 20
blocks allow, so theta's z is also given with the block variance pooled over the runs of one
grain state (docs/non_gaussian_state.md, step 8).
"""

from __future__ import annotations

from reports.nongaussian import STATE, simulated
from sonine_gen.validation.dsmc_stats import pooled_errors

#: the direct estimators and their energy-balance twins (``dsmc.Simulation.balance``)
BALANCE = {"theta": "theta_balance", "tau0": "tau0_balance"}


def grain_pooled_errors(points: list[dict], key: str) -> list[float]:
    """The errors of a grains' quantity ``key`` of ``points`` with the block variance pooled over
    the runs of one grain state (``dsmc_stats.pooled_errors``; exactly-known values keep 0)."""
    return list(pooled_errors([p[f"{key}_err"] for p in points], [p["block_length_tau_c"] for p in points],
                              [p["n_blocks"] for p in points], [tuple(p[c] for c in STATE["grains"]) for p in points]))


def balance_rows(points: list[dict]) -> tuple[list[str], dict, int]:
    """theta and tau0 from the collisions' energy loss next to the direct estimators, per record
    that has them, against the simulated system's Sonine and Gaussian states, with each run's own
    errors and, for theta, the errors pooled over the runs of one grain state ("pooled"); chi^2/n
    of each and the number of records."""
    points = [p for p in points if "theta_balance" in p and p["theta_balance_err"] > 0]  # elastic: exact
    if not points:
        return ["(no record carries the balance estimators)"], {}, 0
    pooled = {k: grain_pooled_errors(points, k) for k in ("theta", "theta_balance")}  # the grains' quantity
    cols = [*BALANCE.items()]
    chi2 = {}
    rows = []
    for i, p in enumerate(points):
        res, cells = simulated(p), [f"{p[k]:g}" for k in ("mu", "omega", "alpha", "alpha0")]
        for q, b in cols:
            for k in (q, b):
                zs = {s: (p[k] - float(res[s][q])) / p[f"{k}_err"] for s in ("gaussian", "sonine")}
                if k in ("theta", "theta_balance"):
                    zs["pooled"] = (p[k] - float(res["sonine"][q])) / pooled[k][i]
                for s, z in zs.items():
                    chi2.setdefault((s, k), []).append(z * z)
                extra = f", {zs['pooled']:+.1f}" if "pooled" in zs else ""
                cells.append(f"{p[k]:.5f} ± {p[f'{k}_err']:.5f} | {zs['sonine']:+.1f} ({zs['gaussian']:+.1f}){extra}")
            cells.append(f"{p[f'{b}_err'] / p[f'{q}_err']:.2f}")
        rows.append("| " + " | ".join(cells) + " |")
    head = ["| μ | ω | α | α0 | θ direct | z S (G), S pooled | θ balance | z S (G), S pooled | σ ratio | τ0 direct | "
            "z S (G) | τ0 balance | z S (G) | σ ratio |", "|" + "---|" * 14]
    chi = {k: sum(v) / len(v) for k, v in chi2.items()}
    keys = [k for q in cols for k in q]
    tail = ["", "| χ²/n | " + " | ".join(keys) + " |", "|---|" + "---|" * len(keys),
            *[f"| {s} | " + " | ".join(f"{chi[(s, k)]:.2f}" if (s, k) in chi else "" for k in keys) + " |"
              for s in ("gaussian", "sonine", "pooled")]]
    return head + rows + tail, chi, len(points)
