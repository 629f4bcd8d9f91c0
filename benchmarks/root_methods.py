"""`make maps` (second part): the root methods for theta (2.18) and tau0 (2.29) side by side.

theta, from 2.18 written as v^3 - v = eps (v = theta^(-1/2), eps = zeta*/(2 lambda)):

* ``Cardano (printed 2.20.1)``: theta = (Xi^(1/3) + Xi^(-1/3) - 1)^2 / (9 eps^2), complex Xi
  for eps < 2/(3 sqrt 3) (numpy complex arithmetic, as a reader would code it);
* ``stable closed form``: v from the trigonometric (eps < 2/(3 sqrt 3)) or real Cardano form,
  then u = v - 1 = eps / (v (v + 1)) (the cubic factored: no difference of nearly equal
  numbers), theta = (1 + u)^-2;
* ``Newton from the safe start``: the monotone Newton iteration on u^3 + 3u^2 + 2u = eps
  (docs/steady_state.md);
* ``closed form + Newton (generated)``: the stable closed form as ``Root.guess``, one Newton
  step from it, then the monotone iteration (which stops at once): the generated module;
* ``mpmath findroot``: 50 digits (the reference, per point).

tau0 (no closed form): Newton on tau0 itself (the generated code before issue 7), Newton on
x = tau0 - 1 with the rewritten bracket from the safe start, the same from the guess with the
factor sqrt(1 + tau0/mu) frozen twice (the generated code now), mpmath findroot.  The error
is that of 1 - theta and of tau0 - 1 (the small quantities), relative, against 50 digits,
on points with 1 - alpha log-uniform in [1e-12, 0.7].
"""

from __future__ import annotations

import argparse
import statistics
import time

import mpmath as mp
import numpy as np

from sonine_gen.validation import reference
from sonine_gen.generated import tracer_d3
from sonine_gen.generated._runtime import _monotone_newton

SQ3 = np.sqrt(3.0)


def theta_cardano_printed(eps):
    """2.20.1-2.20.2 as printed (complex Xi below the discriminant's zero)."""
    e = eps.astype(complex)
    xi = (3 * SQ3 * np.sqrt(27 * e**4 - 4 * e**2) + 27 * e**2 - 2) / 2
    c = xi ** (1 / 3)
    return ((c + 1 / c - 1) ** 2 / (9 * e**2)).real


def u_stable(eps):
    """u = theta^(-1/2) - 1 from the closed form of v^3 - v = eps, then u = eps/(v(v+1))."""
    small = eps < 2 / (3 * SQ3)
    es = np.where(small, eps, 0.0)
    v_trig = 2 / SQ3 * np.cos(np.arccos(1.5 * SQ3 * es) / 3)
    el = np.where(small, 1.0, eps)
    r = np.sqrt(el**2 / 4 - 1 / 27)
    v_card = np.cbrt(el / 2 + r) + np.cbrt(el / 2 - r)
    v = np.where(small, v_trig, v_card)
    return eps / (v * (v + 1))


def u_newton(eps, guess=False):
    """Monotone Newton from the safe start; with ``guess``, from the closed form polished by
    one Newton step (Root.guess: what the generated module does)."""
    def f(u):
        return u**3 + 3 * u**2 + 2 * u - eps, 3 * u**2 + 6 * u + 2

    g = u_stable(eps) if guess else None
    return _monotone_newton(f, np.minimum(eps / 2, np.cbrt(eps)), guess=g)


def sample(n, seed=5):
    rng = np.random.default_rng(seed)
    return {"mu": 10 ** rng.uniform(-2, 2, n), "omega": rng.uniform(0.2, 5, n),
            "alpha": 1 - 10 ** rng.uniform(-12, np.log10(0.7), n), "alpha0": 1 - 10 ** rng.uniform(-12, np.log10(0.7), n),
            "phi": rng.uniform(0.01, 0.45, n), "tex": 10 ** rng.uniform(-3, 2, n)}


def _pieces(p):
    """eps = zeta*/(2 lambda) of 2.18 and what the tau0 residual needs (2.27: K, M, M0;
    gamma0*), from the generated module's closures and chi0 of 5.2."""
    g = tracer_d3.evaluate(**p)
    eps = g["zeta"] / (2 * g["gamma"] * np.sqrt(g["theta"]))  # lambda = gamma* theta^(1/2)
    M, M0 = 1 / (1 + p["mu"]), p["mu"] / (1 + p["mu"])
    K = 8 * np.sqrt(np.pi) / 3 * reference.chi0(p["phi"], p["omega"]) * M * ((1 + p["omega"]) / 2) ** 2 * (1 + p["alpha0"])
    return eps, K, M, M0, g["gamma0"]


def tau0_newton_tau(p, u, K, M, M0, g0):
    """Newton on tau0: residual tau0 zeta0*(tau0) + 2 gamma0* (tau0 - 1/theta), 2.27 as printed."""
    mu, a0 = p["mu"], p["alpha0"]
    th = (1 + u) ** -2.0

    def f(t):
        b = mu / t
        w = np.sqrt((1 + b) / b)
        z0 = K * w * (1 - M * (1 + b) * (1 + a0) / 2)
        dz0 = K * (-(1 / (2 * w)) / b**2 * (1 - M * (1 + b) * (1 + a0) / 2) - w * M * (1 + a0) / 2) * (-mu / t**2)
        return t * z0 + 2 * g0 * (t - 1 / th), z0 + t * dz0 + 2 * g0

    c = M * (1 + a0) / 2
    return _monotone_newton(f, np.maximum(1 / th, c * mu / (1 - c))) - 1


def tau0_newton_x(p, u, K, M, M0, g0, guess=False):
    """Newton on x = tau0 - 1 with 2 - M(1+beta)(1+alpha0) = (1-alpha0) + (1+alpha0) M0 x/tau0;
    with ``guess``, from the root of the residual with sqrt(1 + tau0/mu) frozen twice, polished
    by one Newton step (what the generated module does)."""
    mu, a0 = p["mu"], p["alpha0"]
    om0 = 1 - a0
    a_lin = om0 + (1 + a0) * M0

    def f(x):
        t = 1 + x
        b = mu / t
        w = np.sqrt((1 + b) / b)
        s = om0 + (1 + a0) * M0 * x / t
        dw = -(1 / (2 * w)) / b**2 * (-mu / t**2)
        ds = (1 + a0) * M0 / t**2
        z0, dz0 = K * w * s / 2, K * (dw * s + w * ds) / 2
        return t * z0 + 2 * g0 * (x - u * (u + 2)), z0 + t * dz0 + 2 * g0

    c = M * (1 + a0) / 2
    start = np.maximum(u * (u + 2), -om0 / (2 * (1 - c)))
    g = None
    if guess:
        def linear_root(x):  # residual = P(x) ((1 - alpha0) + a x) + 2 gamma0* (x - u(u+2)), P frozen at x
            P = K / 2 * np.sqrt((1 + x + mu) / mu)
            return (2 * g0 * u * (u + 2) - P * om0) / (P * a_lin + 2 * g0)

        g = linear_root(linear_root(start))
    return _monotone_newton(f, start, guess=g)


def median_time(fn, repeats=5):
    fn()
    ts = []
    for _ in range(repeats):
        t = time.perf_counter()
        fn()
        ts.append(time.perf_counter() - t)
    return statistics.median(ts)


def main(argv=None) -> list[tuple]:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--points", type=int, default=10**5, help="points for the float64 timings")
    ap.add_argument("--ref-points", type=int, default=300, help="points compared with mpmath")
    a = ap.parse_args(argv)
    p = sample(a.points)
    eps, K, M, M0, g0 = _pieces(p)
    u_ref_pts = {k: v[: a.ref_points] for k, v in p.items()}
    # 50-digit references of 1 - theta and tau0 - 1 (reference._State: findroot at 50 digits)
    t_mp = time.perf_counter()
    one_m_theta, x_ref = [], []
    for i in range(a.ref_points):
        with mp.workdps(50):
            st = reference._State(*(mp.mpf(float(u_ref_pts[k][i])) for k in ("mu", "omega", "alpha", "alpha0", "phi", "tex")))
            th = st.theta()
            t0 = st.tau0(th)
            one_m_theta.append(float(1 - th))
            x_ref.append(float(t0 - 1))
    t_mp = (time.perf_counter() - t_mp) / a.ref_points
    one_m_theta, x_ref = np.array(one_m_theta), np.array(x_ref)
    n = a.ref_points

    def err(got, ref):
        return float(np.max(np.abs(got[:n] - ref) / np.abs(ref)))

    def err_full(got, ref, full):  # relative to theta (tau0) itself
        return float(np.max(np.abs(got[:n] - ref) / full))

    rows = []
    u_n = u_newton(eps)
    u_g = u_newton(eps, guess=True)
    for name, fn in (("Cardano (printed 2.20.1)", lambda: 1 - theta_cardano_printed(eps)),
                     ("stable closed form", lambda: 1 - (1 + u_stable(eps)) ** -2.0),
                     ("Newton from the safe start", lambda: 1 - (1 + u_newton(eps)) ** -2.0),
                     ("closed form + Newton (generated)", lambda: 1 - (1 + u_newton(eps, True)) ** -2.0)):
        t = median_time(fn) / a.points
        got = fn()
        if name != "Cardano (printed 2.20.1)":  # 1 - theta from u without cancellation
            uu = {"stable closed form": u_stable(eps), "Newton from the safe start": u_n}.get(name, u_g)
            got = uu * (uu + 2) / (1 + uu) ** 2
        rows.append(("theta", name, t, err(got, one_m_theta), err_full(got, one_m_theta, 1 - one_m_theta)))
    rows.append(("theta", "mpmath findroot (50 digits)", t_mp, 0.0, 0.0))
    for name, fn in (("Newton on tau0 (printed 2.27)", lambda: tau0_newton_tau(p, u_n, K, M, M0, g0)),
                     ("Newton on tau0 - 1, safe start", lambda: tau0_newton_x(p, u_n, K, M, M0, g0)),
                     ("tau0 - 1 from the guess (generated)", lambda: tau0_newton_x(p, u_n, K, M, M0, g0, True))):
        rows.append(("tau0", name, median_time(fn) / a.points, err(fn(), x_ref), err_full(fn(), x_ref, 1 + x_ref)))
    rows.append(("tau0", "mpmath findroot (50 digits)", t_mp, 0.0, 0.0))
    print(f"root methods: cost per point ({a.points} points, medians of 5) and max relative error of "
          f"1 - theta / tau0 - 1 against 50 digits ({n} points, 1 - alpha, 1 - alpha0 in [1e-12, 0.7])")
    print(f"  {'root':<6} {'method':<32} {'s/point':>10} {'1-theta, tau0-1':>16} {'theta, tau0':>12}")
    for r in rows:
        print(f"  {r[0]:<6} {r[1]:<32} {r[2]:10.2e} {r[3]:16.2e} {r[4]:12.2e}")
    return rows


if __name__ == "__main__":
    main()
