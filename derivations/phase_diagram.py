"""`make phase`: marginal segregation points (Lambda = 0, eq. 8.3) and the Delta_theta0
resonance (relax_ratio = 1) in the (sigma0/sigma, m0/m) plane, at the parameters of the
paper's Figs. 13-17 (d = 3, T_ex* = 0.1, alpha = alpha0, first Sonine), for |g*| -> 0
(Lambda_1 = 0), g* = -1 (Lambda_1 - Lambda_g_1 = 0) and |g*| -> oo (Lambda_g_1 = 0).

Along m0/m at each sigma0/sigma every sign change of Lambda is bracketed and classified:
a *zero* (a marginal point, bisected to 1e-10) or a *pole* -- across relax_ratio = 1 (the
resonance, docs/resonance.md), or where |Lambda| at the bracket's midpoint exceeds its ends
(the D^T* determinant).  Poles are drawn as lines, never as marginal curves.
Writes docs/figures/phase_resonance.png and prints how many points of each kind it found.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

import resonance_table  # noqa: E402  (derivations/, the script's folder)
import sonine_gen
from sonine_gen.resonance import bisect, sign_changes

OUT = Path(__file__).resolve().parents[1] / "docs" / "figures"
CASES = [(1.0, 0.2), (0.8, 0.2), (0.7, 0.2), (1.0, 0.1), (0.8, 0.1), (0.7, 0.1)]
REGIMES = {"|g*|->0": 0.0, "g*=-1": -1.0, "|g*|->oo": None}


def lam(out, g):
    return out["Lambda_g_1"] if g is None else out["Lambda_1"] + g * out["Lambda_g_1"]


def classify(omegas, alpha, phi, g, tex=0.1):
    mu = np.geomspace(0.05, 50, 300)
    zeros, poles = [], []
    for om in omegas:
        kw = dict(omega=om, alpha=alpha, alpha0=alpha, phi=phi, tex=tex)
        out = sonine_gen.evaluate(mu=mu, **kw)
        f = lam(out, g)

        def F(m):
            return float(lam(sonine_gen.evaluate(mu=m, **kw), g))

        for kind, lo, hi in sign_changes(mu, f, out["relax_ratio"], F):
            if kind == "pole":
                poles.append((om, 0.5 * (lo + hi)))
            else:
                zeros.append((om, bisect(F, lo, hi, tol=1e-10)))
    return zeros, poles


def main() -> int:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    np.seterr(divide="ignore", invalid="ignore")  # bisection may land on the pole itself (inf there)
    omegas = np.linspace(0.3, 4.0, 38)
    fig, axes = plt.subplots(2, 3, figsize=(13, 8), sharex=True, sharey=True)
    for ax, (alpha, phi) in zip(axes.flat, CASES):
        for (name, g), color in zip(REGIMES.items(), ("C0", "C2", "C1")):
            zeros, poles = classify(omegas, alpha, phi, g)
            if zeros:
                ax.plot(*zip(*zeros), ".", color=color, ms=4, label=f"Λ=0, {name}")
            print(f"alpha=alpha0={alpha}, phi={phi}, {name}: {len(zeros)} zeros, {len(poles)} poles")
        curve = [(om, p) for om in omegas for p in resonance_table.poles(om, alpha, phi)]
        ax.plot(*zip(*curve), "-", color="red", lw=1.5, label="relax_ratio = 1 (pole)")
        ax.set_title(f"α = α0 = {alpha}, φ = {phi}, T_ex* = 0.1")
        ax.set_yscale("log")
        ax.grid(alpha=0.3)
    for ax in axes[-1]:
        ax.set_xlabel("σ0/σ")
    for ax in axes[:, 0]:
        ax.set_ylabel("m0/m")
    axes.flat[0].legend(fontsize=7)
    fig.suptitle("Marginal segregation points (Λ[1] = 0, dots) and the Δθ,0 resonance relax_ratio = 1 (red line)")
    fig.tight_layout()
    OUT.mkdir(parents=True, exist_ok=True)
    fig.savefig(OUT / "phase_resonance.png", dpi=110)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
