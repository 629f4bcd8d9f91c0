"""`make reliability`: where the methods themselves fail (issue 7, item 3).

The study -- D0* by the first, second and N-th Sonine approximations and by DSMC, against
the converged Sonine series and against DSMC, with the cost per point of each method -- is
:mod:`sonine_gen.validation.reliability` (truncation errors and the convergence criterion in
:mod:`sonine_gen.validation.truncation`, z and chi^2 against DSMC in
:mod:`sonine_gen.validation.dsmc_stats`, timings in :mod:`sonine_gen.validation.cost`).  This
script reads the DSMC campaign (docs/dsmc/campaign.json, checks.json) and writes
docs/sonine_reliability.csv and, by ``reports.reliability_md``, docs/sonine_reliability.md
(``--out`` elsewhere).
Deterministic (seeded) apart from the measured wall times.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

import numpy as np

from reports.markdown import write_csv
from reports.reliability_md import write_md
from sonine_gen.validation import reliability as RL

ROOT = Path(__file__).resolve().parents[1]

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


# ----------------------------------------------------------------------------- entry point
def run(cfg: RL.Config, out: Path = ROOT / "docs"):
    """Compute, write the CSV and the markdown into ``out``; returns (data, rows)."""
    dsmc_dir = ROOT / "docs" / "dsmc"
    campaign = json.loads((dsmc_dir / "campaign.json").read_text())
    checks = json.loads((dsmc_dir / "checks.json").read_text())
    data = RL.compute(cfg, campaign, checks)
    rows = RL.records(data)
    out.mkdir(parents=True, exist_ok=True)
    write_csv(out / "sonine_reliability.csv", [c for c, _ in CSV_COLUMNS],
              ([r.get(c) for c, _ in CSV_COLUMNS] for r in rows), fmt=_fmt)
    write_md(data, rows, out / "sonine_reliability.md", CSV_COLUMNS)
    return data, rows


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
    cfg = RL.Config(n_max=a.n_max, box=a.box, seed=a.seed, paper=not a.no_paper, mass_scan=not a.no_mass_scan,
                    validate_n=a.validate_n, dsmc_blocks=a.dsmc_blocks, time_shipped=not a.no_time_shipped,
                    batch=a.batch)
    t0 = time.perf_counter()
    data, rows = run(cfg, a.out)
    print(f"wrote {a.out / 'sonine_reliability.md'} and .csv ({len(rows)} rows) in {time.perf_counter() - t0:.0f} s")
    return 0


if __name__ == "__main__":
    sys.exit(main())
