"""Where the methods themselves fail (issue 7, item 3): the study behind `make reliability`
(reports/sonine_reliability.py writes it to docs/sonine_reliability.{md,csv}).

D0* by the first and second Sonine approximations (generated module, ``D0_1``, ``D0_2``),
by the N-th Sonine approximations N = 3..N_MAX (:mod:`sonine_gen.validation.truncation`) and
by DSMC (the campaign records of ``make dsmc``), each measured against the converged Sonine
series (the highest order N_MAX) and against DSMC, with the cost per point of each method.

Points: (a) the paper's -- the 26 DSMC campaign points (Figs. 9-12 at alpha0 = 0.5 ... 1 and
two controls) and Figs. 1-4 (two systems, alpha = alpha0 = 0.5 ... 1, phi = 0.1, T_ex* =
0.1); (b) a seeded sample of the parameter box (``sonine_gen.runtime.sweep.sample_box``), a
scan in the mass ratio where the bath is weak and the suspension dense (slow convergence),
and the elastic Lorentz gas without bath (mu -> 0), whose exact D0/D0[1] = 32/(9 pi)
calibrates the convergence criterion.

D_U*: its N-th Sonine value is (gamma0* - gamma*)/tau0 D0*[N] for every N (the source of
3.9 is proportional to the same f0M V as that of 3.7, the operator is the same), so its
relative truncation error is that of D0* exactly; checked here on the generated closed
forms at N = 1, 2 (independent derivations) at every point.

Deterministic (seeded) apart from the measured wall times.
"""

from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np
from tqdm import tqdm

import sonine_gen
from sonine_gen.runtime.sweep import sample_box
from sonine_gen.validation import cost, dsmc_stats
from sonine_gen.validation.truncation import (LORENTZ, LORENTZ_EXACT, convergence, flags_of, orders, quadrature_bar,
                                              state_of, tail_factor)

PARAMS = ("mu", "omega", "alpha", "alpha0", "phi", "tex")
FIG1_4 = dict(phi=0.1, tex=0.1, systems=[(4.0, 2.0), (0.5, 0.8)], alpha=[0.5, 0.6, 0.7, 0.8, 0.9, 1.0])
#: weak bath (T_ex* = 100), dense (phi = 0.44), small and inelastic tracer: where the stability scan
#: found the largest D0_2/D0_1 - 1; plus an elastic variant
MASS_SCAN = [dict(omega=0.2, alpha=0.5, alpha0=0.35, phi=0.44, tex=100.0, mus=[1e-3, 1e-2, 3e-2, 0.1, 1.0, 10.0]),
             dict(omega=1.0, alpha=1.0, alpha0=1.0, phi=0.44, tex=100.0, mus=[1e-2, 0.1])]
#: where the criterion is checked against a higher order: slow, odd/even-alternating and monotone cases
VALIDATE = [dict(mu=0.03, omega=0.2, alpha=0.5, alpha0=0.35, phi=0.44, tex=100.0),
            dict(mu=0.1, omega=1.0, alpha=1.0, alpha0=1.0, phi=0.44, tex=100.0),
            dict(mu=0.5, omega=0.5, alpha=0.9, alpha0=1.0, phi=0.2, tex=1.0)]
DSMC_POINT = dict(mu=0.5, omega=0.5, alpha=0.9, alpha0=0.7, phi=0.2, tex=1.0)  # as the campaign's dt/N checks
#: the point sets of the summary
SETS = {"paper (fig9-12, controls, fig1-4)": ("fig9-12", "control", "fig1-4"), "box": ("box",),
        "mass-scan": ("mass-scan",)}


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


def d0_of(r: dict, N: int) -> float:
    """D0*[N] at an analysed point: the generated closed forms for N = 1, 2."""
    return r[f"D0_{N}"] if N <= 2 else r["vals"][N - 1]


# ----------------------------------------------------------------------------- points
def points(cfg: Config, campaign: list[dict]) -> list[dict]:
    """The parameter points of the study; ``campaign``: the records of docs/dsmc/campaign.json."""
    pts = []
    if cfg.paper:
        for r in campaign:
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


# ----------------------------------------------------------------------------- main computation
def compute(cfg: Config, campaign: list[dict], checks: list[dict]) -> dict:
    """Every order at every point, the convergence criterion, timings, the DSMC rerun and the
    check of the criterion; ``checks``: the records of docs/dsmc/checks.json."""
    pts = points(cfg, campaign)
    N = cfg.n_max
    gen = sonine_gen.evaluate(**{k: np.array([p[k] for p in pts]) for k in PARAMS}) if pts else {}
    lor_vals, lor_signs = orders(N, LORENTZ)
    lor_quad = quadrature_bar(N, LORENTZ, lor_vals)
    K = tail_factor(lor_vals)
    pending = []
    for i, p in enumerate(tqdm(pts, desc=f"D0*[1..{N}]", unit="point")):
        st = state_of(p, gen, i)
        t = time.perf_counter()
        vals, signs = orders(N, st)
        t_lean = time.perf_counter() - t
        checked = p["case"] != "box" or p["idx"] % cfg.quad_every == 0
        pending.append((vals, signs, quadrature_bar(N, st, vals) if checked else None, t_lean))
    checked_rel = [np.max(np.abs(q / v)) for v, _, q, _ in pending if q is not None]
    quad_bar = max(checked_rel, default=0.0)  # used where the rule was not refined
    results = [analyse(p, gen, i, K, quad_bar, *pend) for i, (pend, p) in enumerate(zip(pending, pts))]
    lorentz = dict(case="lorentz", label="elastic Lorentz gas, no bath", mu=LORENTZ["mu"], omega=1.0, alpha=1.0,
                   alpha0=1.0, phi=float("nan"), tex=float("nan"), vals=lor_vals, signs=lor_signs, quad=lor_quad,
                   **convergence(lor_vals, lor_quad, K), exact=LORENTZ_EXACT * lor_vals[0], K=K)
    timing = dict(generated=cost.time_generated(cfg.batch, cfg.seed))
    if cfg.time_shipped:
        timing["nth"] = cost.time_shipped(N, dict(DSMC_POINT, alpha0=0.65))  # 0.65: not a point of the sweep
    return dict(cfg=cfg, results=results, lorentz=lorentz, K=K, timing=timing, rerun=rerun(cfg, checks),
                quad_bar=quad_bar, n_quad_checked=len(checked_rel), validation=validate(cfg, K),
                checks=checks if cfg.paper else [])


def analyse(p, gen, i, K, quad_bar, vals, signs, quad, t_lean) -> dict:
    """Point ``p`` (index ``i`` of the generated outputs ``gen``) with its orders ``vals``: the
    convergence criterion, the generated closed forms and the D_U* relation there."""
    quad_checked = quad is not None
    if not quad_checked:
        quad = quad_bar * np.abs(vals)
    g = {k: float(gen[k][i]) for k in ("gamma0", "gamma", "tau0", "nu1", "D0_1", "D0_2", "DU_1", "DU_2", "det0_2")}
    ratio_u = (g["gamma0"] - g["gamma"]) / g["tau0"]
    du_scale = (g["gamma0"] + g["gamma"]) / g["tau0"]
    du_dev = max(abs(g[f"DU_{k}"] - ratio_u * g[f"D0_{k}"]) / (du_scale * g[f"D0_{k}"]) for k in (1, 2))
    return dict(p, vals=vals, signs=signs, quad=quad, quad_checked=quad_checked, t_lean=t_lean,
                **convergence(vals, quad, K), D0_1=g["D0_1"], D0_2=g["D0_2"], det0_2=g["det0_2"],
                ho_vs_gen=max(abs(vals[0] / g["D0_1"] - 1), abs(vals[1] / g["D0_2"] - 1)),
                du_dev=du_dev, coll_frac=g["nu1"] / (g["nu1"] + g["gamma0"]))


def rerun(cfg: Config, checks: list[dict]) -> dict | None:
    """The DSMC rerun of DSMC_POINT with timed blocks, anchored on the campaign's own run
    there (checks.json, dt = 0.02)."""
    if not cfg.dsmc_blocks:
        return None
    rr = dsmc_stats.run_length(DSMC_POINT, n_grains=cfg.dsmc_size[0], n_tracers=cfg.dsmc_size[1],
                               n_blocks=cfg.dsmc_blocks, seed=700)
    return dict(rr, anchor=next((r for r in checks if r["tag"] == "dt = 0.02"), None))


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
        quad = quadrature_bar(cfg.validate_n, st, vals)
        head = vals[:cfg.n_max]
        conv = convergence(head, quad[:cfg.n_max], K)
        exact = LORENTZ_EXACT * vals[0] if p is None else None
        out.append(dict(params=p or dict(mu=LORENTZ["mu"], omega=1.0, alpha0=1.0, lorentz=True), vals=vals,
                        est=conv["ref_unc"], actual_hi=abs(head[-1] / vals[-1] - 1),
                        actual_exact=abs(head[-1] / exact - 1) if exact else None,
                        hi_unc=convergence(vals, quad, K)["ref_unc"], quad_hi=abs(quad[-1] / vals[-1])))
    return out


# ----------------------------------------------------------------------------- records
def method_rows(res: dict, timing: dict) -> list[dict]:
    """One record per theory method at the analysed point ``res`` (and the DSMC one at campaign
    points): value, reference, errors, z against DSMC, cost and flags (the columns of
    docs/sonine_reliability.csv)."""
    Nmax = len(res["vals"])
    is_lor = res["case"] == "lorentz"
    ref = res["exact"] if is_lor else res["ref"]
    unc = abs(ref / res["ref"] - 1) if is_lor else res["ref_unc"]
    common = dict(case=res["case"], point=res["label"], **{k: res[k] for k in PARAMS}, D0_ref=ref,
                  ref_kind="exact 32/(9 pi) D0*[1]" if is_lor else f"sonine{Nmax}", ref_unc=unc)
    ds = res.get("dsmc")
    nth = timing.get("nth", {})
    out = []
    for N in range(1, Nmax + 1):
        value = res["vals"][N - 1] if is_lor or N > 2 else res[f"D0_{N}"]
        if N == 2 and not is_lor:
            det_ok = res["det0_2"] > 0 and res["signs"][1] > 0
        else:
            det_ok = bool(np.all(res["signs"][:N] > 0))
        if N <= 2:
            cost_s = cost_lean = timing["generated"]["batch"]
        else:
            cost_s, cost_lean = nth.get("shipped", {}).get(N, float("nan")), nth.get("lean", {}).get(N, float("nan"))
        rel = value / ref - 1
        z = (value - ds[0]) / ds[1] if ds else None
        scored = N < Nmax or is_lor  # N_MAX is the reference itself
        out.append(dict(common, method=f"sonine{N}" if N <= 2 else "sonineN", N=N, D0=value,
                        D0_err=abs(res["quad"][N - 1]), rel_err_vs_ref=rel, y_rel_err=abs(rel) if scored else unc,
                        D0_dsmc=ds[0] if ds else None, D0_dsmc_err=ds[1] if ds else None, z_dsmc=z,
                        rel_err_vs_dsmc=value / ds[0] - 1 if ds else None, cost_s_per_point=cost_s,
                        cost_s_per_point_lean=cost_lean,
                        flags=";".join(flags_of(value=value, det_ok=det_ok, rel=rel if scored else None,
                                                ref_unc=unc, not_converged=res["not_converged"], z=z))))
    if ds:
        out.append(dsmc_row(common, ds[0], ds[1], ds[2], not_converged=res["not_converged"]))
    return out


def dsmc_row(common: dict, d0, err, wall, not_converged=False) -> dict:
    """The record of one DSMC run against the reference ``common["D0_ref"]``."""
    ref = common["D0_ref"]
    z = (ref - d0) / err
    return dict(common, method="dsmc", N=None, D0=d0, D0_err=err, rel_err_vs_ref=d0 / ref - 1, y_rel_err=err / d0,
                D0_dsmc=d0, D0_dsmc_err=err, z_dsmc=z, rel_err_vs_dsmc=0.0, cost_s_per_point=wall,
                cost_s_per_point_lean=wall,
                flags=";".join(flags_of(value=d0, det_ok=True, rel=None, ref_unc=common["ref_unc"] or 0.0,
                                        not_converged=not_converged, z=z)))


def dsmc_extra_rows(data) -> list[dict]:
    """Records of DSMC runs away from the campaign proper: checks.json's dt/N checks and the rerun."""
    th = sonine_gen.evaluate(**DSMC_POINT)
    st = state_of(DSMC_POINT, {k: np.atleast_1d(v) for k, v in th.items()}, 0)
    vals, _ = orders(data["cfg"].n_max, st)
    recs = [(r["tag"], r["D0"], r["D0_err"], r["wall_s"], "dsmc-check") for r in data["checks"]]
    if data["rerun"]:
        rr = data["rerun"]
        recs += [(f"N={rr['N']}, N0={rr['N0']}, {r['n_blocks']} blocks", r["D0"], r["D0_err"], r["wall_s"],
                  "dsmc-run-length") for r in rr["rows"]]
    return [dsmc_row(dict(case=case, point=tag, **DSMC_POINT, D0_ref=vals[-1], ref_kind=f"sonine{len(vals)}",
                          ref_unc=None), d0, err, wall)
            for tag, d0, err, wall, case in recs]


def records(data) -> list[dict]:
    """Every record of the study (the rows of docs/sonine_reliability.csv)."""
    rows = []
    for r in data["results"] + [data["lorentz"]]:
        rows += method_rows(r, data["timing"])
    if data["cfg"].paper or data["rerun"]:
        rows += dsmc_extra_rows(data)
    return rows


# ----------------------------------------------------------------------------- summaries
def rel_errors(rs, N) -> np.ndarray:
    """D0*[N]/D0*[N_MAX] - 1 at the analysed points ``rs``."""
    return np.array([d0_of(r, N) / r["ref"] - 1 for r in rs])


def summarize(data) -> dict:
    """Per method and point set: max |error|, counts above 1 % / 0.1 %; z statistics against DSMC."""
    res = data["results"]
    Nmax = data["cfg"].n_max
    sets = {name: [r for r in res if r["case"] in cases] for name, cases in SETS.items()}
    summ = {}
    for name, rs in sets.items():
        for N in range(1, Nmax) if rs else ():
            e = np.abs(rel_errors(rs, N))
            summ[(name, N)] = dict(n=len(rs), max=float(np.max(e)), where=rs[int(np.argmax(e))],
                                   gt1=int(np.sum(e > 1e-2)), gt01=int(np.sum(e > 1e-3)))
    camp = [r for r in res if r.get("dsmc")]
    zs = {N: dsmc_stats.z_stats([d0_of(r, N) for r in camp], [r["dsmc"][0] for r in camp],
                                [r["dsmc"][1] for r in camp]) for N in range(1, Nmax + 1)} if camp else {}
    return dict(sets=sets, summ=summ, zs=zs, camp=camp)


def consistency(res) -> dict:
    """Counts of points with a non-positive determinant or D0*, and the largest differences of
    the N-th order path from the closed forms and from the D_U* relation."""
    return dict(n_det=sum(1 for r in res if r["det0_2"] <= 0 or np.any(r["signs"] <= 0)),
                n_neg=sum(1 for r in res if min(r["D0_1"], r["D0_2"], *r["vals"]) <= 0),
                ho_vs_gen=max((r["ho_vs_gen"] for r in res), default=float("nan")),
                du_dev=max((r["du_dev"] for r in res), default=float("nan")))


def above(rs, N, level, keys=("mu", "omega", "alpha0", "phi", "tex", "coll_frac")):
    """The points where |D0*[N]/ref - 1| > ``level`` and the range (min, max) of each of ``keys``
    over them."""
    sel = [r for r, x in zip(rs, np.abs(rel_errors(rs, N))) if x > level]
    return sel, {k: (min(r[k] for r in sel), max(r[k] for r in sel)) for k in keys} if sel else {}


MU_EDGES = (1e-2, 1e-1, 1, 10, 100)
CF_EDGES = (0, 0.1, 0.5, 0.9, 1.0)


def binned_errors(rs, mu_edges=MU_EDGES, cf_edges=CF_EDGES):
    """max |error| of D0*[1], D0*[2] over points binned by mass ratio (rows) and collision
    fraction nu1*/(nu1* + gamma0*) (columns): cells (e1, e2, count), None where empty."""
    grid = []
    for lo, hi in zip(mu_edges, mu_edges[1:]):
        cells = []
        for clo, chi in zip(cf_edges, cf_edges[1:]):
            sel = [r for r in rs if lo <= r["mu"] < hi and clo <= r["coll_frac"] < chi]
            cells.append((max(abs(r["D0_1"] / r["ref"] - 1) for r in sel),
                          max(abs(r["D0_2"] / r["ref"] - 1) for r in sel), len(sel)) if sel else None)
        grid.append(cells)
    return grid
