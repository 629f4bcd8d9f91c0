"""Issue 16's alternative, measured: the tracer's collision matrix J from exact finite sums of
Lindenfeld-Shizgal type (``sonine_gen.validation.bracket_sums``: elastic, tau0 = 1) against
the generated Chebyshev tables, at order N = 8 and mass ratios 1e-4 .. 1e4.

For each mass ratio: the float64 error of
* the sums as such codes run them (every term in float64, unmerged),
* the sums merged into one polynomial per element in the monomials F^a G^b M1^c M2^d
  (exact coefficients rounded once; the form a code generator would print),
* the generated tables (``_orders.moments`` at delta = 0),
each against the exact sums (Fractions), relative to the diagonal scale sqrt|J_kk J_ll|;
and the cost per point of the merged polynomial (one matrix product of its monomial basis, as
the tables are evaluated) against the tables, on 10^5 points on one core.

    python -m benchmarks.bracket_sums [--order 8] [--csv docs/figures/bracket_sums.csv]
"""

from __future__ import annotations

import argparse
import csv
from collections import defaultdict
from fractions import Fraction
from pathlib import Path

import numpy as np

from benchmarks.bench_evaluate import median_time
from sonine_gen.generated import _orders
from sonine_gen.generated import tracer_orders_tables_d3 as tables
from sonine_gen.validation import bracket_sums as bs

MASS_RATIOS = (Fraction(1, 10**4), Fraction(1, 10**3), Fraction(1, 100), Fraction(1, 10), Fraction(1, 3), Fraction(1),
               Fraction(3), Fraction(10), Fraction(100), Fraction(10**3), Fraction(10**4))


def merged(N: int):
    """(monomials [(a, b, c, d)], coefficient matrix (monomials, N*N)) of H1(p, q), p, q < N,
    the factor M1 or M2 of each term multiplied in (M1^(c+1) or M2^(d+1))."""
    acc = [defaultdict(Fraction) for _ in range(N * N)]
    for p in range(N):
        for q in range(N):
            for c, a, b, cc, d, e in bs.terms(p, q):
                acc[p * N + q][(a, b, cc + (e == 1), d + (e == 2))] += c
    monos = sorted({m for el in acc for m, c in el.items() if c})
    index = {m: i for i, m in enumerate(monos)}
    C = np.zeros((len(monos), N * N))
    for col, el in enumerate(acc):
        for m, c in el.items():
            C[index[m], col] = float(c)
    return monos, C


def merged_eval(monos, C, mu):
    """H1 for every point of ``mu`` (1-d), (points, N*N): the monomial basis (products of
    tables of powers, built by repeated multiplication) times C."""
    M1, M2 = mu / (1 + mu), 1 / (1 + mu)
    F, G = (M1 * M1 + M2 * M2) / (2 * M1 * M2), (M1 - M2) / M2
    top = np.max(np.array(monos), axis=0)
    powers = []
    for x, n in zip((F, G, M1, M2), top):
        t = np.empty((n + 1, x.size))
        t[0] = 1.0
        for j in range(1, n + 1):
            t[j] = t[j - 1] * x
        powers.append(t)
    basis = np.empty((x.size, len(monos)))
    for j, (a, b, c, d) in enumerate(monos):
        basis[:, j] = powers[0][a] * powers[1][b] * powers[2][c] * powers[3][d]
    return basis @ C


def errors(N: int, monos, C) -> list:
    rows = []
    for mu in MASS_RATIOS:
        M1, M2 = mu / (1 + mu), 1 / (1 + mu)
        exact = [[bs.partial(p, q, M1, M2) for q in range(N)] for p in range(N)]
        diag = np.array([float(exact[k][k]) for k in range(N)])
        scale = np.sqrt(np.abs(np.outer(diag, diag)))
        raw = np.array([[bs.partial(p, q, float(M1), float(M2), as_float=True) for q in range(N)] for p in range(N)])
        poly = merged_eval(monos, C, np.array([float(mu)]))[0].reshape(N, N)
        u, _ = bs.in_table_units(float(mu))
        J = _orders.moments(tables, ("J",), N, np.array([float(mu)]), np.array([1.0]), np.array([1.0]))["J"][0]

        def err(M):
            return float(np.max([[abs(Fraction(float(M[p, q])) - exact[p][q]) for q in range(N)] for p in range(N)]
                                / scale))
        rows.append((float(mu), err(raw), err(poly), err(J / u)))
    return rows


def cost(N: int, monos, C, points: int = 10**5, repeats: int = 5) -> tuple[float, float]:
    rng = np.random.default_rng(1)
    mu = 10 ** rng.uniform(-2, 2, points)
    one = np.ones(points)

    return (median_time(lambda: merged_eval(monos, C, mu), repeats) / points,
            median_time(lambda: _orders.moments(tables, ("J",), N, mu, one, one), repeats) / points)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--order", type=int, default=8)
    ap.add_argument("--csv", type=Path, default=None)
    a = ap.parse_args(argv)
    N = a.order
    monos, C = merged(N)
    n_terms = sum(len(bs.terms(p, q)) for p in range(N) for q in range(N))
    print(f"J at order {N} (elastic, tau0 = 1): {n_terms} terms of the sums, {len(monos)} monomials and "
          f"{int((C != 0).sum())} coefficients merged; the tables: {int((tables.TABLES['J']['small'] != 0).sum())} "
          f"coefficients per side of beta = 1 at order {tables.N_ORDERS}")
    print(f"  {'m0/m':>8} {'sums, float64':>14} {'merged polynomial':>18} {'Chebyshev tables':>17}   (error / diagonal scale)")
    rows = errors(N, monos, C)
    for mu, raw, poly, tab in rows:
        print(f"  {mu:8.0e} {raw:14.1e} {poly:18.1e} {tab:17.1e}")
    t_poly, t_tab = cost(N, monos, C)
    print(f"  cost per point (10^5 points, mu in [1e-2, 1e2]): merged polynomial {t_poly * 1e6:.2f} us, "
          f"tables {t_tab * 1e6:.2f} us")
    if a.csv:
        with open(a.csv, "w", newline="") as fh:
            w = csv.writer(fh)
            w.writerow(["order", "mu", "err_sums_float64", "err_merged_polynomial", "err_tables"])
            for r in rows:
                w.writerow([N, f"{r[0]:.0e}", *(f"{x:.2e}" for x in r[1:])])
            w.writerow([N, "cost_s_per_point", "", f"{t_poly:.3e}", f"{t_tab:.3e}"])
        print(f"  wrote {a.csv}")
    return rows


if __name__ == "__main__":
    main()
