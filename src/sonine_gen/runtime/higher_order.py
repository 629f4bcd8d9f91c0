"""N-th Sonine approximations of the tracer diffusion coefficient D0* (and D_U*), d = 3.

The unknown of 3.7 is expanded as B0 = -f0M sum_l b_l L_l(x) V, x = m0 V^2/(2 T0), with
the generalised Laguerre (Sonine) polynomials L_l = L_l^(d/2), l = 0..N-1.  Projecting 3.7
on L_k(x) V gives the N x N system R b = e_0 (d T0/m0) with, per unit n0 and in units of
nu = sqrt(2) n sigma^2 sqrt(T/m) (m = T = sigma = 1),

    R_kl = gamma0* [D_kl + (T_ex/m0) F_kl] - chi0 sbar^2 J_kl / sqrt(2)

where D, F are the drift and diffusion parts of the Fokker-Planck moment (exact Gaussian
integrals, ``moments.maxwell_moment``) and J_kl = int L_k V . J0[f0M L_l V, fM] (weak form),
evaluated by an exact product quadrature.  Then D0*[N] = tau0 (d T0/m0) (R^-1)_00; for
N = 1, 2 this is 4.12 and b20.  D_U*[N] = (gamma0* - gamma*)/tau0 D0*[N] for every N, because
the source of 3.9 is proportional to the same f0M V as that of 3.7.

Quadrature (float64): the direction of g is fixed along z and, by the symmetry about that
axis, the azimuth of sigma-hat is fixed too (factor 2 pi); G by Gauss-Hermite (nodes of
negligible weight dropped), |g| by Gauss-Legendre on [0, L], cos(sigma, g) by Gauss-Legendre
on [0, 1].  The rules are exact up to degree about 2 n_herm - 1 in G, which bounds the
usable order: the integrand has degree 4N in V, so n_herm >= 2N + 2.  The quadrature error is
measured by changing the rules (``collision_matrix(..., n_herm=..., n_rad=...)`` with other
node counts; docs/sonine_reliability.md: <= 1.3e-14 relative at 66 points) and checked
against the exact rational engine, :func:`sonine_gen.validation.higher_order_mp.d0_orders_mp`.
"""

from __future__ import annotations

import math

import numpy as np

from sonine_gen.generated import sonine_tables_d3 as tables
from sonine_gen.runtime.quadrature_rules import rules


def _laguerre_coeffs(N: int) -> np.ndarray:
    """Coefficients c[k, j] of L_k^(3/2)(x) = sum_j c[k, j] x^j, k, j < N (generated, exact)."""
    return tables.LAGUERRE[:N, :N]


def _laguerre(c: np.ndarray, x: np.ndarray) -> np.ndarray:
    """All L_k(x) for k < N (rows) at the points x (Horner per row)."""
    N = c.shape[0]
    out = np.zeros((N,) + x.shape)
    for k in range(N):
        acc = np.zeros_like(x)
        for j in range(N - 1, -1, -1):
            acc = acc * x + c[k, j]
        out[k] = acc
    return out


def fokker_planck_matrices(N: int, a0: float, m0: float) -> tuple[np.ndarray, np.ndarray]:
    """Drift D_kl = int f0M L_l V . V.d(L_k V) and diffusion F_kl = -(m0)^-1 int f0M L_l V .
    Laplacian(L_k V) (multiply F by T_ex), per unit n0, exact.  With W = sqrt(a0) V the
    Maxwellian and the Sonine polynomials depend on W alone, V.d/dV is scale-free, V.V = W.W/a0
    and the Laplacian is a0 times that in W: D = D(a0 = 1)/a0 and F = F(m0 = 1)/m0, with the
    unit moments exact from ``generated/sonine_tables_d3.py`` (derivations/sonine_tables.py;
    the validation's ``d0_orders_mp`` keeps the direct a0-dependent form)."""
    return tables.FP_DRIFT[:N, :N] / a0, tables.FP_DIFFUSION[:N, :N] / m0


def lean_rule(n: int, n_rad: int = 48) -> dict:
    """The lean product rule for moments of Sonine order n (tracer or host): n_herm = 2n (exact
    in G for the degree 4n - 2 integrand), n_cos = n + 2 (exact in cos), n_rad = 48 (the only
    inexact rule; docs/sonine_reliability.md measures it).  About 12x cheaper than the default
    rule of :func:`collision_moments`, as accurate against the 40-digit engine
    (tests/runtime/test_transport_orders.py)."""
    return dict(n_herm=2 * n, n_cos=n + 2, n_rad=n_rad)


def collision_matrix(N: int, mu: float, tau0: float, alpha0: float, **rule) -> np.ndarray:
    """J_kl = int L_k(x1) V1 . J0[f0M L_l V, fM] with unit densities, chi0 = sbar = 1."""
    return collision_moments(N, mu, tau0, alpha0, **rule)["J"]


def collision_moments(N: int, mu: float, tau0: float, alpha0: float, *, host_order: int = 0,
                      n_herm: int | None = None, n_rad: int = 96, n_cos: int | None = None,
                      r_max: float = 10.0, host_weight=None) -> dict:
    """The tracer's collision moments at one point, unit densities, chi0 = sbar = 1 (k < N):
    ``J`` as :func:`collision_matrix`; with ``host_order`` = Nh > 0 also ``Jh[k, l]`` =
    int L_k(x1) V1 . J0[f0M, fM L_l(x2) V] (the host perturbed, l < Nh; x2 = m V2^2/2T) and
    the collisional-transfer rows ``KT[k]``, ``K1[k]`` = int L_k(x1) V1 . K0[fM Q] (3.16)
    with Q = x2 - 3/2 and Q = 1 (multiply by n chi0 sbar^3 per unit n0) -- one quadrature.
    ``host_weight``: coefficients [c0, c1, ...] of a polynomial P(x2) multiplying the host's
    Maxwellian in every moment (fM -> fM P; P = S2 gives the a2 parts of issue 17)."""
    n = max(N, host_order)
    weight = np.asarray(host_weight if host_weight is not None else [1.0], dtype=float)
    n_herm = n_herm or max(8, 2 * n + 4 + 2 * (weight.size - 1))  # P has degree 2 (size - 1) in V2
    n_cos = n_cos or max(8, 2 * n + 4)
    m0, T0 = mu, tau0
    a0, a = m0 / (2 * T0), 0.5
    A, b = a0 + a, a0 * a / (a0 + a)
    M = 1.0 / (1.0 + mu)
    (xh, wh), (rr, wr), (c, wc), _ = rules(n_herm, n_rad, n_cos, 1, r_max)
    G = np.stack(np.meshgrid(xh, xh, xh, indexing="ij"), -1).reshape(-1, 3) / math.sqrt(A)
    wG = np.prod(np.stack(np.meshgrid(wh, wh, wh, indexing="ij"), -1).reshape(-1, 3), axis=1)
    keep = wG > wG.max() * 1e-22  # nodes below this weight cannot matter at 1e-16
    G, wG = G[keep], wG[keep]
    wr = wr * rr**2 * np.exp(-(rr**2))
    gmag = rr / math.sqrt(b)
    s = np.stack([np.sqrt(1 - c**2), np.zeros_like(c), c], -1)  # azimuth 0 (axial symmetry)
    gg = np.repeat(gmag, c.size)  # the (g, s) grid
    ss = np.tile(s, (gmag.size, 1))
    sg = ss[:, 2] * gg
    w_gs = np.repeat(wr, c.size) * np.tile(wc, gmag.size) * sg
    gvec = np.stack([np.zeros_like(gg), np.zeros_like(gg), gg], -1)[None]
    coef = _laguerre_coeffs(n)
    out = {"J": np.zeros((N, N))}
    if host_order:
        out.update(Jh=np.zeros((N, host_order)), KT=np.zeros(N), K1=np.zeros(N))
    kick = M * (1.0 + alpha0) * sg
    for i0 in range(0, G.shape[0], 64):
        Gc, wc_ = G[i0:i0 + 64], wG[i0:i0 + 64]
        V1 = Gc[:, None, :] + (a / A) * gvec
        V1p = V1 - (kick[:, None] * ss)[None]
        v1sq, v1psq = np.einsum("ijk,ijk->ij", V1, V1), np.einsum("ijk,ijk->ij", V1p, V1p)
        Lk1 = _laguerre(coef[:N, :n], a0 * v1sq)  # (N, nG, ngs)
        Lk1p = _laguerre(coef[:N, :n], a0 * v1psq)
        W = wc_[:, None] * w_gs[None, :]
        if weight.size > 1:
            V2 = Gc[:, None, :] - (a0 / A) * gvec
            W = W * np.polynomial.polynomial.polyval(a * np.einsum("ijk,ijk->ij", V2, V2), weight)
        # J_kl = sum w L_l(x1) [L_k(x1') V1.V1' - L_k(x1) V1^2]
        dot = np.einsum("ijk,ijk->ij", V1, V1p)
        out["J"] += np.einsum("lij,kij->kl", Lk1 * W, Lk1p * dot) - np.einsum("lij,kij->kl", Lk1 * W, Lk1 * v1sq)
        if host_order:
            _host_moments(out, Gc[:, None, :] - (a0 / A) * gvec, V1, V1p, ss, Lk1, Lk1p, W, coef[:host_order, :n], a)
    norm = (a0 * a / math.pi**2) ** 1.5 * A**-1.5 * b**-1.5 * 4.0 * math.pi * 2.0 * math.pi
    return {k: v * norm for k, v in out.items()}


def _host_moments(out, V2, V1, V1p, ss, Lk1, Lk1p, W, coef_host, a) -> None:
    """Add one chunk of Jh, KT, K1 (:func:`collision_moments`); V2 = G - (a0/A) g."""
    x2 = a * np.einsum("ijk,ijk->ij", V2, V2)
    L2 = _laguerre(coef_host, x2)
    d2p, d2 = np.einsum("ijk,ijk->ij", V2, V1p), np.einsum("ijk,ijk->ij", V2, V1)
    out["Jh"] += np.einsum("lij,kij->kl", L2 * W, Lk1p * d2p) - np.einsum("lij,kij->kl", L2 * W, Lk1 * d2)
    v1s = np.einsum("ijk,jk->ij", V1, ss)  # V1 . s and V1' . s
    v1ps = np.einsum("ijk,jk->ij", V1p, ss)
    transfer = Lk1 * v1s - Lk1p * v1ps  # s . [psi(V1) - psi(V1')], psi = L_k V
    out["KT"] += np.einsum("ij,kij->k", W * (x2 - 1.5), transfer)
    out["K1"] += np.einsum("ij,kij->k", W, transfer)


def tracer_matrix(N: int, *, mu, omega, alpha0, tau0, theta, gamma0, chi0, **rule) -> np.ndarray:
    """R of the module docstring at a steady state (tau0, theta, gamma0* = gamma0/nu, chi0
    given); ``rule``: node counts of :func:`collision_moments`."""
    J = collision_matrix(N, mu, tau0, alpha0, **rule)
    return tracer_R(J, mu=mu, omega=omega, tau0=tau0, theta=theta, gamma0=gamma0, chi0=chi0)


def tracer_R(J, *, mu, omega, tau0, theta, gamma0, chi0):
    """R of the module docstring from the collision matrix J."""
    N = J.shape[0]
    tex = 1.0 / theta  # T_ex/T
    D, F = fokker_planck_matrices(N, float(mu / (2 * tau0)), float(mu))
    sbar = 0.5 * (1.0 + omega)
    return gamma0 * (D + tex * F) - chi0 * sbar**2 * J / math.sqrt(2.0)


def d0_from_matrix(R: np.ndarray, *, mu, tau0) -> np.ndarray:
    """D0*[1..N] from the leading n x n blocks of R (all orders from one system)."""
    out = []
    for n in range(1, R.shape[0] + 1):
        e0 = np.zeros(n)
        e0[0] = 1.0
        out.append(tau0 * 3 * tau0 / mu * np.linalg.solve(R[:n, :n], e0)[0])
    return np.array(out)


def d0_orders(N: int, *, mu, omega, alpha0, tau0, theta, gamma0, chi0, **rule) -> np.ndarray:
    """D0*[1..N] at a steady state (tau0, theta, gamma0* = gamma0/nu, chi0 given)."""
    R = tracer_matrix(N, mu=mu, omega=omega, alpha0=alpha0, tau0=tau0, theta=theta, gamma0=gamma0, chi0=chi0, **rule)
    return d0_from_matrix(R, mu=mu, tau0=tau0)



#: the tracer's steady-state inputs of :func:`transport_orders` (outputs of the generated state scenes)
STATE_KEYS = ("tau0", "theta", "gamma", "gamma0", "zeta", "chi0", "Phi", "Delta_theta0", "phi_Delta_phi0",
              "phi_dmu0", "pstar", "xi")


def transport_orders(N: int, host_vectors, *, mu, omega, alpha0, tau0, theta, gamma, gamma0, zeta, chi0, Phi,
                     Delta_theta0, phi_Delta_phi0, phi_dmu0, pstar, xi, phi, dry: bool = False, **rule) -> dict:
    """D0*, D^T*, D* at Sonine orders 1..N at one steady state, with the host's
    first-order distribution ``host_vectors[n]`` = (a_vec, c_vec) of
    :func:`sonine_gen.runtime.host.solve` for the tracer's order n >= 2 (order 1 has no host
    part; ``evaluate`` takes the host at the same order n, a convergence study may not).

    In the basis L_k(x) V the systems of 3.6 and 3.8 read R_T t = X and R u = Y with
    R_T = R - (2 gamma*/theta + zeta*/2) G0 and G0_kk = (tau0/mu) int fM L_k^2 V^2 (m = T = 1),
    and D^T*[n] = t_0, D*[n] = u_0 (the leading n x n blocks), where (docs/convergence.md)

        X = (tau0 + theta Delta_theta0)(G0_00 e_0 - G0_11 e_1) - mu p* G0_00 e_0
            + tau0 chi0 sbar^3 n sigma^3 K^T - tau0 chi0 sbar^2 Jh a*/sqrt 2,
        Y = phi Delta_phi0 (G0_00 e_0 - G0_11 e_1) - mu xi G0_00 e_0
            + tau0 (n sigma^3/phi) phi d(mu0/T)/dphi K^1/8 - tau0 chi0 sbar^2 Jh c*/sqrt 2 + Phi G0 t

    (3.11, 3.13 projected; K^T, K^1, Jh of :func:`collision_moments`, by default with the
    :func:`lean_rule`; n sigma^3 = 6 phi/pi).
    At N = 1, 2 these are 4.11, 4.13 and b18, b22.  Orders n > 1 without ``host_vectors[n]``
    give D0* only (``DT``, ``D`` stop at the highest host order).

    ``dry``: the homogeneous cooling state (docs/dry_reference.md; gamma = gamma0 = 0,
    Delta_theta0 = 0, theta = 1): the time derivative -zeta T d/dT on the unknowns, which scale
    as n0 v0^-3 F(V/v0) at fixed n, is +zeta/2 div_V(V .), i.e. -zeta/2 times the drift moments
    D of 3.7 (at first order the shift -zeta*/2 on every row)."""
    n_host = max((len(a) + 1 for a, _ in host_vectors.values()), default=2)
    mom = collision_moments(N, mu, tau0, alpha0, host_order=n_host, **(rule or lean_rule(max(N, n_host))))
    R = tracer_R(mom["J"], mu=mu, omega=omega, tau0=tau0, theta=theta, gamma0=gamma0, chi0=chi0)
    if dry:
        R = R - 0.5 * zeta * fokker_planck_matrices(N, float(mu / (2 * tau0)), float(mu))[0]
    G0 = tau0 / mu * tables.GRAM[0, :N]
    state = dict(mu=mu, omega=omega, tau0=tau0, theta=theta, gamma=gamma, zeta=zeta, chi0=chi0, Phi=Phi,
                 Delta_theta0=Delta_theta0, phi_Delta_phi0=phi_Delta_phi0, phi_dmu0=phi_dmu0, pstar=pstar, xi=xi,
                 phi=phi)
    return transport_from_moments(mom, R, G0, host_vectors, state)


def transport_from_moments(mom: dict, R, G0, host_vectors: dict, state: dict, *, solve=np.linalg.solve,
                           sqrt2=math.sqrt(2.0), six_over_pi=6.0 / math.pi) -> dict:
    """The systems of :func:`transport_orders` from the collision moments ``mom`` (J, Jh, KT,
    K1), the matrix R and the diagonal ``G0``; ``solve``, ``sqrt2``, ``six_over_pi`` let the
    40-digit reference (validation.higher_order_mp) run the same assembly on mpmath numbers.

    Also, per order n (float path): ``detT`` = det of G0^-1 R_T (n x n), whose zeros are the
    poles of D^T*[n] (detT[1] is 4.11's denominator, the output ``detT_1``), and ``rateT``, the
    smallest real part of the eigenvalues of G0^-1 R_T: the slowest relaxation of the
    tracer's velocity moments against the growth rate 2 gamma*/theta + zeta*/2 of grad T;
    rateT[1] = detT[1]."""
    st = state
    N = R.shape[0]
    G0 = np.asarray(G0)
    RT = R - (2 * st["gamma"] / st["theta"] + st["zeta"] / 2) * np.diag(G0)
    sbar = (1 + st["omega"]) / 2
    kin = 0 * G0
    kin[0] = G0[0]
    if N > 1:
        kin[1] = -G0[1]
    tau0, mu, chi0 = st["tau0"], st["mu"], st["chi0"]
    X0 = (tau0 + st["theta"] * st["Delta_theta0"]) * kin + tau0 * chi0 * sbar**3 * six_over_pi * st["phi"] * mom["KT"]
    X0[0] -= mu * st["pstar"] * G0[0]
    Y0 = st["phi_Delta_phi0"] * kin + tau0 * six_over_pi * st["phi_dmu0"] * mom["K1"] / 8  # n sigma^3/phi = 6/pi
    Y0[0] -= mu * st["xi"] * G0[0]
    e0 = 0 * G0
    e0[0] = 1
    out = {"D0": [], "DT": [], "D": [], "detT": [], "rateT": []}
    for n in range(1, N + 1):
        out["D0"].append(tau0 * 3 * tau0 / mu * solve(R[:n, :n], e0[:n])[0])
        if n >= 2 and n not in host_vectors:  # beyond the host's tables: D0* only
            continue
        if solve is np.linalg.solve:  # the rates of the D^T* system (float path only)
            out["detT"].append(np.linalg.det(RT[:n, :n] / G0[:n, None]))
            out["rateT"].append(np.min(np.linalg.eigvals(RT[:n, :n] / G0[:n, None]).real))
        X, Y = X0[:n].copy(), Y0[:n].copy()
        if n >= 2:
            a, c = host_vectors[n]
            cross = tau0 * chi0 * sbar**2 / sqrt2 * mom["Jh"][:n, 1:1 + len(a)]
            X -= cross @ a
            Y -= cross @ c
        t = solve(RT[:n, :n], X)
        u = solve(R[:n, :n], Y + st["Phi"] * G0[:n] * t)
        out["DT"].append(t[0])
        out["D"].append(u[0])
    return {k: np.array(v) for k, v in out.items()}
