"""The committed DSMC records of the collision-step check against the theory of the system each
one simulated (docs/dsmc/step_check.json, ``python -m reports.dsmc_step_check``; issue 17, step 7),
the campaign's energy-balance estimators against the Sonine state, and the check of the block
errors over 20 seeds and of the time step (docs/dsmc/balance_{seeds,steps}.json, step 8).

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
from conftest import NONGAUSSIAN_MODEL

pytestmark = pytest.mark.xdist_group(NONGAUSSIAN_MODEL)  # one worker derives it (tests/conftest.py)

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


def test_the_campaigns_energy_balance_meets_the_sonine_state():
    """docs/dsmc/campaign.json (alpha = 0.9, ``make dsmc``; step 8 of docs/non_gaussian_state.md).
    theta from the energy balance (``dsmc.Simulation.balance``, errors 0.05-0.2 of the direct
    estimator's) with the block variance pooled over the 25 runs of the one grain state
    (``reports.nongaussian_balance.grain_pooled_errors``): within 3 sigma of the Sonine state everywhere,
    chi^2/n <= 1.3 (the direct theta's mean offset of 3.6e-4 would be 3 of these errors at every
    point).  tau0 from the tracers' balance (errors 0.26-0.78 of the direct ones) tells the Sonine
    state from the Gaussian one, which the direct tau0 does not (chi^2/n 1.46 and 1.20)."""
    from reports.nongaussian import simulated
    from reports.nongaussian_balance import balance_rows, grain_pooled_errors

    recs = [r for r in json.loads((ROOT / "docs" / "dsmc" / "campaign.json").read_text()) if r["alpha"] < 1]
    assert len(recs) == 25
    pooled = grain_pooled_errors(recs, "theta_balance")
    z = [(r["theta_balance"] - float(simulated(r)["sonine"]["theta"])) / e for r, e in zip(recs, pooled)]
    assert max(map(abs, z)) < 3 and sum(x * x for x in z) / len(z) <= 1.3, z
    assert max(r["theta_balance_err"] / r["theta_err"] for r in recs) < 0.25
    chi = balance_rows(recs)[1]
    assert chi[("sonine", "tau0_balance")] < chi[("gaussian", "tau0_balance")] - 0.5
    assert chi[("sonine", "tau0_balance")] < 1.4


def test_twenty_seeds_scatter_as_their_block_errors_say():
    """docs/dsmc/balance_seeds.json (``python -m reports.dsmc_balance_check``): 20 seeds of one
    campaign point.  For independent Gaussian blocks the run means scatter by their rms block
    error, within 1 +- 3/sqrt(2 * 19) = 0.51-1.49 (3 sigma of a sample sd of 20), and the block
    errors scatter by 1/sqrt(2 * 19) = 0.16 of their rms, whose own sample sd of 20 is known to
    16 %: below 0.24 at 3 sigma (the campaign's balance theta errors, 0.43-1.36, would read
    about 0.24).  The means of the 20 runs, with the error from their scatter, lie within 3 of
    the Sonine state of the simulated system, and D0* within 3 of its 8th Sonine order."""
    from reports.dsmc_balance_check import SEED_KEYS, SEEDS, error_scatter, seed_theory

    recs = json.loads((ROOT / "docs" / "dsmc" / "balance_seeds.json").read_text())
    assert sorted(r["seed"] for r in recs) == list(SEEDS)
    theory = seed_theory(recs[0])
    for key in SEED_KEYS:
        s = error_scatter(recs, key)
        assert abs(s["means"] - 1) < 3 * s["means_expected_sd"], (key, s)
        assert s["spread"] < s["spread_expected"] * (1 + 3 / (2 * 19) ** 0.5), (key, s)
        assert abs(s["mean"] - theory[key][0]) < 3 * s["mean_err"], (key, s, theory[key])


def test_the_balance_estimators_have_no_slope_with_the_time_step():
    """docs/dsmc/balance_steps.json: the check point at dt = 0.01-0.08 tau_c, 48 blocks each.
    The symmetric step's error is O(dt^2), below these errors at dt <= 0.08 (step 7's strong point
    shows none at 0.08), so every balance theta and tau0 lies within 3 sigma of the Sonine state
    of the simulated system and neither has a linear slope in dt beyond 3 of its errors (checks.json's
    12-block tau0 had one of 2.6)."""
    from reports.dsmc_balance_check import STEPS, slope
    from reports.nongaussian import simulated

    recs = json.loads((ROOT / "docs" / "dsmc" / "balance_steps.json").read_text())
    assert sorted(r["dt_tau_c"] for r in recs) == sorted(STEPS)
    for r in recs:
        th = simulated(r)["sonine"]
        for key in ("theta", "tau0"):
            assert abs(r[f"{key}_balance"] - float(th[key])) < 3 * r[f"{key}_balance_err"], (r["dt_tau_c"], key)
    for key in ("theta_balance", "tau0_balance"):
        s, e = slope(recs, key)
        assert abs(s) < 3 * e, (key, s, e)
