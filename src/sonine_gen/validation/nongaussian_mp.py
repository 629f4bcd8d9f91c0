"""The mpmath reference of the non-Gaussian steady state (issue 17): theta, a2, tau0, a2_0
as the simultaneous root of the four defining moment equations, at 30+ digits.

The equations are given, not imported (validation stays independent of the model it checks,
docs/architecture.md): the caller passes ``derivations.nongaussian.steady_residuals(3)``, the
engine's collision moments, which tests/derivations/test_nongaussian.py checks against the
quadrature of the defining integrals.  Here they are evaluated in mpmath and solved together
by ``mpmath.findroot`` from the Gaussian state of :mod:`sonine_gen.validation.reference`, whose
closures (chi, chi0, R, R0, lambda) are used.  Independent of the fast path
(``sonine_gen.runtime.nongaussian``): no elimination of the cumulants, no generated code, no
Newton in u or tau0 - 1.
"""

from __future__ import annotations

from dataclasses import dataclass

import mpmath as mp
import sympy as sp

from sonine_gen.validation import reference as ref

#: the unknowns, in the order of the residuals
KEYS = ("theta", "a2", "tau0", "a2_0")


@dataclass(frozen=True)
class Model:
    """The residuals of :data:`KEYS` and nu1*, as mpmath functions (:func:`compile_model`)."""

    residuals: tuple
    nu1: object
    rates: tuple  # d/ds of KEYS away from the steady state (s = nu t)
    zeta: object  # zeta*(a2) per chi, in (a2, alpha)


def compile_model(model: dict) -> Model:
    """``model``: the dict of ``steady_residuals`` (residuals by key, "unknowns", "params",
    "nu1", "nu1_args", "rates" by key, "zeta" per chi).  The tracer's equations run to 11000
    operations: their common subexpressions are evaluated once (``cse``, 20 times faster)."""
    args = tuple(model["unknowns"]) + tuple(model["params"])
    a2, alpha = model["unknowns"][1], model["params"][1]
    return Model(tuple(sp.lambdify(args, model[k], modules="mpmath", cse=True) for k in KEYS),
                 sp.lambdify(model["nu1_args"], model["nu1"], modules="mpmath"),
                 tuple(sp.lambdify(args, model["rates"][k], modules="mpmath", cse=True) for k in KEYS),
                 sp.lambdify((a2, alpha), model["zeta"], modules="mpmath"))


def host_met(st, theta, n_grains: int | None, grains_first_step: float | None):
    """The temperature of the host a DSMC's tracer meets, over theta T_ex (``solve``): (N - 1)/N
    for ``n_grains`` grains with their drift removed, times 1 - eps for the grains-first step."""
    shrink = 1 if n_grains is None else 1 - mp.mpf(1) / n_grains
    if grains_first_step is None:
        return shrink
    return shrink * (1 - st.lam() * (1 / theta - 1) * mp.mpf(grains_first_step))


def solve(point: dict, model: Model, dps: int = 30, n_grains: int | None = None,
          grains_first_step: float | None = None) -> dict:
    """{"gaussian": {...}, "sonine": {...}} of theta, a2, tau0, a2_0 (mpf) at ``point`` (keys mu,
    omega, alpha, alpha0, phi, tex), and in both also nu1* (with a2) and D0_1 = tau0/(nu1* + gamma0*).

    ``n_grains``: the tracer's quantities as a DSMC of that many grains with their drift removed
    measures them (``simulation.dsmc``).  theta and a2 stay the infinite system's (the internal
    degrees of freedom obey its balance), but a tracer meets one grain at a time, whose <v^2>/d is
    (N - 1)/N of that T: tau0, a2_0 and D0_1 are the tracer's steady state in a host at
    theta (N - 1)/N with the same bath, each against that host temperature.

    ``grains_first_step``: h nu(T_ex) of a DSMC whose collision step ran the grains' pairs before
    the tracers' (``dsmc.Config.symmetric_collisions`` False).  Its tracers meet grains cooled by
    eps = zeta h/2 = lambda (1/theta - 1) h nu(T_ex) (the grains' steady energy balance, 2.18) below
    the T it measures at the end of the step: tau0 is the steady state in a host at theta (1 - eps),
    times 1 - eps, and D0_1 (reduced with sqrt(T) and T) times sqrt(1 - eps)."""
    with mp.workdps(dps):
        mu, om, al, al0, phi, tex = (mp.mpf(point[k]) for k in ("mu", "omega", "alpha", "alpha0", "phi", "tex"))
        st = ref._State(mu, om, al, al0, phi, tex)
        th = st.theta()
        gauss = {"theta": th, "a2": mp.mpf(0), "tau0": st.tau0(th), "a2_0": mp.mpf(0)}
        c0, sbar = ref.chi0(phi, om), (1 + om) / 2
        params = (mu, al, al0, st.lam(), st.lam0(), ref.chi(phi), c0, sbar)
        x = mp.findroot(lambda *u: [f(*u, *params) for f in model.residuals], [gauss[k] for k in KEYS])
        son = dict(zip(KEYS, (x[i] for i in range(4))))
        shrink = host_met(st, th, n_grains, None)
        host = {name: host_met(st, s["theta"], n_grains, grains_first_step)  # the host met, / theta
                for name, s in (("gaussian", gauss), ("sonine", son))}
        if host["gaussian"] != 1:
            gauss["tau0"] = st.tau0(th * host["gaussian"])
            t = mp.findroot(lambda t0, b0: [f(son["theta"] * host["sonine"], son["a2"], t0, b0, *params)
                                            for f in model.residuals[2:]], [son["tau0"], son["a2_0"]])
            son["tau0"], son["a2_0"] = t[0], t[1]
        for name, s in (("gaussian", gauss), ("sonine", son)):
            s["nu1"] = model.nu1(mu, s["tau0"], al0, s["a2"], c0, sbar)
            s["D0_1"] = s["tau0"] / (s["nu1"] + st.lam0() / mp.sqrt(s["theta"] * host[name]))  # 4.12
            step = host[name] / shrink  # 1 - eps: the host met against the T measured
            s["tau0"], s["D0_1"] = s["tau0"] * step, s["D0_1"] * mp.sqrt(step)
        return {"gaussian": gauss, "sonine": son}


def first_order(point: dict, model: Model, dps: int = 30) -> dict:
    """D^T*[1], D*[1], Lambda (8.3) and the normal solution's derivatives on the Sonine state at
    ``point`` (mpf; keys of ``runtime.normal_solution.KEYS`` but detT_1, rate_T).  The tangent of
    the invariant curve is the eigenvector of the 4 x 4 Jacobian of ``model.rates`` (numerical
    derivatives, ``mpmath.eig``) that leans most on theta; the phi derivatives solve the
    invariance differentiated along phi (closures at phi e^(+-h)).  Then 4.11 and 4.13 at the
    first order with the reference's p*, xi, phi d(mu0/T)/dphi and K0 terms, nu1*(a2), the
    shift 2 gamma*/theta + T dzeta*/dT and Phi = n dzeta/dn - 2 gamma* (1/theta - 1) phi dln R."""
    with mp.workdps(dps + 10):
        son = solve(point, model, dps + 10)["sonine"]
        mu, om, al, al0, phi, tex = (mp.mpf(point[k]) for k in ("mu", "omega", "alpha", "alpha0", "phi", "tex"))
        st = ref._State(mu, om, al, al0, phi, tex)
        sbar = (1 + om) / 2

        def params(p):
            return (mu, al, al0, st.lam(p), st.lam0(p), ref.chi(p), ref.chi0(p, om), sbar)

        x = [son[k] for k in KEYS]

        def rate(i, y, p=phi):
            return model.rates[i](*y, *params(p))

        def moved(j, v):
            return [v if k == j else x[k] for k in range(4)]

        J = mp.matrix(4, 4)
        for i in range(4):
            for j in range(4):
                J[i, j] = mp.diff(lambda v: rate(i, moved(j, v)), x[j])
        _, V = mp.eig(J)  # the eigenvalues are not needed: the mode is picked by its theta weight
        k = max(range(4), key=lambda n: abs(V[0, n]) / mp.norm([V[i, n] for i in range(4)]))
        h = [V[i, k] / V[0, k] for i in range(4)]  # d(theta, a2, tau0, a2_0)/d theta
        if max(abs(mp.im(v)) for v in h) > mp.mpf(10) ** (-dps) * max(abs(v) for v in h):
            raise ValueError("the grains' temperature mode is not real here")  # mp.eig may rotate its phase
        h = [mp.re(v) for v in h]
        P = [ref.phi_deriv(lambda p: rate(i, x, p), phi) for i in range(4)]
        A = mp.matrix(3, 3)
        for i in range(3):
            for j in range(3):
                A[i, j] = J[i + 1, j + 1] - h[i + 1] * J[0, j + 1]
        g = mp.lu_solve(A, mp.matrix([h[i + 1] * P[0] - P[i + 1] for i in range(3)]))  # phi d(a2, tau0, a2_0)/dphi
        th, a2, t0 = son["theta"], son["a2"], son["tau0"]
        c, c0, lam, lam0 = ref.chi(phi), ref.chi0(phi, om), st.lam(), st.lam0()
        gam, gam0 = lam / mp.sqrt(th), lam0 / mp.sqrt(th)
        zeta = c * model.zeta(a2, al)
        dzeta = c * mp.diff(lambda v: model.zeta(v, al), a2)
        nu1 = model.nu1(mu, t0, al0, a2, c0, sbar)
        M0, beta = mu / (1 + mu), mu / t0
        ps, xi = ref.pstar(phi, al), ref._xi(phi, al)
        phi_dmu0 = ref.phi_deriv(lambda p: ref.mu0_over_T(p, om), phi)
        shift = 2 * gam / th + zeta / 2 + dzeta * th * h[1]
        DT = ref._x1(t0 + th * h[2], mu, ps, om, M0, c0, phi, al0) / (nu1 + gam0 - shift)
        Phi = (zeta * (1 + ref.phi_deriv(lambda p: mp.log(ref.chi(p)), phi)) + dzeta * g[0]
               - 2 * gam * (1 / th - 1) * ref.phi_deriv(lambda p: mp.log(ref.R(p)), phi))
        D = (ref._y1_sources(g[1], mu, xi, M0, al0, beta, phi_dmu0) + Phi * DT) / (nu1 + gam0)
        lam_k, lam_g = ref._segregation(xi, ps, DT, t0 / (nu1 + gam0), D)
        out = {"DT_1": DT, "D_1": D, "Lambda_1": lam_k, "Lambda_g_1": lam_g, "Delta_theta0": h[2],
               "phi_Delta_phi0": g[1], "Phi": Phi, "theta_da2": th * h[1], "theta_da2_0": th * h[3],
               "phi_da2": g[0], "phi_da2_0": g[2]}
    return out
