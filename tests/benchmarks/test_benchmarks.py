"""The benchmark script must not rot: `make bench` in a tiny configuration runs every contender
(times are measured by `make bench`, never asserted)."""

import csv
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]


def test_bench_evaluate_runs_tiny(tmp_path):
    from benchmarks import bench_evaluate

    rows = bench_evaluate.main(["--points", "300", "--repeats", "1", "--mp-points", "2", "--csv", str(tmp_path / "s.csv")])
    names = [n for n, _ in rows]
    assert names[0] == "generated numpy" and any("cse=True" in n for n in names) and len(rows) == 13
    assert "hand-written numpy (paper)" in names and "Sonine steady state (a2, a2_0)" in names
    assert "compiled C -O3" in names and "compiled C -O3 -march=native" in names
    assert "compiled C -O3, libm pow" in names
    # the recorded float64 errors against 50 digits: generated and compiled at rounding level,
    # the hand-written transcription within its 1e-10 agreement (tests/benchmarks/test_handwritten.py)
    with open(tmp_path / "s.csv") as fh:
        err = {r["method"]: float(r["err_worst"]) for r in csv.DictReader(fh)}
    assert err["generated numpy"] < 1e-13 and err["compiled C -O3"] < 1e-13
    assert err["hand-written numpy (paper)"] < 1e-9


def test_bench_orders_runs_tiny(tmp_path, monkeypatch):
    """Every contender of the N-th order benchmark runs and is written; the phase diagram is
    timed (at order 6 it is a real marginal_curve search: its zeros are checked elsewhere)."""
    from benchmarks import bench_orders

    monkeypatch.setattr(bench_orders, "ORDERS", (3,))
    monkeypatch.setattr(bench_orders.d0_orders_d3, "N_ORDERS", 3)  # time the compiled scene at the order run
    rows = bench_orders.main(["--points", "200", "--repeats", "1", "--quad-points", "1", "--csv", str(tmp_path / "o.csv")])
    assert [name for _, name, _, _ in rows] == ["evaluate(order=N), all orders", "evaluate(order=N, scene='lambda')",
                                                "all orders, method='compiled'", "scene='lambda', method='compiled'",
                                                "D0*-only scene (d0_orders_d3)", "D0*-only scene, compiled C",
                                                "quadrature path (per point)"]
    with open(tmp_path / "o.csv") as fh:
        recorded = list(csv.DictReader(fh))
    assert len(recorded) == 9 and all(r["method"].startswith("phase diagram") for r in recorded[-2:])
    assert all(float(r["cost_s_per_point"]) > 0 for r in recorded)


def test_bracket_sums_bench_runs_small(tmp_path):
    """The bracket-sum comparison at order 3: every mass ratio, all three representations within
    1e-12 there (the loss of the raw sums starts at higher orders), the cost and the CSV."""
    from benchmarks import bracket_sums

    rows = bracket_sums.main(["--order", "3", "--csv", str(tmp_path / "b.csv")])
    assert [r[0] for r in rows] == [float(m) for m in bracket_sums.MASS_RATIOS]
    assert all(max(r[1:]) < 1e-12 for r in rows)
    with open(tmp_path / "b.csv") as fh:
        assert len(list(csv.reader(fh))) == len(rows) + 2
