"""The committed DSMC records of the collision-step check against the theory of the system each
one simulated (docs/dsmc/step_check.json, ``python -m reports.dsmc_step_check``; issue 17, step 7).

The grains-first step shows its tracers a host cooled by eps = zeta dt/2; ``nongaussian_mp.solve``
with ``grains_first_step`` is the tracer's steady state in that host.  These records are
independent of that formula (a DSMC), so they test it: the grains-first runs at dt = 0.08 and
0.16 tau_c lie 4 and 9 errors below the symmetric step's theory and within 3 of their own.
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from sonine_gen.simulation import dsmc

ROOT = Path(__file__).resolve().parents[2]
RECORDS = ROOT / "docs" / "dsmc" / "step_check.json"


@pytest.fixture(scope="module")
def records():
    recs = json.loads(RECORDS.read_text())
    assert {(r["dt_tau_c"], r["symmetric_collisions"]) for r in recs} == {
        (dt, s) for dt in (0.08, 0.16) for s in (False, True)}
    return recs


def test_each_step_meets_the_theory_of_its_own_simulated_system(records):
    from reports.nongaussian import simulated

    shift = {}
    for r in records:
        own = float(simulated(r)["sonine"]["tau0"])
        assert abs(r["tau0"] - own) <= 3 * r["tau0_err"]
        if not r["symmetric_collisions"]:  # and the symmetric step's theory would not do for it
            sym = float(simulated({**r, "symmetric_collisions": True})["sonine"]["tau0"])
            assert sym - r["tau0"] > 3.5 * r["tau0_err"]
            shift[r["dt_tau_c"]] = sym - own
    assert shift[0.16] / shift[0.08] == pytest.approx(2.0, rel=0.02)  # first order in dt


def test_the_grains_first_step_lowers_the_tracers_collision_rate_by_eps_w_over_2(records):
    for r in records:
        p = dsmc.Params(**{k: r[k] for k in ("mu", "omega", "alpha", "alpha0", "phi", "tex")})
        st, k = p.state(), p.rates()
        eps = k["gamma"] * (1 / st["theta"] - 1) * r["dt_tau_c"] * k["tau_c"]
        want = 0.0 if r["symmetric_collisions"] else -0.5 * eps / (1 + st["tau0"] / p.mu)
        assert abs(r["nu_g0_excess"] - want) <= 3 * r["nu_g0_excess_err"]
        assert r["nu_g0_excess_err"] < abs(0.5 * eps / (1 + st["tau0"] / p.mu)) / 3
