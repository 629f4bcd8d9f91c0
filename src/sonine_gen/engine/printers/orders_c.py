"""Printer: the D0*-only N-th order scene as C99 for the compiled backend
(``sonine_gen.runtime.compiled.load("d0_orders_d3")``), from the same exact moment tables as
the numpy scene (:mod:`orders_module`) and the same formulas (``orders_runtime``): the
Chebyshev basis from the angle of delta, the sparse coefficients of every J_kl (times its
constant), the prefactor powers (one pow per distinct exponent and point), R of 3.7, and per order a Gaussian elimination with partial pivoting
(NaN where a pivot vanishes or the matrix is not finite).  Outputs D0_1 .. D0_N at the
tables' highest order N; one point per loop iteration, no allocation."""

from __future__ import annotations

import json

import sympy as sp

from sonine_gen.engine.printers.c_module import C_HEADER, _c_string
from sonine_gen.engine.printers.orders_module import D0_INPUTS, STATE, TRACER, _const
from sonine_gen.runtime.c_abi import META_SYMBOL, entry_point

SCENE = "d0_orders_d3"
INPUTS = tuple(n for n in D0_INPUTS if n != "zeta")  # the suspension: no dry shift


def _array(name: str, ctype: str, values) -> str:
    vals = list(values)
    body = ", ".join(vals) if vals else "0"
    return f"static const {ctype} {name}[{max(len(vals), 1)}] = {{{body}}};"


def _elements(tab: dict, N: int):
    """The elements of one moment kind in the numpy tables' order (k * N + l, or k)."""
    rows = not isinstance(next(iter(tab)), tuple)
    return [tab[k] for k in range(N)] if rows else [tab[k, l_] for k in range(N) for l_ in range(N)]


def moment_tables(tabs: dict, kinds, N: int) -> list[str]:
    """C arrays of every element of the moment ``kinds``, one after the other: the CSR of each
    side's Chebyshev coefficients (times the element's constant), and per element the index
    of its k2 and K exponents in the lists of distinct ones (one pow per exponent and point)."""
    entries = [e for name in kinds for e in _elements(tabs[name], N)]
    live = [e for e in entries if e is not None]
    nj = 1 + max(j for e in live for s in ("small", "large") for j, _ in e[s])
    nm = 1 + max(m for e in live for s in ("small", "large") for _, m in e[s])
    k2e = [sp.Rational(3 - e["cls"][1] - 2 * e["a"], 2) if e else sp.Integer(0) for e in entries]
    Ke = [int(e["c"]) if e else 0 for e in entries]
    k2u, Ku = sorted(set(k2e)), sorted(set(Ke))
    L = [f"#define NE {len(entries)}", f"#define NJ {nj}", f"#define NM {nm}",
         f"#define NK2 {len(k2u)}", f"#define NKP {len(Ku)}",
         _array("K2POW", "double", (repr(float(x)) for x in k2u)),
         _array("KPOW", "double", (repr(float(x)) for x in Ku)),
         _array("K2IDX", "unsigned char", (str(k2u.index(x)) for x in k2e)),
         _array("KIDX", "unsigned char", (str(Ku.index(x)) for x in Ke))]
    for side in ("small", "large"):
        off, rows, vals = [0], [], []
        for e in entries:
            if e is not None:
                c = _const(e["cls"])
                for (j, m), v in sorted(e[side].items()):
                    rows.append(str(j * nm + m))
                    vals.append(repr(c * float(v)))  # as the numpy plan: coefficient times constant
            off.append(len(rows))
        L += [_array(f"OFF_{side.upper()}", "int", map(str, off)), _array(f"ROW_{side.upper()}", "short", rows),
              _array(f"VAL_{side.upper()}", "double", vals)]
    return L


def d0_c_source(J: dict, N: int, fp_drift, fp_diffusion, producer: str) -> str:
    """``J``: the tracer-perturbed table of ``parametric.moment_tables(N, "tracer")``;
    ``fp_drift``, ``fp_diffusion``: the unit Fokker-Planck tables (N x N, exact)."""
    spec = {**TRACER, **STATE}
    meta = {"scene": SCENE, "entry": entry_point(SCENE), "roots": [],
            "inputs": [[n, spec[n][0][0], spec[n][0][1], spec[n][1][0] == "(", spec[n][1][-1] == ")", spec[n][1]]
                       for n in INPUTS],
            "outputs": [f"D0_{n}" for n in range(1, N + 1)]}
    L = [C_HEADER.format(producer=producer, scene=SCENE, sympy_version=sp.__version__)]
    L.append("/*\n * " + __doc__.replace("\n", "\n * ").replace("*/", "* /") + "\n *\n * Inputs in[j]: "
             + ", ".join(INPUTS) + f" (checked by the caller).  Outputs out[n - 1] = D0_n, n = 1..{N}.\n */\n")
    L += ["#include <math.h>", "", f"#define NO {N}"] + moment_tables({"J": J}, ("J",), N) + [""]
    L.append(f"const char {META_SYMBOL}[] = {_c_string(json.dumps(meta, sort_keys=True))};\n")
    L.append(_array("FP_DRIFT", "double", (repr(float(fp_drift[k][l_])) for k in range(N) for l_ in range(N))))
    L.append(_array("FP_DIFF", "double", (repr(float(fp_diffusion[k][l_])) for k in range(N) for l_ in range(N))))
    L.append(_BODY.replace("@ENTRY@", entry_point(SCENE)))
    return "\n".join(L) + "\n"


#: T_j of an argument from its angle (the numpy kernel's ``chebyshev``), shared with orders_full_c
CHEBYSHEV_C = r"""
/* T_j(delta - 1), j < n: (-1)^j cos(j phi), 1 - delta = cos(phi), for 0 <= delta <= 2; cosh beyond */
static void chebyshev(double delta, int n, double *T)
{
    if (delta >= 0.0 && delta <= 2.0) {
        const double phi = 2.0 * asin(sqrt(delta / 2.0));
        for (int j = 0; j < n; ++j)
            T[j] = (j % 2 ? -1.0 : 1.0) * cos(j * phi);
    } else if (delta < 0.0) {
        const double psi = 2.0 * asinh(sqrt(-delta / 2.0));
        for (int j = 0; j < n; ++j)
            T[j] = (j % 2 ? -1.0 : 1.0) * cosh(j * psi);
    } else {
        const double psi = acosh(delta - 1.0);
        for (int j = 0; j < n; ++j)
            T[j] = cosh(j * psi);
    }
}

"""

#: Gaussian elimination with partial pivoting and the determinant (numpy.linalg.solve / det),
#: shared with orders_full_c
GAUSS_C = r"""
/* Solve A x = B (m x m, nrhs columns) in place by Gaussian elimination with partial pivoting;
   *det = det(A).  Returns 0, or -1 where a pivot vanishes or is not finite (B is then NaN
   and *det 0 or NaN), as numpy.linalg.solve / det (LAPACK getrf) would. */
static int gauss(int m, double A[NO][NO], double B[NO][2], int nrhs, double *det)
{
    double d = 1.0;
    for (int c = 0; c < m; ++c) {
        int p = c;
        for (int r = c + 1; r < m; ++r)
            if (fabs(A[r][c]) > fabs(A[p][c]))
                p = r;
        if (!(A[p][c] != 0.0) || !isfinite(A[p][c])) {
            *det = isfinite(A[p][c]) ? 0.0 : NAN;
            for (int r = 0; r < m; ++r)
                for (int q = 0; q < nrhs; ++q)
                    B[r][q] = NAN;
            return -1;
        }
        if (p != c) {
            d = -d;
            for (int l = c; l < m; ++l) {
                const double t = A[c][l];
                A[c][l] = A[p][l];
                A[p][l] = t;
            }
            for (int q = 0; q < nrhs; ++q) {
                const double t = B[c][q];
                B[c][q] = B[p][q];
                B[p][q] = t;
            }
        }
        d *= A[c][c];
        for (int r = c + 1; r < m; ++r) {
            const double f = A[r][c] / A[c][c];
            for (int l = c + 1; l < m; ++l)
                A[r][l] -= f * A[c][l];
            for (int q = 0; q < nrhs; ++q)
                B[r][q] -= f * B[c][q];
        }
    }
    for (int q = 0; q < nrhs; ++q)
        for (int r = m - 1; r >= 0; --r) {
            double s = B[r][q];
            for (int l = r + 1; l < m; ++l)
                s -= A[r][l] * B[l][q];
            B[r][q] = s / A[r][r];
        }
    *det = d;
    return 0;
}
"""

_BODY = CHEBYSHEV_C + GAUSS_C + r"""
int @ENTRY@(long n, const double *const *in, double *const *out)
{
    for (long i = 0; i < n; ++i) {
        const double mu = in[0][i], omega = in[1][i], alpha0 = in[2][i], tau0 = in[3][i];
        const double theta = in[4][i], gamma0 = in[5][i], chi0 = in[6][i];
        const double beta = mu / tau0;
        const double k2 = beta / (1.0 + beta), K = 1.0 / (1.0 + beta);
        const double delta = ((1.0 - alpha0) * (1.0 + beta) + 2.0 * beta * (tau0 - 1.0)) / (1.0 + mu);
        const int small = beta < 1.0;
        double Tu[NJ], Tw[NM], basis[NJ * NM], R[NO * NO], pk2[NK2], pK[NKP];
        chebyshev(delta, NJ, Tu);
        chebyshev(4.0 * (small ? k2 : K), NM, Tw);
        for (int j = 0; j < NJ; ++j)
            for (int m = 0; m < NM; ++m)
                basis[j * NM + m] = Tu[j] * Tw[m];
        for (int e = 0; e < NK2; ++e)  /* one pow per distinct exponent, not per element */
            pk2[e] = pow(k2, K2POW[e]);
        for (int e = 0; e < NKP; ++e)
            pK[e] = pow(K, KPOW[e]);
        const int *off = small ? OFF_SMALL : OFF_LARGE;
        const short *row = small ? ROW_SMALL : ROW_LARGE;
        const double *val = small ? VAL_SMALL : VAL_LARGE;
        const double a0 = mu / (2.0 * tau0), sbar = 0.5 * (1.0 + omega);
        const double cJ = chi0 * sbar * sbar / sqrt(2.0);
        for (int e = 0; e < NO * NO; ++e) {
            double s = 0.0;
            for (int q = off[e]; q < off[e + 1]; ++q)
                s += val[q] * basis[row[q]];
            const double J = s * pk2[K2IDX[e]] * pK[KIDX[e]];
            R[e] = gamma0 * (FP_DRIFT[e] / a0 + FP_DIFF[e] / (mu * theta)) - cJ * J;
        }
        for (int m = 1; m <= NO; ++m) {  /* (R_m^-1 e_0)_0 of the leading m x m block */
            double A[NO][NO], B[NO][2], det;
            for (int k = 0; k < m; ++k) {
                for (int l = 0; l < m; ++l)
                    A[k][l] = R[k * NO + l];
                B[k][0] = k == 0 ? 1.0 : 0.0;
            }
            gauss(m, A, B, 1, &det);
            out[m - 1][i] = 3.0 * tau0 * tau0 / mu * B[0][0];
        }
    }
    return 0;
}
"""
