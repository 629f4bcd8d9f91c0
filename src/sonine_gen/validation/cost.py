"""Cost per point of the Sonine methods (docs/sonine_reliability.md, docs/performance.md):
wall times on this machine, one core."""

from __future__ import annotations

import time

import numpy as np
from tqdm import tqdm

import sonine_gen
from sonine_gen.runtime import higher_order
from sonine_gen.runtime.sweep import sample_box
from sonine_gen.validation.truncation import orders, state_of


def time_generated(n: int, seed: int) -> dict:
    """The generated module (both Sonine orders and every other output from one call): seconds
    per point on a batch of ``n`` box points (best of 3) and for one scalar call (median of 50)."""
    b = sample_box(n, seed + 1)
    ts = []
    for _ in range(3):
        t = time.perf_counter()
        sonine_gen.evaluate(**b)
        ts.append(time.perf_counter() - t)
    p = {k: float(v[0]) for k, v in b.items()}
    one = []
    for _ in range(50):
        t = time.perf_counter()
        sonine_gen.evaluate(**p)
        one.append(time.perf_counter() - t)
    return dict(batch=min(ts) / n, scalar=float(np.median(one)), n=n)


def time_shipped(n_max: int, p: dict) -> dict:
    """higher_order.d0_orders(N) with its default rule at a point not seen before, N =
    3..n_max (the first call of each N includes the one-time exact Fokker-Planck moments of
    that order, cached per N afterwards); and the lean path of ``truncation.orders`` at the
    same point.  Also the largest difference of the two."""
    g = sonine_gen.evaluate(**p)
    st = state_of(p, {k: np.atleast_1d(v) for k, v in g.items()}, 0)
    shipped, lean, diff = {}, {}, 0.0
    for N in tqdm(range(3, n_max + 1), desc="timing higher_order", unit="order"):
        t = time.perf_counter()
        v = higher_order.d0_orders(N, **st)
        shipped[N] = time.perf_counter() - t
        t = time.perf_counter()
        w, _ = orders(N, st)
        lean[N] = time.perf_counter() - t
        diff = max(diff, float(np.max(np.abs(w / v - 1))))
    return dict(shipped=shipped, lean=lean, max_rel_diff=diff, point=p)
