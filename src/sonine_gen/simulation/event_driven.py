"""A time-step-free Monte Carlo of the grains' homogeneous steady state: a second simulation
beside :mod:`simulation.dsmc`, written to test it where the two theories disagree (issue 17).

:mod:`simulation.dsmc` splits each step into bath(dt/2), collisions(dt), bath(dt/2).  Here there
is no step.  Collision candidates form a Poisson process of rate (N - 1)/2 n chi pi sigma^2 g_max
(the majorant frequency method); between its events every grain follows its own exact
Ornstein-Uhlenbeck process, so a grain is brought to the current time only when it is drawn
(and all of them at the sampling times).  A candidate pair (i, j) collides with probability
|g|/g_max, and the impact direction is then drawn from the hemisphere about g with density
proportional to sigma^.g, which together give the Enskog rate n chi sigma^2 Theta(s.g)(s.g).
g_max = 9 (T_ex/m)^(1/2) is not a strict bound: candidates above it (counted in ``over``)
collide with probability 1; at theta <= 1 that needs |g|^2/(2T) > 40, a Maxwellian tail of 1e-16.

Units and parameters are those of :mod:`simulation.dsmc` (m = sigma = T_ex = 1, ``Params.rates``).
Only the grains are simulated, and theta, a2 and the collision frequency are measured, in the
grains' rest frame (theta over the N - 1 internal degrees of freedom: no 1/N bias).  a2 comes
with the estimator of :mod:`simulation.dsmc` ((3/5) <v^4>/<v^2>^2 - 1 per sample, then averaged:
biased by -(2/3)/N, tests/simulation/test_event_driven.py) and, beside it, as the ratio of the
block's mean moments (unbiased at this order).  Pure Python in the event loop: 3-4 microseconds a
candidate.
"""

from __future__ import annotations

import math

import numpy as np

from sonine_gen.simulation.dsmc import D, Params

G_MAX = 9.0


def _directions(u1, u2, gx, gy, gz, g):
    """A unit vector with density ~ cos(angle to g) on the hemisphere about g."""
    c = math.sqrt(u1)
    s = math.sqrt(1.0 - u1)
    ph = 2.0 * math.pi * u2
    ex, ey, ez = gx / g, gy / g, gz / g
    # an orthonormal pair (a, b) perpendicular to e
    if abs(ex) < 0.9:
        ax, ay, az = 0.0, -ez, ey
    else:
        ax, ay, az = ez, 0.0, -ex
    na = math.sqrt(ax * ax + ay * ay + az * az)
    ax, ay, az = ax / na, ay / na, az / na
    bx, by, bz = ey * az - ez * ay, ez * ax - ex * az, ex * ay - ey * ax
    cp, sp = s * math.cos(ph), s * math.sin(ph)
    return (c * ex + cp * ax + sp * bx, c * ey + cp * ay + sp * by, c * ez + cp * az + sp * bz, c * g)


def run(params: Params, n_grains: int = 2000, *, t_burn: float = 100.0, t_run: float = 1000.0,
        sample_every: float = 0.5, n_blocks: int = 20, seed: int = 1) -> dict:
    """Burn in for ``t_burn`` then measure for ``t_run`` (both in mean free times tau_c at T_ex),
    sampling every ``sample_every`` tau_c; block means of theta and a2 with their standard errors."""
    if n_grains < 2:
        raise ValueError(f"n_grains must be an integer >= 2, got {n_grains!r}")
    k = params.rates()
    nchi, gam, q = k["n"] * k["chi"], k["gamma"], 0.5 * (1.0 + params.alpha)
    tau_c = k["tau_c"]
    rate = (n_grains - 1) / 2.0 * nchi * math.pi * G_MAX
    rng = np.random.default_rng(seed)
    v = rng.standard_normal((D, n_grains)).tolist()
    vx, vy, vz = v
    last = [0.0] * n_grains
    t = 0.0
    stats = {"candidates": 0, "collisions": 0, "over": 0}
    samples = []
    n_burn_coll = 0

    def bring_all(t_now):
        e = np.exp(-gam * (t_now - np.asarray(last)))
        w = np.sqrt(1.0 - e * e)
        out = []
        for comp in (vx, vy, vz):
            a = np.asarray(comp) * e + w * rng.standard_normal(n_grains)
            comp[:] = a.tolist()
            out.append(a)
        last[:] = [t_now] * n_grains
        return out

    t_end = (t_burn + t_run) * tau_c
    next_sample = t_burn * tau_c
    chunk = 200_000
    while t < t_end:
        dts = (rng.exponential(1.0, chunk) / rate).tolist()
        ii = rng.integers(0, n_grains, chunk).tolist()
        jj = rng.integers(1, n_grains, chunk).tolist()
        uu = rng.random((3, chunk)).tolist()
        xi = rng.standard_normal((6, chunk)).tolist()
        for n in range(chunk):
            t += dts[n]
            while t >= next_sample and next_sample <= t_end:
                if not samples:
                    n_burn_coll = stats["collisions"]
                a = bring_all(next_sample)
                # measured in the grains' rest frame: their mean velocity is a mode at T_ex that
                # collisions do not touch (simulation.dsmc, "The drift"); it is left in the dynamics
                u = [c - c.mean() for c in a]
                v2 = u[0] ** 2 + u[1] ** 2 + u[2] ** 2
                pi, pj = rng.integers(0, n_grains, (2, 2000))
                g_pairs = np.sqrt(sum((c[pi] - c[pj]) ** 2 for c in a))[pi != pj].mean()
                samples.append((v2.mean(), (v2 * v2).mean(), g_pairs, sum((c * c).mean() for c in a)))
                next_sample += sample_every * tau_c
            i = ii[n]
            j = (i + jj[n]) % n_grains
            for p, (x0, x1, x2) in ((i, (xi[0][n], xi[1][n], xi[2][n])), (j, (xi[3][n], xi[4][n], xi[5][n]))):
                e = math.exp(-gam * (t - last[p]))
                w = math.sqrt(1.0 - e * e)
                vx[p], vy[p], vz[p] = e * vx[p] + w * x0, e * vy[p] + w * x1, e * vz[p] + w * x2
                last[p] = t
            gx, gy, gz = vx[i] - vx[j], vy[i] - vy[j], vz[i] - vz[j]
            g = math.sqrt(gx * gx + gy * gy + gz * gz)
            stats["candidates"] += 1
            if g > G_MAX:
                stats["over"] += 1
            elif uu[0][n] * G_MAX > g:
                continue
            sx, sy, sz, sg = _directions(uu[1][n], uu[2][n], gx, gy, gz, g)
            dv = q * sg
            vx[i] -= dv * sx
            vy[i] -= dv * sy
            vz[i] -= dv * sz
            vx[j] += dv * sx
            vy[j] += dv * sy
            vz[j] += dv * sz
            stats["collisions"] += 1
            if t >= t_end:
                break
    out = {"tau_c": tau_c, **stats, **_summary(np.array(samples), n_blocks, n_grains)}
    # collisions per grain and unit time over the measurement, against n chi pi <|g|>
    out["nu_gg"] = 2 * (stats["collisions"] - n_burn_coll) / (n_grains * t_run * tau_c)
    out["nu_gg_enskog"] = float(nchi * math.pi * out.pop("mean_g"))
    return out


def _summary(m: np.ndarray, n_blocks: int, n_grains: int) -> dict:
    """Block means and standard errors of theta and both a2 estimators from the samples
    (rows: <u^2>, <u^4> of the velocities u about their mean, <|g|> over pairs, <v^2> in the lab
    frame), and the mean <|g|>; theta = N <u^2>/((N - 1) d), the temperature of the N - 1 internal
    degrees of freedom, and theta_lab = <v^2>/d, with the mean velocity's share."""
    per = D / (D + 2) * m[:, 1] / m[:, 0] ** 2 - 1
    blocks = np.array_split(np.arange(len(m)), n_blocks)
    ratio = [D / (D + 2) * m[s, 1].mean() / m[s, 0].mean() ** 2 - 1 for s in blocks]
    out = {"n_samples": len(m), "mean_g": m[:, 2].mean()}
    internal = n_grains / (n_grains - 1)
    for key, b in (("theta", [internal * m[s, 0].mean() / D for s in blocks]),
                   ("theta_lab", [m[s, 3].mean() / D for s in blocks]), ("a2", [per[s].mean() for s in blocks]),
                   ("a2_ratio_of_means", ratio)):
        out[key], out[key + "_err"] = float(np.mean(b)), float(np.std(b, ddof=1) / math.sqrt(n_blocks))
    return out
