"""Stability scan of the parameter box (Sec. VII; docs/stability.md, ``make figures``).

Tracer mode (6.7-6.8): rho0_k decays as exp(-s k^2 t') with s = D0*/(2 sqrt(2) mu), so the
homogeneous steady state is linearly stable wherever D0* > 0.  The scan samples the box of
``sweep.sample_box`` and records where either Sonine system itself fails: D0* <= 0, a
non-positive determinant, the D^T* rate detT_1 <= 0, relax_ratio < 1.
"""

from __future__ import annotations

import numpy as np

import sonine_gen
from sonine_gen.runtime.sweep import sample_box

KEYS = ("mu", "omega", "alpha", "alpha0", "phi", "tex")
#: outputs listed with each worst point
WORST_OUTPUTS = ("D0_1", "D0_2", "det0_2", "detT_1", "detT_2", "DT_1", "DT_2", "relax_ratio")
#: bins of the map: log10(m0/m) in [-2, 2], sigma0/sigma in [0.2, 5]
BINS = (np.linspace(-2, 2, 41), np.linspace(0.2, 5, 25))


def scan(n: int, seed: int):
    """(parameters, outputs) at ``n`` seeded points of the box."""
    p = sample_box(n, seed)
    return p, sonine_gen.evaluate(**p)


def binned(p, stat: str, weights, bins=BINS):
    """``weights`` over the (log10 mu, omega) cells of ``bins``: their maximum (``stat="max"``)
    or mean (``"mean"``); NaN in empty cells."""
    lmu = np.log10(p["mu"])
    cnt, _, _ = np.histogram2d(lmu, p["omega"], bins=bins)
    if stat == "max":
        out = np.full(cnt.shape, np.nan)
        ix = np.clip(np.digitize(lmu, bins[0]) - 1, 0, len(bins[0]) - 2)
        iy = np.clip(np.digitize(p["omega"], bins[1]) - 1, 0, len(bins[1]) - 2)
        np.fmax.at(out, (ix, iy), weights)
        return out
    s, _, _ = np.histogram2d(lmu, p["omega"], bins=bins, weights=weights.astype(float))
    return np.where(cnt > 0, s / np.maximum(cnt, 1), np.nan)


def criteria(out) -> dict:
    """Score per criterion (lowest first is worst) of the worst-point lists."""
    r0 = out["D0_2"] / out["D0_1"] - 1
    return {"max |D0_2/D0_1 - 1|": -np.abs(r0), "min D0_2": out["D0_2"],
            "min det0_2/(L11 L22)": out["det0_2"] / np.abs(out["nu1"] + out["gamma0"])
            / np.abs(out["nu4"] + 3 * out["gamma0"]),
            "min detT_1": out["detT_1"], "max |DT_2/DT_1 - 1|": -np.abs(out["DT_2"] / out["DT_1"] - 1)}


def worst_points(p, out, k: int = 5) -> list[list]:
    """The ``k`` worst points of each criterion: [criterion, parameters..., WORST_OUTPUTS...]."""
    rows = []
    for crit, score in criteria(out).items():
        for i in np.argsort(score)[:k]:
            rows.append([crit] + [float(p[key][i]) for key in KEYS] + [float(out[key][i]) for key in WORST_OUTPUTS])
    return rows


def summary(out, n: int) -> dict:
    """Counts and fractions of the failures over the ``n`` scanned points."""
    r0 = out["D0_2"] / out["D0_1"] - 1
    return {
        "points": n,
        "D0_1 <= 0": int((out["D0_1"] <= 0).sum()),
        "D0_2 <= 0": int((out["D0_2"] <= 0).sum()),
        "det0_2 <= 0": int((out["det0_2"] <= 0).sum()),
        "max |D0_2/D0_1 - 1|": float(np.abs(r0).max()),
        "fraction |D0_2/D0_1 - 1| > 0.05": float((np.abs(r0) > 0.05).mean()),
        "fraction detT_1 <= 0": float((out["detT_1"] <= 0).mean()),
        "fraction detT_2 <= 0": float((out["detT_2"] <= 0).mean()),
        "fraction relax_ratio < 1": float((out["relax_ratio"] < 1).mean()),
        "fraction |relax_ratio - 1| < 0.1": float((np.abs(out["relax_ratio"] - 1) < 0.1).mean()),
    }
