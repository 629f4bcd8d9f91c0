"""`make resonance`: where relax_ratio = 1 (the Delta_theta0 pole, docs/resonance.md) lies in
the (sigma0/sigma, m0/m) plane at the parameters of the paper's Figs. 13-17 (d = 3,
T_ex* = 0.1, alpha = alpha0 in {1, 0.8, 0.7}, phi in {0.2, 0.1}): m0/m at the pole for each
sigma0/sigma, bracketed on a grid in m0/m in [0.05, 50] and bisected."""

from __future__ import annotations

import numpy as np

import sonine_gen
from sonine_gen import resonance

OMEGAS = (0.5, 1.0, 1.5, 2.0, 3.0, 4.0)


def poles(omega, alpha, phi, tex=0.1):
    mu = np.geomspace(0.05, 50, 400)
    r = sonine_gen.evaluate(mu=mu, omega=omega, alpha=alpha, alpha0=alpha, phi=phi, tex=tex)["relax_ratio"]

    def f(m):
        return float(sonine_gen.evaluate(mu=m, omega=omega, alpha=alpha, alpha0=alpha, phi=phi, tex=tex)["relax_ratio"])

    return [resonance.find_pole(f, mu[i], mu[i + 1]) for i in np.where(np.diff(np.sign(r - 1)))[0]]


def main() -> int:
    print("m0/m at relax_ratio = 1 (T_ex* = 0.1), columns sigma0/sigma = " + ", ".join(map(str, OMEGAS)))
    for alpha in (1.0, 0.8, 0.7):
        for phi in (0.2, 0.1):
            cells = [",".join(f"{p:.4g}" for p in poles(om, alpha, phi)) or "-" for om in OMEGAS]
            print(f"  alpha = alpha0 = {alpha}, phi = {phi}:  " + "  ".join(f"{c:>8}" for c in cells))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
