"""DSMC of the Enskog-Lorentz homogeneous steady state (Sec. VI A of the paper): the toolkit's
own ground truth for theta, tau0 and D0*.

Model no more than the scene needs: the state is homogeneous, so there is no spatial grid
and there are no walls.  N grains (mass m, diameter sigma, restitution alpha, contact value
chi of 5.1) and N0 tracers (m0, sigma0, alpha0, chi0 of 5.2) at vanishing concentration:
no tracer-tracer collisions, and a grain-tracer collision updates only the tracer.

* Collisions: Bird's no-time-counter scheme with the Enskog rates.  Candidate pairs are
  drawn uniformly with a unit vector sigma^ uniform on the sphere, and accepted with
  probability (sigma^.g)_+ / g_max, g_max = max|v_i| + max|v_j| (an exact majorant); the
  number of candidates per step is (N - 1)/2 n chi 4 pi sigma^2 g_max dt for grain pairs and
  N0 n chi0 4 pi sigma-bar^2 g_max dt for tracer-grain pairs (fractions carried over).
  Candidates that share a particle with an earlier one are deferred to a later round
  within the step, so collisions act sequentially.
* Bath (Fokker-Planck, 2.1 and 2.14b): the exact Ornstein-Uhlenbeck update
  v -> e^(-gamma dt) v + sqrt(T_ex/m (1 - e^(-2 gamma dt))) xi, gamma = gamma_St R(phi)
  for grains, gamma0 = gamma_St (sigma0 m/sigma m0) R0 for tracers (2.7-2.22).
* Splitting: Strang, bath(dt/2) collisions(dt) bath(dt/2), and inside the collisions
  grains(dt/2) tracers(dt) grains(dt/2), so that the whole step is symmetric (error O(dt^2));
  positions advance with the trapezoidal mean of the velocities before and after the step.
* The drift: grain-grain collisions conserve the grains' total momentum, so only the bath
  acts on their mean velocity V, an Ornstein-Uhlenbeck mode at T_ex (<V^2> = d T_ex/(N m))
  that the infinite system does not have.  Kept, it adds (1 - theta)/N to theta (the internal
  modes obey the infinite system's energy balance exactly: N - 1 partners cool N - 1 degrees
  of freedom), and the tracers follow it, which adds to their T0 and their diffusion
  (docs/non_gaussian_state.md, "The grains' drift").  ``Config.remove_drift`` (default) sets
  V = 0 after every step: the internal motion is unchanged (the bath is linear, collisions see
  relative velocities).  theta is then measured over the N - 1 internal degrees of freedom, and
  tau0 and D0* against one grain's <v^2>/d, which is (N - 1)/N of it: the host a tracer meets.

Units: m = sigma = T_ex = 1, so gamma_St = 1/sqrt(T_ex*) and n sigma^3 = 6 phi/pi (d = 3).
Time is reported in mean free times of the grains at T_ex, tau_c = 1/nu_gg(T_ex).

Measurements, per block of length L (many velocity relaxation times) after a burn-in:
theta = T/T_ex, tau0 = T0/T, the kurtosis excess a2 = (3/5)<v^4>/<v^2>^2 - 1 of both
species per sample (biased by -(2/3)/N: :func:`simulation.estimators.measured` removes it), the collision frequency
per particle of each pair type next to its Enskog value n chi pi sigma-bar^2 <|g|> (<|g|> over random pairs of the same run), and the reduced tracer
diffusion coefficient D0* = m0 nu/(2 d T) dMSD/dt (4.8 with 5.5), from the Einstein
relation (slope (MSD(L) - MSD(L/2))/(L/2), free of the ballistic offset) and from the
Green-Kubo integral int_0^(L/2) <v0(0).v0(t)> dt = <v0(0).(r0(L/2) - r0(0))>.  Errors are
standard errors over blocks (each block is many correlation times long, so blocks are
nearly independent; ``replicas`` adds independent runs).
"""

from __future__ import annotations

import json
import math
import os
import subprocess
import time
from dataclasses import asdict, dataclass
from pathlib import Path

import numpy as np

from sonine_gen.generated import state_d3
from sonine_gen.generated._runtime import _check_range
from sonine_gen.simulation.estimators import BATCH_KEYS, batch_stats

D = 3


@dataclass(frozen=True)
class Params:
    """A parameter point of the general scene (d = 3)."""

    mu: float
    omega: float
    alpha: float
    alpha0: float
    phi: float
    tex: float

    def __post_init__(self):
        for k, (lo, hi, _doc) in state_d3.PARAMS.items():  # the model's ranges, written once
            x, interval = getattr(self, k), state_d3.INTERVALS[k]
            if not isinstance(x, (int, float)) or isinstance(x, bool):
                raise ValueError(f"{k} must be a real number in {interval}, got {x!r}")
            _check_range(k, np.asarray(float(x)), lo, hi, interval)  # the generated modules' own check

    def state(self) -> dict:
        """Steady state, closures and relaxation rates of the theory at this point (generated
        ``state_d3`` scene: no reference, which stays independent of what it checks)."""
        return {k: float(v) for k, v in state_d3.evaluate(**asdict(self)).items()}

    def rates(self) -> dict:
        """Density, contact values, friction coefficients and the mean free time tau_c in simulation units."""
        n = 6 * self.phi / math.pi
        g_st = 1 / math.sqrt(self.tex)
        st = self.state()
        # tau_c: mean free time of a grain at T = T_ex (Maxwellian <|g|> = sqrt(16 T/(pi m)))
        return {"n": n, "chi": st["chi"], "chi0": st["chi0"], "gamma": g_st * st["R"],
                "gamma0": g_st * self.omega / self.mu * st["R0"],
                "sbar": (1 + self.omega) / 2, "M": 1 / (1 + self.mu),
                "tau_c": 1 / (n * st["chi"] * math.pi * math.sqrt(16 / math.pi))}


@dataclass(frozen=True)
class Config:
    """Run length and resolution.  Times are in mean free times tau_c of the grains at T_ex."""

    n_grains: int = 2000
    n_tracers: int = 2000
    dt: float = 0.02  # time step / tau_c
    burn_in: float = 20.0  # / tau_c, and at least 10 bath / collision relaxation times
    block: float = 0.0  # block length / tau_c; 0: 20 velocity relaxation times (``relaxation_rate``)
    n_blocks: int = 20
    sample_every: int = 5  # steps between samples of T, T0, a2, <|g|>
    seed: int = 1
    # the grains' total momentum set to 0 after every step (module docstring: "The drift");
    # False is the dynamics of the records written before 2026-12-25
    remove_drift: bool = True
    # grains' pairs split about the tracers' within the collision step (``Simulation._collide``);
    # False is the grains-first step of the records written before 2026-12-25 (an O(dt) bias of T0)
    symmetric_collisions: bool = True

    def __post_init__(self):
        for k in ("n_grains", "n_tracers", "n_blocks", "sample_every"):
            if not (isinstance(getattr(self, k), int) and getattr(self, k) >= (2 if k == "n_grains" else 1)):
                raise ValueError(f"{k} must be an integer >= {2 if k == 'n_grains' else 1}, got {getattr(self, k)!r}")
        for k in ("dt", "burn_in"):
            if not getattr(self, k) > 0:
                raise ValueError(f"{k} must be > 0, got {getattr(self, k)!r}")
        if not self.block >= 0:
            raise ValueError(f"block must be >= 0 (0: automatic), got {self.block!r}")


def code_version() -> str:
    from sonine_gen import __version__
    try:
        rev = subprocess.run(["git", "rev-parse", "--short", "HEAD"], cwd=Path(__file__).parent,
                             capture_output=True, text=True, timeout=5).stdout.strip()
    except (OSError, subprocess.SubprocessError):
        rev = ""
    return f"{__version__}+{rev}" if rev else __version__


class Simulation:
    """One DSMC run; :meth:`advance` steps it, :meth:`run` does burn-in and blocks with
    checkpoints."""

    def __init__(self, params: Params, config: Config = Config()):
        self.p, self.c = params, config
        self.k = params.rates()
        self.rng = np.random.default_rng(config.seed)
        self.tau_c = self.k["tau_c"]
        self.h = config.dt * self.tau_c
        self.v = self.rng.standard_normal((config.n_grains, D))  # start at T = T_ex
        self.v0 = self.rng.standard_normal((config.n_tracers, D)) / math.sqrt(params.mu)
        self.r = np.zeros((config.n_grains, D))
        self.r0 = np.zeros((config.n_tracers, D))
        self.t = 0.0
        self.carry = [0.0, 0.0]  # fractional candidate counts (grain pairs, tracer pairs)
        self.n_coll = [0, 0]
        self.loss = [0.0, 0.0]  # kinetic energy taken by collisions (grains, tracers), for ``balance``

    # ------------------------------------------------------------------ dynamics
    def _bath(self, h):
        for v, g, m in ((self.v, self.k["gamma"], 1.0), (self.v0, self.k["gamma0"], self.p.mu)):
            e = math.exp(-g * h)
            v *= e
            v += math.sqrt((1 - e * e) / m) * self.rng.standard_normal(v.shape)

    def _unit_vectors(self, n):
        s = self.rng.standard_normal((n, D))
        return s / np.linalg.norm(s, axis=1, keepdims=True)

    def _collide(self, h):
        """Collisions over h.  The tracers' rates depend on the grains, which cool while they
        collide, so the grains' pairs are split symmetrically about the tracers' (grains h/2,
        tracers h, grains h/2): the step is then symmetric like the Strang step around it, and
        its error O(h^2).  Grains first over h (``Config.symmetric_collisions`` False, the
        records before 2026-12-25) shows the tracers a host cooler by zeta h/2 than the step's
        mean: an O(h) bias of T0 (docs/non_gaussian_state.md, step 7)."""
        if self.c.symmetric_collisions:
            self._grain_pairs(h / 2)
            self._tracer_pairs(h)
            self._grain_pairs(h / 2)
        else:
            vmax = self._vmax()
            self._grain_pairs(h, vmax)
            self._tracer_pairs(h, vmax)

    def _vmax(self) -> float:
        """The grains' largest speed now, for the majorant g_max."""
        return np.sqrt((self.v**2).sum(1).max())

    def _grain_pairs(self, h, vmax=None):
        k, c = self.k, self.c
        gmax = 2 * (self._vmax() if vmax is None else vmax)
        expect = (c.n_grains - 1) / 2 * k["n"] * k["chi"] * 4 * math.pi * gmax * h + self.carry[0]
        m = int(expect)
        self.carry[0] = expect - m
        if m:
            i = self.rng.integers(0, c.n_grains, m)
            j = (i + self.rng.integers(1, c.n_grains, m)) % c.n_grains  # j != i
            s = self._unit_vectors(m)
            u = self.rng.random(m)
            self.n_coll[0] += self._apply(i, j, s, u, gmax, grains=True)

    def _tracer_pairs(self, h, vmax=None):
        """Tracer-grain candidates (only the tracer changes)."""
        k, c = self.k, self.c
        v0max = np.sqrt((self.v0**2).sum(1).max())
        gmax0 = (self._vmax() if vmax is None else vmax) + v0max
        expect = c.n_tracers * k["n"] * k["chi0"] * 4 * math.pi * k["sbar"] ** 2 * gmax0 * h + self.carry[1]
        m = int(expect)
        self.carry[1] = expect - m
        if m:
            i = self.rng.integers(0, c.n_tracers, m)
            j = self.rng.integers(0, c.n_grains, m)
            s = self._unit_vectors(m)
            u = self.rng.random(m)
            self.n_coll[1] += self._apply(i, j, s, u, gmax0, grains=False)

    def _apply(self, i, j, s, u, gmax, grains):
        """Accept and perform candidates in rounds of particle-disjoint pairs (a candidate
        that shares a particle with an earlier one waits for the next round)."""
        done = 0
        idx = np.arange(len(i))
        while len(idx):
            # grains: i and j share one index space, interleaved in candidate order so that the
            # earliest waiting pair is always free; tracers: only the tracer i is changed
            keys = np.column_stack([i[idx], j[idx]]).ravel() if grains else i[idx]
            first = np.zeros(len(keys), bool)
            first[np.unique(keys, return_index=True)[1]] = True
            free = first.reshape(-1, 2).all(1) if grains else first
            sel = idx[free]
            a, b, ss = i[sel], j[sel], s[sel]
            g = (self.v[a] if grains else self.v0[a]) - self.v[b]
            sg = (ss * g).sum(1)
            acc = sg > u[sel] * gmax  # probability (sigma^.g)_+ / g_max
            a, b, ss, sg = a[acc], b[acc], ss[acc], sg[acc]
            if grains:
                dv = (0.5 * (1 + self.p.alpha) * sg)[:, None] * ss
                self.v[a] -= dv
                self.v[b] += dv
                self.loss[0] += 0.25 * (1 - self.p.alpha**2) * float((sg**2).sum())  # m = 1, reduced mass 1/2
            else:
                e_before = (self.v0[a] ** 2).sum()
                self.v0[a] -= (self.k["M"] * (1 + self.p.alpha0) * sg)[:, None] * ss
                self.loss[1] += 0.5 * self.p.mu * float(e_before - (self.v0[a] ** 2).sum())
            done += int(acc.sum())
            idx = idx[~free]
        return done

    def advance(self, steps: int):
        h = self.h
        for _ in range(steps):
            v_old, v0_old = self.v.copy(), self.v0.copy()
            self._bath(h / 2)
            self._collide(h)
            self._bath(h / 2)
            if self.c.remove_drift:
                self.v -= self.v.mean(0)
            self.r += 0.5 * h * (v_old + self.v)
            self.r0 += 0.5 * h * (v0_old + self.v0)
            self.t += h

    def burn_in(self):
        """Advance to the steady state: burn_in mean free times and at least 10 of the slowest
        relaxation time (bath of either species, collisions)."""
        relax = max(1 / self.k["gamma"], 1 / self.k["gamma0"], self.tau_c)
        self.advance(int(math.ceil(max(self.c.burn_in * self.tau_c, 10 * relax) / self.h)))

    # --------------------------------------------------------------- measurement
    def _dof(self) -> int:
        """The grains' velocities that carry their temperature: N - 1 with the drift removed."""
        return self.c.n_grains - (1 if self.c.remove_drift else 0)

    def balance(self, loss, steps: int) -> tuple[float, float]:
        """theta and T0/T_ex from the energy the collisions took over ``steps`` steps (``loss``:
        grains, tracers), not from the velocities: the energy balance of the step.  A bath
        half-step maps the mean kinetic energy E -> q E + (1 - q) E_ex (q = e^(-gamma h), E_ex
        its value at T_ex) and the collisions take L in between, so the steady state has
        <E> = E_ex - q <L>/(1 - q^2) exactly, for any h and N.  <L> fluctuates with T^(3/2)
        but enters multiplied by 1 - theta, so this theta's error is about (1 - theta) times the
        direct one's (a control variate: docs/dsmc.md, "Energy balance")."""
        out = []
        for L, g, n in ((loss[0], self.k["gamma"], self._dof()), (loss[1], self.k["gamma0"], self.c.n_tracers)):
            q = math.exp(-g * self.h)
            out.append(1 - q * L / steps / ((1 - q * q) * D * n / 2))  # m = T_ex = 1
        return out[0], out[1]

    def temperature(self) -> float:
        """The grains' T per sample, theta's estimator: with the drift removed, of the N - 1
        internal degrees of freedom, whose energy balance is the infinite system's (pairs of grains
        see it: <g^2> = 2 d T/m); one grain's velocity, the host a tracer meets, has (N - 1)/N of it."""
        return (self.v**2).sum() / (D * self._dof())

    def _mean_g(self, pairs=2000):
        """<|g|> over random grain pairs and random tracer-grain pairs."""
        n, n0 = self.c.n_grains, self.c.n_tracers
        i = self.rng.integers(0, n, pairs)
        j = (i + self.rng.integers(1, n, pairs)) % n
        i0, j0 = self.rng.integers(0, n0, pairs), self.rng.integers(0, n, pairs)
        return (np.linalg.norm(self.v[i] - self.v[j], axis=1).mean(),
                np.linalg.norm(self.v0[i0] - self.v[j0], axis=1).mean())

    def block(self, length_steps: int) -> dict:
        """One block: time averages and the displacement estimators of D0*."""
        c = self.c
        half = length_steps // 2
        r0_start, v0_start = self.r0.copy(), self.v0.copy()
        r_start = self.r.copy()
        n_start, loss_start = list(self.n_coll), list(self.loss)
        acc = {k: 0.0 for k in ("T_int", "T", "T0", "v4", "v04", "g", "g0", "nu")}
        samples = 0
        for chunk in range(length_steps // c.sample_every):  # half is a multiple of sample_every
            self.advance(c.sample_every)
            if (chunk + 1) * c.sample_every == half:
                dr0_half, dr_half = self.r0 - r0_start, self.r - r_start
            v2, v02 = (self.v**2).sum(1), (self.v0**2).sum(1)
            # the grains' T two ways (they differ when the drift is removed, by (N - 1)/N): of
            # their internal motion (theta) and of one grain's velocity, the host a tracer meets
            T, T0 = v2.mean() / D, self.p.mu * v02.mean() / D
            acc["T_int"] += self.temperature()
            acc["T"] += T
            acc["T0"] += T0
            acc["v4"] += (v2**2).mean() / v2.mean() ** 2
            acc["v04"] += (v02**2).mean() / v02.mean() ** 2
            g, g0 = self._mean_g()
            acc["g"] += g
            acc["g0"] += g0
            acc["nu"] += self.k["n"] * math.sqrt(2 * T)  # nu of 4.10 (sigma = m = 1)
            samples += 1
        dur = length_steps * self.h
        avg = {k: v / samples for k, v in acc.items()}
        T = avg["T"]
        dr0 = self.r0 - r0_start
        slope0 = ((dr0**2).sum(1).mean() - (dr0_half**2).sum(1).mean()) / (dur - half * self.h)
        gk0 = (v0_start * dr0_half).sum(1).mean()  # int_0^(L/2) <v0(0).v0(t)> dt
        dr = self.r - r_start
        slope = ((dr**2).sum(1).mean() - (dr_half**2).sum(1).mean()) / (dur - half * self.h)
        nu = avg["nu"]
        k = self.k
        nu_g0 = (self.n_coll[1] - n_start[1]) / (c.n_tracers * dur)
        nu_g0_enskog = k["n"] * k["chi0"] * math.pi * k["sbar"] ** 2 * avg["g0"]
        theta_b, T0_b = self.balance([a - b for a, b in zip(self.loss, loss_start)], length_steps)
        return {
            "theta": avg["T_int"], "tau0": avg["T0"] / T,
            "theta_balance": theta_b, "tau0_balance": T0_b / (theta_b * self._dof() / c.n_grains),
            "a2": D / (D + 2) * avg["v4"] - 1, "a2_0": D / (D + 2) * avg["v04"] - 1,
            "D0_einstein": self.p.mu * nu * slope0 / (2 * D * T),
            "D0_green_kubo": self.p.mu * nu * gk0 / (D * T),
            "D_self_grains": nu * slope / (2 * D * T),  # reduced like D0* with m0 -> m
            "nu_gg": 2 * (self.n_coll[0] - n_start[0]) / (c.n_grains * dur),
            "nu_gg_enskog": k["n"] * k["chi"] * math.pi * avg["g"],
            "nu_g0": nu_g0, "nu_g0_enskog": nu_g0_enskog,
            # per block, so that the host's temperature, which moves both, cancels in the error
            "nu_g0_excess": nu_g0 / nu_g0_enskog - 1,
        }

    # --------------------------------------------------------------- checkpoints
    def state(self) -> dict:
        return {"v": self.v, "v0": self.v0, "r": self.r, "r0": self.r0,
                "scalars": np.array([self.t, *self.carry, *self.n_coll, *self.loss], dtype=float),
                "rng": np.frombuffer(json.dumps(self.rng.bit_generator.state).encode(), dtype=np.uint8)}

    def restore(self, st: dict):
        self.v, self.v0, self.r, self.r0 = (np.array(st[k]) for k in ("v", "v0", "r", "r0"))
        s = st["scalars"]
        self.t, self.carry, self.n_coll = float(s[0]), [float(s[1]), float(s[2])], [int(s[3]), int(s[4])]
        # the booked loss (absent from checkpoints written before 2026-12-25): a block's loss is a
        # difference of this running sum, so a resumed run rounds it as an uninterrupted one
        self.loss = [float(s[5]), float(s[6])] if len(s) > 6 else [0.0, 0.0]
        self.rng.bit_generator.state = json.loads(bytes(st["rng"]).decode())


def step_nu(params: Params, dt: float) -> float:
    """The time step h = dt tau_c in units of 1/nu(T_ex), nu = n sigma^2 sqrt(2 T/m) (4.10): the
    theory's clock, for the O(h) bias of the grains-first records (``nongaussian_mp.solve``)."""
    k = params.rates()
    return dt * k["tau_c"] * k["n"] * math.sqrt(2.0)


def relaxation_rate(params: Params) -> float:
    """The slower velocity relaxation rate, tracer's or grains', in the steady state (simulation
    units): n sqrt(2 theta) (nu1* + gamma0*), the rate behind D0*[1] = tau0/(nu1* + gamma0*) (4.12),
    for the tracer and for a grain (the mechanically equivalent tracer), on the paper's state."""
    from sonine_gen.runtime.evaluate import evaluate

    p = params
    pts = {k: np.array([getattr(p, k), v]) for k, v in (("mu", 1.0), ("omega", 1.0), ("alpha0", p.alpha))}
    r = evaluate(**pts, alpha=np.full(2, p.alpha), phi=np.full(2, p.phi), tex=np.full(2, p.tex))
    return float(np.min(p.rates()["n"] * np.sqrt(2 * r["theta"]) * (r["nu1"] + r["gamma0"])))


def _block_steps(sim: Simulation) -> int:
    c = sim.c
    # 20 velocity relaxation times: the ballistic part of the MSD then biases the Einstein
    # estimator by (2/x) e^(-x/2) ~ 7e-6 at x = 20 relaxation times per block (-0.5 % at the 7-8
    # of the rates at T_ex used before 2026-12-25: docs/non_gaussian_state.md, step 5), and the
    # error of D0* depends on the number of blocks, not on their length
    L = c.block * sim.tau_c if c.block > 0 else 20 / relaxation_rate(sim.p)
    unit = 2 * c.sample_every  # both halves of a block are whole numbers of sampling intervals
    return unit * max(1, 2 * round(L / sim.h / 2) // unit)


def run(params: Params, config: Config = Config(), *, checkpoint: str | os.PathLike | None = None,
        progress: bool = True, stop_after: int | None = None) -> dict | None:
    """Burn-in, then ``n_blocks`` blocks; returns the measurement record (JSON-ready).  With
    ``checkpoint`` the state and the finished blocks are saved after every block, and a
    run interrupted and called again with the same arguments resumes where it stopped
    (same numbers as an uninterrupted run).  ``stop_after`` = k ends this call after k new
    blocks (returns None if the run is not complete): a run split over time-limited jobs."""
    from tqdm import tqdm

    start = time.perf_counter()
    sim = Simulation(params, config)
    blocks: list[dict] = []
    ck = Path(checkpoint) if checkpoint else None
    meta = {"params": asdict(params), "config": asdict(config)}
    burned = False
    if ck and ck.exists():
        with np.load(ck, allow_pickle=False) as z:
            saved = json.loads(bytes(z["meta"]).decode())
            if saved["params"] != meta["params"] or saved["config"] != meta["config"]:
                raise ValueError(f"checkpoint {ck} belongs to another run: {saved['params']}, {saved['config']}")
            sim.restore({k: z[k] for k in ("v", "v0", "r", "r0", "scalars", "rng")})
            blocks = saved["blocks"]
            burned = True
    nb = _block_steps(sim)
    if not burned:
        sim.burn_in()
    bar = tqdm(total=config.n_blocks, initial=len(blocks), desc="dsmc blocks", unit="block", disable=not progress)
    new = 0
    while len(blocks) < config.n_blocks:
        if stop_after is not None and new >= stop_after:
            bar.close()
            return None
        blocks.append(sim.block(nb))
        new += 1
        bar.update()
        if ck:
            tmp = ck.with_name(ck.name + ".tmp.npz")
            m = dict(meta, blocks=blocks)
            np.savez(tmp, meta=np.frombuffer(json.dumps(m).encode(), dtype=np.uint8), **sim.state())
            os.replace(tmp, ck)
    bar.close()
    return summarize(params, config, blocks, wall=time.perf_counter() - start,
                     extra={"block_length_tau_c": nb * config.dt, "steps_per_block": nb})


def summarize(params: Params, config: Config, blocks: list[dict], wall: float = 0.0, extra=None) -> dict:
    """Mean and standard error over blocks of every measured quantity, with the run's
    parameters and the code version."""
    out = {**asdict(params), "N": config.n_grains, "N0": config.n_tracers, "dt_tau_c": config.dt,
           "seed": config.seed, "remove_drift": config.remove_drift,
           "symmetric_collisions": config.symmetric_collisions, "n_blocks": len(blocks), "wall_s": round(wall, 2), "code_version": code_version()}
    out.update(extra or {})
    for k in blocks[0]:
        x = np.array([b[k] for b in blocks])
        out[k] = float(x.mean())
        out[f"{k}_err"] = float(x.std(ddof=1) / math.sqrt(len(x))) if len(x) > 1 else float("nan")
        if k in BATCH_KEYS and len(x) >= 8:
            out.update({f"{k}_{name}": v for name, v in batch_stats(x).items()})
    out["D0"], out["D0_err"] = out["D0_einstein"], out["D0_einstein_err"]
    return out


def compare(record: dict) -> dict:
    """Theory (first and second Sonine, Maxwellian steady state) next to a DSMC record:
    {quantity: (dsmc, err, theory_1, theory_2)} and relative deviations."""
    import sonine_gen

    th = sonine_gen.evaluate(**{k: record[k] for k in ("mu", "omega", "alpha", "alpha0", "phi", "tex")})
    rows = {
        "theta": (record["theta"], record["theta_err"], float(th["theta"]), float(th["theta"])),
        "tau0": (record["tau0"], record["tau0_err"], float(th["tau0"]), float(th["tau0"])),
        "D0*": (record["D0"], record["D0_err"], float(th["D0_1"]), float(th["D0_2"])),
    }
    return rows


def ensemble(points: list[tuple[Params, Config]], scheduler="processes", progress=True) -> list[dict]:
    """Many runs through dask (``dask.delayed``, one task per run) on ``scheduler``: a local
    one ("processes", "threads", "sync"), or a ``dask.distributed.Client`` (None: the active
    client, if any); tests/runtime/test_distributed.py runs it on a LocalCluster."""
    from sonine_gen.runtime.sweep import require_dask

    dask = require_dask()

    tasks = [dask.delayed(run)(p, c, progress=False) for p, c in points]
    if progress:
        from tqdm.dask import TqdmCallback

        with TqdmCallback(desc="dsmc runs", unit="run"):
            return list(dask.compute(*tasks, scheduler=scheduler))
    return list(dask.compute(*tasks, scheduler=scheduler))
