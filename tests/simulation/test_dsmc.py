"""DSMC of the homogeneous steady state (sonine_gen.simulation.dsmc): controls with exact answers, the
collision frequencies, one inelastic point against the Maxwellian theory, reproducibility,
checkpoints, dask ensembles and the CLI.  Small runs (seconds each); the validation
campaign is `make dsmc` (docs/dsmc/)."""

import json
import math

import numpy as np
import pytest

import sonine_gen
from sonine_gen import cli
from sonine_gen.simulation import dsmc, relaxation
from conftest import NONGAUSSIAN_MODEL

SMALL = dict(n_grains=1000, n_tracers=1000)


def _within(x, err, want, k=3.0):
    return abs(x - want) <= k * err


@pytest.fixture(scope="module")
def elastic():
    """alpha = alpha0 = 1: the Maxwellian at T_ex is exact, theta = tau0 = 1."""
    return dsmc.run(dsmc.Params(2.0, 1.5, 1.0, 1.0, 0.2, 1.0), dsmc.Config(**SMALL, n_blocks=16, block=10.0, seed=3),
                    progress=False)


@pytest.fixture(scope="module")
def equivalent():
    """Mechanically equivalent tracers: tau0 = 1 and D0* = the grains' self-diffusion."""
    return dsmc.run(dsmc.Params(1.0, 1.0, 0.8, 0.8, 0.2, 1.0), dsmc.Config(**SMALL, n_blocks=10, seed=4),
                    progress=False)


def test_elastic_control(elastic):
    r = elastic
    assert _within(r["theta"], r["theta_err"], 1.0) and _within(r["tau0"], r["tau0_err"], 1.0)
    # the test has teeth: 3 sigma is below 1 % (the error is 1.8e-3 to 2.9e-3 over six seeds each
    # with the drift removed and kept)
    assert r["theta_err"] < 3e-3 and r["tau0_err"] < 3e-3
    # Gaussian velocities: kurtosis excess 0 within errors
    assert _within(r["a2"], r["a2_err"], 0.0) and _within(r["a2_0"], r["a2_0_err"], 0.0)
    assert r["a2_err"] < 3e-3


def test_equivalent_control(equivalent):
    r = equivalent
    assert _within(r["tau0"], r["tau0_err"], 1.0)
    err = math.hypot(r["D0_err"], r["D_self_grains_err"])
    assert _within(r["D0"], err, r["D_self_grains"]) and err < 0.05 * r["D0"]


@pytest.mark.parametrize("pair", ["gg", "g0"])
def test_collision_frequency_is_the_enskog_value(elastic, equivalent, pair):
    """Measured collisions per particle and time against n chi pi sigma-bar^2 <|g|> with
    <|g|> over random pairs of the same run (grain pairs: times (N-1)/N, the number of
    partners a simulated grain has)."""
    for r in (elastic, equivalent):
        want = r[f"nu_{pair}_enskog"] * ((r["N"] - 1) / r["N"] if pair == "gg" else 1.0)
        err = math.hypot(r[f"nu_{pair}_err"], r[f"nu_{pair}_enskog_err"])
        assert _within(r[f"nu_{pair}"], err, want) and err < 0.01 * want


def test_inelastic_point_against_the_steady_state_theory():
    """mu = 8, omega = 2, alpha = 0.9, alpha0 = 0.7, phi = 0.2, T_ex* = 1 (the CLI example,
    Figs. 9-12): theta and tau0 of the Maxwellian theory (2.18, 2.29) within 0.5 %."""
    p = dsmc.Params(8.0, 2.0, 0.9, 0.7, 0.2, 1.0)
    r = dsmc.run(p, dsmc.Config(**SMALL, n_blocks=10, seed=5), progress=False)
    th = sonine_gen.evaluate(**vars(p))
    assert r["theta_err"] < 2e-3 and r["tau0_err"] < 2.5e-3
    assert abs(r["theta"] / th["theta"] - 1) < 5e-3 and abs(r["tau0"] / th["tau0"] - 1) < 5e-3
    # theta from the energy balance: about (1 - theta) 3/2 = 0.06 times the direct error near theta = 1
    # (docs/dsmc/campaign.json: 0.05 to 0.2), so 3 sigma is 5e-4 and the Gaussian theory suffices
    # (its a2 moves theta by 2e-5); the direct and the balance estimators of the same run agree
    assert r["theta_balance_err"] < r["theta_err"] / 4
    assert _within(r["theta_balance"], r["theta_balance_err"], float(th["theta"]))
    assert _within(r["theta"], r["theta_err"], r["theta_balance"])
    assert _within(r["tau0_balance"], r["tau0_balance_err"], float(th["tau0"]), k=3.5)


def test_the_energy_balance_books_the_collisions_exactly(elastic):
    """The collisions' loss (``Simulation.loss``) is the kinetic energy they took, to rounding, for
    the grains (whose momentum they keep) and the tracers; elastic grains lose none, so their
    balance theta is 1 exactly."""
    sim = dsmc.Simulation(dsmc.Params(8.0, 2.0, 0.7, 0.6, 0.2, 1.0), dsmc.Config(**SMALL, seed=6))
    sim.advance(50)
    energy = lambda: (0.5 * (sim.v**2).sum(), 0.5 * sim.p.mu * (sim.v0**2).sum())  # noqa: E731
    before, loss = energy(), list(sim.loss)
    sim._collide(5 * sim.h)
    after = energy()
    took = [b - a for b, a in zip(before, after)]
    assert sum(sim.n_coll) > 1000 and took[0] > 0 and took[1] != 0
    for k in range(2):
        assert sim.loss[k] - loss[k] == pytest.approx(took[k], rel=1e-10, abs=1e-9)
    assert elastic["theta_balance"] == 1.0 and elastic["theta_balance_err"] == 0.0
    assert _within(elastic["tau0_balance"], elastic["tau0_balance_err"], 1.0)


def test_same_seed_same_numbers_and_checkpoint_resume(tmp_path):
    p = dsmc.Params(0.5, 0.5, 0.9, 0.8, 0.1, 1.0)
    c = dsmc.Config(n_grains=200, n_tracers=200, n_blocks=3, block=2.0, burn_in=2.0, seed=11)
    a = dsmc.run(p, c, progress=False)
    b = dsmc.run(p, c, progress=False)
    drop = {"wall_s"}
    assert {k: v for k, v in a.items() if k not in drop} == {k: v for k, v in b.items() if k not in drop}
    ck = tmp_path / "run.npz"
    assert dsmc.run(p, c, checkpoint=ck, progress=False, stop_after=1) is None and ck.exists()
    resumed = dsmc.run(p, c, checkpoint=ck, progress=False)
    assert {k: v for k, v in resumed.items() if k not in drop} == {k: v for k, v in a.items() if k not in drop}
    with pytest.raises(ValueError, match="another run"):
        dsmc.run(p, dsmc.Config(n_grains=200, n_tracers=200, n_blocks=4, block=2.0, burn_in=2.0, seed=11),
                 checkpoint=ck, progress=False)


def test_ensemble_through_dask_equals_direct_runs():
    pytest.importorskip("dask")
    pts = [(dsmc.Params(1.0, 1.0, 1.0, 1.0, 0.1, 1.0), dsmc.Config(n_grains=100, n_tracers=100, n_blocks=2,
                                                                    block=1.0, burn_in=1.0, seed=s)) for s in (1, 2)]
    got = dsmc.ensemble(pts, scheduler="sync", progress=False)
    for (p, c), r in zip(pts, got):
        want = dsmc.run(p, c, progress=False)
        assert r["theta"] == want["theta"] and r["D0"] == want["D0"]


def test_input_errors():
    with pytest.raises(ValueError, match="alpha0"):
        dsmc.Params(1, 1, 1, 1.5, 0.1, 1)
    with pytest.raises(ValueError, match="phi"):
        dsmc.Params(1, 1, 1, 1, 0.0, 1)
    with pytest.raises(ValueError, match="n_grains"):
        dsmc.Config(n_grains=1)
    with pytest.raises(ValueError, match="dt"):
        dsmc.Config(dt=0)


def test_cli(tmp_path, capsys):
    out = tmp_path / "r.json"
    args = ["dsmc", "--mu", "2", "--omega", "1", "--alpha", "0.9", "--alpha0", "0.9", "--phi", "0.1", "--tex", "1",
            "--n-grains", "200", "--n-tracers", "200", "--blocks", "2", "--block", "2", "--out", str(out)]
    assert cli.main(args) == 0
    text = capsys.readouterr().out
    rec = json.loads(out.read_text())
    assert "theta" in text and "2nd Sonine" in text and f"{rec['theta']:10.5f}" in text
    for k in ("mu", "omega", "alpha", "alpha0", "phi", "tex", "theta", "theta_err", "tau0", "tau0_err", "D0", "D0_err",
              "code_version", "seed"):
        assert k in rec
    assert cli.main(args[:-2] + ["--alpha", "2"]) == 2


def test_relaxation_rate_of_theta_elastic():
    """Elastic grains relax to T_ex by the bath alone: dT/dt = 2 gamma (T_ex - T), exactly
    linear, so A = -2 gamma* (units of nu).  A small run (noise ~6 %) within 25 %; the
    resonance study with the tau0 rate C is `make dsmc-relaxation` (docs/dsmc/relaxation.md)."""
    p = dsmc.Params(3.0, 1.9, 1.0, 1.0, 0.2, 1.0)
    r = relaxation.measure_rate(p, dsmc.Config(n_grains=5000, n_tracers=50, dt=0.01, seed=2), mode="theta",
                        replicas=2, progress=False)
    want = -2 * float(sonine_gen.evaluate(**vars(p))["gamma"])
    assert abs(r["theory"] / want - 1) < 1e-10
    assert abs(r["rate"] / want - 1) < 0.25 and np.isfinite(r["rate_err"])
    with pytest.raises(ValueError, match="mode"):
        relaxation.measure_rate(p, mode="x")


def test_normal_solution_slope_of_a_tracer_equal_to_the_grains():
    """A tracer equal to the grains (elastic) is a grain: along theta's relaxation T0 = T once its
    own transient has decayed, so ``measure_slope`` (dT0/dT after kicks of the grains) is 1 for
    any kick.  A small run (0.988 +- 0.018 with this seed) within 4 sigma; the Sonine against the
    Gaussian slope is `make dsmc-normal-solution` (docs/dsmc/normal_solution.md)."""
    p = dsmc.Params(1.0, 1.0, 1.0, 1.0, 0.2, 100.0)  # a weak bath: theta relaxes at 1.2 nu, the tracer at 6.8
    r = relaxation.measure_slope(p, dsmc.Config(n_grains=500, n_tracers=2000, seed=4), factor=2.0,
                                 window=(1.0, 3.0), duration=4.0, cycles=6, progress=False)
    assert 0 < r["slope_err"] < 0.1
    assert abs(r["slope"] - 1) < 4 * r["slope_err"], r["slope"]
    for kw, match in ((dict(factor=1.0), "factor"), (dict(cycles=5), "cycles"), (dict(window=(2.0, 9.0)), "window")):
        with pytest.raises(ValueError, match=match):
            relaxation.measure_slope(p, **kw)


def test_batch_stats_tells_independent_from_correlated_blocks():
    """Batch means of iid block values stay flat with the grouping and their lag-1 correlation is
    ~0; for an AR(1) series with coefficient 0.8 the grouped error grows (towards
    sqrt((1 + 0.8)/(1 - 0.8)) = 3 for long groups) and lag1 is ~0.8."""
    from sonine_gen.simulation.estimators import batch_stats

    rng = np.random.default_rng(0)
    iid = batch_stats(rng.normal(size=4000))
    e1, e2, e4 = iid["err_groups_1_2_4"]
    assert abs(e4 / e1 - 1) < 0.1 and abs(iid["lag1"]) < 0.05
    ar = np.zeros(4000)
    for i in range(1, 4000):
        ar[i] = 0.8 * ar[i - 1] + rng.normal()
    cor = batch_stats(ar)
    e1, e2, e4 = cor["err_groups_1_2_4"]
    assert e1 < e2 < e4 and e4 / e1 > 1.7 and abs(cor["lag1"] - 0.8) < 0.05



@pytest.mark.xdist_group(NONGAUSSIAN_MODEL)  # reports.nongaussian.reference
def test_the_grains_drift_is_removed_and_would_bias_a_small_system():
    """40 grains, heavy tracers in a weak bath (mu = 8, alpha = 0.5, T_ex* = 10), one seed with
    and without the drift removed.  Kept, the grains' mean velocity is a mode at T_ex that the
    tracers follow (dsmc module docstring): their D0* rises by more than two errors.  Removed,
    theta, tau0 and D0* are the Sonine state's within 3 sigma (reference_state="sonine", 8th order;
    tau0 and D0* of the tracer among 40 grains, next test) and the total momentum is zero.  theta
    with the drift kept: + (1 - theta)/N."""
    from reports.nongaussian import reference

    p = dsmc.Params(8.0, 2.0, 0.5, 0.5, 0.2, 10.0)
    th = {k: float(v[0]) for k, v in sonine_gen.evaluate(**{k: np.array([v]) for k, v in vars(p).items()},
                                                         order=8, reference_state="sonine").items()}
    inf, few = (reference(vars(p), n)["sonine"] for n in (None, 40))
    want = {"theta": th["theta"], "tau0": float(few["tau0"]), "D0": th["D0_8"] * float(few["D0_1"] / inf["D0_1"])}
    # blocks of 37.6 tau_c, 11 relaxation times (the automatic 20 take twice as long): an Einstein
    # remainder of 8e-4 of D0*, against errors of 1 % and a drift effect of 17 %
    run = {rd: dsmc.run(p, dsmc.Config(n_grains=40, n_tracers=1000, n_blocks=10, seed=21, remove_drift=rd,
                                       block=37.6), progress=False) for rd in (True, False)}
    clean, drift = run[True], run[False]
    assert clean["remove_drift"] and not drift["remove_drift"]
    for key in ("theta", "tau0", "D0"):
        assert _within(clean[key], clean[key + "_err"], want[key]), key
    assert _within(drift["theta"], drift["theta_err"], th["theta"] + (1 - th["theta"]) / 40)
    # the tracers follow V: with the symmetric step (2026-12-25) seeds 21-24 give D0* +8 +- 2 % and
    # tau0 +1.6 +- 0.6 % (one run's error of tau0, 0.8 %, is most of that); D0* is asserted
    assert drift["D0"] - clean["D0"] > 2 * math.hypot(drift["D0_err"], clean["D0_err"])
    sim = dsmc.Simulation(p, dsmc.Config(n_grains=40, n_tracers=10))
    sim.advance(20)
    assert np.abs(sim.v.sum(0)).max() < 1e-12


@pytest.mark.xdist_group(NONGAUSSIAN_MODEL)  # reports.nongaussian.reference
def test_a_tracer_among_few_grains_meets_one_grains_temperature():
    """With the drift removed the grains' N - 1 internal degrees of freedom keep the infinite
    system's theta, but a tracer meets one grain at a time, whose <v^2>/d is (N - 1)/N of it: its
    tau0 is the tracer's steady state in a host at theta (N - 1)/N (``nongaussian_mp.solve``
    with ``n_grains``).  At 10 grains (mu = 8, alpha = 0.5, T_ex* = 1) that is +9 % on tau0, and
    the run tells it from the infinite system's by more than 5 sigma (8.9 here)."""
    from reports.nongaussian import reference

    point = dict(mu=8.0, omega=2.0, alpha=0.5, alpha0=0.5, phi=0.2, tex=1.0)
    r = dsmc.run(dsmc.Params(**point), dsmc.Config(n_grains=10, n_tracers=500, n_blocks=20, seed=6, dt=0.05),
                 progress=False)
    inf, few = (float(reference(point, n)["sonine"]["tau0"]) for n in (None, 10))
    assert _within(r["tau0"], r["tau0_err"], few)
    assert r["tau0"] - inf > 5 * r["tau0_err"]
    assert _within(r["theta"], r["theta_err"], float(reference(point)["sonine"]["theta"]))


def test_blocks_are_twenty_steady_state_velocity_relaxation_times():
    """The automatic block is 20 velocity relaxation times of the steady state (the Einstein
    estimator's ballistic bias (2/x) e^(-x/2) is then 7e-6): the rate is nu tau0/D0*[1] (4.12) of
    the tracer or of a grain (the mechanically equivalent tracer), whichever is slower; the
    gamma0* it uses, times nu = n sqrt(2 theta), is the bath friction the simulation applies."""
    for point in ((8.0, 2.0, 0.5, 0.5, 0.2, 100.0), (0.5, 0.5, 0.9, 0.7, 0.3, 1.0)):
        p = dsmc.Params(*point)
        rates = []
        for mu, om, al0 in ((p.mu, p.omega, p.alpha0), (1.0, 1.0, p.alpha)):
            e = {k: float(v[0]) for k, v in sonine_gen.evaluate(
                mu=np.array([mu]), omega=np.array([om]), alpha=np.array([p.alpha]), alpha0=np.array([al0]),
                phi=np.array([p.phi]), tex=np.array([p.tex])).items()}
            nu = 6 * p.phi / math.pi * math.sqrt(2 * e["theta"])
            rates.append(nu * e["tau0"] / e["D0_1"])
            if mu == p.mu:
                assert e["gamma0"] * nu == pytest.approx(p.rates()["gamma0"], rel=1e-9)
        assert dsmc.relaxation_rate(p) == pytest.approx(min(rates), rel=1e-12)
        sim = dsmc.Simulation(p, dsmc.Config(n_grains=10, n_tracers=10))
        blocks = dsmc._block_steps(sim) * sim.h * min(rates)
        assert abs(blocks - 20) <= 2 * sim.c.sample_every * sim.h * min(rates)


def test_the_symmetric_collision_step_removes_the_grains_first_bias():
    """The grains cool while they collide.  Run before the tracers' (grains first over dt), the
    tracers meet them eps = zeta dt/2 below the T measured at the end of the step, so the tracers'
    collision rate falls under its Enskog value n chi0 pi sigma-bar^2 <|g|> by eps w/2 (w: the
    grains' share of <g^2>, 1/(1 + tau0/mu)), and T0 with it (docs/dsmc/step_check.json; the
    records' tau0 against the theory with that host: tests/reports/test_dsmc_records.py).  Split
    symmetrically (grains dt/2, tracers dt, grains dt/2) the step has no O(dt) error.  At
    dt = 0.25 tau_c (mu = 8, alpha = 0.5, T_ex* = 100) eps = 0.021: a deficit of 0.93 %."""
    p = dsmc.Params(8.0, 2.0, 0.5, 0.5, 0.2, 100.0)
    st, k = p.state(), p.rates()
    eps = k["gamma"] * (1 / st["theta"] - 1) * 0.25 * k["tau_c"]
    assert eps == pytest.approx(0.021, abs=1e-3)
    want = {False: -0.5 * eps / (1 + st["tau0"] / p.mu), True: 0.0}
    for sym in (False, True):
        r = dsmc.run(p, dsmc.Config(n_grains=400, n_tracers=2000, n_blocks=10, block=30.0, dt=0.25, seed=7,
                                    symmetric_collisions=sym), progress=False)
        # per-block ratio: 0.15 to 0.18 % here, so the two steps are 5 to 8 errors apart
        assert r["nu_g0_excess_err"] < 0.25 * abs(want[False])
        assert _within(r["nu_g0_excess"], r["nu_g0_excess_err"], want[sym])
