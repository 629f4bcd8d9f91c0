"""Is a compiled DSMC kernel worth it?  Steps per second of sonine_gen.simulation.dsmc's vectorised
numpy step against the same algorithm as a numba kernel (sequential loops, numba's own RNG),
same N, N0, dt, same process, medians over repeats.  Not part of the toolkit: the
measurement behind the choice recorded in docs/dsmc.md.  Run: .venv/bin/python
benchmarks/dsmc_kernel.py (needs numba)."""

import math
import statistics
import time

import numpy as np

from sonine_gen.simulation import dsmc
def numba_kernel():
    import numba

    @numba.njit(cache=False)
    def advance(v, v0, r, r0, steps, h, n, chi, chi0, sbar, gamma, gamma0, mu, alpha, alpha0, M, carry):
        N, N0 = v.shape[0], v0.shape[0]
        e1, e01 = math.exp(-gamma * h / 2), math.exp(-gamma0 * h / 2)
        s1, s01 = math.sqrt(1 - e1 * e1), math.sqrt((1 - e01 * e01) / mu)
        vold = np.empty(3)
        ncoll = 0
        for _ in range(steps):
            dr = np.zeros((N, 3))
            dr0 = np.zeros((N0, 3))
            for i in range(N):
                for c in range(3):
                    dr[i, c] = v[i, c]
                    v[i, c] = e1 * v[i, c] + s1 * np.random.standard_normal()
            for i in range(N0):
                for c in range(3):
                    dr0[i, c] = v0[i, c]
                    v0[i, c] = e01 * v0[i, c] + s01 * np.random.standard_normal()
            vmax = 0.0
            for i in range(N):
                vmax = max(vmax, math.sqrt(v[i, 0] ** 2 + v[i, 1] ** 2 + v[i, 2] ** 2))
            v0max = 0.0
            for i in range(N0):
                v0max = max(v0max, math.sqrt(v0[i, 0] ** 2 + v0[i, 1] ** 2 + v0[i, 2] ** 2))
            gmax = 2 * vmax
            ex = (N - 1) / 2 * n * chi * 4 * math.pi * gmax * h + carry[0]
            m = int(ex)
            carry[0] = ex - m
            for _k in range(m):
                i = np.random.randint(0, N)
                j = (i + np.random.randint(1, N)) % N
                sx, sy, sz = np.random.standard_normal(), np.random.standard_normal(), np.random.standard_normal()
                nn = math.sqrt(sx * sx + sy * sy + sz * sz)
                sx, sy, sz = sx / nn, sy / nn, sz / nn
                sg = sx * (v[i, 0] - v[j, 0]) + sy * (v[i, 1] - v[j, 1]) + sz * (v[i, 2] - v[j, 2])
                if sg > np.random.random() * gmax:
                    f = 0.5 * (1 + alpha) * sg
                    v[i, 0] -= f * sx; v[i, 1] -= f * sy; v[i, 2] -= f * sz
                    v[j, 0] += f * sx; v[j, 1] += f * sy; v[j, 2] += f * sz
                    ncoll += 1
            gmax0 = vmax + v0max
            ex = N0 * n * chi0 * 4 * math.pi * sbar * sbar * gmax0 * h + carry[1]
            m = int(ex)
            carry[1] = ex - m
            for _k in range(m):
                i = np.random.randint(0, N0)
                j = np.random.randint(0, N)
                sx, sy, sz = np.random.standard_normal(), np.random.standard_normal(), np.random.standard_normal()
                nn = math.sqrt(sx * sx + sy * sy + sz * sz)
                sx, sy, sz = sx / nn, sy / nn, sz / nn
                sg = sx * (v0[i, 0] - v[j, 0]) + sy * (v0[i, 1] - v[j, 1]) + sz * (v0[i, 2] - v[j, 2])
                if sg > np.random.random() * gmax0:
                    f = M * (1 + alpha0) * sg
                    v0[i, 0] -= f * sx; v0[i, 1] -= f * sy; v0[i, 2] -= f * sz
                    ncoll += 1
            for i in range(N):
                for c in range(3):
                    v[i, c] = e1 * v[i, c] + s1 * np.random.standard_normal()
                    r[i, c] += 0.5 * h * (dr[i, c] + v[i, c])
            for i in range(N0):
                for c in range(3):
                    v0[i, c] = e01 * v0[i, c] + s01 * np.random.standard_normal()
                    r0[i, c] += 0.5 * h * (dr0[i, c] + v0[i, c])
        return ncoll

    return advance


def main():
    p = dsmc.Params(8.0, 2.0, 0.9, 0.7, 0.2, 1.0)
    steps, repeats = 300, 5
    adv = numba_kernel()
    for n in (2000, 20000):
        sim = dsmc.Simulation(p, dsmc.Config(n_grains=n, n_tracers=n, seed=1))
        k = sim.k
        args = (steps, sim.h, k["n"], k["chi"], k["chi0"], k["sbar"], k["gamma"], k["gamma0"], p.mu, p.alpha,
                p.alpha0, k["M"], np.zeros(2))
        adv(sim.v.copy(), sim.v0.copy(), sim.r.copy(), sim.r0.copy(), 2, *args[1:])  # compile
        t_np, t_nb = [], []
        for _ in range(repeats):
            t = time.perf_counter(); sim.advance(steps); t_np.append(time.perf_counter() - t)
            v, v0, r, r0 = sim.v.copy(), sim.v0.copy(), sim.r.copy(), sim.r0.copy()
            t = time.perf_counter(); adv(v, v0, r, r0, *args); t_nb.append(time.perf_counter() - t)
        a, b = statistics.median(t_np) / steps, statistics.median(t_nb) / steps
        print(f"N = N0 = {n}: numpy {a * 1e3:.3f} ms/step, numba {b * 1e3:.3f} ms/step, ratio {a / b:.2f}")


if __name__ == "__main__":
    main()
