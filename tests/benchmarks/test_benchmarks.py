"""The benchmark script must not rot: `make bench` in a tiny configuration (no assertion on
times, only that every contender ran and produced a positive time)."""

from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[2]


def test_bench_evaluate_runs_tiny(capsys):
    from benchmarks import bench_evaluate

    rows = bench_evaluate.main(["--points", "300", "--repeats", "1", "--mp-points", "1"])
    names = [n for n, _ in rows]
    assert names[0] == "generated numpy" and any("cse=True" in n for n in names) and len(rows) == 11
    assert "hand-written numpy (paper)" in names
    assert "compiled C -O3" in names and "compiled C -O3 -march=native" in names
    assert "compiled C -O3, libm pow" in names
    assert all(np.isfinite(t) and t > 0 for _, t in rows)
    assert "x generated" in capsys.readouterr().out
