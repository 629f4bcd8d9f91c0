"""The linear relaxation rates A and C of the homogeneous steady state measured by DSMC
(:mod:`sonine_gen.simulation.dsmc`): kick theta or tau0 and integrate the decay back
(``make dsmc-relaxation``, docs/dsmc/relaxation.md)."""

from __future__ import annotations

import math
from dataclasses import asdict

import numpy as np

from sonine_gen.simulation.dsmc import D, Config, Params, Simulation


def measure_rate(params: Params, config: Config = Config(), *, mode: str = "theta", factor: float = 1.5,
                 duration: float = 6.0, replicas: int = 4, progress: bool = True) -> dict:
    """Linear relaxation rate of theta (``mode="theta"``: grain velocities scaled by
    sqrt(``factor``) at t = 0) or of tau0 (``mode="tau0"``: tracer velocities scaled), from
    the steady state, in units of the collision frequency nu of 4.10 at the steady state --
    the rates A and C of docs/resonance.md, so that C/A is the DSMC ``relax_ratio``.

    The theta equation is autonomous (it does not involve the tracers), and with theta at
    its steady value delta tau0 decays with C alone, so each run has one exponential
    y - y_ss = delta0 e^(rate t).  The rate is -delta0 / int_0^t_end (y - y_ss) dt on the
    mean trajectory of ``replicas`` independent runs (an integral averages the noise that
    a log-linear fit of the tail would amplify); t_end = ``duration`` / |theory rate| leaves
    a bias e^(-duration); y_ss is the mean before the kick.  Every replica is run with a kick
    up (``factor``) and one down (1/``factor``) and the two rates are averaged, which cancels
    the first nonlinear correction of a finite kick.  Error: jackknife over replicas."""
    from tqdm import tqdm

    if mode not in ("theta", "tau0"):
        raise ValueError(f"mode must be 'theta' or 'tau0', got {mode!r}")
    if not factor > 0 or factor == 1:
        raise ValueError(f"factor must be > 0 and != 1, got {factor!r}")
    if not (isinstance(replicas, int) and replicas >= 2):
        raise ValueError(f"replicas must be an integer >= 2, got {replicas!r}")
    ref = params.state()
    guess = abs(float(ref["relax_A" if mode == "theta" else "relax_C"]))
    trajs, y_ss_all, nus = [], [], []
    runs = [(rep, f) for rep in range(replicas) for f in (factor, 1 / factor)]
    for rep, f in tqdm(runs, desc=f"relaxation {mode}", unit="run", disable=not progress):
        sim = Simulation(params, Config(**{**asdict(config), "seed": config.seed + 1000 * rep + (f < 1)}))
        sim.burn_in()

        def y():
            T = sim.temperature()
            return T if mode == "theta" else sim.p.mu * (sim.v0**2).sum(1).mean() / D / T

        before = []
        for _ in range(400):  # the steady value, sampled before the kick
            sim.advance(1)
            before.append((y(), sim.temperature()))
        y_ss = float(np.mean([b[0] for b in before]))
        nu = sim.k["n"] * math.sqrt(2 * float(np.mean([b[1] for b in before])))
        if mode == "theta":
            sim.v *= math.sqrt(f)
        else:
            sim.v0 *= math.sqrt(f)
        y0 = y()
        # the same number of steps in every replica: the end time from the theory's nu
        total = int(math.ceil(duration / (guess * sim.k["n"] * math.sqrt(2 * float(ref["theta"]))) / sim.h))
        ys = [y0]
        for _ in range(total):
            sim.advance(1)
            ys.append(y())
        trajs.append(np.array(ys))
        y_ss_all.append(y_ss)
        nus.append(nu)
    trajs, y_ss_all, nus = np.array(trajs), np.array(y_ss_all), np.array(nus)
    h = sim.h

    def one_sign(sel):
        dev = trajs[sel].mean(0) - y_ss_all[sel].mean()
        integral = h * (dev.sum() - 0.5 * (dev[0] + dev[-1]))
        return -dev[0] / integral / nus[sel].mean()

    def rate_of(reps):  # runs 2k (up) and 2k+1 (down) belong to replica k
        return 0.5 * (one_sign(2 * reps) + one_sign(2 * reps + 1))

    all_ = np.arange(replicas)
    est = rate_of(all_)
    jack = np.array([rate_of(np.delete(all_, k)) for k in all_])
    err = math.sqrt((replicas - 1) / replicas * ((jack - jack.mean()) ** 2).sum())
    return {"mode": mode, "rate": float(est), "rate_err": float(err), "theory": -guess, "replicas": replicas,
            "factor": factor, "dt_tau_c": config.dt, **asdict(params)}


def measure_slope(params: Params, config: Config = Config(), *, factor: float = 2.0, window: tuple = (1.0, 5.0),
                  duration: float = 8.0, cycles: int = 40, progress: bool = True) -> dict:
    """d T0/d T along theta's relaxation: the normal solution's slope (tau0 + theta Delta_theta0
    for a small kick, the combination of 4.11), measured by DSMC.  One run, burnt in once, then ``cycles`` cycles: the steady
    values sampled for 1/nu, the grain velocities scaled by sqrt(``factor``) (every other cycle by
    1/sqrt(``factor``)), and theta(t), tau0(t) recorded for ``duration``/nu, after which the
    state has relaxed again.  Times are in 1/nu of the steady state.  Per cycle the deviations
    of T and T0 from the steady means (all cycles' pre-kick samples) are integrated over ``window`` =
    (t1, t2), which starts once the tracer's own modes have decayed.  The estimate is the ratio
    of the integrals of T0 and T, each the difference of a kick up and the next kick down, summed
    over the pairs: the steady values cancel (measured ones would carry their noise into every
    cycle, and the theory's are off by O(1/N)).  T0 and not tau0 = T0/T: the grains' own temperature
    fluctuations are slow (the bath alone relaxes them at elastic collisions) and tau0 would carry
    them with slope -tau0, while T0 follows them along the normal solution as it follows the kick.  Error: jackknife over pairs of cycles.  Returns also the
    mean trajectories of each sign (``t``, ``theta_up``, ``T0_up``, ...; T in units of T_ex), which the theories' balances,
    integrated from the same kick, are compared with (reports.dsmc_normal_solution)."""
    from tqdm import tqdm

    if not factor > 0 or factor == 1:
        raise ValueError(f"factor must be > 0 and != 1, got {factor!r}")
    if not (isinstance(cycles, int) and cycles >= 4 and cycles % 2 == 0):
        raise ValueError(f"cycles must be an even integer >= 4, got {cycles!r}")
    if not 0 <= window[0] < window[1] <= duration:
        raise ValueError(f"window must satisfy 0 <= t1 < t2 <= duration = {duration}, got {window!r}")
    sim = Simulation(params, config)
    sim.burn_in()
    nu = sim.k["n"] * math.sqrt(2 * float(params.state()["theta"]))
    every = config.sample_every
    per_nu = 1 / (nu * sim.h)  # steps per 1/nu
    n_pre, n_run = int(math.ceil(per_nu / every)), int(math.ceil(duration * per_nu / every))

    def sample():
        return sim.temperature(), sim.p.mu * (sim.v0**2).sum(1).mean() / D

    pre, runs = [], []
    for c in tqdm(range(cycles), desc="normal-solution slope", unit="cycle", disable=not progress):
        for _ in range(n_pre):
            sim.advance(every)
            pre.append(sample())
        sim.v *= math.sqrt(factor if c % 2 == 0 else 1 / factor)
        traj = [sample()]
        for _ in range(n_run):
            sim.advance(every)
            traj.append(sample())
        runs.append(traj)
    pre, runs = np.array(pre), np.array(runs)  # (samples, 2), (cycles, n_run + 1, 2)
    theta_ss, T0_ss = pre.mean(0)
    t = np.arange(n_run + 1) * every * sim.h * nu
    sel = (t >= window[0]) & (t <= window[1])
    pair = runs[0::2] - runs[1::2]  # kick up minus kick down: the steady values cancel
    Ix, Iy = (np.trapezoid(pair[:, sel, k], t[sel], axis=1) for k in (0, 1))
    m = cycles // 2
    est = Iy.sum() / Ix.sum()
    jack = np.array([(Iy.sum() - Iy[k]) / (Ix.sum() - Ix[k]) for k in range(m)])
    err = math.sqrt((m - 1) / m * ((jack - jack.mean()) ** 2).sum())
    mean = {f"{q}_{s}": runs[s0::2, :, k].mean(0).tolist() for k, q in enumerate(("theta", "T0"))
            for s, s0 in (("up", 0), ("down", 1))}
    return {"slope": float(est), "slope_err": float(err), "theta_ss": float(theta_ss), "T0_ss": float(T0_ss),
            "factor": factor, "window": list(window), "duration": duration, "cycles": cycles, "t": t.tolist(),
            **mean, **asdict(params), **{k: v for k, v in asdict(config).items() if k != "block"}}
