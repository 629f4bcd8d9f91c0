"""`make reliability` (reports/sonine_reliability.py) in a tiny configuration: the paper's
points and the mass-ratio scan at N_MAX = 6, four box points, no DSMC rerun, no timing of the
shipped N-th order path (about 15 s).

Checks: the lean N-th order path equals higher_order.d0_orders and, at N = 1, 2, the
generated closed forms; D_U*[N] = (gamma0* - gamma*)/tau0 D0*[N]; the Lorentz gas
approaches 32/(9 pi) monotonically and is flagged as not converged; the flags fire at
the slow point built for them and not at a fast one; z against DSMC has the sign of the
brief and the first Sonine fits the campaign worse than the second; the CSV is complete.
"""

import csv
import json
import math

import numpy as np
import pytest


import sonine_gen
from _model import ROOT
from reports import sonine_reliability as R
from sonine_gen.runtime import higher_order as H
from sonine_gen.validation import reliability as RL
from sonine_gen.validation import truncation as T
N_MAX = 6


@pytest.fixture(scope="module")
def run(tmp_path_factory):
    out = tmp_path_factory.mktemp("reliability")
    cfg = RL.Config(n_max=N_MAX, box=4, dsmc_blocks=0, time_shipped=False, batch=2000, validate_n=0)
    data, rows = R.run(cfg, out)
    with open(out / "sonine_reliability.csv") as fh:
        table = list(csv.DictReader(fh))
    return data, rows, table, out


def _find(data, **p):
    for r in data["results"]:
        if all(abs(r[k] - v) <= 1e-12 * abs(v) for k, v in p.items()):
            return r
    raise KeyError(p)


def test_lean_path_equals_higher_order():
    p = dict(mu=0.5, omega=0.5, alpha=0.9, alpha0=0.7, phi=0.2, tex=1.0)
    g = sonine_gen.evaluate(**p)
    st = T.state_of(p, {k: np.atleast_1d(v) for k, v in g.items()}, 0)
    lean, signs = T.orders(5, st)
    shipped = H.d0_orders(5, **st)
    assert np.max(np.abs(lean / shipped - 1)) < 1e-12
    assert np.all(signs > 0)


def test_orders_one_two_are_the_generated_closed_forms(run):
    data = run[0]
    assert max(r["ho_vs_gen"] for r in data["results"]) < 1e-11


def test_du_relation(run):
    data = run[0]
    # generated closed forms at N = 1, 2 (independent derivations of 4.9 and b20)
    assert max(r["du_dev"] for r in data["results"]) < 1e-12
    # N >= 3: sonine_gen.evaluate(order=N) against the relation applied to this script's D0*[3]
    p = dict(mu=4.0, omega=2.0, alpha=0.8, alpha0=0.8, phi=0.1, tex=0.1)
    out = sonine_gen.evaluate(**p, order=3)
    r = _find(data, **p)
    ratio = (float(out["gamma0"]) - float(out["gamma"])) / float(out["tau0"])
    assert float(out["DU_3"]) == pytest.approx(ratio * r["vals"][2], rel=1e-11)


def test_lorentz_limit_monotone_towards_32_over_9pi(run):
    lor = run[0]["lorentz"]
    ratio = lor["vals"] / lor["vals"][0]
    exact = 32 / (9 * math.pi)
    assert ratio[1] == pytest.approx(13 / 12, rel=1e-5)
    assert np.all(np.diff(ratio) > 0) and np.all(ratio < exact)
    assert np.all(np.diff(exact - ratio) < 0)
    # K measured there, and the criterion fires where convergence is known to be slow
    assert 1.5 < run[0]["K"] < 5
    assert lor["not_converged"]
    lor_rows = [r for r in run[2] if r["case"] == "lorentz"]
    assert all("ref_not_converged" in r["flags"] for r in lor_rows)
    assert float(lor_rows[-1]["rel_err_vs_ref"]) < -1e-3  # N_MAX itself is off the exact value


def test_flags_fire_where_constructed(run):
    data, _, table, _ = run
    slow = _find(data, mu=0.03, omega=0.2, alpha0=0.35)  # weak bath, dense, light tracer
    fast = _find(data, mu=8.0, omega=2.0, alpha0=0.7)  # Figs. 9-12: converged to 1e-15
    assert slow["not_converged"] and not fast["not_converged"]
    s1 = next(r for r in table if r["case"] == "mass-scan" and float(r["mu"]) == 0.03 and r["method"] == "sonine1")
    assert {"ref_not_converged", "err_gt_1pct", "err_gt_0.1pct"} <= set(s1["flags"].split(";"))
    f2 = next(r for r in table if r["case"] == "fig9-12" and float(r["mu"]) == 8 and float(r["alpha0"]) == 0.7
              and r["method"] == "sonine2")
    assert f2["flags"] == ""
    assert T.flags_of(value=-1.0, det_ok=False, rel=0.02, ref_unc=0.0, not_converged=False, z=3.5) == [
        "det_nonpositive", "D0_nonpositive", "err_gt_1pct", "err_gt_0.1pct", "dsmc_z_gt2", "dsmc_z_gt3"]


def test_convergence_uses_the_larger_of_the_last_two_steps():
    K = 3.0
    # odd/even alternation: the last step tiny, the one before it large
    v = np.array([1.0, 1.01, 1.0101, 1.0101 * (1 + 5e-5), 1.0101 * (1 + 5e-5) * (1 + 1e-9)])
    c = T.convergence(v, np.zeros_like(v), K)
    assert c["not_converged"] and c["ref_unc"] == pytest.approx(K * 5e-5, rel=1e-3)
    w = np.array([1.0, 1.001, 1.001 * (1 + 1e-7), 1.001 * (1 + 1e-7) * (1 + 1e-9)])
    assert not T.convergence(w, np.zeros_like(w), K)["not_converged"]


def test_dsmc_z_sign_and_chi2(run):
    data, _, table, _ = run
    camp = json.loads((ROOT / "docs" / "dsmc" / "campaign.json").read_text())
    rec = camp[0]
    row = next(r for r in table if r["method"] == "sonine2" and r["case"] == "fig9-12"
               and float(r["mu"]) == rec["mu"] and float(r["alpha0"]) == rec["alpha0"])
    g = sonine_gen.evaluate(**{k: rec[k] for k in RL.PARAMS})
    assert float(row["z_dsmc"]) == pytest.approx((float(g["D0_2"]) - rec["D0"]) / rec["D0_err"], rel=1e-8)
    zs = RL.summarize(data)["zs"]
    assert len(zs[1]["z"]) == 26
    assert zs[1]["chi2"] > zs[2]["chi2"]  # the first Sonine error of the light tracers is visible to DSMC
    assert zs[2]["p"] > 0.01  # the second Sonine is consistent with the campaign


def test_csv_complete(run):
    _, rows, table, out = run
    assert [c for c, _ in R.CSV_COLUMNS] == list(table[0])
    assert len(table) == len(rows)
    methods = {r["method"] for r in table}
    assert methods == {"sonine1", "sonine2", "sonineN", "dsmc"}
    for r in table:
        assert float(r["y_rel_err"]) >= 0
        if r["method"] == "sonineN":
            assert 3 <= int(r["N"]) <= N_MAX
        if r["method"] in ("sonine1", "sonine2", "dsmc"):
            assert float(r["cost_s_per_point"]) > 0
    n_points = len(run[0]["results"]) + 1  # + the Lorentz gas
    assert sum(r["method"] != "dsmc" for r in table) == n_points * N_MAX
    md = (out / "sonine_reliability.md").read_text()
    assert "do not edit" in md and all(f"`{c}`" in md for c, _ in R.CSV_COLUMNS)
