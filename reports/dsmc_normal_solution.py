"""The normal solution's slope d T0/d T measured by DSMC against the Sonine and the
Gaussian states (issue 17, step 6).

Elastic grains and tracer (a2 = a2_0 = 0 at the steady state, theta = tau0 = 1 exactly), with
the temperature mode the slowest (docs/non_gaussian_state.md): the grains are kicked, and while
theta relaxes tau0 follows it along the normal solution: T0 moves with slope
d T0/d T = tau0 + theta Delta_theta0 (for small kicks), 4.11's combination.  The Sonine state's tracer cumulant
follows T as well and moves the slope (Delta_theta0 2.5 % above d4 here); the Gaussian state
has no such response.  ``simulation.relaxation.measure_slope`` measures the slope; both
theories are integrated from the same kick with the same estimator (their derived balances,
``derivations.nongaussian.steady_residuals(3)["rates"]``; the Gaussian one with the cumulants
frozen at 0, which is Appendix D's d1), on the DSMC's time axis (1/nu of the steady state, so
d/dt = sqrt(theta/theta_ss) d/ds).

``python -m reports.dsmc_normal_solution [--cycles N] [--point elastic|inelastic]``
(``make dsmc-normal-solution``: the elastic point, 400 cycles in about 45 minutes on one core)
writes docs/dsmc/normal_solution.{json,md}; ``--point inelastic`` (alpha = alpha0 = 0.5, where
the steady state itself is non-Gaussian) writes normal_solution_inelastic.{json,md}.
"""

from __future__ import annotations

import argparse
import json
import math
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import sympy as sp

from derivations import nongaussian
from sonine_gen.runtime import nongaussian as rt_nongaussian, normal_solution
from sonine_gen.simulation.dsmc import Config, Params, code_version
from sonine_gen.simulation.relaxation import measure_slope

DOCS = Path(__file__).resolve().parents[1] / "docs" / "dsmc"
#: kick: x4 and x1/4 (the signal grows with it, and both theories are integrated from the same kick)
FACTOR = 4.0


@dataclass(frozen=True)
class Scene:
    """A point of the measurement, its output stem, the window (in 1/nu after the kick) over
    which T0 and T are integrated, the record length after each kick and the cycles."""

    point: Params
    stem: str
    window: tuple
    duration: float
    cycles: int


POINTS = {
    # The steady state is Maxwellian, the Sonine state's response its cumulants' alone (d4 2.5 %
    # off). Window from when the tracer's slowest own mode, 7.7 nu, has decayed to 5e-4, to when
    # theta's, 1.6 nu, is down to 0.2 %.
    "elastic": Scene(Params(mu=0.5, omega=1.0, alpha=1.0, alpha0=1.0, phi=0.1, tex=100.0), "normal_solution",
                     (1.0, 4.0), 5.5, 400),
    # The same tracer at alpha = alpha0 = 0.5 (a2 = 0.015, a2_0 = 0.024): the Sonine slope 3.8 %
    # above the Gaussian one for small kicks.  theta relaxes at 4.6 nu and the next mode at
    # 2.3 times that, so the elastic window would keep 1 % of the signal: (0.2, 1.0) keeps 25
    # times more, where the theories differ by 3 % (0.3691 and 0.3581, both integrated over it).
    "inelastic": Scene(Params(mu=0.5, omega=1.0, alpha=0.5, alpha0=0.5, phi=0.1, tex=100.0),
                       "normal_solution_inelastic", (0.2, 1.0), 2.0, 600),
}
CONFIG = Config(n_grains=2000, n_tracers=8000, seed=11)


def theory(point: Params, t: np.ndarray, factor: float, frozen: bool) -> dict:
    """theta(t), tau0(t) of the balances after the kick, each sign, on the grid ``t`` (1/nu):
    RK4 with 8 sub-steps per grid step.  ``frozen``: the cumulants held at 0 (the Gaussian state)."""
    model = nongaussian.steady_residuals(3)
    kw = dict(mu=point.mu, omega=point.omega, alpha=point.alpha, alpha0=point.alpha0, phi=point.phi, tex=point.tex)
    st, parts = rt_nongaussian.solve_flat(**{k: np.array([v]) for k, v in kw.items()})
    g = parts["gaussian"]
    lam, lam0 = g["gamma"][0] * math.sqrt(g["theta"][0]), g["gamma0"][0] * math.sqrt(g["theta"][0])
    p = (point.mu, point.alpha, point.alpha0, lam, lam0, g["chi"][0], g["chi0"][0], (1 + point.omega) / 2)
    sub = {s: sp.Float(v, 30) for s, v in zip(model["params"], p)}  # numbers in first: a far smaller tree
    f = [sp.lambdify(model["unknowns"], model["rates"][k].xreplace(sub), "math", cse=True)
         for k in ("theta", "a2", "tau0", "a2_0")]
    x_ss = np.array([st[k][0] for k in ("theta", "a2", "tau0", "a2_0")])
    if frozen:
        x_ss = np.array([g["theta"][0], 0.0, g["tau0"][0], 0.0])

    def rhs(x):
        r = np.array([float(fi(*x)) for fi in f])
        if frozen:
            r[1] = r[3] = 0.0
        return math.sqrt(x[0] / x_ss[0]) * r  # per 1/nu of the steady state

    out = {}
    for sign, fac in (("up", factor), ("down", 1 / factor)):
        x = x_ss * np.array([fac, 1, 1 / fac, 1])  # grain velocities scaled: theta x f, tau0 / f
        traj, h = [x.copy()], (t[1] - t[0]) / 8
        for _ in range(len(t) - 1):
            for _ in range(8):
                k1 = rhs(x)
                k2 = rhs(x + h / 2 * k1)
                k3 = rhs(x + h / 2 * k2)
                k4 = rhs(x + h * k3)
                x = x + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
            traj.append(x.copy())
        traj = np.array(traj)
        out[f"theta_{sign}"], out[f"T0_{sign}"] = traj[:, 0], traj[:, 0] * traj[:, 2]  # T0/T_ex = theta tau0
    out["theta_ss"], out["T0_ss"] = x_ss[0], x_ss[0] * x_ss[2]
    return out


def slope(traj: dict, t: np.ndarray, window) -> float:
    """The estimator of ``measure_slope`` on mean trajectories: the integrals of T0 and T over
    ``window``, each the kick up's minus the kick down's."""
    sel = (t >= window[0]) & (t <= window[1])
    iy, ix = (np.trapezoid(np.asarray(traj[f"{q}_up"])[sel] - np.asarray(traj[f"{q}_down"])[sel], t[sel])
              for q in ("T0", "theta"))
    return iy / ix


def main(argv=None) -> dict:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--point", choices=sorted(POINTS), default="elastic")
    ap.add_argument("--cycles", type=int, default=None, help="default: the scene's (elastic 400, inelastic 600)")
    args = ap.parse_args(argv)
    sc = POINTS[args.point]
    point, stem, cycles = sc.point, sc.stem, args.cycles or sc.cycles
    t0 = time.time()
    rec = measure_slope(point, CONFIG, factor=FACTOR, window=sc.window, duration=sc.duration, cycles=cycles)
    rec.update(wall_s=time.time() - t0, code=code_version())
    t = np.array(rec["t"])
    th = {name: slope(theory(point, t, FACTOR, frozen), t, sc.window) for name, frozen in
          (("sonine", False), ("gaussian", True))}
    kw = {k: np.array([getattr(point, k)]) for k in ("mu", "omega", "alpha", "alpha0", "phi", "tex")}
    lin = normal_solution.first_order(**kw)["Delta_theta0"][0]
    from sonine_gen.generated import state_d3

    rec["theory"] = {**th, "Delta_theta0_sonine": float(lin), "Delta_theta0_gaussian": float(
        state_d3.evaluate(**kw)["Delta_theta0"][0])}
    DOCS.mkdir(parents=True, exist_ok=True)
    (DOCS / f"{stem}.json").write_text(json.dumps(rec))
    z = {k: (rec["slope"] - v) / rec["slope_err"] for k, v in th.items()}
    lines = [
        "# The normal solution's slope dT0/dT by DSMC (issue 17, step 6)", "",
        f"Generated by `python -m reports.dsmc_normal_solution --point {args.point}` (docs/dsmc/{stem}.json). Point: "
        f"m0/m = {point.mu:g}, σ0/σ = {point.omega:g}, α = {point.alpha:g}, α0 = {point.alpha0:g}, φ = {point.phi:g}, "
        f"T_ex* = {point.tex:g}; "
        f"{CONFIG.n_grains} grains, {CONFIG.n_tracers} tracers, {cycles} kicks of θ by ×{FACTOR:g} and "
        f"×1/{FACTOR:g}, slope from the window t ν = {sc.window[0]:g}–{sc.window[1]:g} after each kick "
        f"({rec['wall_s'] / 60:.0f} min on one core).", "",
        "| | slope dT0/dT (kick ±, window) | (DSMC − theory)/σ |", "|---|---|---|",
        f"| DSMC | {rec['slope']:.4f} ± {rec['slope_err']:.4f} | |",
        f"| Sonine state (4 balances) | {th['sonine']:.4f} | {z['sonine']:+.1f} |",
        f"| Gaussian state (d1) | {th['gaussian']:.4f} | {z['gaussian']:+.1f} |", "",
        f"For small kicks the slope is τ0 + θΔθ0 (4.11's combination), with Δθ0 = {lin:.4f} on the Sonine state "
        f"and {rec['theory']['Delta_theta0_gaussian']:.4f} on the Gaussian one (d4).", ""]
    (DOCS / f"{stem}.md").write_text("\n".join(lines))
    print("\n".join(lines))
    return rec


if __name__ == "__main__":
    main()
