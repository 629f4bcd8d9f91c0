"""The hard-sphere Lorentz gas, exactly: the independent reference of the N-th Sonine D0*
and D^T* for a light tracer (mu -> 0) in a dilute elastic host without bath.

For scatterers at rest the collision operator is diagonal in the angular momentum, and on
the l = 1 part it is multiplication by -v/ell (1/ell = pi n sigma-bar^2): with
int d sigma Theta(s.v)(s.v)(v' - v) = -pi v v (v' = v - 2 (s.v) s), J[g(v) v] = -(v/ell) g v.
So in the Sonine basis L_k^(3/2)(x) V, x = m0 V^2/2T0, its matrix is a Gamma-function
matrix, -pi n sigma-bar^2 int f0M L_k L_l V^2 |V| = -(2 sqrt(pi)) a0^(-3/2) sum_ij c_ki c_lj
Gamma(i + j + 3), and the exact solution is F = -(ell/v) V.grad f0 (D^T*/D^T*[1] = 16/(9 pi),
D0*/D0*[1] = 32/(9 pi)).  Nothing here uses the moment engine or the runtime.
"""

from __future__ import annotations

import mpmath as mp


def _laguerre_coeffs(k: int):
    """Coefficients of L_k^(3/2)(x), lowest power first (closed form)."""
    return [(-1) ** j * mp.binomial(k + mp.mpf(3) / 2, k - j) / mp.factorial(j) for j in range(k + 1)]


def lorentz_ratios(N: int, dps: int = 40) -> dict:
    """{"DT": [D^T*[n]/D^T*[1]], "D0": [D0*[n]/D0*[1]]} for n = 1..N in the Lorentz limit:
    the N-th Sonine approximation of the exact operator with the sources of 3.6 and 3.7
    (T d ln f0/dT = x - 3/2 and 1, i.e. the L_0 - L_1 and L_0 parts)."""
    with mp.workdps(dps):
        c = [_laguerre_coeffs(k) for k in range(N)]
        gram = [3 * mp.gamma(k + mp.mpf(5) / 2) / (mp.factorial(k) * mp.gamma(mp.mpf(5) / 2)) for k in range(N)]
        Jm = mp.matrix(N, N)  # in units of 2 sqrt(pi) a0^(-3/2); the ratios do not depend on it
        for k in range(N):
            for l_ in range(N):
                Jm[k, l_] = sum(c[k][i] * c[l_][j] * mp.gamma(i + j + 3) for i in range(k + 1) for j in range(l_ + 1))
        out = {"DT": [], "D0": []}
        for n in range(1, N + 1):
            X = mp.matrix([gram[0]] + ([-gram[1]] if n > 1 else []) + [0] * (n - 2))
            e0 = mp.matrix([1] + [0] * (n - 1))
            A = Jm[:n, :n]
            out["DT"].append(mp.lu_solve(A, X)[0] / (gram[0] / Jm[0, 0]))
            out["D0"].append(mp.lu_solve(A, e0)[0] / (1 / Jm[0, 0]))
        return out
