"""Figs. 13-17 beyond the second Sonine approximation: the marginal curves Lambda[N] = 0
(8.4) of the suspension and of the dry mixture at orders 1, 2 and N_CONV, their poles, and
how far the paper's BNE/RBNE boundaries move with the order.

The suspension's first and second orders are traced on the whole plane (``marginal_curve``,
generated scenes); order N_CONV is continued from the second (``continue_curve``: a few N-th
order evaluations per point of the curve), and a thinned copy of it once more to N_CHECK,
which bounds what is left.  The dry mixture's second order is searched per point on a
coarser grid, then continued to N_CONV.  Written by `make convergence` into docs/figures/fig13-17_orders.csv
(read back by `make figures`, which draws the curves) and the section of docs/convergence.md
returned by :func:`section`.
"""

from __future__ import annotations

import csv
from pathlib import Path

import numpy as np
from tqdm import tqdm

from reports.markdown import table, write_csv
from reports.paper_figures import MU_RANGE, OMEGA, PHASE, PHASE_TEX
from sonine_gen.runtime.segregate import MarginalCurve, continue_curve, marginal_curve

CSV = Path(__file__).resolve().parents[1] / "docs" / "figures" / "fig13-17_orders.csv"
#: the order drawn as converged: on the planes Lambda[4] is within 1e-4 of Lambda[6]
#: (the check column of the section measures it at every N_CONV zero)
N_CONV = 4
N_CHECK = 6
HEADER = ["fig", "phi", "reference", "order", "kind", "branch", "omega", "mu", "residual", "valid", "cause"]


def panels():
    """(fig, phi, alpha, g) of every curve of Figs. 13-17."""
    return [(fig, phi, alpha, g) for fig, (alpha, phis, g) in PHASE.items() for phi in phis]


def compute() -> dict:
    """{(fig, phi): {(reference, order): MarginalCurve}}: orders 1, 2, N_CONV and N_CHECK of
    the suspension, 1, 2 and N_CONV of the dry mixture; written to CSV."""
    curves = {}
    for fig, phi, alpha, g in tqdm(panels(), desc="marginal curves at order N", unit="curve"):
        kw = dict(alpha=alpha, alpha0=alpha, phi=phi, g=g, mu_range=MU_RANGE)
        c = {("suspension", n): marginal_curve(OMEGA, order=n, tex=PHASE_TEX, **kw) for n in (1, 2)}
        c["suspension", N_CONV] = continue_curve(_thin(c["suspension", 2], OMEGA[::2]), N_CONV)
        c["suspension", N_CHECK] = continue_curve(_thin(c["suspension", N_CONV], OMEGA[::6], poles=False), N_CHECK)
        # dry: the first order is generated; the second searched per point (coarser), then continued
        c["dry", 1] = marginal_curve(OMEGA, reference="dry", **kw)
        c["dry", 2] = marginal_curve(OMEGA[::2], reference="dry", order=2, n_mu=60, iterations=44, **kw)
        c["dry", N_CONV] = continue_curve(_thin(c["dry", 2], OMEGA[::2]), N_CONV)
        curves[(fig, phi)] = c
    rows = []
    for (fig, phi), c in curves.items():
        for (ref, n), cur in c.items():
            rows += [[fig, phi, ref, n, "zero", int(b), o, m, r, int(v), ""] for b, o, m, r, v in cur.zeros]
            rows += [[fig, phi, ref, n, "pole", "", o, m, "", "", cause] for o, m, cause in cur.poles]
    write_csv(CSV, HEADER, rows, fmt=lambda x: f"{x:.17g}" if isinstance(x, float) else x)
    return curves


def _thin(curve: MarginalCurve, omega, poles: bool = True) -> MarginalCurve:
    """The valid zeros of ``curve`` (where Lambda is meaningful: the stretches that count;
    all zeros where none is valid) on the sigma0/sigma values ``omega`` only, with its D^T* poles there next to a valid
    zero (the poles deep in the invalid regions do not bound any curve; resonance poles
    are kept) or without poles."""
    keep = np.isin(curve.zeros[:, 1], omega)
    if (curve.zeros[keep, 4] > 0).any():  # else (Fig. 16: every zero in doubt) all of them
        keep &= curve.zeros[:, 4] > 0
    near = {o for o in curve.zeros[keep, 1]}
    kept = [p for p in curve.poles if p[0] in set(omega) and (p[2] == "resonance" or p[0] in near)] if poles else []
    return MarginalCurve(curve.zeros[keep], kept, curve.params, curve.unconfirmed)


def load() -> dict:
    """The curves of :func:`compute` from the CSV (computed first if it is missing)."""
    if not CSV.exists():
        return compute()
    zeros: dict = {}
    poles: dict = {}
    with open(CSV) as fh:
        for r in csv.DictReader(fh):
            key = (int(r["fig"]), float(r["phi"]), r["reference"], int(r["order"]))
            zeros.setdefault(key, [])
            poles.setdefault(key, [])
            if r["kind"] == "zero":
                zeros[key].append([float(r[k]) for k in ("branch", "omega", "mu", "residual", "valid")])
            else:
                poles[key].append((float(r["omega"]), float(r["mu"]), r["cause"]))
    out: dict = {}
    for fig, phi, ref, n in zeros:
        alpha, _, g = PHASE[fig]
        params = dict(alpha=alpha, alpha0=alpha, phi=phi, tex=PHASE_TEX if ref == "suspension" else None, g=g,
                      order=n, reference=ref)
        z = np.array(zeros[(fig, phi, ref, n)]).reshape(-1, 5)
        out.setdefault((fig, phi), {})[ref, n] = MarginalCurve(z, poles[(fig, phi, ref, n)], params)
    return out


def shifts(ref: MarginalCurve, other: MarginalCurve, valid: bool = True):
    """For every valid zero of ``ref`` (every zero with ``valid`` False): (omega, mu,
    mu_other/mu - 1) with mu_other the nearest zero of ``other`` at the same sigma0/sigma (in
    ln m0/m; NaN when ``other`` has none)."""
    out = []
    for _, o, m, _, v in ref.zeros:
        if valid and not v:
            continue
        cand = other.zeros[other.zeros[:, 1] == o, 2]
        near = cand[np.argmin(np.abs(np.log(cand / m)))] if len(cand) else np.nan
        out.append((o, m, near / m - 1))
    return np.array(out).reshape(-1, 3)


def _worst(s):
    """'max |shift| (at sigma0/sigma, m0/m)' of a :func:`shifts` array."""
    if not len(s) or np.all(np.isnan(s[:, 2])):
        return "—"
    k = int(np.nanargmax(np.abs(s[:, 2])))
    return f"{100 * abs(s[k, 2]):.2g} % ({s[k, 0]:.2f}, {s[k, 1]:.3g})"


def _row(c: dict, ref: str, check: bool):
    """(cells of the shift table, lost, [2] shifts, check shifts) for one panel and reference."""
    conv = c[ref, N_CONV]
    valid = bool((conv.zeros[:, 4] > 0).any())
    s1, s2 = shifts(conv, c[ref, 1], valid), shifts(conv, c[ref, 2], valid)
    sc = shifts(c[ref, N_CHECK], conv, valid) if check else np.zeros((0, 3))
    lost = int(np.sum(np.isnan(s1[:, 2]) | (np.abs(np.log1p(np.nan_to_num(s1[:, 2], nan=1e9))) > 1)))
    median = f"{100 * np.nanmedian(np.abs(s1[:, 2])):.2g} %" if len(s1) else "—"
    cells = [f"{len(s1)}" if valid else f"0 ({len(s1)} in doubt)", _worst(s1), median, str(lost), _worst(s2)]
    return cells + ([_worst(sc)] if check else []), lost, s2, sc


def _finite_max(*arrays) -> float:
    vals = [abs(x) for a in arrays for x in a[:, 2] if np.isfinite(x)]
    return max(vals, default=0.0)


def section(curves: dict) -> list[str]:
    """The markdown section of docs/convergence.md."""
    rows, dry_rows, s2s, scs, dry2s, lost_at = [], [], [], [], [], []
    for fig, phi, alpha, g in panels():
        c = curves[(fig, phi)]
        head = [str(fig), f"{alpha:g}", f"{phi:g}", {0.0: "0", -np.inf: "-inf"}.get(g, f"{g:g}")]
        cells, lost, s2, sc = _row(c, "suspension", True)
        rows.append(head + cells)
        s2s.append(s2)
        scs.append(sc)
        if lost:
            lost_at.append(f"Fig. {fig} (φ = {phi:g})")
        cells, _, s2, _ = _row(c, "dry", False)
        dry_rows.append(head + cells)
        dry2s.append(s2)
    columns = ["Fig.", "α = α0", "φ", "g*", f"valid zeros [{N_CONV}]", "[1]: max shift (σ0/σ, m0/m)", "[1]: median",
               "lost", "[2]: max shift"]
    return [
        f"## Figs. 13-17: where the BNE/RBNE boundaries move at order {N_CONV}",
        "",
        "Generated by `make convergence` (reports/marginal_orders.py; curves in",
        "docs/figures/fig13-17_orders.csv, drawn by `make figures`).  The suspension's marginal curves",
        f"Λ[k] = 0 at k = 1 (the paper's), 2 and {N_CONV}; orders 1 and 2 are traced on the whole plane, order",
        f"{N_CONV} is continued from the valid zeros of order 2 (`segregate.continue_curve`, on every second σ0/σ",
        f"of the figure) and, on every sixth, once more to order {N_CHECK}.  For each valid zero of Λ[{N_CONV}] (`validity`",
        f"holds), the shift is m0/m of the nearest zero of the other order at the same σ0/σ over m0/m of",
        f"Λ[{N_CONV}] = 0, minus 1 (where no zero is valid, as in Fig. 16, over all zeros).  'lost': zeros of",
        f"Λ[{N_CONV}] with no zero of Λ[1] within a factor e in m0/m.  The last column bounds what order {N_CONV}",
        f"leaves: the shift of Λ[{N_CHECK}] = 0.",
        "",
        *table(columns + [f"[{N_CHECK}] against [{N_CONV}]"], rows),
        "",
        f"Reading: the second Sonine's boundaries are converged at the figures' scale (within"
        f" {100 * _finite_max(*s2s):.2g} % of order {N_CONV} in m0/m; order {N_CHECK} moves order {N_CONV} by at most"
        f" {100 * _finite_max(*scs):.2g} %).  The paper's first Sonine boundaries are off by a few per cent in m0/m",
        "(the medians above), up to the maxima listed"
        + (f"; in {', '.join(lost_at)} a stretch of the converged curve has no first-order counterpart." if lost_at
           else "."),
        "For α = α0 = 1 and |g*| → ∞ (Fig. 15) the boundary is D0* + D* = 0, and D*/D0* is a state factor",
        "independent of the order (elastic, Φ = 0: the ∇n source of the D* equation is that of D0* times it;",
        "`tests/runtime/test_segregation_orders.py`), so every order gives the same curve.",
        "",
        "### The dashed curves: the dry mixture (no gas phase) at order 4",
        "",
        f"The same for the dry reference (homogeneous cooling state, docs/dry_reference.md): Λ[1] = 0 generated on",
        "the whole plane, Λ[2] = 0 searched per point on every second σ0/σ (60 m0/m per line), Λ[4] = 0",
        "continued from its valid zeros.  The dry rule at orders ≥ 2 has an independent check only for",
        "α = 1 (it equals the suspension at vanishing drag); for α < 1 these curves rest on the derivation",
        "alone (docs/dry_reference.md).",
        "",
        *table(columns, dry_rows),
        "",
        f"Reading: the dry boundaries move much more than the suspension's: the second order is within"
        f" {100 * _finite_max(*dry2s):.2g} % of order {N_CONV}, and the first order (the paper's dashed curves) is off",
        "by the shifts listed -- the dry host's a* enters from the second order (docs/dry_reference.md).",
        "",
    ]


def main() -> int:
    np.seterr(divide="ignore", invalid="ignore")  # the tracers step onto poles (inf there)
    for line in section(compute()):
        print(line)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
