"""Printer: the full and Lambda-only N-th order scenes as one C99 source for the compiled
backend (``sonine_gen.runtime.compiled.load("tracer_orders_d3")``; ``evaluate(order=N,
method="compiled")``), from the same exact tables and formulas as the numpy scenes
(``orders_runtime``, ``runtime.host``): per point the tracer's moments J, Jh, K^T, K^1, the
host's operator and transfer rows at Sonine order N and its solves for a*, c* at each order,
R and R_T of 3.7, and per order n the D^T* system (with its determinant) and the D0*, D*
system by Gaussian elimination with partial pivoting, and the slowest rate by the
Householder-Hessenberg / Laguerre / Routh-Hurwitz routine of ``orders_runtime.slowest_rate``.

``order`` (1..N) and ``all_orders`` (1: every order 1..order, as the full scene; 0: order
``order`` alone, as the Lambda-only scene) are inputs per point.  Outputs per order n:
D0_n, DT_n, D_n, detT_n, rateT_n and certT_n (1 where rateT_n is certified or NaN for a
reason LAPACK would share; 0 where the caller must ask LAPACK); NaN for orders not formed.
The suspension only (no dry -zeta*/2 drift).  One point per loop iteration, no allocation."""

from __future__ import annotations

import json

import sympy as sp

from sonine_gen.engine.printers.c_module import C_HEADER, _c_string
from sonine_gen.engine.printers.orders_c import CHEBYSHEV_C, GAUSS_C, _array, moment_tables
from sonine_gen.engine.printers.orders_module import STATE, TRACER
from sonine_gen.runtime.c_abi import META_SYMBOL, entry_point

SCENE = "tracer_orders_d3"
#: the host's own inputs (outputs of the generated host_d3 scene; runtime.host.STATE_KEYS)
HOST = {
    "alpha": ((0.0, 1.0), "(0.0, 1.0]", "grain-grain coefficient of restitution"),
    "chi": ((0.0, float("inf")), "(0.0, inf)", "chi, grain pair correlation at contact"),
    "n_sigma_d": ((0.0, float("inf")), "[0.0, inf)", "n sigma^3 of the grains"),
    "phi_dlnchi": ((-float("inf"), float("inf")), "(-inf, inf)", "phi dln chi/dphi"),
}
KINDS = ("J", "Jh", "KT", "K1")
#: the per-order outputs, in the order of out[(n - 1) * len(PER_ORDER) + q]
PER_ORDER = ("D0", "DT", "D", "detT", "rateT", "certT")


def inputs(N: int) -> dict:
    """name -> ((low, high), interval, doc) of the C scene's inputs, in their order."""
    out = {k: TRACER[k] for k in ("mu", "omega")}
    out["alpha"] = HOST["alpha"]
    out.update({k: TRACER[k] for k in ("alpha0", "phi")})
    out.update(STATE)
    out.update({k: HOST[k] for k in ("chi", "n_sigma_d", "phi_dlnchi")})
    out["order"] = ((1.0, float(N)), f"[1.0, {float(N)}]", f"Sonine order N (an integer, 1..{N})")
    out["all_orders"] = ((0.0, 1.0), "[0.0, 1.0]", "1: every order 1..N; 0: order N alone")
    return out


def _host_tables(host: dict, N: int) -> list[str]:
    """The host's Chebyshev series in 2 alpha - 1 (host_sonine.tables), modes 1..N-1 only."""
    coll, kT, k1 = host["COLLISION"], host["TRANSFER_T"], host["TRANSFER_1"]
    series = [coll[k][l_] for k in range(1, N) for l_ in range(1, N)] + [kT[k] for k in range(1, N)] + \
             [k1[k] for k in range(N - 1)]
    P = 1 + max((j for s in series for j, c in enumerate(s) if c != 0), default=0)
    m = N - 1
    flat = lambda block: (repr(float(s[j])) if j < len(s) else "0.0" for s in block for j in range(P))  # noqa: E731
    return [f"#define NP {P}",
            _array("H_COLL", "double", flat(series[:m * m])),
            _array("H_KT", "double", flat(series[m * m:m * m + m])),
            _array("H_K1", "double", flat(series[m * m + m:]))]


def full_c_source(tabs: dict, N: int, sonine: dict, host: dict, producer: str) -> str:
    """``tabs``: :func:`derivations.tracer_orders.tables` at order N; ``sonine``:
    ``sonine_tables.tables(3)`` (FP_DRIFT, FP_DIFFUSION, GRAM); ``host``:
    ``host_sonine.tables(3)``."""
    spec = inputs(N)
    outputs = [f"{k}_{n}" for n in range(1, N + 1) for k in PER_ORDER]
    meta = {"scene": SCENE, "entry": entry_point(SCENE), "roots": [],
            "inputs": [[k, v[0][0], v[0][1], v[1][0] == "(", v[1][-1] == ")", v[1]] for k, v in spec.items()],
            "outputs": outputs}
    L = [C_HEADER.format(producer=producer, scene=SCENE, sympy_version=sp.__version__)]
    L.append("/*\n * " + __doc__.replace("\n", "\n * ").replace("*/", "* /") + "\n *\n * Inputs in[j]: "
             + ", ".join(spec) + "\n * (checked by the caller).  Outputs out[(n - 1) * 6 + q], q: "
             + ", ".join(PER_ORDER) + ".\n */\n")
    L += ["#include <math.h>", "", f"#define NO {N}", f"#define NQ {len(PER_ORDER)}",
          "#define SIX_OVER_PI (6.0 / 3.141592653589793)  /* the double nearest pi, as numpy's 6/math.pi */"]
    mom = moment_tables(tabs, KINDS, N)
    L += mom + _host_tables(host, N)
    L.append(f"const char {META_SYMBOL}[] = {_c_string(json.dumps(meta, sort_keys=True))};\n")
    fp = lambda name: (repr(float(sonine[name][k][l_])) for k in range(N) for l_ in range(N))  # noqa: E731
    L += [_array("FP_DRIFT", "double", fp("FP_DRIFT")), _array("FP_DIFF", "double", fp("FP_DIFFUSION")),
          _array("GRAM0", "double", (repr(float(sonine["GRAM"][0][k])) for k in range(N)))]
    L.append(CHEBYSHEV_C)
    L.append(GAUSS_C + _LINALG)
    L.append(_BODY.replace("@ENTRY@", entry_point(SCENE)))
    return "\n".join(L) + "\n"


_LINALG = r"""
/* The slowest rate of orders_runtime.slowest_rate, one matrix (n >= 3; H is overwritten):
   Householder reduction to Hessenberg form, Laguerre's iteration on det(H - lam I) by
   Hyman's recurrence from Gershgorin's lower bound, Routh-Hurwitz test of the deflated
   characteristic polynomial.  *cert = 0 where it cannot certify the root (LAPACK decides). */
#define LAGUERRE_STEPS 40
#define LAGUERRE_STOP 1e-14
#define ROUTH_MARGIN 1e-10

static double slowest_rate(int n, double H[NO][NO], int *cert)
{
    double scale = 0.0, left = INFINITY, left_c = INFINITY;
    for (int i = 0; i < n; ++i) {
        double rs = 0.0, cs = 0.0;
        for (int j = 0; j < n; ++j) {
            scale = fmax(scale, fabs(H[i][j]));
            if (j != i) {
                rs += fabs(H[i][j]);
                cs += fabs(H[j][i]);
            }
        }
        left = fmin(left, H[i][i] - rs);
        left_c = fmin(left_c, H[i][i] - cs);
    }
    if (!isfinite(scale)) {  /* not finite: NaN, as LAPACK's refusal gives */
        *cert = 1;
        return NAN;
    }
    if (!(scale > 0.0))
        scale = 1.0;
    left = fmax(left, left_c);
    for (int k = 0; k < n - 2; ++k) {  /* Householder: H <- P H P, P = I - beta v v^T */
        double v[NO], xx = 0.0, vv = 0.0;
        const int m = n - k - 1;
        for (int i = 0; i < m; ++i) {
            v[i] = H[k + 1 + i][k];
            xx += v[i] * v[i];
        }
        v[0] += copysign(sqrt(xx), v[0]);
        for (int i = 0; i < m; ++i)
            vv += v[i] * v[i];
        const double beta = vv > 0.0 ? 2.0 / vv : 0.0;
        for (int j = 0; j < n; ++j) {
            double w = 0.0;
            for (int i = 0; i < m; ++i)
                w += v[i] * H[k + 1 + i][j];
            w *= beta;
            for (int i = 0; i < m; ++i)
                H[k + 1 + i][j] -= v[i] * w;
        }
        for (int i = 0; i < n; ++i) {
            double u = 0.0;
            for (int j = 0; j < m; ++j)
                u += H[i][k + 1 + j] * v[j];
            u *= beta;
            for (int j = 0; j < m; ++j)
                H[i][k + 1 + j] -= u * v[j];
        }
    }
    double lam = left - 1e-3 * scale;
    int converged = 0;
    for (int it = 0; it < LAGUERRE_STEPS; ++it) {
        double x[NO] = {0.0}, d1[NO] = {0.0}, d2[NO] = {0.0}, f = 0.0, f1 = 0.0, f2 = 0.0;
        x[n - 1] = 1.0;
        for (int k = n - 1; k >= 0; --k) {  /* Hyman: rows n..2 of (H - lam I) x = f e_1, upwards */
            double s0 = 0.0, s1 = 0.0, s2 = 0.0;
            for (int j = k; j < n; ++j) {
                s0 += H[k][j] * x[j];
                s1 += H[k][j] * d1[j];
                s2 += H[k][j] * d2[j];
            }
            s0 -= lam * x[k];
            s1 = s1 - x[k] - lam * d1[k];
            s2 = s2 - 2.0 * d1[k] - lam * d2[k];
            if (k == 0) {
                f = s0, f1 = s1, f2 = s2;
                break;
            }
            const double r = -1.0 / H[k][k - 1];
            x[k - 1] = s0 * r, d1[k - 1] = s1 * r, d2[k - 1] = s2 * r;
        }
        const double G = f1 / f;
        const double root = sqrt(fmax((n - 1) * (n * (G * G - f2 / f) - G * G), 0.0));
        const double step = f == 0.0 ? 0.0 : n / (G < 0.0 ? G - root : G + root);
        lam -= step;
        if (fabs(step) <= LAGUERRE_STOP * scale) {
            converged = 1;
            break;
        }
    }
    if (!converged) {
        *cert = 0;
        return lam;
    }
    /* det(s I - B), B = (H - lam I)/scale, by the recurrence over the leading blocks */
    double p[NO + 1][NO + 1] = {{0.0}};
    p[0][0] = 1.0;
    for (int k = 1; k <= n; ++k) {
        for (int j = 0; j <= k; ++j)
            p[k][j] = 0.0;
        for (int j = 0; j < k; ++j)
            p[k][j + 1] += p[k - 1][j];
        const double hkk = (H[k - 1][k - 1] - lam) / scale;
        for (int j = 0; j < k; ++j)
            p[k][j] -= hkk * p[k - 1][j];
        double chain = 1.0;
        for (int i = k - 1; i >= 1; --i) {
            chain *= H[i][i - 1] / scale;
            const double h = H[i - 1][k - 1] / scale * chain;  /* row i - 1 < k - 1: off the diagonal */
            for (int j = 0; j < i; ++j)
                p[k][j] -= h * p[i - 1][j];
        }
    }
    /* Routh array of q(-s)(-1)^m, q = p[n][1..n] (degree m = n - 1), descending */
    const int m = n - 1;
    double row[NO + 1], r0[NO + 1], r1[NO + 1];
    for (int i = 0; i <= m; ++i)
        row[m - i] = p[n][i + 1] * (((i + m) % 2) ? -1.0 : 1.0);
    int n0 = 0, n1 = 0, ok = 1;
    for (int i = 0; i <= m; i += 2)
        r0[n0++] = row[i];
    for (int i = 1; i <= m; i += 2)
        r1[n1++] = row[i];
    while (n1 > 0) {
        double big = 0.0;
        for (int i = 0; i < n0; ++i)
            big = fmax(big, fabs(r0[i]));
        for (int i = 0; i < n1; ++i)
            big = fmax(big, fabs(r1[i]));
        ok = ok && r1[0] > ROUTH_MARGIN * big;
        double next[NO + 1];
        const double f = r0[0] / (r1[0] != 0.0 ? r1[0] : 1.0);
        for (int i = 0; i < n0 - 1; ++i)
            next[i] = r0[i + 1] - f * (i < n1 - 1 ? r1[i + 1] : 0.0);
        const int nn = n0 - 1;
        for (int i = 0; i < n1; ++i)
            r0[i] = r1[i];
        n0 = n1;
        for (int i = 0; i < nn; ++i)
            r1[i] = next[i];
        n1 = nn;
    }
    *cert = ok;
    return lam;
}
"""

_BODY = r"""
/* The host's a*, c* (modes 1..m, m = n - 1) at order n: runtime.host.solve_orders */
static void host_solve(int n, double Lh[NO][NO], const double *kT, const double *k1, double gamma, double theta,
                       double zeta, double chi, double n_sigma_d, double phi_dlnchi, double Phi, double *a, double *c)
{
    const int m = n - 1;
    double MA[NO][NO], K[NO][NO], B[NO][2], det;
    const double shift = 2.0 * gamma / theta + 0.5 * zeta, src = chi * n_sigma_d;
    for (int k = 0; k < m; ++k) {
        for (int l = 0; l < m; ++l) {
            const int e = (k + 1) * NO + (l + 1);
            K[k][l] = gamma * (2.0 * FP_DRIFT[e] + FP_DIFF[e] / theta) + chi * Lh[k][l] / sqrt(2.0);
            MA[k][l] = K[k][l];
        }
        MA[k][k] -= shift * GRAM0[k + 1];
        B[k][0] = -src * kT[k];
    }
    B[0][0] += GRAM0[1];
    gauss(m, MA, B, 1, &det);
    for (int k = 0; k < m; ++k) {
        a[k] = B[k][0];
        B[k][0] = -(1.0 + 0.5 * phi_dlnchi) * src * k1[k] + Phi * a[k] * GRAM0[k + 1];
    }
    gauss(m, K, B, 1, &det);
    for (int k = 0; k < m; ++k)
        c[k] = B[k][0];
}

int @ENTRY@(long npts, const double *const *in, double *const *out)
{
    for (long i = 0; i < npts; ++i) {
        const double mu = in[0][i], omega = in[1][i], alpha = in[2][i], alpha0 = in[3][i], phi = in[4][i];
        const double tau0 = in[5][i], theta = in[6][i], gamma = in[7][i], gamma0 = in[8][i], zeta = in[9][i];
        const double chi0 = in[10][i], Phi = in[11][i], Dth0 = in[12][i], phi_Dphi0 = in[13][i];
        const double phi_dmu0 = in[14][i], pstar = in[15][i], xi = in[16][i];
        const double chi = in[17][i], n_sigma_d = in[18][i], phi_dlnchi = in[19][i];
        const int N = (int)in[20][i], first = in[21][i] != 0.0 ? 1 : N;
        for (int q = 0; q < NO * NQ; ++q)
            out[q][i] = NAN;
        /* the tracer's moments: J[k][l], Jh[k][l], K^T[k], K^1[k] for k, l < N */
        const double beta = mu / tau0;
        const double k2 = beta / (1.0 + beta), Kb = 1.0 / (1.0 + beta);
        const double delta = ((1.0 - alpha0) * (1.0 + beta) + 2.0 * beta * (tau0 - 1.0)) / (1.0 + mu);
        const int small = beta < 1.0;
        double Tu[NJ], Tw[NM], basis[NJ * NM], pk2[NK2], pK[NKP], mom[NE];
        chebyshev(delta, NJ, Tu);
        chebyshev(4.0 * (small ? k2 : Kb), NM, Tw);
        for (int j = 0; j < NJ; ++j)
            for (int m = 0; m < NM; ++m)
                basis[j * NM + m] = Tu[j] * Tw[m];
        for (int e = 0; e < NK2; ++e)
            pk2[e] = pow(k2, K2POW[e]);
        for (int e = 0; e < NKP; ++e)
            pK[e] = pow(Kb, KPOW[e]);
        const int *off = small ? OFF_SMALL : OFF_LARGE;
        const short *row = small ? ROW_SMALL : ROW_LARGE;
        const double *val = small ? VAL_SMALL : VAL_LARGE;
        for (int blk = 0; blk < 4; ++blk) {  /* J, Jh: NO x NO elements; K^T, K^1: NO */
            const int base = blk < 2 ? blk * NO * NO : 2 * NO * NO + (blk - 2) * NO;
            for (int k = 0; k < N; ++k)
                for (int l = 0; l < (blk < 2 ? N : 1); ++l) {
                    const int e = base + (blk < 2 ? k * NO + l : k);
                    double s = 0.0;
                    for (int q = off[e]; q < off[e + 1]; ++q)
                        s += val[q] * basis[row[q]];
                    mom[e] = s * pk2[K2IDX[e]] * pK[KIDX[e]];
                }
        }
        const double *J = mom, *Jh = mom + NO * NO, *KT = mom + 2 * NO * NO, *K1 = mom + 2 * NO * NO + NO;
        /* the host's tables at modes 1..N-1: Chebyshev series in w = 2 alpha - 1 */
        double Tw_h[NP], Lh[NO][NO], kTh[NO], k1h[NO];
        const double w = 2.0 * alpha - 1.0;
        Tw_h[0] = 1.0;
        if (NP > 1)
            Tw_h[1] = w;
        for (int j = 2; j < NP; ++j)
            Tw_h[j] = 2.0 * w * Tw_h[j - 1] - Tw_h[j - 2];
        for (int k = 0; k < N - 1; ++k) {
            for (int l = 0; l < N - 1; ++l) {
                double s = 0.0;
                for (int j = 0; j < NP; ++j)
                    s += H_COLL[(k * (NO - 1) + l) * NP + j] * Tw_h[j];
                Lh[k][l] = s;
            }
            double st = 0.0, s1 = 0.0;
            for (int j = 0; j < NP; ++j) {
                st += H_KT[k * NP + j] * Tw_h[j];
                s1 += H_K1[k * NP + j] * Tw_h[j];
            }
            kTh[k] = st;
            k1h[k] = 0.5 * (1.0 - alpha) * s1;
        }
        /* R, R_T and the sources X0, Y0 (orders_runtime.transport_orders) */
        const double a0 = mu / (2.0 * tau0), sbar = 0.5 * (1.0 + omega);
        const double cJ = chi0 * sbar * sbar / sqrt(2.0), shift = 2.0 * gamma / theta + 0.5 * zeta;
        double R[NO][NO], G0[NO], X0[NO], Y0[NO];
        for (int k = 0; k < N; ++k) {
            for (int l = 0; l < N; ++l) {
                const int e = k * NO + l;
                R[k][l] = gamma0 * (FP_DRIFT[e] / a0 + FP_DIFF[e] / mu / theta) - cJ * J[e];
            }
            G0[k] = tau0 / mu * GRAM0[k];
            const double kin = k == 0 ? G0[0] : k == 1 ? -G0[1] : 0.0;
            X0[k] = (tau0 + theta * Dth0) * kin + tau0 * chi0 * sbar * sbar * sbar * SIX_OVER_PI * phi * KT[k];
            Y0[k] = phi_Dphi0 * kin + tau0 * SIX_OVER_PI * phi_dmu0 / 8.0 * K1[k];
        }
        X0[0] -= mu * pstar * G0[0];
        Y0[0] -= mu * xi * G0[0];
        const double cross = tau0 * chi0 * sbar * sbar / sqrt(2.0);
        for (int n = first; n <= N; ++n) {
            double X[NO], Y[NO], A[NO][NO], B[NO][2], H[NO][NO], det, rate;
            int cert = 1;
            for (int k = 0; k < n; ++k)
                X[k] = X0[k], Y[k] = Y0[k];
            if (n >= 2) {
                double a[NO], c[NO];
                host_solve(n, Lh, kTh, k1h, gamma, theta, zeta, chi, n_sigma_d, phi_dlnchi, Phi, a, c);
                for (int k = 0; k < n; ++k)
                    for (int l = 1; l < n; ++l) {
                        const double x = cross * Jh[k * NO + l];
                        X[k] -= x * a[l - 1];
                        Y[k] -= x * c[l - 1];
                    }
            }
            /* the D^T* system per its Gram matrix: A = R_T / G0 (rows), A t = X / G0 */
            for (int k = 0; k < n; ++k) {
                for (int l = 0; l < n; ++l)
                    A[k][l] = R[k][l] / G0[k];
                A[k][k] -= shift;
                B[k][0] = X[k] / G0[k];
            }
            if (n == 1) {
                det = rate = A[0][0];
            } else if (n == 2) {
                det = A[0][0] * A[1][1] - A[0][1] * A[1][0];
                const double half = 0.5 * (A[0][0] + A[1][1]), disc = half * half - det;
                const double root = sqrt(fabs(disc)), r1 = half + (half < 0.0 ? -root : root);
                const double r2 = r1 != 0.0 ? det / r1 : 0.0;
                rate = disc >= 0.0 ? fmin(r1, r2) : half;
            } else {
                for (int k = 0; k < n; ++k)
                    for (int l = 0; l < n; ++l)
                        H[k][l] = A[k][l];
                rate = slowest_rate(n, H, &cert);
            }
            double dLU;
            gauss(n, A, B, 1, &dLU);
            if (n >= 3)
                det = dLU;
            const double t0 = B[0][0];
            /* D0* and D*: R b = (e_0, Y + Phi G0 t), one factorisation; t from A's solution */
            double T[NO];
            for (int k = 0; k < n; ++k)
                T[k] = B[k][0];
            for (int k = 0; k < n; ++k) {
                for (int l = 0; l < n; ++l)
                    A[k][l] = R[k][l];
                B[k][0] = k == 0 ? 1.0 : 0.0;
                B[k][1] = Y[k] + Phi * G0[k] * T[k];
            }
            gauss(n, A, B, 2, &dLU);
            double *const *o = out + (n - 1) * NQ;
            o[0][i] = 3.0 * tau0 * tau0 / mu * B[0][0];
            o[1][i] = t0;
            o[2][i] = B[0][1];
            o[3][i] = det;
            o[4][i] = rate;
            o[5][i] = cert;
        }
    }
    return 0;
}
"""
