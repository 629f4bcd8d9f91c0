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
