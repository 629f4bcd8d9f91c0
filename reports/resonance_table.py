"""`make resonance`: where relax_ratio = 1 (the Delta_theta0 pole, docs/resonance.md) and
where detT_1 = nu1* + gamma0* - 2 gamma*/theta - zeta*/2 = 0 (the pole of D^T*[1]) lie in
the (sigma0/sigma, m0/m) plane at the parameters of the paper's Figs. 13-17 (d = 3,
T_ex* = 0.1, alpha = alpha0 in {1, 0.8, 0.7}, phi in {0.2, 0.1}): m0/m at each pole for
each sigma0/sigma, bracketed on a grid in m0/m in [0.05, 50] and bisected."""

from __future__ import annotations

import numpy as np

import sonine_gen
from sonine_gen.runtime import resonance

OMEGAS = (0.5, 1.0, 1.5, 2.0, 3.0, 4.0)


def poles(omega, alpha, phi, tex=0.1, cause="resonance"):
    """m0/m of the poles of cause ``cause`` (``resonance.denominators``: "resonance",
    relax_ratio = 1, or "determinant", detT_1 = 0) along sigma0/sigma = ``omega``."""
    mu = np.geomspace(0.05, 50, 400)

    def den(m):
        out = sonine_gen.evaluate(mu=m, omega=omega, alpha=alpha, alpha0=alpha, phi=phi, tex=tex)
        return resonance.denominators(out, 1)[cause]

    (cells,) = resonance.sign_change_cells(den(mu))
    return [resonance.bisect(lambda m: float(den(m)), mu[i], mu[i + 1]) for i in cells]


def main() -> int:
    for cause, what in (("resonance", "relax_ratio = 1"), ("determinant", "detT_1 = 0")):
        print(f"m0/m at {what} (T_ex* = 0.1), columns sigma0/sigma = " + ", ".join(map(str, OMEGAS)))
        for alpha in (1.0, 0.8, 0.7):
            for phi in (0.2, 0.1):
                cells = [",".join(f"{p:.4g}" for p in poles(om, alpha, phi, cause=cause)) or "-" for om in OMEGAS]
                print(f"  alpha = alpha0 = {alpha}, phi = {phi}:  " + "  ".join(f"{c:>8}" for c in cells))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
