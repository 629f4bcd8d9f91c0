"""The non-Gaussian steady state against the DSMC campaign (issue 17, step 1): writes
docs/nongaussian.md.

For every point of docs/dsmc/campaign.json, the Gaussian steady state (the paper's: theta
from 2.18, tau0 from 2.29, a2 = a2_0 = 0; ``validation.reference``) and the first-order
Sonine one (``validation.nongaussian_mp``: theta, a2, tau0, a2_0 solved together, 30 digits)
against the measured theta, tau0, a2, a2_0, with (DSMC - theory)/sigma and chi^2/n per
quantity.  The Sonine residuals are the derived closed forms (engine moments) evaluated in
mpmath; the closures (chi, chi0, R, R0, lambda) are the reference's.

    python -m reports.nongaussian
"""

from __future__ import annotations

import json
import math
from functools import lru_cache
from pathlib import Path

from sonine_gen.simulation import dsmc
from sonine_gen.simulation.estimators import measured
from sonine_gen.validation import nongaussian_mp
from sonine_gen.validation.dsmc_stats import chi2n_null, p_above, same_state
from sonine_gen.validation.nongaussian_mp import KEYS

ROOT = Path(__file__).resolve().parents[1]
CAMPAIGN = ROOT / "docs" / "dsmc" / "campaign.json"
STRONG = ROOT / "docs" / "dsmc" / "strong.json"  # alpha = 0.5 (reports.dsmc_strong)
D0_CHECK = ROOT / "docs" / "dsmc" / "d0_check.json"  # reruns of strong.json's points (reports.dsmc_d0_check)
OUT = ROOT / "docs" / "nongaussian.md"


@lru_cache(maxsize=None)
def _model() -> nongaussian_mp.Model:
    from derivations import nongaussian

    return nongaussian_mp.compile_model(nongaussian.steady_residuals(3))


def reference(point: dict, n_grains: int | None = None, grains_first_step: float | None = None) -> dict:
    """The 30-digit reference (``validation.nongaussian_mp``) given the derived equations; the
    tests use it too.  ``n_grains``, ``grains_first_step``: the tracer's quantities as a DSMC of
    that many grains, with that step if its grains collided first, measures them
    (``nongaussian_mp.solve``)."""
    return nongaussian_mp.solve(point, _model(), n_grains=n_grains, grains_first_step=grains_first_step)


def first_order_reference(point: dict) -> dict:
    """D^T*[1], D*[1], Lambda and the normal solution's derivatives on the Sonine state at 30+
    digits (``nongaussian_mp.first_order``); the tests use it too."""
    return nongaussian_mp.first_order(point, _model())


def host_n(record: dict) -> int | None:
    """The grains of a DSMC record whose drift was removed (its tracers meet a host (N - 1)/N as
    warm as theta says), else None: the records made with the drift kept measure the lab frame."""
    return record["N"] if record.get("remove_drift") else None


def grains_first_step(record: dict) -> float | None:
    """h nu(T_ex) of a DSMC ``record`` made with the grains-first collision step (every record
    before 2026-12-25, which has no ``symmetric_collisions`` key), else None."""
    if record.get("symmetric_collisions", False):
        return None
    point = dsmc.Params(**{k: record[k] for k in STATE["point"]})
    return dsmc.step_nu(point, record.get("dt_tau_c", record.get("dt")))


def simulated(record: dict) -> dict:
    """The theory as the DSMC ``record`` measures it: ``reference`` at its point, grain number
    and, for the grains-first records, time step."""
    return reference(record, host_n(record), grains_first_step(record))


def d0_theory(p: dict) -> dict:
    """D0* of the DSMC record ``p``'s simulated system (``simulated``): G[1], S[1] (4.12 on the
    Gaussian and the Sonine state) and G[8], S[8] (the generated 8th order scenes)."""
    import numpy as np

    import sonine_gen

    res, inf = simulated(p), reference(p)
    args = {k: np.array([p[k]]) for k in ("mu", "omega", "alpha", "alpha0", "phi", "tex")}
    out = {"G[1]": float(res["gaussian"]["D0_1"]), "S[1]": float(res["sonine"]["D0_1"])}
    # the finite-N host scales D0*[8] as it scales D0*[1]: a shift of 1e-4 whose own order
    # dependence is below 1e-6
    for key, state, ref in (("G[8]", "gaussian", "gaussian"), ("S[8]", "sonine", "sonine")):
        d8 = sonine_gen.evaluate(**args, order=8, reference_state=state)["D0_8"][0]
        out[key] = float(d8 * res[ref]["D0_1"] / inf[ref]["D0_1"])
    return out


def d0_rows(points) -> tuple[list[str], dict]:
    """D0* at the campaign points: DSMC, D0*[1] and D0*[8] on the Gaussian and the Sonine state
    (``d0_theory``), with z and chi^2/n of each."""
    rows = []
    chi2 = {k: [] for k in ("G[1]", "S[1]", "G[8]", "S[8]")}
    for p in points:
        vals = d0_theory(p)
        zs = {k: (p["D0"] - v) / p["D0_err"] for k, v in vals.items()}
        for k, z in zs.items():
            chi2[k].append(z * z)
        g1, s1, g8 = vals["G[1]"], vals["S[1]"], vals["G[8]"]
        rows.append(f"| {p['mu']:g} | {p['omega']:g} | {p['alpha']:g} | {p['alpha0']:g} | "
                    f"{p['D0']:.5f} ± {p['D0_err']:.5f} | " + " | ".join(f"{vals[k]:.5f}" for k in vals) + " | "
                    + " | ".join(f"{zs[k]:+.1f}" for k in vals) + f" | {g8 / g1 - 1:+.1e} | {s1 / g1 - 1:+.1e} |")
    return rows, {k: sum(v) / len(v) for k, v in chi2.items()}


def rerun_rows(strong: list[dict], reruns: list[dict]) -> list[str]:
    """tau0 and D0* at the points ``reruns`` (d0_check) repeats: every run, strong.json's first,
    with its time step and block length, against the Sonine state of its simulated system (S[8]
    for D0*; the grains-first step's host for the records made with it).  d0_check's automatic
    blocks followed the rule of rates at T_ex (before 2026-12-25)."""
    rows = ["| μ | α | T_ex* | run | dt/τ_c | collision step | block/τ_c | τ0 | z | D0* | z S[8] |",
            "|---|" + "---|" * 10]
    for key in dict.fromkeys(tuple(r[k] for k in STATE["point"]) for r in reruns):
        for r in [r for r in strong + reruns if tuple(r[k] for k in STATE["point"]) == key]:
            t0, d8 = float(simulated(r)["sonine"]["tau0"]), d0_theory(r)["S[8]"]
            block = r.get("block_length_tau_c") or r.get("block")
            rows.append(f"| {r['mu']:g} | {r['alpha']:g} | {r['tex']:g} | {'strong' if r in strong else 'd0_check'} "
                        f"seed {r['seed']} | {r.get('dt', r.get('dt_tau_c')):g} | "
                        f"{'symmetric' if r.get('symmetric_collisions') else 'grains first'} | "
                        f"{f'{block:.1f}' if block else 'T_ex rule'} | {r['tau0']:.5f} ± {r['tau0_err']:.5f} | "
                        f"{(r['tau0'] - t0) / r['tau0_err']:+.1f} | {r['D0']:.5f} ± {r['D0_err']:.5f} | "
                        f"{(r['D0'] - d8) / r['D0_err']:+.1f} |")
    return rows


def table(points) -> tuple[list[str], dict]:
    rows, chi2 = [], {(s, k): [] for s in ("gaussian", "sonine") for k in KEYS}
    for p in points:
        res = simulated(p)
        cells = [f"{p[k]:g}" for k in ("mu", "omega", "alpha", "alpha0", "phi", "tex")]
        for k in KEYS:
            m, e = measured(p, k), p[f"{k}_err"]
            zs = [(m - float(res[s][k])) / e for s in ("gaussian", "sonine")]
            for s, z in zip(("gaussian", "sonine"), zs):
                chi2[(s, k)].append(z * z)
            cells.append(f"{m:.5f} ± {e:.5f} | {float(res['gaussian'][k]):.5f} | {float(res['sonine'][k]):.5f} | "
                         f"{zs[0]:+.1f} | {zs[1]:+.1f}")
        rows.append("| " + " | ".join(cells) + " |")
    return rows, {k: sum(v) / len(v) for k, v in chi2.items()}


#: the issue's grid (theory only): where the Gaussian state's error grows
GRID = dict(alpha=(0.5, 0.7, 0.9), tex=(0.1, 1.0, 10.0, 100.0))
GRID_FIXED = [dict(mu=8.0, omega=2.0, alpha0=a0, phi=0.2) for a0 in (0.5, 0.9)] + [dict(mu=0.5, omega=0.5, alpha0=0.5,
                                                                                        phi=0.2)]


def grid_rows() -> list[str]:
    """Per grid point: a2, a2_0 and the relative shifts of theta and tau0 from the Gaussian state."""
    rows = []
    for fixed in GRID_FIXED:
        for al in GRID["alpha"]:
            for tex in GRID["tex"]:
                p = dict(fixed, alpha=al, tex=tex)
                r = reference(p)
                g, s_ = r["gaussian"], r["sonine"]
                rows.append(f"| {p['mu']:g} | {p['omega']:g} | {p['alpha0']:g} | {al:g} | {tex:g} | "
                            f"{float(s_['a2']):+.4f} | {float(s_['a2_0']):+.4f} | "
                            f"{float(s_['theta'] / g['theta'] - 1):+.2e} | {float(s_['tau0'] / g['tau0'] - 1):+.2e} |")
    return rows


FIGURE = ROOT / "docs" / "figures" / "nongaussian"
BATCH = ("theta", "tau0", "a2", "a2_0", "D0_einstein")


#: the quantities whose efficiency sigma sqrt(t) the cost table gives
COST = ("theta", "tau0", "a2", "a2_0", "D0", "theta_balance", "tau0_balance")


def cost_rows(points: list[dict]) -> list[str]:
    """What each DSMC point cost: wall time on one core and, per quantity that every point
    measures, the efficiency sigma sqrt(t) (the error one core would reach in one second; the
    error after t seconds is it over sqrt(t)), with the medians over the points."""
    import numpy as np

    keys = [k for k in COST if all(f"{k}_err" in p for p in points)]
    rows, eff = [], {k: [] for k in keys}
    for p in points:
        cells = []
        for k in keys:  # an error of 0 is exact (the elastic control's balance theta): no efficiency
            e = p[f"{k}_err"] * math.sqrt(p["wall_s"])
            eff[k] += [e] if e else []
            cells.append(f"{e:.2g}" if e else "exact")
        rows.append(f"| {p['mu']:g} | {p['alpha']:g} | {p['alpha0']:g} | {p['phi']:g} | {p['tex']:g} | "
                    f"{p['N']} + {p['N0']} | {p['wall_s']:.0f} s | " + " | ".join(cells) + " |")
    head = ["| μ | α | α0 | φ | T_ex* | N + N0 | wall, one core | " + " | ".join(f"σ√t {k}" for k in keys) + " |",
            "|" + "---|" * (7 + len(keys))]
    med = (f"| median | | | | | | {np.median([p['wall_s'] for p in points]):.0f} s | "
           + " | ".join(f"{np.median(v):.2g}" for v in eff.values()) + " |")
    return head + rows + [med]


def block_rows(points: list[dict]) -> list[str]:
    """Are the block errors the errors?  Per DSMC point with the batch statistics of
    ``simulation.estimators.batch_stats``: the lag-1 correlation of the block means and the ratio of
    the batch-means error of groups of 4 blocks to the block error, per quantity; then their
    means over every point and quantity against what independent blocks give (lag1 ~ -1/n,
    ratio ~ 1)."""
    import numpy as np

    rows, lags, ratios = [], [], []
    for p in points:
        if f"{BATCH[0]}_lag1" not in p:
            continue
        cells = []
        for k in BATCH:
            e1, _, e4 = p[f"{k}_err_groups_1_2_4"]
            lags.append(p[f"{k}_lag1"])
            ratios.append(e4 / e1)
            cells.append(f"{p[f'{k}_lag1']:+.2f} / {e4 / e1:.2f}")
        rows.append(f"| {p['mu']:g} | {p['alpha']:g} | {p['alpha0']:g} | {p['phi']:g} | {p['tex']:g} | "
                    + " | ".join(cells) + " |")
    if not rows:
        return ["(no DSMC record carries the batch statistics yet)"]
    n = points[0]["n_blocks"]
    lag, rat = np.array(lags), np.array(ratios)
    c4 = (lambda k: math.sqrt(2 / (k - 1)) * math.exp(math.lgamma(k / 2) - math.lgamma((k - 1) / 2)))
    expect = c4(n // 4) / c4(n)  # E[s]/sigma of a standard deviation from k values is c4(k)
    head = ["| μ | α | α0 | φ | T_ex* | " + " | ".join(f"{k}: lag1 / err4/err1" for k in BATCH) + " |",
            "|" + "---|" * (5 + len(BATCH))]
    tail = ["", f"Over {len(lag)} (point, quantity) pairs with {n} blocks each: mean lag-1 correlation "
            f"{lag.mean():+.3f} ± {lag.std(ddof=1) / np.sqrt(len(lag)):.3f} (independent blocks: about −1/n = "
            f"{-1 / n:+.3f}); mean err4/err1 {rat.mean():.3f} ± {rat.std(ddof=1) / np.sqrt(len(rat)):.3f} "
            f"(independent: c4({n // 4})/c4({n}) = {expect:.3f}, the bias of a standard deviation from few values; "
            "correlated blocks make it grow)."]
    return head + rows + tail


def figure(points: list[dict]) -> None:
    """docs/figures/nongaussian.{png,pdf}: a2 and a2_0 of the Sonine state against alpha at
    four T_ex* (the generated fast path, ``evaluate(reference_state="sonine")``), with the
    DSMC points; and the theta, tau0 residuals (DSMC - theory)/sigma for both states."""
    import numpy as np

    import sonine_gen
    from sonine_gen.runtime.figures import pyplot, save

    plt = pyplot()
    fig, ax = plt.subplots(1, 3, figsize=(13, 3.9))
    alpha = np.linspace(0.3, 1.0, 141)
    tracers = (("heavy μ = 8, ω = 2", 8.0, 2.0, "-"), ("light μ = ω = 0.5", 0.5, 0.5, "--"))
    for j, tex in enumerate((0.1, 1.0, 10.0, 100.0)):
        for name, mu, om, ls in tracers:
            o = sonine_gen.evaluate(mu=mu, omega=om, alpha=alpha, alpha0=alpha, phi=0.2, tex=tex, order=1,
                                    reference_state="sonine")
            if mu == 8.0:
                ax[0].plot(alpha, o["a2"], color=f"C{j}", label=f"T_ex* = {tex:g}")
            ax[1].plot(alpha, o["a2_0"], ls, color=f"C{j}", label=f"{name}" if j == 1 else None)
    for p in points:
        c = {0.1: "C0", 1.0: "C1", 10.0: "C2", 100.0: "C3"}.get(p["tex"], "k")
        ax[0].errorbar(p["alpha"], measured(p, "a2"), p["a2_err"], fmt="o", ms=3, color=c)
        if p["alpha0"] == p["alpha"] and (p["mu"], p["omega"]) in ((8.0, 2.0), (0.5, 0.5)):
            ax[1].errorbar(p["alpha"], measured(p, "a2_0"), p["a2_0_err"], fmt="s" if p["mu"] == 8 else "^", ms=3, color=c)
    ax[0].set(xlabel="α", ylabel="a2 (grains)", title="grains, φ = 0.2 (lines: Sonine state; points: DSMC)")
    ax[1].set(xlabel="α = α0", ylabel="a2,0 (tracer)", title="tracer, φ = 0.2")
    ax[0].legend(fontsize=7)
    ax[1].legend(fontsize=7)
    res = [simulated(p) for p in points]
    for k, (key, mk) in enumerate((("theta", "o"), ("tau0", "s"))):
        for st, col, dx in (("gaussian", "C3", -0.15), ("sonine", "C0", 0.15)):
            z = [(p[key] - float(r[st][key])) / p[f"{key}_err"] for p, r in zip(points, res)]
            ax[2].plot(np.arange(len(points)) + dx + 0.3 * k, z, mk, ms=3.5, color=col, mfc="none" if k else col,
                       label=f"{key}, {st} state")
    for y in (-3, 3):
        ax[2].axhline(y, color="0.6", lw=0.8, ls=":")
    ax[2].set(xlabel="DSMC point (campaign α = 0.9, then α = 0.5)", ylabel="(DSMC − theory)/σ",
              title="θ and τ0 residuals")
    ax[2].legend(fontsize=7)
    fig.tight_layout()
    save(fig, FIGURE)
    plt.close(fig)


def null_line(observed: dict, n_points: int, n_blocks: int) -> str:
    """What chi^2/n an exact theory would give with errors from ``n_blocks`` independent blocks
    (``dsmc_stats.chi2n_null``), and P(chi^2/n >= observed) for each entry of ``observed``."""
    null = chi2n_null(n_points, n_blocks)
    ps = ", ".join(f"{k} {p_above(null, v):.2f}" for k, v in observed.items())
    return (f"An exact theory with errors from {n_blocks} independent blocks (z Student t, {n_blocks - 1} degrees of "
            f"freedom) gives χ²/n over {n_points} points a mean of {null['mean']:.3f} and a 95 % range "
            f"{null['lo']:.2f}–{null['hi']:.2f}; P(χ²/n > 1.3) = {p_above(null, 1.3):.2f}. P(χ²/n ≥ observed): {ps}.")


#: what fixes a run's physical state: all of the point for the tracer's quantities, and for the
#: grains' (theta, a2) only alpha, phi and T_ex*, which the tracers do not change
STATE = {"point": ("mu", "omega", "alpha", "alpha0", "phi", "tex"), "grains": ("alpha", "phi", "tex")}
SAME_STATE = {"theta": "grains", "a2": "grains", "tau0": "point", "a2_0": "point", "D0": "point",
              "theta_balance": "grains", "tau0_balance": "point"}


def step_rows() -> list[str]:
    """``reports.dsmc_step_check``'s table, if its records exist."""
    from reports import dsmc_step_check

    path = dsmc_step_check.OUT
    return dsmc_step_check.rows(json.loads(path.read_text())) if path.exists() else ["(not run)"]


def same_state_rows(sets: dict) -> list[str]:
    """A test of the block errors that needs no theory: per set of records (never mixing the
    drift kept and removed) and quantity, chi^2/dof of the runs of one state about their mean
    (``dsmc_stats.same_state``), with P(>= it) for independent blocks (``chi2n_null`` with dof
    points: approximate, as the means are weighted by estimated errors)."""
    rows = ["| records | quantity | runs | states | dof | χ²/dof | P(≥) |", "|---|---|---|---|---|---|---|"]
    for name, recs in sets.items():
        for k, state in SAME_STATE.items():
            rs = [r for r in recs if r.get(f"{k}_err", 0) > 0]  # an exact value (elastic theta_balance) tests nothing
            chi2, dof = same_state([measured(r, k) for r in rs], [r[f"{k}_err"] for r in rs],
                                   [tuple(r[c] for c in STATE[state]) for r in rs])
            if dof:
                p = p_above(chi2n_null(dof, rs[0]["n_blocks"]), chi2 / dof)
                rows.append(f"| {name} | {k} | {len(rs)} | {len(rs) - dof} | {dof} | {chi2 / dof:.2f} | {p:.2f} |")
    return rows


def _chi2_lines(chi2) -> list[str]:
    return ["| χ²/n | " + " | ".join(KEYS) + " |", "|---|" + "---|" * len(KEYS),
            *[f"| {s} | " + " | ".join(f"{chi2[(s, k)]:.2f}" for k in KEYS) + " |" for s in ("gaussian", "sonine")]]


def load_records(name: str) -> list[dict]:
    """docs/dsmc/``name`` ([] if absent), with d0_check's sizes under the record names N, N0."""
    path = ROOT / "docs" / "dsmc" / name
    recs = json.loads(path.read_text()) if path.exists() else []
    return [{"N": r.get("n_grains"), "N0": r.get("n_tracers"), **r} for r in recs]


def same_state_sets(points: list[dict], strong: list[dict]) -> dict:
    """The records for ``same_state_rows``, one dynamics per set: the symmetric step (the campaign),
    the grains-first step with the drift removed (strong's first run and d0_check's reruns) and
    with it kept (``*_drift.json``)."""
    return {"campaign": points,
            "strong_grains_first + d0_check": load_records("strong_grains_first.json") + load_records(D0_CHECK.name),
            "campaign_drift": load_records("campaign_drift.json"),
            "strong_drift + d0_check_drift": load_records("strong_drift.json") + load_records("d0_check_drift.json")}


def main() -> None:
    points = [p for p in json.loads(CAMPAIGN.read_text()) if all(f"{k}_err" in p for k in KEYS)]
    strong = json.loads(STRONG.read_text()) if STRONG.exists() else []
    rows, chi2 = table(points)
    from reports.nongaussian_balance import BALANCE, balance_rows

    balance, balance_chi2, n_balance = balance_rows(points)
    rows_s, chi2_s = table(strong) if strong else ([], {})
    d0, d0_chi2 = d0_rows([p for p in points if "D0_err" in p])
    d0s, d0s_chi2 = d0_rows(strong) if strong else ([], {})
    head = ["μ", "ω", "α", "α0", "φ", "T_ex*"] + [f"{k} DSMC | Gaussian | Sonine | z G | z S" for k in KEYS]
    cols = 6 + 5 * len(KEYS)
    lines = [
        "# The non-Gaussian steady state against the DSMC campaign (issue 17, step 1)",
        "",
        "Generated by `python -m reports.nongaussian` from `docs/dsmc/campaign.json` (α = 0.9, one point at α = 1).",
        "Gaussian: the paper's steady state (a2 = a2,0 = 0). Sonine: θ, a2, τ0, a2,0 solved together from",
        "`derivations/nongaussian.py` (first order in a2 and a2,0). z = (DSMC − theory)/σ with the campaign's block",
        "errors. The tracer's columns (τ0, a2,0, D0*) are the theory of the simulated system: among N grains with",
        "their drift removed a tracer meets one grain at a time, whose ⟨v²⟩/d is (N − 1)/N of the T that θ measures,",
        "so τ0, a2,0 and D0* are the tracer's steady state in a host at θ(N − 1)/N (`nongaussian_mp.solve`,",
        "`n_grains`; +3 to +4.4e-4 on τ0 at N = 2000). The campaign and the strong set were rerun on 2026-12-25 with",
        "the symmetric collision step (`dsmc.Config.symmetric_collisions`); the records made before with the grains'",
        "pairs first (`*_grains_first.json`, `d0_check.json`, the `*_drift.json`) are compared with the theory of that",
        "step, whose tracers meet grains cooled by ζ dt/2 (`nongaussian_mp.solve`, `grains_first_step`; step 7 of",
        "docs/non_gaussian_state.md).",
        "",
        "| " + " | ".join(head) + " |",
        "|" + "---|" * cols,
        *rows,
        "",
        *_chi2_lines(chi2),
        "",
        null_line({k: chi2[("sonine", k)] for k in KEYS}, len(points), points[0]["n_blocks"]),
        "",
        "## θ and τ0 from the energy balance (the campaign's records)",
        "",
        "The collisions' energy loss L gives θ a second estimator, exact in the mean for the simulated process: a",
        "bath half-step maps E → qE + (1 − q)E_ex, so the steady state has ⟨E⟩ = E_ex − q⟨L⟩/(1 − q²)",
        "(`dsmc.Simulation.balance`; the tracers' alike for T0). L fluctuates with T^(3/2), but it enters",
        "times 1 − θ: near θ = 1 its error is a tenth of the direct one's (σ ratio: balance over direct, same run).",
        "z against the simulated system's Sonine state (Gaussian in brackets).",
        "",
        *balance,
        "",
        null_line({k: balance_chi2[("sonine", k)] for k in BALANCE.values()}, n_balance,
                  points[0]["n_blocks"]) if balance_chi2 else "",
        "",
        "## Strong inelasticity: α = 0.5 and 0.7 (`docs/dsmc/strong.json`, `python -m reports.dsmc_strong`)",
        "",
        "| " + " | ".join(head) + " |",
        "|" + "---|" * cols,
        *rows_s,
        "",
        *(_chi2_lines(chi2_s) if strong else ["(not run)"]),
        "",
        null_line({k: chi2_s[("sonine", k)] for k in KEYS}, len(strong), strong[0]["n_blocks"]) if strong else "",
        "",
        "## D0*: truncation against reference state",
        "",
        "G[n]: the n-th Sonine D0* on the Gaussian state (the paper's; G[8] from the generated scene). S[1]: D0*[1]",
        "= τ0/(ν1* + γ0*) on the Sonine state, with ν1* corrected for the grains' a2 (`nongaussian.nu1_rate`). S[8]:",
        "`evaluate(order=8, reference_state=\"sonine\")`, the 8th order on the Sonine state: the grains' a2 in every",
        "matrix element (J + a2 Ja2, `generated/nongaussian_orders_tables_d3.py`), the tracer's a2,0 in the sources.",
        "Last two columns: the truncation's effect G[8]/G[1] − 1 and the state's S[1]/G[1] − 1.",
        "",
        "| μ | ω | α | α0 | D0* DSMC | G[1] | S[1] | G[8] | S[8] | z G[1] | z S[1] | z G[8] | z S[8] | truncation | "
        "state |",
        "|" + "---|" * 15,
        *d0,
        "",
        "| χ²/n | " + " | ".join(d0_chi2) + " |",
        "|---|" + "---|" * len(d0_chi2),
        "| D0* | " + " | ".join(f"{v:.2f}" for v in d0_chi2.values()) + " |",
        "",
        null_line(d0_chi2, len(d0), points[0]["n_blocks"]),
        "",
        "At α = 0.5:",
        "",
        "| μ | ω | α | α0 | D0* DSMC | G[1] | S[1] | G[8] | S[8] | z G[1] | z S[1] | z G[8] | z S[8] | truncation | "
        "state |",
        "|" + "---|" * 15,
        *d0s,
        "",
        *(["| χ²/n | " + " | ".join(d0s_chi2) + " |", "|---|" + "---|" * len(d0s_chi2),
           "| D0* | " + " | ".join(f"{v:.2f}" for v in d0s_chi2.values()) + " |", "",
           null_line(d0s_chi2, len(d0s), strong[0]["n_blocks"])] if strong else ["(not run)"]),
        "",
        "Reruns of strong.json's points (`python -m reports.dsmc_d0_check` → `docs/dsmc/d0_check.json`): new",
        "seeds, one run with dt/4 and two with blocks three times as long, against the Sonine state of the simulated",
        "system. Their automatic blocks followed the rule of rates at T_ex (7–8 steady-state relaxation times at",
        "T_ex* = 100, 10–12 at T_ex* = 10); strong.json's are 20 of them (`dsmc.relaxation_rate`).",
        "",
        *rerun_rows(strong, load_records(D0_CHECK.name)),
        "",
        "## The collision step (`python -m reports.dsmc_step_check` → `docs/dsmc/step_check.json`)",
        "",
        "At μ = 8, α = α0 = 0.5, φ = 0.2, T_ex* = 100, both collision steps at four and eight times the records'",
        "dt, against the Sonine state of each one's simulated system; ν_g0: the tracers' collision rate over its",
        "Enskog value from ⟨|g|⟩ at the end of the step (predicted for the grains-first step: −ε w/2, w = 1/(1 + τ0/μ)).",
        "",
        *step_rows(),
        "",
        "The strong set as first run (grains first, `strong_grains_first.json`) against the theory of that step:",
        "",
        *_chi2_lines(table(load_records("strong_grains_first.json"))[1]),
        "",
        "![a2, a2,0 and the residuals](figures/nongaussian.png)",
        "",
        "## Are the block errors the errors? (the α = 0.5 and 0.7 runs)",
        "",
        *block_rows(strong),
        "",
        "## Are the block errors the errors? (the α = 0.9 campaign, rerun with the batch statistics)",
        "",
        *block_rows(points),
        "",
        "## Are the block errors the errors? Runs of one state",
        "",
        "Runs of one physical state (the grains' θ and a2 depend on α, φ, T_ex* only; the tracer's quantities on",
        "the whole point) should scatter about their mean as their errors say. `d0_check` reruns strong.json's",
        "points with new seeds (one with dt/4, two with blocks three times as long).",
        "",
        *same_state_rows(same_state_sets(points, strong)),
        "",
        "## Cost: wall time per point and the efficiency σ√t",
        "",
        "σ√t (σ the block error, t the wall time on one core in seconds) is the error one core reaches in",
        "one second; a target error ε costs (σ√t/ε)² seconds.",
        "",
        "α = 0.9 campaign:",
        "",
        *cost_rows(points),
        "",
        "α = 0.5 and 0.7:",
        "",
        *(cost_rows(strong) if strong else ["(not run)"]),
        "",
        "## Theory on the issue's grid (φ = 0.2)",
        "",
        "a2, a2,0 of the Sonine state and its relative shifts of θ and τ0 from the Gaussian one.",
        "",
        "| μ | ω | α0 | α | T_ex* | a2 | a2,0 | θ_S/θ_G − 1 | τ0_S/τ0_G − 1 |",
        "|---|---|---|---|---|---|---|---|---|",
        *grid_rows(),
        "",
    ]
    figure(points + strong)
    OUT.write_text("\n".join(lines))
    print("\n".join(lines))


if __name__ == "__main__":
    main()
