"""`make figures`: the committed figures exist and their data (CSV next to them) are what
the evaluators give now (so a stale figure fails)."""

import csv
from pathlib import Path

import numpy as np
import pytest

import sonine_gen
from sonine_gen.runtime import segregate as seg
FIG = Path(__file__).resolve().parents[2] / "docs" / "figures"
NAMES = ["fig01_D0", "fig02_D", "fig03_DT", "fig04_DU", "fig09_tau0", "fig10_tau0", "fig11_D0", "fig12_D0",
         "fig13_phase", "fig14_phase", "fig15_phase", "fig16_phase", "fig17_phase", "stability_map"]


def _rows(name):
    with open(FIG / f"{name}.csv") as fh:
        return list(csv.DictReader(fh))


@pytest.mark.parametrize("name", NAMES)
def test_figure_files_exist(name):
    for suffix in (".png", ".pdf"):
        assert (FIG / f"{name}{suffix}").stat().st_size > 5000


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


def test_stability_table():
    text = (FIG.parent / "stability.md").read_text()
    assert "| D0_2 <= 0 | 0 |" in text and "| D0_1 <= 0 | 0 |" in text
