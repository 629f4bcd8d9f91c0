"""The committed DSMC records of the normal solution (docs/dsmc/normal_solution{,_inelastic}.json,
``python -m reports.dsmc_normal_solution``; issue 17, step 6) against the derived balances."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from conftest import NONGAUSSIAN_MODEL

pytestmark = pytest.mark.xdist_group(NONGAUSSIAN_MODEL)  # one worker derives it (tests/conftest.py)

ROOT = Path(__file__).resolve().parents[2]


@pytest.mark.parametrize("name", ["elastic", "inelastic"])
def test_the_normal_solutions_slope_meets_the_sonine_balances(name):
    """docs/dsmc/normal_solution{,_inelastic}.json (``python -m reports.dsmc_normal_solution
    --point NAME``): dT0/dT measured by DSMC after kicks of the grains' temperature, against the
    derived balances integrated from the same kicks with the same estimator (recomputed here, not
    read from the record).  The Sonine state lies within 3 sigma at both points, the Gaussian one
    (cumulants frozen at 0) more than 3 sigma away: at the elastic point, where the steady state
    is Maxwellian and only the normal solution's cumulants differ (measured -3.8 sigma), and at
    alpha = alpha0 = 0.5, where the steady state is not (+9.3 sigma)."""
    import numpy as np

    from reports.dsmc_normal_solution import FACTOR, POINTS, slope, theory

    sc = POINTS[name]
    rec = json.loads((ROOT / "docs" / "dsmc" / f"{sc.stem}.json").read_text())
    assert {k: rec[k] for k in ("mu", "omega", "alpha", "alpha0", "phi", "tex")} == vars(sc.point)
    assert tuple(rec["window"]) == sc.window and rec["duration"] == sc.duration
    t = np.array(rec["t"])
    z = {state: (rec["slope"] - slope(theory(sc.point, t, FACTOR, frozen), t, sc.window)) / rec["slope_err"]
         for state, frozen in (("sonine", False), ("gaussian", True))}
    assert abs(z["sonine"]) < 3, z
    # the Gaussian state's slope: above the Sonine one at the elastic point, below it at alpha = 0.5
    assert (z["gaussian"] < -3) if name == "elastic" else (z["gaussian"] > 3), z
