"""Thermal-diffusion segregation of the intruder (Sec. VIII): Lambda of 8.3 and its
marginal curves Lambda = 0 in the (sigma0/sigma, m0/m) plane.

Lambda = [xi D^T* - (D0* + D*)(g* + p*)] / (xi D0*)  (8.3), with p* of 3.15,
xi = p* + phi dp*/dphi, and g* = rho g / (n dT/dz) of 8.2 (negative when gravity and the
thermal gradient are parallel, as in the paper).  Lambda > 0: the intruder rises towards
the cold plate (BNE); Lambda < 0: it sinks towards the hot plate (RBNE).  The generated
scenes give Lambda = Lambda_k + g* Lambda_g_k, so every g* costs one evaluation; for
|g*| -> oo the sign of Lambda is that of g* Lambda_g_k, and Lambda = 0 becomes D0* + D* = 0.

``reference="dry"`` uses the dry granular mixture (no gas phase, homogeneous cooling state;
first Sonine generated, order N by ``evaluate_dry(order=N)``; docs/dry_reference.md): the
dashed lines of the paper's Figs. 13-17.

The marginal-curve tracer works on Lambda times the quantities that vanish at its poles --
relax_ratio - 1 (the Delta_theta0 resonance, docs/resonance.md) and the D^T* determinant --
which is continuous and has the zeros of Lambda and no others: a zero that hugs a pole (as
next to the resonance) is not lost in the same grid cell as the pole.  Every sign change of
it along m0/m, for each sigma0/sigma, is bracketed and bisected (all brackets at once,
vectorised, in ln m0/m, to rounding level), and each located point is confirmed as a zero
of 8.4 (relative residual <= 1e-10).  The poles are located the same way as the sign
changes of the denominators and reported separately: they are not marginal curves.  The
classification is ``sonine_gen.runtime.resonance.classify`` (also behind
``resonance.sign_changes``).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from sonine_gen.runtime.domain import check
from sonine_gen.runtime.resonance import classify, denominators, determinant_masks, regularised, validity

#: a converged bracket is a zero of Lambda when the terms of 8.4 cancel to this (relative)
ZERO_TOL = 1e-10


def _module(reference: str, order=None):
    """The scene behind ``reference``; for first-Sonine work on the suspension the
    segregation scene (the general one pruned to what Lambda_1 needs, about half the cost)."""
    from sonine_gen.generated import segregation_d3, tracer_d3, tracer_dry_d3

    if reference not in ("suspension", "dry"):
        raise ValueError(f"reference must be 'suspension' or 'dry', got {reference!r}")
    if reference == "dry":
        return tracer_dry_d3
    return segregation_d3 if order == 1 else tracer_d3


def _check_g(g):
    g = np.asarray(g, dtype=float)
    if np.isnan(g).any():
        raise ValueError("g must be a real number (g* of 8.2) or +-inf, got NaN")
    return g


def _orders(reference: str, order: int = 2):
    """The Sonine orders of Lambda that ``reference`` offers up to ``order`` (up to the host's
    highest order; the suspension always has the second, the dry reference's generated scene
    the first only, its higher orders from ``evaluate_dry(order=N)``)."""
    from sonine_gen.runtime.host import check_order

    check_order(order, 1)
    return tuple(range(1, (max(order, 2) if reference == "suspension" else order) + 1))


def evaluate(mu, omega, alpha, alpha0, phi, tex=None, reference="suspension", order=None, scene="full",
             method="auto"):
    """The outputs of the scene behind ``reference`` (tex is not used by the dry one);
    ``order=1`` may return only the first-Sonine outputs, ``order`` > 2 adds the N-th
    Sonine keys (:func:`sonine_gen.evaluate`; for the dry reference ``order`` >= 2,
    :func:`sonine_gen.evaluate_dry`), with ``scene="lambda"`` only those of order N that
    Lambda and its validity need (the generated Lambda-only scene); ``method`` as in
    :func:`sonine_gen.evaluate` for those N-th orders."""
    from sonine_gen.runtime.evaluate import METHODS

    if method not in METHODS:
        raise ValueError(f"method must be one of {METHODS}, got {method!r}")
    mod = _module(reference, order)
    kw = dict(mu=mu, omega=omega, alpha=alpha, alpha0=alpha0, phi=phi)
    if reference == "dry" and order is not None and order > 1:
        from sonine_gen.runtime.evaluate import evaluate_dry

        return evaluate_dry(**kw, order=order, scene=scene, method=method)
    if reference == "suspension":
        if tex is None:
            raise ValueError("tex (T_ex* > 0) is required for reference='suspension'")
        kw["tex"] = tex
        if order is not None and order > 2:
            from sonine_gen.runtime.evaluate import _evaluate as evaluate_n

            return evaluate_n(**kw, order=order, scene=scene, method=method)
    return mod.evaluate(**kw)


def _lambda_scene(reference: str, order: int) -> str:
    """The scene ``marginal_curve`` and ``continue_curve`` ask for: the Lambda-only one at the
    generated N-th orders, everything otherwise."""
    from sonine_gen.runtime.evaluate import GENERATED_ORDER

    first_n = 2 if reference == "dry" else 3
    return "lambda" if first_n <= order <= GENERATED_ORDER else "full"


def _terms(out: dict, g, order: int):
    """The two terms of 8.4, xi D^T* and (D0* + D*)(g* + p*), for finite g*."""
    D0, D, DT = out[f"D0_{order}"], out[f"D_{order}"], out[f"DT_{order}"]
    return out["xi"] * DT, (D0 + D) * (g + out["pstar"])


def combine(out: dict, g, order: int):
    """(Lambda, relative residual of 8.4) at g* from the outputs of a scene.  For infinite
    g* the first entry is sign(g*) Lambda_g (same sign as Lambda) and the residual that of
    D0* + D* = 0."""
    g = _check_g(g)
    L, Lg = out[f"Lambda_{order}"], out[f"Lambda_g_{order}"]
    D0, D = out[f"D0_{order}"], out[f"D_{order}"]
    inf = np.isinf(g)
    gf = np.where(inf, 0.0, g)
    with np.errstate(invalid="ignore", over="ignore"):
        lam = np.where(inf, np.sign(g) * Lg, L + gf * Lg)
        t1, t2 = _terms(out, gf, order)
        res = np.where(inf, np.abs(D0 + D) / (np.abs(D0) + np.abs(D)), np.abs(t1 - t2) / (np.abs(t1) + np.abs(t2)))
    return lam, res


def _negligible(out: dict, g, order: int):
    """Both terms of 8.4 at rounding level of their natural size xi D0* (g* + p*): Lambda = 0
    identically (mechanically equivalent particles), so the relative residual is noise."""
    g = np.asarray(g, dtype=float)
    D0, D = out[f"D0_{order}"], out[f"D_{order}"]
    if np.isinf(g).any():
        return np.abs(D0 + D) <= 1e-12 * np.abs(D0)
    t1, t2 = _terms(out, g, order)
    return np.abs(t1) + np.abs(t2) <= 1e-12 * np.abs(out["xi"] * D0) * (np.abs(g) + out["pstar"])


def segregation(mu, omega, alpha, alpha0, phi, tex=None, g=0.0, *, reference="suspension", order=None,
                domain="tested", method="auto") -> dict:
    """Segregation factor Lambda (8.3) at g* = ``g`` (broadcasting; ``g=0``: no gravity,
    ``g=-inf``: gravity only).  Returns ``Lambda_1``, ``Lambda_2`` (first and second Sonine;
    the dry reference by default only ``Lambda_1``, its generated scene; ``order`` = N adds
    ``Lambda_n`` up to N with the host at the same order, per point for n > 2 and for the
    dry n >= 2), ``regime_1``, ``regime_2``, ... ("BNE" for
    Lambda > 0, "RBNE" for Lambda < 0, "none" at Lambda = 0) and, for the suspension,
    ``relax_ratio``, ``detT_1`` and ``valid`` (False near the Delta_theta0 pole, for
    relax_ratio < 1 or detT_1 <= 0, where Lambda is not meaningful:
    :func:`sonine_gen.validity`; the same rule as the marginal curves, so for |g*| -> oo
    the D^T* conditions count only where Phi != 0).  For infinite g the
    Lambda entries are +-inf with the sign of the limit.  ``domain`` and ``method`` (of the
    orders > 2) as in :func:`sonine_gen.evaluate` (default "tested": ValueError outside
    runtime.domain.TESTED; "auto")."""
    check(domain, mu=mu, omega=omega, alpha=alpha, alpha0=alpha0, phi=phi, tex=tex)
    g = _check_g(g)
    if order is None:
        order = 2 if reference == "suspension" else 1
    orders = _orders(reference, order)
    top = max(orders)
    out = evaluate(mu, omega, alpha, alpha0, phi, tex, reference,
                   order=top if top > 2 or (reference == "dry" and top > 1) else None, method=method)
    res = {}
    for k in orders:
        lam, _ = combine(out, g, k)
        with np.errstate(invalid="ignore"):  # 0 * inf where Lambda_g = 0 (equivalent tracer): Lambda = 0
            lam = np.where(np.isinf(g) & (lam != 0), np.sign(lam) * np.inf, lam)
        res[f"Lambda_{k}"] = lam
        res[f"regime_{k}"] = np.where(lam > 0, "BNE", np.where(lam < 0, "RBNE", "none"))
    if reference == "suspension":
        res["relax_ratio"], res["detT_1"] = out["relax_ratio"], out["detT_1"]
        res["valid"] = np.broadcast_to(_valid(out, g, max(orders)), np.shape(res["Lambda_1"]))
    return res


@dataclass
class MarginalCurve:
    """Result of :func:`marginal_curve`: ``zeros`` rows (branch, sigma0/sigma, m0/m,
    relative residual of 8.4, valid: 1 where Lambda is meaningful there), ``poles`` rows (sigma0/sigma, m0/m, cause) with cause
    "resonance" (relax_ratio = 1) or "determinant" (another pole of D^T*, D*)."""

    zeros: np.ndarray
    poles: list
    params: dict
    #: sign changes of the regularised Lambda whose residual did not confirm a zero (0 expected)
    unconfirmed: int = 0

    def csv(self) -> str:
        lines = ["kind,branch,omega,mu,residual,valid,cause"]
        lines += [f"zero,{int(b)},{o:.17g},{m:.17g},{r:.3e},{int(v)}," for b, o, m, r, v in self.zeros]
        lines += [f"pole,,{o:.17g},{m:.17g},,,{c}" for o, m, c in self.poles]
        return "\n".join(lines) + "\n"


def marginal_curve(omega, *, alpha, alpha0, phi, tex=None, g=0.0, order=1, reference="suspension",
                   mu_range=(0.05, 50.0), n_mu=400, iterations=64, domain="tested", method="auto") -> MarginalCurve:
    """Every point of Lambda = 0 (8.4) on the lines sigma0/sigma = const of ``omega``, for
    m0/m in ``mu_range`` (log grid of ``n_mu`` points), classified as described in the
    module docstring; zeros are linked into branches by continuity in ln m0/m.  ``domain`` as
    in :func:`sonine_gen.evaluate`: by default ``mu_range`` and the other inputs must lie in
    the tested float64 domain (runtime.domain.TESTED).  ``method`` as in
    :func:`sonine_gen.evaluate` ("compiled": the C Lambda-only scene at the N-th orders)."""
    _orders(reference, order)  # ValueError naming the range of order
    lo_mu, hi_mu = mu_range
    if not 0 < lo_mu < hi_mu:
        raise ValueError(f"mu_range must satisfy 0 < lo < hi, got {mu_range!r}")
    check(domain, mu=np.array([lo_mu, hi_mu]))
    check(domain, omega=omega, alpha=alpha, alpha0=alpha0, phi=phi, tex=tex)
    omega = np.atleast_1d(np.asarray(omega, dtype=float))
    mu = np.geomspace(lo_mu, hi_mu, n_mu)
    O, Mu = np.meshgrid(omega, mu, indexing="ij")
    scene = _lambda_scene(reference, order)

    def lam_at(om, m):
        out = evaluate(m, om, alpha, alpha0, phi, tex, reference=reference, order=order, scene=scene, method=method)
        lam, res = combine(out, g, order)
        dens = denominators(out, order)
        return out, regularised(lam, dens), lam, res, dens

    out, F, lam_grid, _, dens = lam_at(O, Mu)
    cells = classify(lam_grid, dens)  # the zeros and poles of Lambda (resonance.classify)
    with np.errstate(divide="ignore", invalid="ignore"):
        x, om = _bisect_sign_changes(lambda o, m: lam_at(o, m)[1], O, Mu, F, cells["zero"], iterations)
        zout, _, lam, res, _ = lam_at(om, x)
        # a zero: the terms of 8.4 cancel; where both vanish (the mechanically equivalent
        # point, Lambda = 0 identically) their residual is rounding noise over rounding noise
        is_zero = (np.isfinite(res) & (res <= ZERO_TOL)) | _negligible(zout, g, order)
        poles = []
        for cause, den in dens.items():
            px, po = _bisect_sign_changes(lambda o, m, c=cause: lam_at(o, m)[4][c], O, Mu, den, cells[cause],
                                          iterations)
            poles += [(float(o_), float(m_), cause) for o_, m_ in zip(po, px)]
    ok = _valid(zout, g, order)[is_zero]
    zeros = _branches(om[is_zero], x[is_zero], np.c_[res[is_zero], ok])
    params = dict(alpha=alpha, alpha0=alpha0, phi=phi, tex=tex, g=float(g), order=order, reference=reference)
    return MarginalCurve(zeros, sorted(poles), params, unconfirmed=int((~is_zero).sum()))


def continue_curve(curve: MarginalCurve, order: int, *, iterations: int = 20) -> MarginalCurve:
    """The marginal curve (and D^T* poles) at Sonine order ``order``, followed from ``curve``
    (the same parameters and reference at a lower order, typically 2; 1 for the dry one): at fixed sigma0/sigma
    every zero of Lambda and every zero of the D^T* determinant is continued by the secant
    method in ln m0/m from the lower order's point, to a step <= 1e-12, and each zero is
    confirmed as a zero of 8.4 (``ZERO_TOL``).  The resonance poles (relax_ratio = 1) do not
    depend on the order and are kept.  Costs a few N-th order evaluations per point of the
    curve instead of the whole grid of :func:`marginal_curve`, but finds only what the lower
    order has: branches that open at ``order`` alone are missed (where the orders differ by
    a few per cent, as on the planes of Figs. 13-17, docs/convergence.md, there are none).
    A point whose continuation does not converge, or jumps by more than 0.5 in ln m0/m,
    counts as ``unconfirmed``."""
    p = dict(curve.params)
    _orders(p["reference"], order)  # ValueError naming the range of order
    if order <= p["order"]:
        raise ValueError(f"order must exceed the curve's order {p['order']}, got {order}")

    scene = _lambda_scene(p["reference"], order)

    def at(om, x):
        out = evaluate(np.exp(x), om, p["alpha"], p["alpha0"], p["phi"], p["tex"], p["reference"], order=order,
                       scene=scene)
        return out, combine(out, p["g"], order)[0]

    z = curve.zeros
    om, x, ok = _secant(lambda o, x_: at(o, x_)[1], z[:, 1], np.log(z[:, 2]), iterations)
    out, _ = at(om, x)
    _, res = combine(out, p["g"], order)
    ok &= (np.isfinite(res) & (res <= ZERO_TOL)) | _negligible(out, p["g"], order)
    zeros = np.c_[z[:, 0], om, np.exp(x), res, _valid(out, p["g"], order)][ok]
    det = np.array([(o, m) for o, m, c in curve.poles if c == "determinant"]).reshape(-1, 2)
    poles = [pole for pole in curve.poles if pole[2] != "determinant"]
    lost = int((~ok).sum())
    if len(det):
        po, px, pok = _secant(lambda o, x_: at(o, x_)[0][f"detT_{order}"], det[:, 0], np.log(det[:, 1]), iterations)
        poles += [(float(o), float(np.exp(m)), "determinant") for o, m in zip(po[pok], px[pok])]
        lost += int((~pok).sum())
    p["order"] = order
    return MarginalCurve(zeros, sorted(poles), p, unconfirmed=lost)


def _secant(fun, om, x, iterations, h=1e-4, tol=1e-12, jump=0.5, cap=0.05):
    """Zeros of ``fun(omega, x)`` near ``x`` for every entry at once (secant in x, steps
    capped at ``cap`` so that it does not leap to a neighbouring zero, only the unfinished
    entries evaluated): (omega, x, converged)."""
    om, x0 = np.asarray(om, float), np.asarray(x, float)
    x1 = x0 + h
    f0, f1 = fun(om, x0), fun(om, x1)
    active = np.ones(x0.shape, bool)
    for _ in range(iterations):
        with np.errstate(divide="ignore", invalid="ignore"):
            step = np.where(f1 != f0, -f1 * (x1 - x0) / (f1 - f0), 0.0)
        step = np.clip(np.where(active & np.isfinite(step), step, 0.0), -cap, cap)
        x0, f0, x1 = x1.copy(), f1.copy(), x1 + step
        active &= np.abs(step) > tol
        if not active.any():
            break
        f1 = f1.copy()
        f1[active] = fun(om[active], x1[active])
    return om, x1, ~active & (np.abs(x1 - np.asarray(x, float)) < jump)


def _valid(out: dict, g, order: int | None = None) -> np.ndarray:
    """Where Lambda at g* is meaningful: :func:`sonine_gen.validity` for the suspension; for
    the dry mixture its D^T* conditions with nu1* - zeta* in place of detT_1.  For
    |g*| -> oo Lambda involves D^T* only through Phi D^T* in D* (b21), so the D^T*
    conditions matter only where Phi != 0 (not for elastic collisions)."""
    near_det, fast_t = determinant_masks(out, order=order)
    bad_det = near_det | fast_t
    if np.isinf(g):
        bad_det = bad_det & (np.asarray(out["Phi"]) != 0)
    if "relax_ratio" in out:
        v = validity(out, order=order)
        return np.isfinite(out["relax_ratio"]) & ~v["near_resonance"] & ~v["slow_tracer"] & ~bad_det
    return ~bad_det


def _bisect_sign_changes(fun, O, Mu, f, cells, iterations):
    """The sign changes of ``f`` (on the grid O x Mu) in the ``cells`` of
    :func:`resonance.classify`, bisected in ln Mu all at once; ``fun(omega, mu)`` evaluates f.
    Returns (mu, omega) of the located points."""
    i, j = cells
    om = O[i, j]
    a, b, fa = np.log(Mu[i, j]), np.log(Mu[i, j + 1]), f[i, j]
    for _ in range(iterations):  # the sign change stays inside [a, b]
        c = 0.5 * (a + b)
        fc = fun(om, np.exp(c))
        left = np.sign(fc) == np.sign(fa)
        a, fa = np.where(left, c, a), np.where(left, fc, fa)
        b = np.where(left, b, c)
    return np.exp(0.5 * (a + b)), om


def _branches(om, mu, res, jump=0.5):
    """Order the zeros into branches of the curve Lambda = 0, following each from one
    sigma0/sigma to the next.  A branch is a polyline with up to two open ends; an end is
    continued by the nearest new zero (in ln m0/m, predicted linearly from its last two
    points, within ``jump``).  Two adjacent new zeros that continue nothing are the arms of
    a fold and start one branch with two ends; two adjacent ends (closer than ``jump``) that find no zero
    close a fold (and join their branches).  Returns rows (branch, omega, mu, residual) in curve
    order within each branch."""
    from collections import deque

    branches: list[deque] = []
    ends: list[tuple[int, str]] = []  # (branch index, "front" | "back")

    def tip(e):
        b, side = e
        pts = branches[b]
        last, prev = (pts[0], pts[1] if len(pts) > 1 else None) if side == "front" else (
            pts[-1], pts[-2] if len(pts) > 1 else None)
        lm = np.log(last[2])
        return lm if prev is None else 2 * lm - np.log(prev[2])

    def add(e, row):
        b, side = e
        (branches[b].appendleft if side == "front" else branches[b].append)(row)

    for o in np.unique(om):
        sel = np.nonzero(om == o)[0]
        new = [(om[k], mu[k], *res[k]) for k in sel[np.argsort(mu[sel])]]
        lm = np.log([r[1] for r in new])
        pairs = sorted((abs(tip(e) - v), i, j) for i, e in enumerate(ends) for j, v in enumerate(lm))
        end_of, zero_of = {}, {}
        for dist, i, j in pairs:
            if dist < jump and i not in end_of and j not in zero_of:
                end_of[i], zero_of[j] = j, i
        kept = []
        for i, e in enumerate(ends):
            if i in end_of:
                add(e, (0, *new[end_of[i]]))
                kept.append((e, lm[end_of[i]]))
        # ends that found no zero: adjacent pairs close a fold
        lost = sorted((tip(e), e) for i, e in enumerate(ends) if i not in end_of)
        matched_lm = [v for _, v in kept]
        k = 0
        while k < len(lost) - 1:
            (t1, e1), (t2, e2) = lost[k], lost[k + 1]
            if t2 - t1 < jump and not any(t1 < v < t2 for v in matched_lm) and e1[0] != e2[0]:
                b1, b2 = e1[0], e2[0]
                seq2 = list(branches[b2]) if e2[1] == "front" else list(reversed(branches[b2]))
                if e1[1] == "back":
                    branches[b1].extend(seq2)
                else:
                    branches[b1].extendleft(seq2)
                other = ("back" if e2[1] == "front" else "front")
                kept = [((b1, e1[1]) if ee == (b2, other) else ee, v) for ee, v in kept]
                branches[b2] = deque()
                k += 2
            else:
                k += 1
        ends = [e for e, _ in kept]
        # zeros that continue nothing: adjacent pairs are the two arms of a fold
        free = [j for j in range(len(new)) if j not in zero_of]
        k = 0
        while k < len(free):
            j = free[k]
            if k + 1 < len(free) and free[k + 1] == j + 1 and lm[j + 1] - lm[j] < jump:
                branches.append(deque([(0, *new[j]), (0, *new[j + 1])]))
                ends += [(len(branches) - 1, "front"), (len(branches) - 1, "back")]
                k += 2
            else:
                branches.append(deque([(0, *new[j])]))
                ends.append((len(branches) - 1, "back"))
                k += 1
    rows = [(bid, *pt[1:]) for bid, pts in enumerate(b for b in branches if b) for pt in pts]
    return np.array(rows, dtype=float).reshape(-1, 5)
