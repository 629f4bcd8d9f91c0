"""Plot helpers (matplotlib, the ``plot`` extra): saving figures reproducibly and drawing
marginal segregation curves.  The paper's figures themselves are made by
``reports/paper_figures.py`` (``make figures``)."""

from __future__ import annotations

from pathlib import Path

import numpy as np


def pyplot():
    """matplotlib.pyplot on the non-interactive Agg backend."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def save(fig, path, dpi=110) -> list[Path]:
    """Save ``fig`` as PNG and PDF next to each other (``path`` without or with either
    suffix), without creation dates, so that regenerating gives the same bytes."""
    path = Path(path)
    base = path.with_suffix("") if path.suffix in (".png", ".pdf") else path
    base.parent.mkdir(parents=True, exist_ok=True)
    out = [base.with_suffix(".png"), base.with_suffix(".pdf")]
    fig.savefig(out[0], dpi=dpi, metadata={"Software": None})
    fig.savefig(out[1], metadata={"CreationDate": None, "ModDate": None, "Producer": None, "Creator": None})
    return out


def draw_marginal(ax, curve, style="-", color="C0", label=None, poles=True, pole_color="0.45", lw=1.6, alpha=1.0,
                  pole_ms=4, pole_zorder=3):
    """Draw the branches of a :class:`sonine_gen.runtime.segregate.MarginalCurve` on ``ax``
    (sigma0/sigma horizontal, m0/m vertical, log scale): where Lambda is meaningful in
    ``style``, where it is in doubt (``valid`` = 0: near the resonance, relax_ratio < 1, or
    the D^T* rate <= 0) thin dotted; with ``poles``, its poles as markers (x: Delta_theta0
    resonance, +: D^T* determinant) -- never as lines of Lambda = 0."""
    z = curve.zeros
    first = True
    for b in np.unique(z[:, 0]):
        o, m, ok = (z[z[:, 0] == b, k] for k in (1, 2, 4))
        ok = ok > 0
        # valid stretches in the given style; where Lambda is in doubt (validity) thin dotted,
        # reaching to the neighbouring valid points so that the two styles join
        doubt = ~ok
        dotted = doubt | np.r_[doubt[1:], False] | np.r_[False, doubt[:-1]]
        ax.plot(o, np.where(ok, m, np.nan), style, color=color, lw=lw, alpha=alpha, label=label if first else None)
        ax.plot(o, np.where(dotted, m, np.nan), ":", color=color, lw=min(lw, 1.0), alpha=alpha)
        first = False
    if poles and curve.poles:
        for cause, marker in (("resonance", "x"), ("determinant", "+")):
            pts = [(o, m) for o, m, c in curve.poles if c == cause]
            if pts:
                ref, n = curve.params["reference"], curve.params["order"]
                ax.plot(*zip(*pts), marker, color=pole_color, ms=pole_ms, ls="none", zorder=pole_zorder,
                        label=f"pole of Λ[{n}], {ref} ({'Δθ,0 resonance' if cause == 'resonance' else 'D^T* denominator'})")
    ax.set_yscale("log")
    ax.set_xlabel(r"$\sigma_0/\sigma$")
    ax.set_ylabel(r"$m_0/m$")


def plot_marginal(curve, path) -> list[Path]:
    """One marginal curve as a figure (``sonine-gen phase-diagram``)."""
    plt = pyplot()
    fig, ax = plt.subplots(figsize=(5.5, 4.2))
    draw_marginal(ax, curve, label=f"Λ[{curve.params['order']}] = 0 ({curve.params['reference']})")
    p = curve.params
    ax.set_title(f"α={p['alpha']}, α0={p['alpha0']}, φ={p['phi']}, T_ex*={p['tex']}, g*={p['g']}", fontsize=9)
    ax.legend(fontsize=7)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    out = save(fig, path)
    plt.close(fig)
    return out
