"""Where the methods themselves fail (issue 7, item 3), written by `make reliability`.

D0* by the first and second Sonine approximations (generated module, ``D0_1``, ``D0_2``),
by the N-th Sonine approximations N = 3..N_MAX (``sonine_gen.runtime.higher_order``) and by DSMC
(``docs/dsmc/campaign.json``), each measured against the converged Sonine series (the
highest order N_MAX) and against DSMC, with the cost per point of each method.

Points: (a) the paper's -- the 26 DSMC campaign points (Figs. 9-12 at alpha0 = 0.5 ... 1 and
two controls) and Figs. 1-4 (two systems, alpha = alpha0 = 0.5 ... 1, phi = 0.1, T_ex* =
0.1); (b) a seeded sample of the parameter box (``sonine_gen.runtime.sweep.sample_box``), a scan in
the mass ratio where the bath is weak and the suspension dense (slow convergence), and the
elastic Lorentz gas without bath (mu -> 0), whose exact D0/D0[1] = 32/(9 pi) calibrates the
convergence criterion.

D_U*: its N-th Sonine value is (gamma0* - gamma*)/tau0 D0*[N] for every N (the source of
3.9 is proportional to the same f0M V as that of 3.7, the operator is the same), so its
relative truncation error is that of D0* exactly; checked here on the generated closed
forms at N = 1, 2 (independent derivations) at every point.

N-th order values: the collision matrix of ``higher_order.collision_matrix`` with a lean
product rule (n_herm = 2N, exact in G for the degree 4N - 2 integrand; n_cos = N + 2, exact
in cos; n_rad = 48, the only inexact rule), assembled by ``higher_order.tracer_matrix``
(whose Fokker-Planck moments scale as D ~ 1/a0, F ~ 1/m0 from exact unit ones cached per N).
The same values as ``higher_order.d0_orders`` with its default rule (checked at the
timing point, reported).  Quadrature error bar: the change when n_rad = 48 -> 40 (an
over-estimate of the 48-node error).

Writes docs/sonine_reliability.md and docs/sonine_reliability.csv (``--out`` elsewhere).
Deterministic (seeded) apart from the measured wall times.
"""

from __future__ import annotations

import argparse
import csv
import json
import math
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
from tqdm import tqdm

ROOT = Path(__file__).resolve().parents[1]

import sonine_gen  # noqa: E402
from sonine_gen.runtime import higher_order
from sonine_gen.simulation import dsmc
from sonine_gen.validation.reference import chi0 as chi0_of  # noqa: E402
from sonine_gen.runtime.sweep import sample_box  # noqa: E402

PARAMS = ("mu", "omega", "alpha", "alpha0", "phi", "tex")
LORENTZ_EXACT = 32 / (9 * math.pi)  # D0/D0[1] of the elastic Lorentz gas (mu -> 0), no bath
#: the reference D0*[N_MAX] must be good to this (relative) to classify errors at 0.1 % with a 10x margin
CONV_TOL = 1e-4
ERR_LEVELS = (1e-2, 1e-3)  # the 1 % and 0.1 % levels of the brief
FIG1_4 = dict(phi=0.1, tex=0.1, systems=[(4.0, 2.0), (0.5, 0.8)], alpha=[0.5, 0.6, 0.7, 0.8, 0.9, 1.0])
#: weak bath (T_ex* = 100), dense (phi = 0.44), small and inelastic tracer: where the stability scan
#: found the largest D0_2/D0_1 - 1; plus an elastic variant
MASS_SCAN = [dict(omega=0.2, alpha=0.5, alpha0=0.35, phi=0.44, tex=100.0, mus=[1e-3, 1e-2, 3e-2, 0.1, 1.0, 10.0]),
             dict(omega=1.0, alpha=1.0, alpha0=1.0, phi=0.44, tex=100.0, mus=[1e-2, 0.1])]
LORENTZ = dict(mu=1e-6, omega=1.0, alpha0=1.0, tau0=1.0, theta=1.0, gamma0=0.0, chi0=1.0)
#: where the criterion is checked against a higher order: slow, odd/even-alternating and monotone cases
VALIDATE = [dict(mu=0.03, omega=0.2, alpha=0.5, alpha0=0.35, phi=0.44, tex=100.0),
            dict(mu=0.1, omega=1.0, alpha=1.0, alpha0=1.0, phi=0.44, tex=100.0),
            dict(mu=0.5, omega=0.5, alpha=0.9, alpha0=1.0, phi=0.2, tex=1.0)]
DSMC_POINT = dict(mu=0.5, omega=0.5, alpha=0.9, alpha0=0.7, phi=0.2, tex=1.0)  # as the campaign's dt/N checks


@dataclass
class Config:
    n_max: int = 8
    box: int = 100
    seed: int = 7  # issue 7
    paper: bool = True  # the 26 campaign points and Figs. 1-4
    mass_scan: bool = True
    quad_every: int = 5  # quadrature error bar by refinement at every paper/scan point and every k-th box point
    validate_n: int = 12  # check the convergence criterion against D0*[validate_n] at VALIDATE points (0: skip)
    dsmc_blocks: int = 12  # rerun of one DSMC point (0: skip); errors after 1/4, 1/2 and all blocks
    dsmc_size: tuple = (1000, 2000)  # N grains, N0 tracers of the rerun
    time_shipped: bool = True  # time higher_order.d0_orders(N) with its default rule, N = 3..n_max
    batch: int = 200_000  # points of the generated-module timing
    out: Path = field(default_factory=lambda: ROOT / "docs")


# ----------------------------------------------------------------------------- N-th order
def lean_rule(N: int, n_rad: int = 48) -> dict:
    return dict(n_herm=2 * N, n_cos=N + 2, n_rad=n_rad)


def solve_orders(R, *, mu, tau0, **_):
    """D0*[1..N] from the leading blocks of R, and the sign of each leading minor det R_n."""
    signs = [np.linalg.slogdet(R[:n, :n])[0] for n in range(1, R.shape[0] + 1)]
    return higher_order.d0_from_matrix(R, mu=mu, tau0=tau0), np.array(signs)


def orders(N, st, n_rad=48):
    return solve_orders(higher_order.tracer_matrix(N, **st, **lean_rule(N, n_rad)), **st)


def state_of(p: dict, g: dict, i) -> dict:
    return dict(mu=p["mu"], omega=p["omega"], alpha0=p["alpha0"], tau0=float(g["tau0"][i]),
                theta=float(g["theta"][i]), gamma0=float(g["gamma0"][i]), chi0=float(chi0_of(p["phi"], p["omega"])))


# ----------------------------------------------------------------------------- points
def campaign_records():
    return json.loads((ROOT / "docs" / "dsmc" / "campaign.json").read_text())


def check_records():
    return json.loads((ROOT / "docs" / "dsmc" / "checks.json").read_text())


def points(cfg: Config) -> list[dict]:
    pts = []
    if cfg.paper:
        for r in campaign_records():
            case = "fig9-12" if r["tag"] == "fig9-12" else "control"
            pts.append(dict(case=case, label=r["tag"], **{k: float(r[k]) for k in PARAMS},
                            dsmc=(r["D0"], r["D0_err"], r["wall_s"], r["n_blocks"], r["N"], r["N0"])))
        for mu, om in FIG1_4["systems"]:
            for a in FIG1_4["alpha"]:
                pts.append(dict(case="fig1-4", label=f"mu={mu:g}, omega={om:g}", mu=mu, omega=om, alpha=a, alpha0=a,
                                phi=FIG1_4["phi"], tex=FIG1_4["tex"]))
    if cfg.mass_scan:
        for s in MASS_SCAN:
            for mu in s["mus"]:
                pts.append(dict(case="mass-scan", label=f"alpha0={s['alpha0']:g}", mu=mu,
                                **{k: s[k] for k in PARAMS if k != "mu"}))
    if cfg.box:
        b = sample_box(cfg.box, cfg.seed)
        for i in range(cfg.box):
            pts.append(dict(case="box", label=f"box #{i}", idx=i, **{k: float(b[k][i]) for k in PARAMS}))
    return pts


# ----------------------------------------------------------------------------- analysis
def tail_factor(vals: np.ndarray) -> float:
    """K = (exact - D0[N]) / (D0[N] - D0[N-1]) of the Lorentz gas: the remaining error of the
    highest order in units of its last step, where the exact answer is known and the series
    converges most slowly."""
    exact = LORENTZ_EXACT * vals[0]
    return float((exact - vals[-1]) / (vals[-1] - vals[-2]))


def convergence(vals, quad, K):
    """Reference D0*[N_MAX] and its relative uncertainty K max(|s_N|, |s_(N-1)|) + quadrature, with
    s_n = D0*[n]/D0*[n-1] - 1: the larger of the last two steps, because the step sizes need not
    decrease monotonically (at some points odd and even orders converge at different rates)."""
    ref = vals[-1]
    step = vals[-1] / vals[-2] - 1
    prev = vals[-2] / vals[-3] - 1 if len(vals) >= 3 else np.nan
    quad_rel = abs(quad[-1] / ref)
    unc = K * np.nanmax([abs(step), abs(prev)]) + quad_rel
    return dict(ref=ref, step=step, prev_step=prev, quad_rel=quad_rel, ref_unc=unc, not_converged=bool(unc > CONV_TOL))


def flags_of(*, value, det_ok, rel, ref_unc, not_converged, z=None) -> list[str]:
    f = []
    if not det_ok:
        f.append("det_nonpositive")
    if not value > 0:
        f.append("D0_nonpositive")
    if not_converged:
        f.append("ref_not_converged")
    if rel is not None and np.isfinite(rel):
        if abs(rel) > ERR_LEVELS[0]:
            f.append("err_gt_1pct")
        if abs(rel) > ERR_LEVELS[1]:
            f.append("err_gt_0.1pct")
        if abs(rel) < 3 * ref_unc and rel != 0:
            f.append("err_unresolved")
    if z is not None and np.isfinite(z):
        if abs(z) > 2:
            f.append("dsmc_z_gt2")
        if abs(z) > 3:
            f.append("dsmc_z_gt3")
    return f


def chi2_sf(x: float, k: int) -> float:
    import mpmath as mp

    return float(mp.gammainc(k / 2, x / 2, mp.inf, regularized=True))


# ----------------------------------------------------------------------------- timings
def time_generated(n: int, seed: int) -> dict:
    b = sample_box(n, seed + 1)
    ts = []
    for _ in range(3):
        t = time.perf_counter()
        sonine_gen.evaluate(**b)
        ts.append(time.perf_counter() - t)
    p = {k: float(v[0]) for k, v in b.items()}
    one = []
    for _ in range(50):
        t = time.perf_counter()
        sonine_gen.evaluate(**p)
        one.append(time.perf_counter() - t)
    return dict(batch=min(ts) / n, scalar=float(np.median(one)), n=n)


def time_shipped(n_max: int, p: dict) -> dict:
    """higher_order.d0_orders(N) with its default rule at a point not seen before, N =
    3..n_max (the first call of each N includes the one-time exact Fokker-Planck moments of
    that order, cached per N afterwards); and the lean path of this script at the same point.
    Also the largest difference of the two."""
    g = sonine_gen.evaluate(**p)
    st = state_of(p, {k: np.atleast_1d(v) for k, v in g.items()}, 0)
    shipped, lean, diff = {}, {}, 0.0
    for N in tqdm(range(3, n_max + 1), desc="timing higher_order", unit="order"):
        t = time.perf_counter()
        v = higher_order.d0_orders(N, **st)
        shipped[N] = time.perf_counter() - t
        t = time.perf_counter()
        w, _ = orders(N, st)
        lean[N] = time.perf_counter() - t
        diff = max(diff, float(np.max(np.abs(w / v - 1))))
    return dict(shipped=shipped, lean=lean, max_rel_diff=diff, point=p)


def dsmc_run_length(cfg: Config, records) -> dict | None:
    """One DSMC point rerun with blocks timed: D0* and its standard error after k blocks."""
    if not cfg.dsmc_blocks:
        return None
    p = dsmc.Params(**DSMC_POINT)
    c = dsmc.Config(n_grains=cfg.dsmc_size[0], n_tracers=cfg.dsmc_size[1], n_blocks=cfg.dsmc_blocks, seed=700)
    t0 = time.perf_counter()
    sim = dsmc.Simulation(p, c)
    sim.burn_in()
    burn = time.perf_counter() - t0
    nb = dsmc._block_steps(sim)
    blocks, walls = [], []
    for _ in tqdm(range(c.n_blocks), desc="dsmc rerun", unit="block"):
        blocks.append(sim.block(nb))
        walls.append(time.perf_counter() - t0)
    ks = sorted({max(2, c.n_blocks // 4), max(2, c.n_blocks // 2), c.n_blocks})
    rows = []
    for k in ks:
        s = dsmc.summarize(p, c, blocks[:k])
        rows.append(dict(n_blocks=k, wall_s=walls[k - 1], D0=s["D0"], D0_err=s["D0_err"]))
    # anchor: the campaign's own runs at this point (checks.json, dt = 0.02), err ~ 1/sqrt(N0 n_blocks)
    anchor = next((r for r in records if r["tag"] == "dt = 0.02"), None)
    return dict(params=DSMC_POINT, N=c.n_grains, N0=c.n_tracers, burn_in_s=burn, steps_per_block=nb, rows=rows,
                anchor=anchor)


# ----------------------------------------------------------------------------- main computation
def compute(cfg: Config) -> dict:
    pts = points(cfg)
    N = cfg.n_max
    if pts:
        arr = {k: np.array([p[k] for p in pts]) for k in PARAMS}
        gen = sonine_gen.evaluate(**arr)
    else:
        gen = {}
    lor_vals, lor_signs = orders(N, LORENTZ)
    lor_quad = lor_vals - orders(N, LORENTZ, n_rad=40)[0]
    K = tail_factor(lor_vals)
    results, pending = [], []
    for i, p in enumerate(tqdm(pts, desc=f"D0*[1..{N}]", unit="point")):
        st = state_of(p, gen, i)
        t = time.perf_counter()
        vals, signs = orders(N, st)
        t_lean = time.perf_counter() - t
        checked = p["case"] != "box" or p["idx"] % cfg.quad_every == 0
        quad = vals - orders(N, st, n_rad=40)[0] if checked else None
        pending.append((i, vals, signs, quad, t_lean, st))
    checked_rel = [np.max(np.abs(q / v)) for _, v, _, q, _, _ in pending if q is not None]
    quad_bar = max(checked_rel, default=0.0)  # used where the rule was not refined
    for (i, vals, signs, quad, t_lean, st), p in zip(pending, pts):
        quad_checked = quad is not None
        if not quad_checked:
            quad = quad_bar * np.abs(vals)
        conv = convergence(vals, quad, K)
        ratio_u = (float(gen["gamma0"][i]) - float(gen["gamma"][i])) / float(gen["tau0"][i])
        du_scale = (float(gen["gamma0"][i]) + float(gen["gamma"][i])) / float(gen["tau0"][i])
        du_dev = max(abs(float(gen[f"DU_{k}"][i]) - ratio_u * float(gen[f"D0_{k}"][i])) / (du_scale * float(gen[f"D0_{k}"][i]))
                     for k in (1, 2))
        nu1, g0 = float(gen["nu1"][i]), float(gen["gamma0"][i])
        results.append(dict(p, vals=vals, signs=signs, quad=quad, quad_checked=quad_checked, t_lean=t_lean, **conv,
                            D0_1=float(gen["D0_1"][i]), D0_2=float(gen["D0_2"][i]), det0_2=float(gen["det0_2"][i]),
                            ho_vs_gen=max(abs(vals[0] / float(gen["D0_1"][i]) - 1), abs(vals[1] / float(gen["D0_2"][i]) - 1)),
                            du_dev=du_dev, coll_frac=nu1 / (nu1 + g0)))
    lor_conv = convergence(lor_vals, lor_quad, K)
    lorentz = dict(case="lorentz", label="elastic Lorentz gas, no bath", mu=LORENTZ["mu"], omega=1.0, alpha=1.0,
                   alpha0=1.0, phi=float("nan"), tex=float("nan"), vals=lor_vals, signs=lor_signs, quad=lor_quad,
                   **lor_conv, exact=LORENTZ_EXACT * lor_vals[0], K=K)
    timing = dict(generated=time_generated(cfg.batch, cfg.seed))
    if cfg.time_shipped:
        timing["nth"] = time_shipped(N, dict(DSMC_POINT, alpha0=0.65))  # 0.65: not a point of the sweep
    rerun = dsmc_run_length(cfg, check_records())
    return dict(cfg=cfg, results=results, lorentz=lorentz, K=K, timing=timing, rerun=rerun, quad_bar=quad_bar,
                n_quad_checked=len(checked_rel), validation=validate(cfg, K))


def validate(cfg: Config, K: float) -> list[dict]:
    """D0*[N_MAX] and its estimated uncertainty against D0*[validate_n] (and, for the Lorentz gas,
    the exact value): is the criterion conservative?"""
    if not cfg.validate_n:
        return []
    out = []
    jobs = [(p, None) for p in VALIDATE] + [(None, LORENTZ)]
    for p, st in tqdm(jobs, desc=f"D0*[{cfg.validate_n}] checks", unit="point"):
        if st is None:
            g = sonine_gen.evaluate(**p)
            st = state_of(p, {k: np.atleast_1d(v) for k, v in g.items()}, 0)
        vals, _ = orders(cfg.validate_n, st)
        quad = vals - orders(cfg.validate_n, st, n_rad=40)[0]
        head = vals[:cfg.n_max]
        conv = convergence(head, quad[:cfg.n_max], K)
        exact = LORENTZ_EXACT * vals[0] if p is None else None
        out.append(dict(params=p or dict(mu=LORENTZ["mu"], omega=1.0, alpha0=1.0, lorentz=True), vals=vals,
                        est=conv["ref_unc"], actual_hi=abs(head[-1] / vals[-1] - 1),
                        actual_exact=abs(head[-1] / exact - 1) if exact else None,
                        hi_unc=convergence(vals, quad, K)["ref_unc"], quad_hi=abs(quad[-1] / vals[-1])))
    return out


# ----------------------------------------------------------------------------- outputs
CSV_COLUMNS = [
    ("case", "point set: fig9-12, control (the DSMC campaign's controls), fig1-4, mass-scan, box, lorentz, "
             "dsmc-check (campaign.json's dt/N checks), dsmc-run-length (the rerun of this script)"),
    ("point", "label of the point within its set"),
    ("mu", "m0/m"), ("omega", "sigma0/sigma"), ("alpha", "alpha"), ("alpha0", "alpha0"), ("phi", "phi"),
    ("tex", "T_ex*"),
    ("method", "sonine1, sonine2 (generated module D0_1, D0_2), sonineN (higher_order, order in column N), dsmc"),
    ("N", "Sonine order (1 for sonine1, 2 for sonine2, 3..N_MAX for sonineN; empty for dsmc)"),
    ("D0", "D0* of the method (dsmc: the Einstein estimate of the campaign)"),
    ("D0_err", "theory: quadrature error bar of D0*[N] (absolute; at box points not refined, the largest relative "
               "bar of the refined points); dsmc: one standard error over blocks"),
    ("D0_ref", "reference: the converged Sonine value D0*[N_MAX] (lorentz: the exact 32/(9 pi) D0*[1])"),
    ("ref_kind", "what D0_ref is"),
    ("ref_unc", "relative uncertainty of D0_ref: K max(|s_N_MAX|, |s_N_MAX-1|) + quadrature, s_n = D0*[n]/D0*[n-1] - 1, "
                "K from the Lorentz gas"),
    ("rel_err_vs_ref", "D0/D0_ref - 1 (0 by definition for N = N_MAX)"),
    ("y_rel_err", "the value to plot as the relative error of D0*: |rel_err_vs_ref|, or ref_unc for N = N_MAX "
                  "(an estimate of its own truncation error); dsmc: D0_err/D0 (statistical)"),
    ("D0_dsmc", "DSMC D0* at this point (campaign), else empty"),
    ("D0_dsmc_err", "its standard error"),
    ("z_dsmc", "(D0 - D0_dsmc)/D0_dsmc_err (theory rows); dsmc rows: (D0_ref - D0)/D0_err"),
    ("rel_err_vs_dsmc", "D0/D0_dsmc - 1"),
    ("cost_s_per_point", "wall seconds per evaluated point, one core: sonine1/2 generated module on a large batch "
                         "(both from one call); sonineN higher_order.d0_orders(N) default rule at a new point; "
                         "dsmc the run's wall_s"),
    ("cost_s_per_point_lean", "sonineN: the lean rule of this script (same values); else = cost_s_per_point"),
    ("flags", "semicolon-separated: det_nonpositive (det0_2 <= 0, or a leading minor det R_n <= 0), "
              "D0_nonpositive, ref_not_converged (ref_unc > 1e-4), err_gt_1pct, err_gt_0.1pct (|rel_err_vs_ref| "
              "above 1e-2, 1e-3), err_unresolved (|rel_err_vs_ref| < 3 ref_unc: only a bound), dsmc_z_gt2, "
              "dsmc_z_gt3 (|z_dsmc| above 2, 3)"),
]


def _fmt(x):
    if x is None or (isinstance(x, float) and not np.isfinite(x)):
        return ""
    if isinstance(x, (float, np.floating)):
        return f"{float(x):.10g}"
    return str(x)


def method_rows(res: dict) -> list[dict]:
    """CSV rows of the theory methods at one point (and the DSMC row, at campaign points)."""
    out = []
    tim = res["_timing"]
    Nmax = len(res["vals"])
    is_lor = res["case"] == "lorentz"
    ref = res["exact"] if is_lor else res["ref"]
    unc = abs(ref / res["ref"] - 1) if is_lor else res["ref_unc"]
    ref_kind = "exact 32/(9 pi) D0*[1]" if is_lor else f"sonine{Nmax}"
    ds = res.get("dsmc")
    base = {k: res[k] for k in PARAMS}
    gen_cost = tim["generated"]["batch"]
    for N in range(1, Nmax + 1):
        if N <= 2:
            method = f"sonine{N}"
            value = res["vals"][N - 1] if is_lor else res[f"D0_{N}"]
            det_ok = (res["det0_2"] > 0 and res["signs"][1] > 0) if (N == 2 and not is_lor) else bool(np.all(res["signs"][:N] > 0))
            err = abs(res["quad"][N - 1])
            cost = cost_lean = gen_cost
        else:
            method = "sonineN"
            value = res["vals"][N - 1]
            det_ok = bool(np.all(res["signs"][:N] > 0))
            err = abs(res["quad"][N - 1])
            cost = tim.get("nth", {}).get("shipped", {}).get(N, float("nan"))
            cost_lean = tim.get("nth", {}).get("lean", {}).get(N, float("nan"))
        rel = value / ref - 1
        z = rel_d = None
        if ds:
            z = (value - ds[0]) / ds[1]
            rel_d = value / ds[0] - 1
        y = abs(rel) if (N < Nmax or is_lor) else unc
        out.append(dict(case=res["case"], point=res["label"], **base, method=method, N=N, D0=value, D0_err=err,
                        D0_ref=ref, ref_kind=ref_kind, ref_unc=unc, rel_err_vs_ref=rel, y_rel_err=y,
                        D0_dsmc=ds[0] if ds else None, D0_dsmc_err=ds[1] if ds else None, z_dsmc=z,
                        rel_err_vs_dsmc=rel_d, cost_s_per_point=cost, cost_s_per_point_lean=cost_lean,
                        flags=";".join(flags_of(value=value, det_ok=det_ok, rel=rel if N < Nmax or is_lor else None,
                                                ref_unc=unc, not_converged=res["not_converged"], z=z))))
    if ds:
        z = (ref - ds[0]) / ds[1]
        out.append(dict(case=res["case"], point=res["label"], **base, method="dsmc", N=None, D0=ds[0], D0_err=ds[1],
                        D0_ref=ref, ref_kind=ref_kind, ref_unc=unc, rel_err_vs_ref=ds[0] / ref - 1,
                        y_rel_err=ds[1] / ds[0], D0_dsmc=ds[0], D0_dsmc_err=ds[1], z_dsmc=z, rel_err_vs_dsmc=0.0,
                        cost_s_per_point=ds[2], cost_s_per_point_lean=ds[2],
                        flags=";".join(flags_of(value=ds[0], det_ok=True, rel=None, ref_unc=unc,
                                                not_converged=res["not_converged"], z=z))))
    return out


def dsmc_extra_rows(data) -> list[dict]:
    """Rows of DSMC runs away from the campaign proper: campaign.json's dt/N checks and the rerun."""
    rows = []
    th = sonine_gen.evaluate(**DSMC_POINT)
    st = state_of(DSMC_POINT, {k: np.atleast_1d(v) for k, v in th.items()}, 0)
    vals, _ = orders(data["cfg"].n_max, st)
    ref = vals[-1]
    recs = [(r["tag"], r["D0"], r["D0_err"], r["wall_s"], "dsmc-check") for r in check_records()] if data["cfg"].paper else []
    if data["rerun"]:
        rr = data["rerun"]
        recs += [(f"N={rr['N']}, N0={rr['N0']}, {r['n_blocks']} blocks", r["D0"], r["D0_err"], r["wall_s"],
                  "dsmc-run-length") for r in rr["rows"]]
    for tag, d0, err, wall, case in recs:
        rows.append(dict(case=case, point=tag, **DSMC_POINT, method="dsmc", N=None, D0=d0, D0_err=err, D0_ref=ref,
                         ref_kind=f"sonine{len(vals)}", ref_unc=None, rel_err_vs_ref=d0 / ref - 1, y_rel_err=err / d0,
                         D0_dsmc=d0, D0_dsmc_err=err, z_dsmc=(ref - d0) / err, rel_err_vs_dsmc=0.0,
                         cost_s_per_point=wall, cost_s_per_point_lean=wall,
                         flags=";".join(flags_of(value=d0, det_ok=True, rel=None, ref_unc=0.0, not_converged=False,
                                                 z=(ref - d0) / err))))
    return rows


def write_csv(rows, path: Path):
    with open(path, "w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow([c for c, _ in CSV_COLUMNS])
        for r in rows:
            w.writerow([_fmt(r.get(c)) for c, _ in CSV_COLUMNS])


def _e(x, digits=1):
    return f"{x:+.{digits}e}" if np.isfinite(x) else "–"


def summarize(data) -> dict:
    """Per method and point set: max |error|, counts above 1 % / 0.1 %, DSMC z statistics."""
    res = data["results"]
    Nmax = data["cfg"].n_max
    sets = {"paper (fig9-12, controls, fig1-4)": [r for r in res if r["case"] in ("fig9-12", "control", "fig1-4")],
            "box": [r for r in res if r["case"] == "box"],
            "mass-scan": [r for r in res if r["case"] == "mass-scan"]}
    summ = {}
    for name, rs in sets.items():
        if not rs:
            continue
        for N in range(1, Nmax):
            e = np.array([(r[f"D0_{N}"] if N <= 2 else r["vals"][N - 1]) / r["ref"] - 1 for r in rs])
            summ[(name, N)] = dict(n=len(rs), max=float(np.max(np.abs(e))), where=rs[int(np.argmax(np.abs(e)))],
                                   gt1=int(np.sum(np.abs(e) > 1e-2)), gt01=int(np.sum(np.abs(e) > 1e-3)))
    camp = [r for r in res if r.get("dsmc")]
    zs = {}
    for N in range(1, Nmax + 1):
        if not camp:
            break
        z = np.array([((r[f"D0_{N}"] if N <= 2 else r["vals"][N - 1]) - r["dsmc"][0]) / r["dsmc"][1] for r in camp])
        chi2 = float(np.sum(z**2))
        zs[N] = dict(z=z, chi2=chi2, dof=len(z), p=chi2_sf(chi2, len(z)), max=float(np.max(np.abs(z))),
                     gt2=int(np.sum(np.abs(z) > 2)), gt3=int(np.sum(np.abs(z) > 3)), mean=float(np.mean(z)))
    return dict(sets=sets, summ=summ, zs=zs, camp=camp)


def region_lines(rs, N, name="box") -> list[str]:
    """Where the N-th (1 or 2) Sonine error exceeds 1 % and 0.1 %: parameter ranges of those points."""
    lines = []
    e = np.array([abs(r[f"D0_{N}"] / r["ref"] - 1) for r in rs])
    for lev in ERR_LEVELS:
        sel = [r for r, x in zip(rs, e) if x > lev]
        if not sel:
            lines.append(f"* D0*[{N}]: error above {lev:.1%} at none of the {len(rs)} {name} points.")
            continue
        rng = ", ".join(f"{k} ∈ [{min(r[k] for r in sel):.3g}, {max(r[k] for r in sel):.3g}]"
                        for k in ("mu", "omega", "alpha0", "phi", "tex", "coll_frac"))
        lines.append(f"* D0*[{N}]: error above {lev:.1%} at {len(sel)} of {len(rs)} {name} points ({len(sel) / len(rs):.0%}); "
                     f"they have {rng}.")
    return lines


def bin_table(rs) -> list[str]:
    """max |error| of D0*[1], D0*[2] over box points binned by mass ratio and collision fraction."""
    mu_edges = [1e-2, 1e-1, 1, 10, 100]
    cf_edges = [0, 0.1, 0.5, 0.9, 1.0]
    lines = ["| m0/m \\ ν1*/(ν1*+γ0*) | " + " | ".join(f"[{a:g}, {b:g})" for a, b in zip(cf_edges, cf_edges[1:])) + " |",
             "|---|" + "---|" * (len(cf_edges) - 1)]
    for lo, hi in zip(mu_edges, mu_edges[1:]):
        cells = []
        for clo, chi in zip(cf_edges, cf_edges[1:]):
            sel = [r for r in rs if lo <= r["mu"] < hi and clo <= r["coll_frac"] < chi]
            if not sel:
                cells.append("–")
                continue
            e1 = max(abs(r["D0_1"] / r["ref"] - 1) for r in sel)
            e2 = max(abs(r["D0_2"] / r["ref"] - 1) for r in sel)
            cells.append(f"{e1:.1e} / {e2:.1e} ({len(sel)})")
        lines.append(f"| [{lo:g}, {hi:g}) | " + " | ".join(cells) + " |")
    return lines


def point_table(rs, with_dsmc: bool) -> list[str]:
    head = "| set | μ | ω | α | α0 | φ | T_ex* | D0*[N_MAX] | [1]/ref−1 | [2]/ref−1 | [4]/ref−1 | last step | ref unc |"
    if with_dsmc:
        head += " z[1] | z[2] | z[N_MAX] |"
    head += " flags of [2] |"
    lines = [head, "|" + "---|" * (head.count("|") - 1)]
    for r in rs:
        v = r["vals"]
        row = (f"| {r['case']} | {r['mu']:.4g} | {r['omega']:.4g} | {r['alpha']:.3g} | {r['alpha0']:.3g} | {r['phi']:.3g} "
               f"| {r['tex']:.3g} | {v[-1]:.6g} | {_e(r['D0_1'] / r['ref'] - 1)} | {_e(r['D0_2'] / r['ref'] - 1)} "
               f"| {_e(v[3] / r['ref'] - 1) if len(v) > 4 else '–'} | {_e(r['step'])} | {r['ref_unc']:.1e} |")
        if with_dsmc:
            ds = r["dsmc"]
            row += " " + " | ".join(f"{(x - ds[0]) / ds[1]:+.1f}" for x in (r["D0_1"], r["D0_2"], v[-1])) + " |"
        fl = flags_of(value=r["D0_2"], det_ok=r["det0_2"] > 0, rel=r["D0_2"] / r["ref"] - 1, ref_unc=r["ref_unc"],
                      not_converged=r["not_converged"])
        row += f" {', '.join(fl) or '–'} |"
        lines.append(row)
    return lines


def write_md(data, rows, path: Path):
    cfg, res, lor, tim = data["cfg"], data["results"], data["lorentz"], data["timing"]
    Nmax, K = cfg.n_max, data["K"]
    S = summarize(data)
    box = S["sets"]["box"]
    L = ["# Where the methods fail: Sonine orders and DSMC for D0*", "",
         "Generated by `make reliability` (reports/sonine_reliability.py); do not edit.  Deterministic "
         f"(box seed {cfg.seed}, DSMC seed 700) except the wall times.  d = 3.  Data, one row per method × point: "
         "[`sonine_reliability.csv`](sonine_reliability.csv) (columns at the end).", "",
         "## Methods and measures", "",
         "* **sonine1, sonine2**: D0*[1], D0*[2] of the generated module (`sonine_gen.evaluate`, keys `D0_1`, `D0_2`, "
         "denominator `det0_2`).",
         f"* **sonineN**: D0*[N], N = 3..{Nmax}, of `sonine_gen.runtime.higher_order` (collision matrix by product quadrature; "
         "all orders ≤ N from the leading blocks of one N × N system).  Computed here with a lean rule (n_herm = 2N, "
         "n_cos = N + 2, exact; n_rad = 48) and the Fokker–Planck matrices of `higher_order.tracer_matrix`; quadrature error "
         "bar: the change n_rad = 48 → 40 (an over-estimate of the 48-node error), measured at "
         f"{data['n_quad_checked']} points (every paper and scan point, every {cfg.quad_every}th box point; largest "
         f"relative bar {data['quad_bar']:.1e}, used at the other box points).",
         f"* **reference**: the converged value D0*[{Nmax}].  Its uncertainty is K max(|s_{Nmax}|, |s_{Nmax - 1}|), "
         "s_n = D0*[n]/D0*[n−1] − 1, "
         f"+ the quadrature bar, with K = {K:.2f} = (exact − D0*[{Nmax}])/(D0*[{Nmax}] − D0*[{Nmax - 1}]) measured on "
         "the elastic Lorentz gas without bath (exact D0/D0[1] = 32/(9π)), the slowest-converging case known (an "
         "algebraic tail; a geometric series with ratio q has K = q/(1 − q), below 1 for q < 1/2, so K is conservative "
         "elsewhere).",
         f"* **not converged** (`ref_not_converged`): reference uncertainty > {CONV_TOL:g}, i.e. the larger of the "
         f"last two steps > {CONV_TOL / K:.1e} (the larger of two because step sizes need not fall monotonically: "
         "at some points odd and even orders converge at different rates).  1e-4 is what classifying errors at the "
         "0.1 % level needs with a "
         "10× margin.  An error smaller than 3× the reference uncertainty is marked `err_unresolved` (only a bound).",
         "* **determinant sign** (`det_nonpositive`): `det0_2` ≤ 0 (second Sonine) or a leading minor det R_n ≤ 0 "
         "of the N-th order system; `D0_nonpositive`: D0*[N] ≤ 0.",
         "* **DSMC**: z = (theory − DSMC)/err with the campaign's Einstein D0* and its standard error over 20 blocks "
         "(note: `docs/dsmc/campaign.md` prints the opposite sign, (DSMC − [2])/err); |z| > 2, > 3 flagged; χ² = Σz² "
         "over the campaign's 26 points (24 of Figs. 9–12, two controls).",
         "* **D_U***: D_U*[N] = (γ0* − γ*)/τ0 · D0*[N] for every N (same operator, source ∝ the same f0M V), so its "
         "relative truncation error equals that of D0* at every N and every point; DSMC does not measure it.", ""]

    # ---------------------------------------------------------------- summary
    L += ["## Summary", "",
          "Largest |D0*[N]/D0*[ref] − 1| per point set; counts of points above 1 % and 0.1 %.", "",
          "| N | " + " | ".join(f"{name}: max (> 1 %, > 0.1 %)" for name in S["sets"] if S["sets"][name]) + " |",
          "|---|" + "---|" * sum(1 for n in S["sets"] if S["sets"][n])]
    for N in range(1, Nmax):
        cells = []
        for name, rs in S["sets"].items():
            if not rs:
                continue
            s = S["summ"][(name, N)]
            cells.append(f"{s['max']:.2e} ({s['gt1']}, {s['gt01']} of {s['n']})")
        L.append(f"| {N} | " + " | ".join(cells) + " |")
    L.append("")
    for name, rs in S["sets"].items():
        if not rs:
            continue
        for N in (1, 2):
            w = S["summ"][(name, N)]["where"]
            L.append(f"* {name}, worst D0*[{N}]: μ = {w['mu']:.3g}, ω = {w['omega']:.3g}, α = {w['alpha']:.3g}, "
                     f"α0 = {w['alpha0']:.3g}, φ = {w['phi']:.3g}, T_ex* = {w['tex']:.3g} "
                     f"(ν1*/(ν1*+γ0*) = {w['coll_frac']:.2f}; reference uncertainty {w['ref_unc']:.1e}).")
    L.append("")
    for name, rs in S["sets"].items():
        if rs and name != "box":
            L += region_lines(rs, 1, name) + region_lines(rs, 2, name)
    nc = [r for r in res if r["not_converged"]]
    L += ["", f"Reference not converged (uncertainty > {CONV_TOL:g}) at {len(nc)} of {len(res)} points"
          + (": " + "; ".join(f"{r['case']} μ = {r['mu']:.3g}, ω = {r['omega']:.3g}, φ = {r['phi']:.3g}, "
                              f"T_ex* = {r['tex']:.3g} (last steps {r['prev_step']:+.1e}, {r['step']:+.1e})" for r in nc[:12])
             + (" …" if len(nc) > 12 else "") if nc else "") + "."]
    ndet = sum(1 for r in res if r["det0_2"] <= 0 or np.any(r["signs"] <= 0))
    nneg = sum(1 for r in res if min(r["D0_1"], r["D0_2"], *r["vals"]) <= 0)
    L += ["", f"Determinant sign: det0_2 ≤ 0 or a leading minor det R_n ≤ 0 (n ≤ {Nmax}) at {ndet} of {len(res)} "
          f"points; D0*[N] ≤ 0 for some N at {nneg} (the stability scan of `docs/stability.md` found none in 4·10⁵ "
          "box points for N = 1, 2).",
          f"Orders 1, 2 of the N-th order path against the generated closed forms: max relative difference "
          f"{max((r['ho_vs_gen'] for r in res), default=float('nan')):.1e}.  D_U*[k] − (γ0* − γ*)/τ0 D0*[k] of the "
          f"generated module (k = 1, 2), relative to (γ0* + γ*)/τ0 D0*[k]: max "
          f"{max((r['du_dev'] for r in res), default=float('nan')):.1e}.", ""]

    # ---------------------------------------------------------------- DSMC
    if S["zs"]:
        L += [f"## Against DSMC ({len(S['camp'])} campaign points)", "",
              "| method | χ² (dof) | p | mean z | max abs(z) | abs(z) > 2 | abs(z) > 3 |", "|---|---|---|---|---|---|---|"]
        for N, z in S["zs"].items():
            L.append(f"| D0*[{N}] | {z['chi2']:.1f} ({z['dof']}) | {z['p']:.2g} | {z['mean']:+.2f} | {z['max']:.1f} "
                     f"| {z['gt2']} | {z['gt3']} |")
        L += ["", f"Expected for a correct theory and exact error bars: χ² ≈ {len(S['camp'])} ± "
              f"{math.sqrt(2 * len(S['camp'])):.0f}, {len(S['camp']) * 0.0455:.1f} points with |z| > 2, "
              f"{len(S['camp']) * 0.0027:.2f} with |z| > 3.  The DSMC error bars are themselves uncertain by "
              "≈ 1/√(2·19) ≈ 16 % (20 blocks), and DSMC includes what the Sonine solution leaves out (the host's "
              "non-Gaussian a2 ≈ −0.003, finite N and Δt: see docs/dsmc/campaign.md).", ""]
    # ---------------------------------------------------------------- tables of points
    paper = [r for r in res if r["case"] in ("fig9-12", "control")]
    if paper:
        L += ["## DSMC campaign points (Figs. 9–12 and controls)", ""] + point_table(paper, True) + [""]
    f14 = [r for r in res if r["case"] == "fig1-4"]
    if f14:
        L += ["## Figs. 1–4 (φ = 0.1, T_ex* = 0.1, α = α0)", ""] + point_table(f14, False) + [""]
    ms = [r for r in res if r["case"] == "mass-scan"]
    if ms:
        L += ["## Mass-ratio scan: weak bath, dense suspension (slow convergence)", ""] + point_table(ms, False) + [""]
    # ---------------------------------------------------------------- Lorentz
    v = lor["vals"]
    L += ["## Elastic Lorentz gas without bath (μ = 1e-6, α0 = 1, γ0* = 0)", "",
          "D0*[N]/D0*[1] against the exact 32/(9π); the error of the N-th order against the exact value and the "
          "step K·s_N (K fixed here at N = N_MAX).", "",
          "| N | " + " | ".join(str(n) for n in range(1, Nmax + 1)) + " |", "|---|" + "---|" * Nmax,
          "| D0[N]/D0[1] | " + " | ".join(f"{x / v[0]:.5f}" for x in v) + " |",
          "| D0[N]/exact − 1 | " + " | ".join(f"{x / lor['exact'] - 1:+.2e}" for x in v) + " |",
          "| K·(D0[N]/D0[N−1] − 1) | – | " + " | ".join(f"{K * (v[n] / v[n - 1] - 1):.2e}" for n in range(1, Nmax)) + " |",
          "", f"The highest order is {abs(v[-1] / lor['exact'] - 1):.2%} off: `ref_not_converged` fires "
          f"({'yes' if lor['not_converged'] else 'NO'}).", ""]
    if data["validation"]:
        nv = cfg.validate_n
        L += [f"### Is the criterion conservative?  D0*[{Nmax}] against D0*[{nv}]", "",
              f"| point | estimated uncertainty of D0*[{Nmax}] | abs(D0*[{Nmax}]/D0*[{nv}] − 1) | against the exact value "
              f"| estimated uncertainty of D0*[{nv}] | steps s_n, n = 2..{nv} |", "|---|---|---|---|---|---|"]
        for v in data["validation"]:
            pp = v["params"]
            name = ("Lorentz gas, no bath" if pp.get("lorentz") else
                    f"μ = {pp['mu']:g}, ω = {pp['omega']:g}, α = {pp['alpha']:g}, α0 = {pp['alpha0']:g}, φ = {pp['phi']:g}, "
                    f"T_ex* = {pp['tex']:g}")
            steps = v["vals"][1:] / v["vals"][:-1] - 1
            vs_exact = "–" if v["actual_exact"] is None else f"{v['actual_exact']:.1e}"
            L.append(f"| {name} | {v['est']:.1e} | {v['actual_hi']:.1e} | {vs_exact} | {v['hi_unc']:.1e} | "
                     + " ".join(f"{x:+.1e}" for x in steps) + " |")
        L.append("")
    # ---------------------------------------------------------------- box
    if box:
        e1 = np.array([abs(r["D0_1"] / r["ref"] - 1) for r in box])
        e2 = np.array([abs(r["D0_2"] / r["ref"] - 1) for r in box])
        L += [f"## Sampled box ({len(box)} points, `sample_box(n, seed={cfg.seed})`)", "",
              "Box: μ ∈ [0.01, 100] log-uniform, ω ∈ [0.2, 5], α, α0 ∈ [0.3, 1], φ ∈ [1e-4, 0.45], "
              "T_ex* ∈ [1e-3, 100] log-uniform.", "",
              "| quantile of abs(error) | 50 % | 90 % | 99 % | max |", "|---|---|---|---|---|",
              "| D0*[1] | " + " | ".join(f"{np.quantile(e1, q):.1e}" for q in (0.5, 0.9, 0.99, 1.0)) + " |",
              "| D0*[2] | " + " | ".join(f"{np.quantile(e2, q):.1e}" for q in (0.5, 0.9, 0.99, 1.0)) + " |", ""]
        L += region_lines(box, 1) + region_lines(box, 2) + [""]
        L += ["Max abs(error) of D0*[1] / D0*[2] (number of points) by mass ratio and by the collisional share "
              "ν1*/(ν1* + γ0*) of the tracer's first-Sonine velocity relaxation (0: bath only, where the first "
              "Sonine solution is exact):", ""] + bin_table(box) + [""]
        worst = sorted(box, key=lambda r: -abs(r["D0_1"] / r["ref"] - 1))[:8]
        L += ["Worst box points (by D0*[1]):", ""] + point_table(worst, False) + [""]
    # ---------------------------------------------------------------- cost
    g = tim["generated"]
    L += ["## Cost per point (one core, machine shared with other jobs)", "",
          "| method | cost per point | notes |", "|---|---|---|",
          f"| sonine1 + sonine2 (generated) | {g['batch']:.2e} s | batch of {g['n']} points, best of 3; one scalar "
          f"call {g['scalar']:.1e} s (numpy overhead); both orders and all other outputs from one call |"]
    if "nth" in tim:
        nth = tim["nth"]
        for N in sorted(nth["shipped"]):
            L.append(f"| sonine{N} (higher_order) | {nth['shipped'][N]:.2f} s | `d0_orders({N})` default rule at a "
                     f"new point; lean rule of this script {nth['lean'][N]:.3f} s |")
        L.append("")
        L.append(f"Lean path against `higher_order.d0_orders` (default rule) at the timing point, all N ≤ {Nmax}: max "
                 f"relative difference {nth['max_rel_diff']:.1e}.  The difference in cost is the "
                 "default rule's larger node counts (and, in the first call of each N, its one-time exact "
                 "Fokker–Planck moments).")
    camp = S["camp"]
    if camp:
        walls = np.array([r["dsmc"][2] for r in camp])
        rel = np.array([r["dsmc"][1] / r["dsmc"][0] for r in camp])
        L += ["", f"DSMC campaign (N = 2000, N0 = 10000, 20 blocks): wall time per point {np.median(walls):.0f} s median "
              f"({walls.min():.0f}–{walls.max():.0f} s), relative error {np.median(rel):.2%} median "
              f"({rel.min():.2%}–{rel.max():.2%}); wall × (error/D0*)² = {np.median(walls * rel**2):.1e} s median.  "
              "Statistical error ∝ 1/√(N0 × blocks), cost ∝ (N + N0) × blocks "
              "(blocks are 20 velocity relaxation times, nearly independent), so at fixed N, N0 the wall time for a "
              "relative error ε is wall_s × (err/ε)²:", "",
              "| target relative error | 1 % | 0.3 % | 0.1 % | 0.01 % |", "|---|---|---|---|---|",
              "| DSMC wall time per point (median over the campaign) | "
              + " | ".join(f"{np.median(walls * (rel / eps) ** 2):.3g} s" for eps in (1e-2, 3e-3, 1e-3, 1e-4)) + " |", ""]
    if data["rerun"]:
        rr = data["rerun"]
        a = rr["anchor"]
        L += [f"Rerun of one point (μ = 0.5, ω = 0.5, α = 0.9, α0 = 0.7, φ = 0.2, T_ex* = 1; N = {rr['N']}, "
              f"N0 = {rr['N0']}, {rr['steps_per_block']} steps per block, burn-in {rr['burn_in_s']:.1f} s): error "
              "after k blocks, against the prediction from the campaign's run at this point "
              + (f"(N0 = {a['N0']}, {a['n_blocks']} blocks: {a['D0']:.5f} ± {a['D0_err']:.5f}, {a['wall_s']:.0f} s) "
                 "scaled by √(N0 blocks)" if a else "") + ":", "",
              "| blocks | wall s | D0* | error | predicted error | theory D0*[N_MAX] | wall × (error/D0*)² |",
              "|---|---|---|---|---|---|---|"]
        th = [r for r in rows if r["case"] == "dsmc-run-length"]
        for r, t in zip(rr["rows"], th):
            pred = a["D0_err"] * math.sqrt(a["N0"] * a["n_blocks"] / (rr["N0"] * r["n_blocks"])) if a else float("nan")
            L.append(f"| {r['n_blocks']} | {r['wall_s']:.1f} | {r['D0']:.5f} | {r['D0_err']:.5f} | {pred:.5f} "
                     f"| {t['D0_ref']:.5f} | {r['wall_s'] * (r['D0_err'] / r['D0']) ** 2:.1e} s |")
        L.append("")
    # ---------------------------------------------------------------- findings
    L += ["## Findings", ""] + findings(data, S) + [""]
    L += ["## CSV columns (`sonine_reliability.csv`)", "", "| column | meaning |", "|---|---|"]
    L += [f"| `{c}` | {d} |" for c, d in CSV_COLUMNS]
    L.append("")
    path.write_text("\n".join(L))


def findings(data, S) -> list[str]:
    res, Nmax = data["results"], data["cfg"].n_max
    out = []
    for name in S["sets"]:
        if (name, 1) in S["summ"]:
            s1, s2 = S["summ"][(name, 1)], S["summ"][(name, 2)]
            out.append(f"* {name}: first Sonine within {s1['max']:.1e} of the converged value "
                       f"(> 1 % at {s1['gt1']}, > 0.1 % at {s1['gt01']} of {s1['n']}), second Sonine within "
                       f"{s2['max']:.1e} (> 1 % at {s2['gt1']}, > 0.1 % at {s2['gt01']}).")
    if S["zs"]:
        z1, z2, zN = S["zs"][1], S["zs"][2], S["zs"][Nmax]
        out.append(f"* DSMC: χ² = {z1['chi2']:.1f} / {z2['chi2']:.1f} / {zN['chi2']:.1f} for D0*[1] / [2] / [{Nmax}] "
                   f"over {z1['dof']} points (p = {z1['p']:.2g} / {z2['p']:.2g} / {zN['p']:.2g}); |z| > 2 at "
                   f"{z1['gt2']} / {z2['gt2']} / {zN['gt2']}, |z| > 3 at {z1['gt3']} / {z2['gt3']} / {zN['gt3']}."
                   + _zlist(S, 1) + _zlist(S, Nmax))
    nc = [r for r in res if r["not_converged"]]
    if nc:
        out.append(f"* The Sonine series itself is not converged to {CONV_TOL:g} at N = {Nmax} at {len(nc)} points, "
                   f"all with μ ≤ {max(r['mu'] for r in nc):.3g} (and the Lorentz gas: "
                   f"{abs(data['lorentz']['vals'][-1] / data['lorentz']['exact'] - 1):.1%} off at N = {Nmax}).")
    else:
        out.append(f"* The Sonine series is converged to {CONV_TOL:g} at N = {Nmax} at every sampled point "
                   "(the Lorentz gas without bath aside).")
    return out


def _zlist(S, N) -> str:
    camp, z = S["camp"], S["zs"][N]["z"]
    sel = [(r, x) for r, x in zip(camp, z) if abs(x) > 2]
    if not sel:
        return f"  No |z| > 2 for D0*[{N}]."
    return (f"  |z| > 2 for D0*[{N}] at " + "; ".join(
        f"μ = {r['mu']:g}, ω = {r['omega']:.4g}, α0 = {r['alpha0']:g} (z = {x:+.1f}, D0*[{N}]/DSMC − 1 = "
        f"{((r[f'D0_{N}'] if N <= 2 else r['vals'][N - 1]) / r['dsmc'][0] - 1):+.2%})" for r, x in sel) + ".")


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--n-max", type=int, default=8)
    ap.add_argument("--box", type=int, default=100)
    ap.add_argument("--seed", type=int, default=7)
    ap.add_argument("--no-paper", action="store_true")
    ap.add_argument("--no-mass-scan", action="store_true")
    ap.add_argument("--validate-n", type=int, default=12, help="order of the convergence check (0: skip)")
    ap.add_argument("--dsmc-blocks", type=int, default=12, help="blocks of the DSMC rerun (0: skip)")
    ap.add_argument("--no-time-shipped", action="store_true")
    ap.add_argument("--batch", type=int, default=200_000)
    ap.add_argument("--out", type=Path, default=ROOT / "docs")
    a = ap.parse_args(argv)
    cfg = Config(n_max=a.n_max, box=a.box, seed=a.seed, paper=not a.no_paper, mass_scan=not a.no_mass_scan,
                 validate_n=a.validate_n, dsmc_blocks=a.dsmc_blocks, time_shipped=not a.no_time_shipped, batch=a.batch, out=a.out)
    t0 = time.perf_counter()
    data, rows = run(cfg)
    print(f"wrote {cfg.out / 'sonine_reliability.md'} and .csv ({len(rows)} rows) in {time.perf_counter() - t0:.0f} s")
    return 0


def run(cfg: Config):
    """Compute, write the CSV and the markdown into cfg.out; returns (data, rows)."""
    data = compute(cfg)
    rows = []
    for r in data["results"] + [data["lorentz"]]:
        r["_timing"] = data["timing"]
        rows += method_rows(r)
    if cfg.paper or data["rerun"]:
        rows += dsmc_extra_rows(data)
    cfg.out.mkdir(parents=True, exist_ok=True)
    write_csv(rows, cfg.out / "sonine_reliability.csv")
    write_md(data, rows, cfg.out / "sonine_reliability.md")
    return data, rows


if __name__ == "__main__":
    sys.exit(main())
