"""`make figures`: the plotted data (the CSVs next to the figures) recomputed by the evaluators
and compared number by number, so a stale figure fails."""

import csv
from pathlib import Path

import numpy as np

import sonine_gen
from sonine_gen.runtime import segregate as seg
FIG = Path(__file__).resolve().parents[2] / "docs" / "figures"


def _rows(name):
    with open(FIG / f"{name}.csv") as fh:
        return list(csv.DictReader(fh))


def test_figs_1_4_data():
    rows = _rows("fig01-04")
    assert len(rows) == 2 * 51
    p = {k: np.array([float(r[k]) for r in rows]) for k in ("mu", "omega", "alpha")}
    out = sonine_gen.evaluate(mu=p["mu"], omega=p["omega"], alpha=p["alpha"], alpha0=p["alpha"], phi=0.1, tex=0.1)
    for k in ("D0_1", "D0_2", "D_1", "D_2", "DT_1", "DT_2", "DU_1", "DU_2", "relax_ratio", "detT_1"):
        assert np.allclose([float(r[k]) for r in rows], out[k], rtol=1e-13, atol=0), k


def test_figs_9_12_data():
    rows = _rows("fig09-12")
    p = {k: np.array([float(r[k]) for r in rows]) for k in ("mu", "omega", "alpha0")}
    out = sonine_gen.evaluate(**p, alpha=0.9, phi=0.2, tex=1.0)
    for k in ("tau0", "D0_1", "D0_2"):
        assert np.allclose([float(r[k]) for r in rows], out[k], rtol=1e-13, atol=0), k


def test_figs_13_17_points_are_zeros_of_lambda():
    rows = _rows("fig13-17")
    params = {13: (1.0, 0.0), 14: (0.8, 0.0), 15: (1.0, -np.inf), 16: (0.8, -np.inf), 17: (0.7, -1.0)}
    zeros = [r for r in rows if r["kind"] == "zero"]
    assert {int(r["fig"]) for r in zeros} == set(params)
    for ref in ("suspension", "dry"):
        for fig, (alpha, g) in params.items():
            sel = [r for r in zeros if int(r["fig"]) == fig and r["reference"] == ref]
            assert sel, (fig, ref)
            mu, om, phi = (np.array([float(r[k]) for r in sel]) for k in ("mu", "omega", "phi"))
            out = seg.evaluate(mu, om, alpha, alpha, phi, 0.1, reference=ref)
            _, res = seg.combine(out, g, 1)
            ok = (res <= 1e-10) | seg._negligible(out, g, 1)
            assert ok.all(), (fig, ref, res[~ok])


def test_figs_13_17_higher_orders_are_zeros_of_their_order():
    """fig13-17_orders.csv (reports/marginal_orders.py): every order-2 zero of the suspension
    is a zero of Lambda_2, and every fifth zero of the other orders (the dry mixture's from 2)
    one of Lambda_N at its order N (recomputed here)."""
    rows = [r for r in _rows("fig13-17_orders") if r["kind"] == "zero"]
    params = {13: (1.0, 0.0), 14: (0.8, 0.0), 15: (1.0, -np.inf), 16: (0.8, -np.inf), 17: (0.7, -1.0)}
    for ref in ("suspension", "dry"):
        orders = sorted({int(r["order"]) for r in rows if r["reference"] == ref})
        assert orders[:2] == [1, 2] and max(orders) >= 4
        for n in orders[1:]:
            for fig, (alpha, g) in params.items():
                sel = [r for r in rows if int(r["fig"]) == fig and int(r["order"]) == n and r["reference"] == ref]
                sel = sel if (n, ref) == (2, "suspension") else sel[::5]
                assert sel, (fig, ref, n)
                mu, om, phi = (np.array([float(r[k]) for r in sel]) for k in ("mu", "omega", "phi"))
                fast = n == 2 and ref == "suspension"
                out = seg.evaluate(mu, om, alpha, alpha, phi, 0.1, reference=ref, order=None if fast else n)
                _, res = seg.combine(out, g, n)
                ok = (res <= 1e-10) | seg._negligible(out, g, n)
                assert ok.all(), (fig, ref, n, res[~ok])


def test_stability_worst_points_are_what_the_evaluator_gives():
    """The plotted worst points of the stability scan (stability_worst.csv), recomputed."""
    rows = _rows("stability_worst")
    keys = ["mu", "omega", "alpha", "alpha0", "phi", "tex"]
    p = {k: np.array([float(r[k]) for r in rows]) for k in keys}
    out = sonine_gen.evaluate(**p)
    for k in ("D0_1", "D0_2", "det0_2", "detT_1", "detT_2", "DT_1", "DT_2", "relax_ratio"):
        assert np.allclose([float(r[k]) for r in rows], out[k], rtol=1e-13, atol=0), k
    crit = np.array([r["criterion"] for r in rows])
    # each criterion's five points are ordered as the scan ranked them
    for c, key in (("min D0_2", "D0_2"), ("min detT_1", "detT_1")):
        v = out[key][crit == c]
        assert v.size == 5 and np.all(np.diff(v) >= 0), c


def test_stability_scan_counts_recomputed():
    """docs/stability.md's counts of non-positive D0* (400 000 seeded points): a recount on 40 000
    points of the same box must also find none, and the table must say so."""
    from sonine_gen.runtime.sweep import sample_box

    p = sample_box(40_000, 20261213)
    out = sonine_gen.evaluate(**p)
    assert int((out["D0_1"] <= 0).sum()) == 0 and int((out["D0_2"] <= 0).sum()) == 0
    table = {}
    for line in (FIG.parent / "stability.md").read_text().splitlines():
        cells = [c.strip() for c in line.strip("|").split("|")]
        if len(cells) == 2 and cells[0] in ("D0_1 <= 0", "D0_2 <= 0", "points"):
            table[cells[0]] = int(cells[1])
    assert table == {"points": 400_000, "D0_1 <= 0": 0, "D0_2 <= 0": 0}
