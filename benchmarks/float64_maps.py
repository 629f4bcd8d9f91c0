"""`make maps`: numerical stability maps of the generated float64 code (issue 7, item 2).

Error of every output of the general scene against the 50-digit mpmath reference, in the
measure of :mod:`sonine_gen.validation.accuracy` (relative; for outputs that change sign, against the
size of their terms), over

* (1 - alpha, mu) on log scales, 1 - alpha in [1e-12, 0.7], mu in [1e-4, 1e4], alpha0 = alpha,
  for omega = 0.1, 1, 10;
* (1 - alpha0, mu) at alpha = 1 (elastic host, nearly elastic tracer), omega = 2;
* the neighbourhood of the mechanically equivalent point, mu - 1 and omega - 1 in
  +-[1e-12, 1e-1] and exactly 0;
* the exact limit points of ``sonine_gen.validation.accuracy.EXACT_POINTS`` (alpha = 1, mu = omega = 1,
  phi = 1e-12) and the dilute scene (phi = 0 at fixed lambda).

Writes docs/figures/float64_map{suffix}.png/.pdf (worst error over all outputs, per cell)
and docs/figures/float64_map{suffix}.csv (every point, every output).  ``--coarse`` is the
small version the test suite runs.
"""

from __future__ import annotations

import argparse
import csv
from pathlib import Path

import numpy as np

from sonine_gen.validation import accuracy
from sonine_gen.generated import tracer_d3, tracer_dilute_d3

ROOT = Path(__file__).resolve().parents[1]
FIG = ROOT / "docs" / "figures"
TARGET = 1e-12


def panels(coarse: bool) -> list[tuple[str, dict, tuple[str, str]]]:
    na, nm, ne = (5, 5, 2) if coarse else (13, 17, 6)
    out = [(f"alpha0 = alpha, omega = {om:g}", accuracy.alpha_mu_grid(na, nm, omega=om), ("1-alpha", "mu"))
           for om in (0.1, 1.0, 10.0)]
    out.append(("alpha = 1, omega = 2", accuracy.alpha0_mu_grid(na, nm, alpha=1.0, omega=2.0), ("1-alpha0", "mu")))
    out.append(("equivalent point, alpha = alpha0 = 0.9", accuracy.equivalent_grid(ne), ("mu-1", "omega-1")))
    return out


def evaluate_panel(points: dict, progress=None, dilute=False):
    """(errors per key as arrays of the panel's shape, reference, generated)."""
    shape = np.shape(points["mu"])
    fp = accuracy.flat(points)
    got = (tracer_dilute_d3 if dilute else tracer_d3).evaluate(**fp)
    ref = accuracy.reference_arrays(fp, progress=progress)
    keys = [k for k in got if k in ref]
    errs = {k: accuracy.error(k, got[k], ref).reshape(shape) for k in keys}
    return errs, ref, got


def run(coarse: bool = False, progress: bool = True) -> dict:
    """All panels and the exact points; returns {panel title: (points, errors)}."""
    res = {}
    for title, pts, axes in panels(coarse):
        errs, _, _ = evaluate_panel(pts, progress=title if progress else None)
        res[title] = (pts, errs, axes)
    ex = accuracy.stack(accuracy.EXACT_POINTS)
    errs, _, _ = evaluate_panel(ex, progress="exact points" if progress else None)
    res["exact points"] = (ex, errs, None)
    exd = accuracy.stack(accuracy.EXACT_DILUTE)
    errs, _, _ = evaluate_panel(exd, progress="dilute scene" if progress else None, dilute=True)
    res["dilute scene (phi = 0)"] = (exd, errs, None)
    return res


def worst_table(res: dict) -> list[tuple[str, float, str]]:
    """Per output key: the worst error over all panels and where."""
    rows = {}
    for title, (pts, errs, _) in res.items():
        fp = accuracy.flat(pts)
        for k, e in errs.items():
            e = e.ravel()
            i = int(np.argmax(e))
            if k not in rows or e[i] > rows[k][0]:
                where = ", ".join(f"{n}={fp[n][i]:.6g}" for n in fp)
                rows[k] = (float(e[i]), f"{title}: {where}")
    return [(k, v[0], v[1]) for k, v in rows.items()]


def write_csv(res: dict, path: Path) -> None:
    keys = sorted({k for _, errs, _ in res.values() for k in errs})
    with open(path, "w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(["panel", "mu", "omega", "alpha", "alpha0", "phi", "tex", "lam"] + keys)
        for title, (pts, errs, _) in res.items():
            fp = accuracy.flat(pts)
            n = len(fp["mu"])
            for i in range(n):
                row = [title] + [repr(float(fp[c][i])) if c in fp else "" for c in
                                 ("mu", "omega", "alpha", "alpha0", "phi", "tex", "lam")]
                row += [f"{errs[k].ravel()[i]:.3e}" if k in errs else "" for k in keys]
                w.writerow(row)


def plot(res: dict, path: Path) -> None:
    from sonine_gen.runtime.figures import pyplot, save

    plt = pyplot()
    grids = [(t, v) for t, v in res.items() if v[2] is not None]
    fig, axs = plt.subplots(1, len(grids), figsize=(4.0 * len(grids), 3.8), constrained_layout=True)
    for ax, (title, (pts, errs, (xl, yl))) in zip(axs, grids):
        e = np.max(np.stack(list(errs.values())), axis=0)
        le = np.log10(np.maximum(e, 1e-18))
        if xl == "mu-1":  # signed offsets: plot against the index, labelled by offset
            off = accuracy.signed_offsets((len(pts["mu"]) - 1) // 2)
            xs = ys = np.arange(len(off))
            ticks = [f"{o:.0e}" if o else "0" for o in off]
        else:
            xs, ys = np.log10(1 - pts[xl.split("-")[1]][:, 0]), np.log10(pts["mu"][0])
        im = ax.pcolormesh(ys, xs, le, vmin=-17, vmax=-8, cmap="viridis", shading="nearest")
        bad = np.argwhere(e > TARGET)
        for i, j in bad:
            ax.plot(ys[j], xs[i], "rx", ms=6)
        if xl == "mu-1":
            ax.set_xticks(ys[::2], ticks[::2], rotation=90, fontsize=6)
            ax.set_yticks(xs[::2], ticks[::2], fontsize=6)
            ax.set_xlabel("omega - 1")
            ax.set_ylabel("mu - 1")
        else:
            ax.set_xlabel("log10 mu")
            ax.set_ylabel(f"log10 ({xl})")
        ax.set_title(title, fontsize=8)
    fig.colorbar(im, ax=axs, label="log10 worst error over all outputs (x: above 1e-12)")
    save(fig, path)
    plt.close(fig)


def main(argv=None) -> list:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--coarse", action="store_true", help="small grids (the test suite's version)")
    ap.add_argument("--suffix", default="", help="file-name suffix, e.g. _before")
    ap.add_argument("--no-files", action="store_true")
    a = ap.parse_args(argv)
    res = run(a.coarse)
    table = sorted(worst_table(res), key=lambda r: -r[1])
    print(f"worst float64 error per output ({'coarse' if a.coarse else 'full'} maps; target {TARGET:g})")
    for k, e, where in table:
        flag = "  ABOVE TARGET" if e > TARGET else ""
        print(f"  {k:<11} {e:9.2e}  {where}{flag}")
    if not a.no_files:
        write_csv(res, FIG / f"float64_map{a.suffix}.csv")
        plot(res, FIG / f"float64_map{a.suffix}")
        print(f"wrote {FIG}/float64_map{a.suffix}.(png|pdf|csv)")
    return table


if __name__ == "__main__":
    main()
