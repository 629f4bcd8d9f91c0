"""D^T*, D* and Lambda at Sonine orders 1..8, with the tracer's and the host's orders varied
separately, at representative points of the paper's systems -> docs/transport_orders.md.

Run: ``python -m reports.transport_orders`` (``make convergence`` runs it; about 6 minutes).  The host's order enters D^T*
and D* only through J0[f0, A] and J0[f0, C] (3.6, 3.8), so "host at 2" is the tracer's
N-th order with the paper's a*, c*, and "tracer at 2" is the paper's tracer system with the
host's N-th order a_vec, c_vec.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from reports.markdown import table
from sonine_gen.generated import host_d3, state_d3, tracer_d3
from sonine_gen.runtime import higher_order, host
from sonine_gen.runtime.evaluate import evaluate, segregation_factors

OUT = Path(__file__).resolve().parents[1] / "docs" / "transport_orders.md"
CHART = OUT.parent / "figures" / "transport_orders_paper.png"
N_MAX = 8  # the tables stop at 8: the steps there are <= 1e-5 (host.MAX_HOST_ORDER = 12 is available)
STATE = higher_order.STATE_KEYS
HOST = host.STATE_KEYS
#: (label, inputs): light, heavy and large intruders at moderate density and inelasticity
POINTS = [
    ("light, mu = 0.1", dict(mu=0.1, omega=0.5, alpha=0.8, alpha0=0.8, phi=0.2, tex=1.0)),
    ("heavy, mu = 8", dict(mu=8.0, omega=2.0, alpha=0.8, alpha0=0.8, phi=0.2, tex=1.0)),
    ("heavy, dense, mu = 8", dict(mu=8.0, omega=2.0, alpha=0.8, alpha0=0.8, phi=0.4, tex=1.0)),
    ("inelastic, mu = 4", dict(mu=4.0, omega=1.5, alpha=0.5, alpha0=0.5, phi=0.1, tex=10.0)),
]


def orders(p: dict, host_of, n_tracer: int = N_MAX) -> dict:
    """D^T*, D*, Lambda at tracer orders 1..n_tracer with the host at host_of(n)."""
    s = state_d3.evaluate(**p)
    h = host_d3.evaluate(alpha=p["alpha"], phi=p["phi"], tex=p["tex"])
    hst = {k: np.float64(h[k]) for k in HOST}
    vec = {n: host.solve(host_of(n), alpha=np.float64(p["alpha"]), **hst) for n in range(2, n_tracer + 1)}
    r = higher_order.transport_orders(n_tracer, vec, mu=p["mu"], omega=p["omega"], alpha0=p["alpha0"],
                                      phi=p["phi"], **{k: float(s[k]) for k in STATE})
    lam = segregation_factors(r["DT"], r["D0"], r["D"], float(s["pstar"]), float(s["xi"]))[0]
    return {"DT": r["DT"], "D": r["D"], "Lambda": lam}


N_PAPER = 6  # the order taken as converged for the paper's systems (the tables above: <= 1e-5 from 8)


def _relative(vals: dict, key: str, n: int):
    """|X[n]/X[N_PAPER] - 1| for X = key, elementwise."""
    return np.abs(vals[f"{key}_{n}"] / vals[f"{key}_{N_PAPER}"] - 1)


def paper_systems_section() -> list[str]:
    """D^T*, D*, Lambda at orders 1, 2 against order N_PAPER along the curves of Figs. 1-4
    (alpha = alpha0) and 9-12 (alpha0), and the share of each Fig. 13-17 plane (coarse grid)
    where Lambda[2] is off by > 1 %, > 10 % or has the other sign."""
    from reports.paper_figures import FIG1_4, FIG9_12, FIG9_12_SYSTEMS, MU_RANGE, OMEGA, PHASE, PHASE_TEX

    a = np.linspace(0.5, 1.0, 11)
    curves = [(f"Figs. 1-4, (m0/m, s0/s) = ({mu:g}, {om:g}), alpha = alpha0", dict(
        mu=mu, omega=om, alpha=a, alpha0=a, phi=FIG1_4["phi"], tex=FIG1_4["tex"])) for mu, om in FIG1_4["systems"]]
    systems = sorted({s for v in FIG9_12_SYSTEMS.values() for s in v})
    curves += [(f"Figs. 9-12, ({mu:g}, {om:.3g}), alpha0 (alpha = {FIG9_12['alpha']})", dict(
        mu=mu, omega=om, alpha0=a, **FIG9_12)) for mu, om in systems]
    rows, errs = [], []
    for label, p in curves:
        v = evaluate(**p, order=N_PAPER)
        for key in ("DT", "D", "Lambda"):
            e1, e2 = _relative(v, key, 1), _relative(v, key, 2)
            errs.append((label, key, e1, e2))
            rows.append([label, key, f"{e1.max():.2%}", f"{e2.max():.2%}", f"{a[e2.argmax()]:.2f}",
                         ">10 %" if e2.max() > 0.1 else (">1 %" if e2.max() > 0.01 else "")])
    paper_chart(a, errs, CHART)
    out = ["## The paper's systems: how far the first and second Sonine are from order 6", "",
           f"Largest |X[k]/X[{N_PAPER}] - 1| along each curve (11 points in [0.5, 1]), host at the tracer's order.", "",
           *table(["curve", "X", "k = 1", "k = 2", "at", "mark"], rows), "",
           f"![first and second Sonine against order {N_PAPER}](figures/{CHART.name})", ""]
    om, mu = np.linspace(OMEGA[0], OMEGA[-1], 8), np.geomspace(*MU_RANGE, 12)
    O, M = np.meshgrid(om, mu, indexing="ij")
    rows = []
    for fig_no, (alpha, phis, g) in PHASE.items():
        for phi in phis:
            v = evaluate(mu=M, omega=O, alpha=alpha, alpha0=alpha, phi=phi, tex=PHASE_TEX, order=N_PAPER)
            gf = 0.0 if np.isinf(g) else g
            lam = {n: (v[f"Lambda_g_{n}"] * np.sign(g) if np.isinf(g) else v[f"Lambda_{n}"] + gf * v[f"Lambda_g_{n}"])
                   for n in (2, N_PAPER)}
            ok = sonine_validity(v)
            err = np.abs(lam[2] / lam[N_PAPER] - 1)[ok]
            flip = (np.sign(lam[2]) != np.sign(lam[N_PAPER]))[ok]
            rows.append([f"{fig_no}", f"{alpha}", f"{phi}", "-inf" if np.isinf(g) else f"{g:g}", f"{ok.sum()}",
                         f"{(err > 0.01).mean():.0%}", f"{(err > 0.1).mean():.0%}", f"{flip.sum()}"])
    return out + [f"## Figs. 13-17: Lambda[2] against Lambda[{N_PAPER}] on a coarse grid", "",
                  f"8 x 12 points (sigma0/sigma in [{OMEGA[0]}, {OMEGA[-1]}], m0/m log-spaced in {MU_RANGE}), where",
                  f"`validity(order={N_PAPER})` holds; for g* = -inf the sign is that of -Lambda_g. 'other sign': the",
                  "second Sonine puts the point on the other side of a BNE/RBNE boundary.", "",
                  *table(["Fig.", "alpha", "phi", "g*", "valid points", "> 1 %", "> 10 %", "other sign"], rows), ""]


def paper_chart(a, errs, path: Path):
    """|X[k]/X[N_PAPER] - 1| against alpha (Figs. 1-4) or alpha0 (Figs. 9-12), k = 1 dashed,
    k = 2 solid, one panel per X, with the 1 % and 10 % marks."""
    from sonine_gen.runtime.figures import pyplot, save

    plt = pyplot()
    keys = ("DT", "D", "Lambda")
    fig, axes = plt.subplots(1, 3, figsize=(13, 4), sharey=True)
    labels = list(dict.fromkeys(e[0] for e in errs))
    for (label, key, e1, e2) in errs:
        ax, c = axes[keys.index(key)], f"C{labels.index(label)}"
        ax.semilogy(a, np.maximum(e2, 1e-9), "-o", color=c, ms=3, label=label.replace("alpha0", "α0").replace("alpha", "α"))
        ax.semilogy(a, np.maximum(e1, 1e-9), "--", color=c)
    for ax, key in zip(axes, keys):
        for level in (0.01, 0.1):
            ax.axhline(level, color="0.5", lw=0.8, ls=":")
        ax.set_title(f"|{key}[k]/{key}[{N_PAPER}] − 1|: k = 2 solid, k = 1 dashed", fontsize=9)
        ax.set_xlabel("α (Figs. 1–4) or α0 (Figs. 9–12)")
        ax.grid(alpha=0.3)
    axes[0].legend(fontsize=6)
    fig.tight_layout()
    save(fig, path.with_suffix(""))
    plt.close(fig)


def sonine_validity(v: dict):
    from sonine_gen.runtime.resonance import validity

    return validity(v, order=N_PAPER)["valid"]


def rate_section(n_box: int = 20000, n_each: int = 12, order: int = 6) -> list[str]:
    """Does the flag detT_1 <= 0 keep its meaning at order N?  Points of a seeded box where
    detT_1 <= 0 and where 0 < detT_1 < 0.1 (nu1* + gamma0*), with the N-th order's slowest
    rate rateT_N and the sign of its determinant."""
    rng = np.random.default_rng(7)
    p = dict(mu=np.exp(rng.uniform(-3, 3, n_box)), omega=np.exp(rng.uniform(-1, 1, n_box)),
             alpha=rng.uniform(0.3, 1, n_box), alpha0=rng.uniform(0.3, 1, n_box), phi=rng.uniform(0.01, 0.5, n_box),
             tex=np.exp(rng.uniform(-3, 6, n_box)))
    g = tracer_d3.evaluate(**p)
    x = g["detT_1"] / (g["nu1"] + g["gamma0"])
    neg, small = np.nonzero(x <= 0)[0], np.nonzero((x > 0) & (x < 0.1))[0]
    sel = np.r_[neg[:n_each], small[:n_each]]
    e = evaluate(**{k: v[sel] for k, v in p.items()}, order=order)
    rate = (g["nu1"] + g["gamma0"])[sel]
    rows, flips = [], 0
    for i, j in enumerate(sel):
        r = [e[f"rateT_{k}"][i] / rate[i] for k in range(3, order + 1)]
        flips += (r[-1] <= 0) != (x[j] <= 0)
        rows.append([f"{p['mu'][j]:.3g}", f"{x[j]:+.3f}", *[f"{v:+.3f}" for v in r],
                     " ".join(f"{np.sign(e[f'detT_{k}'][i]):+.0f}" for k in range(3, order + 1))])
    head = ["m0/m", "detT_1/(nu1*+gamma0*)", *[f"rateT_{k}/(nu1*+gamma0*)" for k in range(3, order + 1)],
            f"sign detT_3..{order}"]
    return ["## Does `detT_1 <= 0` keep its meaning at higher order?", "",
            f"Of {n_box} seeded points of the box (m0/m in [e^-3, e^3], sigma0/sigma in [1/e, e], alpha, alpha0 in",
            "[0.3, 1], phi in [0.01, 0.5], T_ex* in [e^-3, e^6]), "
            f"{len(neg)} have detT_1 <= 0. At {n_each} of them and {n_each} with 0 < detT_1 < 0.1 (nu1* + gamma0*):",
            "the slowest rate of the N-th order D^T* system (`rateT_N`, the smallest real part of the eigenvalues",
            "of G0^-1 R_T; rateT_1 = detT_1) and the sign of its determinant.", "",
            *table(head, rows), "",
            f"The sign of rateT_{order} differs from that of detT_1 at {flips} of {len(sel)} points. The slowest rate",
            "stays within a few per cent of detT_1 (relative to nu1* + gamma0*), so the flag keeps its meaning, with",
            "rateT_N in place of detT_1 at order N (`sonine_gen.validity(out, order=N)`); the determinant's sign does",
            "not (it is (-1)^(number of negative rates) and flips where detT_1 is far from 0)."]


def unconverged_section(n_box: int = 60, order: int = 8, bound: float = 1e-4) -> list[str]:
    """Where even order ``order`` has not converged: seeded box points (the box of
    :func:`rate_section`) at which the last step |X[order] - X[order-1]| exceeds ``bound``
    relative to |X[order]| for X = D^T*, D*, Lambda (the series converge monotonically or
    with shrinking oscillations where they converge, so the last step bounds the remainder
    to within a small factor)."""
    from sonine_gen.runtime.resonance import validity

    rng = np.random.default_rng(8)
    p = dict(mu=np.exp(rng.uniform(-3, 3, n_box)), omega=np.exp(rng.uniform(-1, 1, n_box)),
             alpha=rng.uniform(0.3, 1, n_box), alpha0=rng.uniform(0.3, 1, n_box), phi=rng.uniform(0.01, 0.5, n_box),
             tex=np.exp(rng.uniform(-3, 6, n_box)))
    e = evaluate(**p, order=order)
    ok = validity(e, order=order)["valid"]
    step = {k: np.abs(e[f"{k}_{order}"] - e[f"{k}_{order - 1}"]) / np.abs(e[f"{k}_{order}"]) for k in ("DT", "D", "Lambda")}
    worst = np.max(list(step.values()), axis=0)
    rows = [[f"{p['mu'][i]:.3g}", f"{p['omega'][i]:.3g}", f"{p['alpha'][i]:.2f}", f"{p['alpha0'][i]:.2f}",
             f"{p['phi'][i]:.2f}", f"{p['tex'][i]:.3g}", *[f"{step[k][i]:.1e}" for k in step], "yes" if ok[i] else "no"]
            for i in np.argsort(-worst) if worst[i] > bound]
    return [f"## Where order {order} has not converged", "",
            f"{n_box} seeded points of the same box; a quantity counts as converged at order {order} when its last step",
            f"|X[{order}] - X[{order - 1}]| is at most {bound:g} of |X[{order}]|.  {int((worst > bound).sum())} points exceed",
            f"that for D^T*, D* or Lambda, {int((ok & (worst > bound)).sum())} of them where `validity(order={order})` holds",
            f"(of {int(ok.sum())} valid points).  Largest step first:", "",
            *table(["m0/m", "s0/s", "alpha", "alpha0", "phi", "T_ex*", "step DT", "step D", "step Lambda", "valid"], rows),
            "", "Median last step over the valid points: " + ", ".join(
                f"{k} {np.median(step[k][ok]):.1e}" for k in step) + ".", ""]


def main() -> None:
    lines = ["# D^T*, D* and Lambda beyond the second Sonine approximation", "",
             "Generated by `python -m reports.transport_orders` (reports/transport_orders.py). Each row is one",
             "quantity at tracer Sonine orders 1..8; *host = tracer* is `sonine_gen.evaluate(order=N)`, *host at 2*",
             "keeps the paper's a*, c* (a5, a6), *tracer at 2* keeps the paper's 2x2 tracer system with the host's",
             "N-th order coefficients. The last column is the relative change of the final order against order 2.",
             ""]
    header = ["point", "quantity", "variant"] + [f"[{n}]" for n in range(1, N_MAX + 1)] + ["[8]/[2] - 1"]
    rows = []
    for label, p in POINTS:
        same, host2 = orders(p, lambda n: n), orders(p, lambda n: 2)
        tracer2 = {k: [orders(p, lambda n, nh=nh: nh, 2)[k][1] for nh in range(2, N_MAX + 1)] for k in ("DT",)}
        for key in ("DT", "D", "Lambda"):
            for variant, vals in (("host = tracer", same[key]), ("host at 2", host2[key])):
                cells = [f"{v:.6g}" for v in vals]
                rows.append([label, key, variant] + cells + [f"{vals[-1] / vals[1] - 1:+.2%}"])
        t2 = tracer2["DT"]
        rows.append([label, "DT", "tracer at 2"] + ["", *[f"{v:.6g}" for v in t2]] + [f"{t2[-1] / t2[0] - 1:+.2%}"])
    lines += table(header, rows)
    lines += ["", *paper_systems_section(), *unconverged_section(), *rate_section()]
    OUT.write_text("\n".join(lines) + "\n")
    print(f"wrote {OUT}")


if __name__ == "__main__":
    main()
