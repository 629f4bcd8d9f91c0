"""Tracer diffusion in a granular suspension: the model of the paper in SymPy.

Reads like Secs. II-V and Appendices A-D of the paper; equation labels in brackets.  The
engine (``sonine_gen``) provides the scene container, the moment engine, the Sonine
truncations, the l'Hopital derivatives of the steady state and the printers; this file
and ``collision.py`` hold the physics.

Where each ingredient comes from, and how it is checked (tests/ and docs/errata.md):

* closures 5.1-5.3, 2.10, 2.21-2.22 (d = 3): transcribed (they are models, not results);
* collision frequencies nu1..nu6 (b3-b5, b11-b13), zeta0 (2.25), the K0 moments (b7b,
  b14, the mu0 terms of b21/b22.2), the Fokker-Planck entries and the moments of the source
  terms 3.11, 3.13: *derived* in general d by ``collision.py`` with the moment engine; they
  equal Appendix C (with c10's lambda read as xi), b9/b15 (b15 right) and b16, b22.1,
  b22.2 exactly, and X2* of b17 gains theta*Delta_theta0/tau0^2; every collision moment is
  also checked against a direct quadrature (``tests/test_collision_integrals.py``);
* Delta_theta0 and Delta_phi0: derived here from d1-d2 by l'Hopital's rule
  (``sonine_gen.engine.steady``), identical to d4, d5;
* host coefficients a*, c* (a5-a7): inputs from the host's own theory (GGG19a), which
  needs the host's integral equations (not derived here).
"""

from __future__ import annotations

from types import SimpleNamespace

from functools import lru_cache

import sympy as sp

from derivations import collision, outputs
from sonine_gen.engine import steady
from sonine_gen.engine.scene import Def, Param, Root, Scene
from sonine_gen.engine.sonine import SonineSystem
from sonine_gen.engine.symbols import alpha, alpha0, d, lam, mu, omega, phi, tau0, tex, theta

half = sp.Rational(1, 2)
pi = sp.pi


def R(s: str) -> sp.Rational:
    """Exact decimal constant of a closure (e.g. the fit coefficients of 2.22)."""
    return sp.Rational(s)


def real(name: str) -> sp.Symbol:
    return sp.Symbol(name, real=True)


def pos(name: str) -> sp.Symbol:
    return sp.Symbol(name, positive=True)


#: Upper end of the admitted volume fractions: a(phi) of 2.22 stays in (0, 1] below it and
#: it is below random close packing (0.64).  The Enskog equation itself is reliable only up to
#: about 0.25 for strong inelasticity (Sec. II).
PHI_MAX = 0.6

INPUT_DOCS = {
    "mu": "mass ratio m0/m",
    "omega": "diameter ratio sigma0/sigma",
    "alpha": "grain-grain coefficient of restitution",
    "alpha0": "tracer-grain coefficient of restitution",
    "phi": "solid volume fraction (2.9)",
    "tex": "reduced bath temperature T_ex* (2.20)",
    "lam": "lambda of 2.20, the reduced drag at theta = 1 (gamma* = lambda theta^(-1/2))",
}
INF = float("inf")
PARAMS = {
    "lam0": Param(sp.Symbol("lam0", positive=True), 0.0, float("inf"),
                  doc="lambda0 of 3.10b, the tracer's reduced drag at theta = 1 (gamma0* = lambda0 theta^(-1/2))"),
    "mu": Param(mu, 0.0, INF, doc=INPUT_DOCS["mu"]),
    "omega": Param(omega, 0.0, INF, doc=INPUT_DOCS["omega"]),
    "alpha": Param(alpha, 0.0, 1.0, hi_open=False, doc=INPUT_DOCS["alpha"]),
    "alpha0": Param(alpha0, 0.0, 1.0, hi_open=False, doc=INPUT_DOCS["alpha0"]),
    "phi": Param(phi, 0.0, PHI_MAX, doc=INPUT_DOCS["phi"]),
    "tex": Param(tex, 0.0, INF, doc=INPUT_DOCS["tex"]),
    "lam": Param(lam, 0.0, INF, doc=INPUT_DOCS["lam"]),
}

# --------------------------------------------------------------------------- closures
M_ = 1 / (1 + mu)  # M = m/(m+m0)
M0_ = mu / (1 + mu)  # M0 = m0/(m+m0)
sbar_ = (1 + omega) / 2  # sigma-bar/sigma

chi_e = (1 - phi / 2) / (1 - phi) ** 3  # 5.1 (Carnahan-Starling)
chi0_e = (  # 5.2 (Boublik)
    1 / (1 - phi)
    + 3 * omega / (1 + omega) * phi / (1 - phi) ** 2
    + 2 * omega**2 / (1 + omega) ** 2 * phi**2 / (1 - phi) ** 3
)
# 5.3 without C3 + ln n0 (constants at fixed n0: only d/dphi of it enters)
mu0T_e = (
    -sp.log(1 - phi)
    + 3 * omega * phi / (1 - phi)
    + 3 * omega**2 * (sp.log(1 - phi) + phi * (2 - phi) / (1 - phi) ** 2)
    - omega**3 * (2 * sp.log(1 - phi) + phi * (1 - 6 * phi + 3 * phi**2) / (1 - phi) ** 3)
)
Rfun_e = 10 * phi / (1 - phi) + (1 - phi) ** 3 * (1 + R("1.5") * sp.sqrt(phi))  # 2.10
a_e = 1 - R("2.660") * phi + R("9.096") * phi**2 - R("11.338") * phi**3  # 2.22
# 2.21, R0 = 1 + (R-1)[a omega + (1-a) omega^2], written as R + (R-1)(omega-1)(1+(1-a)omega):
# the same function, but exactly R at omega = 1 in floating point (mechanically equivalent
# particles then have gamma0* = gamma* to the last bit).
R0fun_e = Rfun_e + (Rfun_e - 1) * (omega - 1) * (1 + (1 - a_e) * omega)
lam_e = sp.sqrt(2) * pi ** (d / 2) / (2**d * d * sp.gamma(d / 2) * phi) * Rfun_e / sp.sqrt(tex)  # 2.20
lam0_over_lam_e = omega / mu * R0fun_e / Rfun_e  # 3.10b
pstar_e = 1 + 2 ** (d - 2) * chi_e * phi * (1 + alpha)  # 3.15


def phi_d(e: sp.Expr) -> sp.Expr:
    """phi * d e/d phi at fixed T, T_ex*, n0."""
    return phi * sp.diff(e, phi)


def phi_dln(e: sp.Expr, chain: dict | None = None) -> sp.Expr:
    """phi * d ln(e)/d phi.  The logarithm is expanded first, so constant factors drop out and
    a power phi^k gives k; each remaining factor f contributes phi f'/f, left unexpanded (an
    expanded rational function of chi0 or R0 is 20-60 times longer and no more accurate).
    ``chain`` maps a symbol standing for a function of phi (R) to phi times its derivative."""
    chain = chain or {}

    def phi_d_total(f):
        return phi * sp.diff(f, phi) + sum(sp.diff(f, s) * ds for s, ds in chain.items())

    out = sp.Integer(0)
    for t in sp.Add.make_args(sp.expand_log(sp.log(e), force=True)):
        c, f = t.as_independent(phi, *chain, as_Add=False)
        if isinstance(f, sp.log):
            out += c * phi_d_total(f.args[0]) / f.args[0]
        else:
            out += phi_d_total(t)
    return out


R_sym, R0_sym = pos("R"), pos("R0")
phi_dR_sym, phi_dR0_sym = real("phi_dR"), real("phi_dR0")


def general_closure(named: bool = True) -> dict[str, sp.Expr]:
    """Closure quantities of the d = 3 suspension at finite density (inputs phi, tex).

    ``named``: the drag functions R, R0 (2.10, 2.21) and phi times their derivatives are
    steps of their own (key ``_named``), and the rest is written in terms of them: the
    formula sheet then shows lambda = ... R ... rather than R spelled out five times.
    ``named=False`` gives everything explicitly in phi (what the dilute limit is taken of)."""
    if named:
        Rs, dRs = R_sym, phi_dR_sym
        R0s = Rs + (Rs - 1) * (omega - 1) * (1 + (1 - a_e) * omega)  # 2.21, as R0fun_e
        dR0s = sp.diff(R0s, Rs) * dRs + phi * sp.diff(R0s, phi)  # chain rule, R = R(phi)
        named_steps = [(R_sym, Rfun_e, "2.10", "R"), (phi_dR_sym, phi_d(Rfun_e), "", r"\phi\partial_\phi R"),
                       (R0_sym, R0s, "2.21", "R_0"), (phi_dR0_sym, dR0s, "", r"\phi\partial_\phi R_0")]
        R0 = R0_sym
        chain = {R_sym: phi_dR_sym, R0_sym: phi_dR0_sym}
    else:
        Rs, R0, chain, named_steps = Rfun_e, R0fun_e, {}, []
    lam_n = lam_e / Rfun_e * Rs
    out = {
        "chi": chi_e,
        "chi0": chi0_e,
        "R": Rs,
        "R0": R0,
        "lam": lam_n,
        "lam0_over_lam": omega / mu * R0 / Rs,  # 3.10b
        "phi_dlnchi": phi_dln(chi_e),
        "phi_dlnchi0": phi_dln(chi0_e),
        "phi_dlnR": phi_dln(Rs, chain),
        "phi_dlnlam": phi_dln(lam_n, chain),
        "phi_dlnlam0": phi_dln(lam_n * omega / mu * R0 / Rs, chain),
        "pstar": pstar_e,
        "dpstar": pstar_e + phi_d(pstar_e),
        "phi_dmu0": phi_d(mu0T_e),
        "phi": phi,
    }
    if named:
        out["_named"] = named_steps
    return out


def dilute_closure() -> dict[str, sp.Expr]:
    """The phi -> 0 limit of :func:`general_closure` at fixed lambda (the dilute scene).

    lambda ~ R(phi)/(phi sqrt(T_ex*)) diverges as phi -> 0 at fixed T_ex*, so the dilute
    limit of the paper (written at fixed gamma*) holds lambda fixed: T_ex* is eliminated in
    favour of lambda.  Each value is SymPy's limit of the finite-density expression; note
    phi dln(lambda)/dphi -> -1, which keeps phi*Delta_phi0 finite and non-zero.
    """
    out = {}
    for k, e in general_closure(named=False).items():
        if k == "lam":
            out[k] = lam
            continue
        e = e.subs(sp.sqrt(tex), sp.Symbol("_sqrt_tex", positive=True))  # tex cancels
        out[k] = sp.limit(e, phi, 0, "+")
    return out


UNDEFINED = sp.Symbol("_not_defined_for_this_closure", real=True)  # a scene using it fails its check


def disk_closure() -> dict[str, sp.Expr]:
    """Hard disks (d = 2) at finite density with user-supplied drag parameters.

    chi: Henderson's contact value (1 - 7 phi/16)/(1 - phi)^2 [D. Henderson, Mol. Phys. 30,
    971 (1975)]; chi0: the tracer limit of Jenkins & Mancini's binary-disk contact value
    chi_ij = 1/(1-phi) + (9/16) phi/(1-phi)^2 sigma_i sigma_j M1/(sigma_ij M2) [J. T. Jenkins
    and F. Mancini, J. Appl. Mech. 54, 27 (1987)], i.e. 1/(1-phi) + (9/8) omega/(1+omega)
    phi/(1-phi)^2 (equal to chi at omega = 1).  R(phi) is not known for disks (Sec. II), so
    lambda and lambda0 are inputs; and no tracer chemical potential consistent with chi0 is
    at hand, so the mutual diffusion D (which needs d(mu0)/dphi and the phi-derivatives of
    lambda, lambda0) is left out of the d = 2 scene.
    """
    chi2 = (1 - sp.Rational(7, 16) * phi) / (1 - phi) ** 2
    chi02 = 1 / (1 - phi) + sp.Rational(9, 8) * omega / (1 + omega) * phi / (1 - phi) ** 2
    return {
        "chi": chi2,
        "chi0": chi02,
        "lam": lam,
        "lam0_over_lam": LAM0 / lam,
        "phi_dlnchi": UNDEFINED, "phi_dlnchi0": UNDEFINED, "phi_dlnR": UNDEFINED,
        "phi_dlnlam": UNDEFINED, "phi_dlnlam0": UNDEFINED, "dpstar": UNDEFINED, "phi_dmu0": UNDEFINED,
        "pstar": 1 + chi2 * phi * (1 + alpha),  # 3.15 with d = 2
        "phi": phi,
    }


LAM0 = sp.Symbol("lam0", positive=True)

# ------------------------------------------------------------------------ the model
class _Steps:
    """The ordered steps of a model under construction and the symbols they define."""

    def __init__(self, closure: dict[str, sp.Expr], dim: int):
        self.steps: list = []
        self.S: dict[str, sp.Symbol] = {}
        self.closure, self.dim = closure, dim
        self.M0sym = pos("M0")

    def define(self, name, expr, label="", doc="", latex="", kind=real, aid=False):
        sym = kind(name)
        self.steps.append(Def(sym, sp.sympify(expr), doc=doc, label=label, latex=latex, aid=aid))
        self.S[name] = sym
        return sym

    def engine(self, e):
        """An expression of derivations/collision.py in this model's symbols (d = dim); the
        factor M - 1 = -M0 is named so that no 1 - M is formed in floating point."""
        M = self.S["M"]
        e = sp.factor(collision.reduced(e, self.dim))
        e = e.replace(lambda z: z.is_Add and sp.expand(z - (M - 1)) == 0, lambda z: -self.M0sym)
        return e.xreplace({collision.sbar: sbar_, collision.phi: self.closure["phi"]})


def _closure_steps(m: _Steps, closure: dict[str, sp.Expr]) -> None:
    """Closures and their phi-derivatives (5.1-5.3, 3.15, 2.10, 2.21); numbers are folded
    away by the scene, unused steps pruned."""
    define = m.define
    define("M", M_, doc="m/(m+m0)", latex="M", kind=pos)
    define("M0", M0_, doc="m0/(m+m0)", latex="M_0", kind=pos)
    chi = define("chi", closure["chi"], "5.1", latex=r"\chi^{(0)}", kind=pos)
    chi0 = define("chi0", closure["chi0"], "5.2", latex=r"\chi_0^{(0)}", kind=pos)
    for sym, e, label, tex_name in closure.get("_named", []):
        define(sym.name, e, label, latex=tex_name, kind=pos if sym.is_positive else real)
    named_chi = {closure["chi"]: chi, closure["chi0"]: chi0}  # phi chi'/chi: divide by the step
    define("phi_dlnchi", closure["phi_dlnchi"].xreplace(named_chi), latex=r"\phi\partial_\phi\ln\chi^{(0)}")
    define("phi_dlnchi0", closure["phi_dlnchi0"].xreplace(named_chi), latex=r"\phi\partial_\phi\ln\chi_0^{(0)}")
    define("pstar", closure["pstar"], "3.15", latex="p^*")
    define("dpstar", closure["dpstar"], latex=r"\xi", doc="xi = p* + phi d p*/d phi (Sec. VIII)")
    define("phi_dmu0", closure["phi_dmu0"], "5.3", latex=r"\phi\partial_\phi(\mu_0/T)")


def _zeta_steps(m: _Steps):
    """zeta* (2.17) and zeta0*(beta) from the engine (2.25); returns (zeta, zeta0 of _beta, _beta)."""
    d = sp.Integer(m.dim)
    # 1 - alpha^2 as (1 - alpha)(1 + alpha): 1 - alpha is exact in floating point near 1
    # (Sterbenz), 1 - alpha**2 loses eps/(1 - alpha^2) of zeta* (5e-9 at 1 - alpha = 1e-8)
    zeta = m.define("zeta", sp.sqrt(2) * pi ** ((d - 1) / 2) / (d * sp.gamma(d / 2)) * m.S["chi"]
                    * (1 - alpha) * (1 + alpha), "2.17", latex=r"\zeta^*")
    beta_ = pos("_beta")
    return zeta, m.engine(collision.frequencies()["zeta0"]).xreplace({pos("beta"): beta_}), beta_


def _elastic_bracket(e, m: _Steps, beta, x, t0):
    """Rewrite the bracket M (1 + beta)(1 + alpha0) - 2 of zeta0* (2.27), beta = mu/tau0, as
    -(1 - alpha0) - (1 + alpha0) M0 x/tau0 with x = tau0 - 1 (M (1 + beta) = 1 - M0 x/tau0):
    the same number, but for a nearly elastic tracer at tau0 near 1 a sum of two small terms
    instead of the difference of O(1) ones (relative error eps/zeta0*, 5e-4 at 1 - alpha =
    1e-12, before; docs/accuracy.md)."""
    if x is None:
        return e
    target = sp.expand(m.S["M"] * (1 + beta) * (1 + alpha0) - 2)
    # 1 - alpha0 as a named step: printed inside a flat sum, "... + alpha0 - 1" would be
    # evaluated left to right and lose the digits this rewrite is for
    repl = -m.S["one_m_alpha0"] - (1 + alpha0) * m.M0sym * x / t0

    def hit(z):
        return z.is_Add and (sp.expand(z - target) == 0 or sp.expand(z + target) == 0)

    out = e.replace(hit, lambda z: repl if sp.expand(z - target) == 0 else -repl)
    assert out != e, "bracket of 2.27 not found"
    return out


def _in_s0(e, m: _Steps, beta, s0):
    """Every sum in ``e`` that contains M, rewritten as a polynomial in beta and s0 = 2 -
    M (1 + beta)(1 + alpha0) (M eliminated; checked to be the same function).  In these
    variables the collision frequencies of Appendix C lose their cancellations: e.g. the
    bracket of nu5* is 4 s0^2 - 2 s0 + 1 + 5 beta s0 (> 0), whereas in M and beta it is a
    difference of O(beta) terms for a heavy tracer (relative error eps beta, 5e-11 at mu =
    1e4, before; docs/accuracy.md)."""
    M = m.S["M"]
    M_of_s = (2 - s0) / ((1 + alpha0) * (1 + beta))

    def rewrite(z):
        num, den = sp.fraction(sp.together(z.xreplace({M: M_of_s})))
        return sp.factor(sp.expand(num)) / sp.factor(den)

    out = e.replace(lambda z: z.is_Add and z.has(M), rewrite)
    back = (out - e).xreplace({s0: 2 - M * (1 + beta) * (1 + alpha0)})
    assert sp.simplify(back) == 0, "s0 form differs"
    return out


def _tracer_steps(m: _Steps, t0, zeta0_of_beta, beta_, x=None):
    """beta (2.28), zeta0* and beta d zeta0*/d beta at the root tau0, and nu1*..nu6* (b3-b5,
    b11-b13) from the moment engine (Appendix C is a check).  With ``x`` = tau0 - 1 (a
    symbol defined before) they are written in s0 = 2 - M (1 + beta)(1 + alpha0), formed
    without cancellation from x (:func:`_elastic_bracket`, :func:`_in_s0`)."""
    m.define("beta", mu / t0, "2.28", latex=r"\beta", kind=pos)
    beta = m.S["beta"]
    if x is None:
        def form(e):
            return e
    else:
        s0 = m.define("s0", m.S["one_m_alpha0"] + (1 + alpha0) * m.M0sym * x / t0,
                      latex="s_0", doc="2 - M (1 + beta)(1 + alpha0), the bracket of 2.27 (_elastic_bracket)")

        def form(e):
            return _in_s0(e, m, beta, s0)
    m.define("zeta0", form(zeta0_of_beta.subs(beta_, beta)), "2.25", latex=r"\zeta_0^*")
    m.define("beta_dzeta0", form((beta_ * sp.diff(zeta0_of_beta, beta_)).subs(beta_, beta)),
             latex=r"\beta\partial_\beta\zeta_0^*")
    fr = collision.frequencies()
    labels = {"nu1": "b3", "nu2": "b4", "nu3": "b5", "nu4": "b11", "nu5": "b12", "nu6": "b13"}
    for k in labels:
        m.define(k, form(m.engine(fr[k])), labels[k], latex=rf"\nu_{k[-1]}^*")


def _source_terms(m: _Steps, th_Dth, phiDph):
    """Moments of the source terms 3.11 and 3.13 (derivations/collision.py) for given
    theta*Delta_theta0 and phi*Delta_phi0: returns (tracer rows, K0 rows)."""
    Dt, Dp = real("_theta_Dtheta"), real("_phi_Dphi")
    src = {k: m.engine(v).xreplace({Dt: th_Dth, Dp: phiDph}) for k, v in collision.source_rows(Dt, Dp).items()}
    return src, {k: m.engine(v) for k, v in collision.k0_terms().items()}


def _segregation(m: _Steps, out: dict, k: int, DT_, D0_, D_) -> None:
    """Segregation factor 8.3 in the k-th Sonine approximation, Lambda = Lambda_k + g* Lambda_g_k."""
    pstar, dpstar = m.S["pstar"], m.S["dpstar"]
    out.update(pstar=pstar, xi=dpstar)
    out[f"Lambda_{k}"] = m.define(f"Lambda_{k}", (dpstar * DT_ - (D0_ + D_) * pstar) / (dpstar * D0_), "8.3",
                                  latex=rf"\Lambda[{k}]")
    out[f"Lambda_g_{k}"] = m.define(f"Lambda_g_{k}", -(D0_ + D_) / (dpstar * D0_), "8.3",
                                    latex=rf"\partial_{{g^*}}\Lambda[{k}]")


def build(closure: dict[str, sp.Expr], dim: int = 3) -> SimpleNamespace:
    """All steps of the model for a closure in dimension ``dim``; returns a namespace with
    steps and outputs."""
    d = sp.Integer(dim)  # noqa: F841  (shadows the module's d = 3 in the formulas below)
    m = _Steps(closure, dim)
    steps, S, define, engine = m.steps, m.S, m.define, m.engine
    _closure_steps(m, closure)
    M, M0, chi, chi0 = S["M"], S["M0"], S["chi"], S["chi0"]
    phi_dlnchi, phi_dlnchi0, pstar, dpstar, phi_dmu0 = (
        S[k] for k in ("phi_dlnchi", "phi_dlnchi0", "pstar", "dpstar", "phi_dmu0"))
    lam_ = define("lambda_", closure["lam"], "2.20", latex=r"\lambda", kind=pos)
    lam0 = define("lambda0", closure["lam0_over_lam"] * lam_, "3.10b", latex=r"\lambda_0", kind=pos)
    ph = closure["phi"]
    phi_dlnR = define("phi_dlnR", closure["phi_dlnR"], latex=r"\phi\partial_\phi\ln R")
    phi_dlnlam = define("phi_dlnlam", closure["phi_dlnlam"], latex=r"\phi\partial_\phi\ln\lambda")
    phi_dlnlam0 = define("phi_dlnlam0", closure["phi_dlnlam0"], latex=r"\phi\partial_\phi\ln\lambda_0")

    # --- steady state of the grains (2.17, 2.18): with theta = (1+u)^-2 the cubic 2.18 is
    # u^3 + 3u^2 + 2u = eps, convex and increasing for u >= 0, no cancellation as alpha -> 1.
    zeta, zeta0_of_beta, beta_ = _zeta_steps(m)
    eps = define("eps", zeta / (2 * lam_), "2.20.1", latex=r"\varepsilon")
    u = pos("u_theta")
    # guess: the closed form of v^3 - v = eps (v = 1 + u = theta^(-1/2)), trigonometric below
    # the discriminant's zero eps = 2/(3 sqrt 3), hyperbolic above (the printed Cardano form
    # 2.20.1 loses 1e-16/eps^2, docs/accuracy.md), and u = eps/(v (v + 1)) without cancellation
    z = define("z_theta", 3 * sp.sqrt(3) / 2 * eps, latex="z_\\theta", aid=True)
    # (both branches equal 1 at z = 1, so their sum minus 1 is each one on its side: no branch)
    v_closed = 2 / sp.sqrt(3) * (sp.cos(sp.acos(sp.Min(z, 1)) / 3) + sp.cosh(sp.acosh(sp.Max(z, 1)) / 3) - 1)
    v_theta = define("v_theta_guess", v_closed, latex=r"v_\theta", aid=True)
    steps.append(
        Root(
            u,
            u**3 + 3 * u**2 + 2 * u - eps,
            sp.Min(eps / 2, sp.cbrt(eps)),
            doc="theta = (1+u)^-2 solves 2.18",
            label="2.18",
            latex=r"u_\theta",
            guess=eps / (v_theta * (v_theta + 1)),
        )
    )
    th = define("theta", 1 / (1 + u) ** 2, "2.18", latex=r"\theta", kind=pos)
    gamma = define("gamma", lam_ / sp.sqrt(th), latex=r"\gamma^*", kind=pos)

    # --- steady state of the tracer (2.27, 2.29), solved for x = tau0 - 1: zeta0* vanishes
    # for an elastic tracer at tau0 = 1 and is formed from x without cancellation
    # (_elastic_bracket); 1/theta - 1 = u (u + 2) likewise.
    t0 = pos("tau0")
    x = real("tau0_m1")
    define("one_m_alpha0", 1 - alpha0, latex=r"1-\alpha_0")
    gamma0_ = lam0 / sp.sqrt(th)
    zeta0_x = _elastic_bracket(zeta0_of_beta, m, beta_, x, 1 + x).subs(beta_, mu / (1 + x))
    # max(1/theta, c mu/(1 - c)) - 1, with c (1 + mu) = (1 + alpha0)/2 and 1 - c = M0 + M (1 - alpha0)/2
    start_x = sp.Max(u * (u + 2), -(1 - alpha0) / (2 * (M0 + M * (1 - alpha0) / 2)))
    # guess: the residual is P(x) [(1 - alpha0) + a x] + 2 gamma0* (x - u(u+2)) with P = K
    # sqrt(1 + (1 + x)/mu) slowly varying (2.27); with P frozen at the start it is linear in x
    a_lin = S["one_m_alpha0"] + (1 + alpha0) * M0
    P_x = sp.factor((1 + x) * zeta0_x / (S["one_m_alpha0"] + a_lin * x))
    assert not P_x.has(S["one_m_alpha0"]), "the residual's form assumed for the guess"
    # P = Kp sqrt(mu + 1 + x): the residual in this form has 4 operations on x instead of 10
    Kp = sp.factor(sp.powsimp(sp.powdenest(P_x / sp.sqrt(mu + 1 + x), force=True), force=True))
    assert not Kp.has(x), Kp
    P_x = Kp * sp.sqrt(mu + 1 + x)
    residual_x = P_x * (S["one_m_alpha0"] + a_lin * x) + 2 * gamma0_ * (x - u * (u + 2))
    for pt in ((sp.Rational(7, 3), sp.Rational(1, 3), sp.Rational(3, 4), sp.Rational(1, 5)),
               (sp.Rational(1, 9), sp.Rational(-2, 7), sp.Rational(1, 2), sp.Rational(3, 2))):  # mu, x, alpha0, chi0
        at = dict(zip((mu, x, alpha0, S["chi0"]), pt)) | {S["one_m_alpha0"]: 1 - pt[2], S["M"]: 1 / (1 + pt[0]),
                                                           m.M0sym: pt[0] / (1 + pt[0]), omega: sp.Rational(3, 2)}
        assert abs(sp.N(((1 + x) * zeta0_x - P_x * (S["one_m_alpha0"] + a_lin * x)).xreplace(at), 30)) < 1e-25
    start_x = define("tau0_m1_start", start_x, latex=r"(\tau_0 - 1)_\mathrm{start}", aid=True)
    P_s = define("P_start", P_x.subs(x, start_x), latex=r"P_\mathrm{start}", aid=True)

    def linear_root(P):  # root of the residual with P frozen
        return (2 * gamma0_ * u * (u + 2) - P * S["one_m_alpha0"]) / (P * a_lin + 2 * gamma0_)

    # P taken at the first such root: its error is then of second order in the variation of P
    guess1 = define("tau0_m1_guess1", linear_root(P_s), latex=r"(\tau_0 - 1)_1", aid=True)
    guess_x = define("tau0_m1_guess", linear_root(P_x.subs(x, guess1)), latex=r"(\tau_0 - 1)_2", aid=True)
    steps.append(
        Root(
            x,
            # tau0 zeta0*(tau0) + 2 gamma0* (tau0 - 1/theta): convex in tau0 on tau0 > 0 and
            # increasing at the root (docs/steady_state.md); its unique positive root is physical.
            residual_x,
            start_x,
            doc="tau0 - 1, tau0 = T0/T the temperature ratio",
            label="2.29",
            latex=r"\tau_0 - 1",
            guess=guess_x,
        )
    )
    define("tau0", 1 + x, "2.29", latex=r"\tau_0", kind=pos)
    gamma0 = define("gamma0", lam0 / sp.sqrt(th), latex=r"\gamma_0^*", kind=pos)
    _tracer_steps(m, t0, zeta0_of_beta, beta_, x)
    zeta0, beta_dzeta0 = S["zeta0"], S["beta_dzeta0"]
    nu1, nu2, nu3, nu4, nu5, nu6 = (S[f"nu{i}"] for i in range(1, 7))

    # --- Delta_theta0, Delta_phi0 from d1-d2 by l'Hopital (derived, not typed)
    z, z0 = real("_zeta"), real("_zeta0")
    Z0 = sp.Function("Z0")
    L, L0 = pos("_lam"), pos("_lam0")
    Omega = 2 * L * th ** -half * (1 / th - 1) - z  # d2
    Omega0 = 2 * L0 * th ** -half * (1 / th - t0) - t0 * Z0(t0)  # d2
    back = {Z0(t0): zeta0, L: lam_, L0: lam0, z: zeta}
    dth = steady.delta_theta(Omega, Omega0, th, t0)
    # tau0 d zeta0/d tau0 = -beta d zeta0/d beta
    dth = dth.subs(sp.Derivative(Z0(t0), t0), -beta_dzeta0 / t0).xreplace(back)
    Dth = define("Delta_theta0", sp.factor(dth), "d4", latex=r"\Delta_{\theta,0}")
    # linear relaxation rates of theta and tau0 at the steady state (docs/resonance.md): the
    # denominator of d4 is C - A, so Delta_theta0 has a pole where relax_ratio = C/A = 1
    A_rate, C_rate = steady.relaxation_rates(Omega, Omega0, th, t0)
    relax_A = define("relax_A", sp.factor(A_rate.xreplace(back)), latex="A")
    relax_C = define("relax_C", sp.factor(C_rate.subs(sp.Derivative(Z0(t0), t0), -beta_dzeta0 / t0).xreplace(back)),
                     latex="C")
    relax_ratio = define("relax_ratio", relax_C / relax_A, latex=r"C/A")

    def dphi(e):  # phi d/dphi at fixed theta, tau0: phi enters through lambda, lambda0, chi, chi0
        e = e.subs(Z0(t0), z0)
        return (sp.diff(e, L) * L * phi_dlnlam + sp.diff(e, L0) * L0 * phi_dlnlam0
                + sp.diff(e, z) * z * phi_dlnchi + sp.diff(e, z0) * z0 * phi_dlnchi0)

    dph = steady.delta_phi(Omega, Omega0, th, t0, dphi, Dth)
    dph = dph.subs(sp.Derivative(Z0(t0), t0), -beta_dzeta0 / t0).xreplace({**back, z0: zeta0})
    phiDph = define("phi_Delta_phi0", sp.factor(dph), "d5", latex=r"\phi\Delta_{\phi,0}")

    # --- host Sonine coefficients (Appendix A, inputs from GGG19a)
    nuk = define("nu_kappa", 8 / (sp.sqrt(2) * (d + 2)) * pi ** ((d - 1) / 2) / sp.gamma(d / 2)
                 * (1 + alpha) / d * chi * ((d - 1) / 2 + sp.Rational(3, 16) * (d + 8) * (1 - alpha)), "a7",
                 latex=r"\nu_\kappa^*")
    a_star = define("a_star", (1 + 3 * 2 ** (d - 3) / (d + 2) * chi * ph * (1 + alpha) ** 2 * (2 * alpha - 1))
                    / (nuk + gamma - sp.Rational(3, 2) * zeta), "a5", latex="a^*")
    # n d zeta/dn - 2 n gamma (1/theta - 1) d ln gamma/dn of 3.8, reduced.  At the steady state
    # 2 gamma* (1/theta - 1) = zeta* (2.18), so Phi = zeta* (1 + phi dln chi - phi dln R): the
    # difference of two O(1 - alpha) terms of the printed form (relative error eps/(1 - alpha),
    # 1e-3 at 1 - alpha = 1e-12) becomes one product
    Phi = define("Phi_n", zeta * (1 + phi_dlnchi - phi_dlnR), latex=r"\Phi")
    c_star = define("c_star", (a_star * Phi + 3 * 2 ** (d - 2) / (d + 2) * chi * ph * (1 + alpha)
                               * (1 + phi_dlnchi / 2) * alpha * (alpha - 1)) / (nuk + 3 * gamma), "a6", latex="c^*")

    # --- Sonine matrices (b15, b18.1, b23; the D system shares the D0 matrix): collision
    # frequencies plus the Fokker-Planck moments derived from the operator of 3.7
    fp = {k: v.xreplace({sp.Symbol("_theta_tau0", positive=True): th * t0})
          for k, v in collision.fokker_planck_rows(sp.Symbol("_theta_tau0", positive=True)).items()}
    fp = {k: engine(v) for k, v in fp.items()}
    L11 = define("L11", nu1 + gamma0 * fp["11"], latex=r"\Lambda_{11}")
    L12 = define("L12", t0**2 * nu2 + gamma0 * fp["12"], latex=r"\Lambda_{12}")
    L21 = define("L21", nu5 / t0**2 + gamma0 * fp["21"], "b15", latex=r"\Lambda_{21}")
    L22 = define("L22", nu4 + gamma0 * fp["22"], latex=r"\Lambda_{22}")
    shiftT = define("shift_T", 2 * gamma / th + zeta / 2, latex=r"s_T")  # -(2 gamma/theta + zeta/2) A0 of 3.6
    tracer = sp.Matrix([[L11, L12], [L21, L22]])
    thermal = tracer - shiftT * sp.eye(2)

    # --- source terms: moments of 3.11 and 3.13 (derivations/collision.py), the pressure
    # terms -(p/rho) df0/dV and -(dp/dn)/m df0/dV, whose V-moments are -mu p* and
    # -mu (p* + phi dp*/dphi) and whose S0-moments vanish
    src, k0 = _source_terms(m, th * Dth, phiDph)
    X1 = define("X1", src["X1_src"] - mu * pstar + k0["X1_K"], "b16", latex="X_1^*")
    X2 = define("X2", src["X2_src"] + k0["X2_K"], "b17", latex="X_2^*")

    host = {S["a_star"]: 2, S["c_star"]: 2}
    sysT = SonineSystem(thermal, sp.Matrix([X1 - t0**2 * nu3 * a_star, X2 - nu6 * a_star]), host)
    sys0 = SonineSystem(tracer, sp.Matrix([t0, 0]), host)
    sysU = SonineSystem(tracer, sp.Matrix([gamma0 - gamma, 0]), host)

    out = {}
    DT1 = define("DT_1", sysT.truncation(1)[0], "4.11", latex=r"D^{T*}[1]")
    DT2, a02 = sysT.truncation(2)
    DT2 = define("DT_2", DT2, "b18", latex=r"D^{T*}[2]")
    a02 = define("a0_2", a02, "b22.3", latex=r"a_0^*[2]")
    D01 = define("D0_1", sys0.truncation(1)[0], "4.12", latex=r"D_0^*[1]")
    D02 = define("D0_2", sys0.truncation(2)[0], "b20", latex=r"D_0^*[2]")
    DU1 = define("DU_1", sysU.truncation(1)[0], "4.14", latex=r"D_U^*[1]")
    DU2 = define("DU_2", sysU.truncation(2)[0], "b25", latex=r"D_U^*[2]")

    def Y1(DT):  # b22.1 (b21 at first order)
        return Phi * DT + src["Y1_src"] - mu * dpstar + k0["Y1_mu0"] * phi_dmu0

    Y1_1 = define("Y1_1", Y1(DT1), "b21", latex=r"Y_1^*[1]")
    Y1_2 = define("Y1_2", Y1(DT2), "b22.1", latex=r"Y_1^*[2]")
    Y2_2 = define("Y2_2", Phi * a02 + src["Y2_src"] + k0["Y2_mu0"] * phi_dmu0, "b22.2", latex=r"Y_2^*[2]")
    sysD1 = SonineSystem(tracer, sp.Matrix([Y1_1 - t0**2 * nu3 * c_star, 0]), host)
    sysD2 = SonineSystem(tracer, sp.Matrix([Y1_2 - t0**2 * nu3 * c_star, Y2_2 - nu6 * c_star]), host)
    D1 = define("D_1", sysD1.truncation(1)[0], "4.13", latex=r"D^*[1]")
    D2 = define("D_2", sysD2.truncation(2)[0], "b22", latex=r"D^*[2]")

    for k in ("theta", "tau0", "gamma", "gamma0", "zeta", "zeta0"):
        out[k] = {"tau0": t0}.get(k, S.get(k))
    for i in range(1, 7):
        out[f"nu{i}"] = S[f"nu{i}"]
    out.update({"D0_1": D01, "D0_2": D02, "D_1": D1, "D_2": D2, "DT_1": DT1, "DT_2": DT2, "DU_1": DU1, "DU_2": DU2})
    out["relax_ratio"] = relax_ratio
    out["Phi"] = Phi  # couples D* to D^T* (b21): D* is free of D^T* where it is 0 (elastic)
    # where the Sonine systems themselves fail (stability scan): the D^T* denominator of
    # first Sonine and the 2x2 determinants of the D^T* and D0*/D*/D_U* systems
    out["detT_1"] = define("detT_1", sysT.determinant(1), latex=r"\det{}_T[1]")
    out["detT_2"] = define("detT_2", sysT.determinant(2), latex=r"\det{}_T[2]")
    out["det0_2"] = define("det0_2", sys0.determinant(2), latex=r"\det{}_0[2]")
    # tracer-mode decay rate per k^2 in the units t', r' of 6.5: d rho0_k/dt' = -s k^2 rho0_k (6.7)
    for k, D0_ in ((1, D01), (2, D02)):
        out[f"decay_{k}"] = define(f"decay_{k}", D0_ / (2 * sp.sqrt(2) * mu), "6.7", latex=rf"s[{k}]")
    for k, (DT_, D0_, D_) in {1: (DT1, D01, D1), 2: (DT2, D02, D2)}.items():
        _segregation(m, out, k, DT_, D0_, D_)
    return SimpleNamespace(steps=steps, outputs=out, symbols=S, systems={"DT": sysT, "D0": sys0, "DU": sysU})


def dry_closure() -> dict[str, sp.Expr]:
    """Closures of the dry granular mixture at finite density (d = 3): those of
    :func:`general_closure` without the gas phase (no R, lambda)."""
    return {k: v for k, v in general_closure(named=False).items()
            if k in ("chi", "chi0", "phi_dlnchi", "phi_dlnchi0", "pstar", "dpstar", "phi_dmu0", "phi")}


def build_dry(closure: dict[str, sp.Expr], dim: int = 3) -> SimpleNamespace:
    """Dry granular mixture (no gas phase), first Sonine approximation (docs/dry_reference.md).

    The reference state is the homogeneous cooling state, dT/dt = -zeta T, with tau0 fixed
    by zeta0* = zeta* (the tracer cools at the rate of the grains).  In the first-order
    Chapman-Enskog equations the time derivative of the reference state acts on the
    unknowns: every first-Sonine coefficient scales as T^(1/2) at fixed n, so -zeta T d/dT
    gives -zeta/2 on the D0, D, D^T rows; d/dt of the gradient, grad(d ln T/dt) =
    -zeta/2 grad ln T - n dzeta/dn grad ln n, adds -zeta/2 to the D^T row and couples D to
    D^T through Phi = n dzeta/dn / nu (3.6, 3.8 with gamma = 0 and d ln T/dt = -zeta in
    place of the steady state).  tau0 does not depend on T here: Delta_theta0 = 0."""
    m = _Steps(closure, dim)
    S, define = m.S, m.define
    _closure_steps(m, closure)
    M, M0, chi0 = S["M"], S["M0"], S["chi0"]
    zeta, zeta0_of_beta, beta_ = _zeta_steps(m)

    # --- tau0 of the homogeneous cooling state: x (zeta0*(mu/x) - zeta*) = 0 with x = tau0.
    # With zeta0* = K sqrt(1 + x/mu) (a - b/x) (2.27; a = 1 - cM, b = cM0, c = (1+alpha0)/2)
    # the residual is convex for x > 0 and negative at x = 0+, so its one positive root is
    # approached monotonically by Newton from any x with residual >= 0; x = max(2b/a,
    # 4 mu zeta*^2/(K a)^2) is one (there zeta0* >= K sqrt(x/mu) a/2 >= zeta*).
    d = sp.Integer(dim)
    t0 = pos("tau0")
    c = (1 + alpha0) / 2
    a_, b_ = 1 - c * M, c * M0
    K = 4 * pi ** ((d - 1) / 2) / (d * sp.gamma(d / 2)) * chi0 * M * sbar_ ** (d - 1) * (1 + alpha0)  # 2.27
    # the start rests on zeta0* = K sqrt((1+beta)/beta)(1 - cM(1+beta)): check it on the engine's zeta0*
    form = K * sp.sqrt((1 + beta_) / beta_) * (1 - c * M * (1 + beta_))
    for pt in ((sp.Rational(1, 3), sp.Rational(7, 5), sp.Rational(4, 5), sp.Rational(3, 2), 2),
               (sp.Rational(3, 4), sp.Rational(1, 7), sp.Rational(1, 2), sp.Rational(6, 5), sp.Rational(1, 3))):
        at = dict(zip((M, beta_, alpha0, chi0, omega), pt)) | {M0: 1 - pt[0]}
        assert abs(sp.N((zeta0_of_beta - form).xreplace(at), 30)) < 1e-25, "2.27 prefactor"
    m.steps.append(Root(t0, t0 * (zeta0_of_beta.subs(beta_, mu / t0) - zeta),
                        sp.Max(2 * b_ / a_, 4 * mu * zeta**2 / (K * a_) ** 2),
                        doc="T0/T of the homogeneous cooling state (zeta0 = zeta)", label="",
                        latex=r"\tau_0"))
    _tracer_steps(m, t0, zeta0_of_beta, beta_)
    zeta0, beta_dzeta0, nu1 = S["zeta0"], S["beta_dzeta0"], S["nu1"]
    # phi d tau0/d phi at fixed T from F = tau0 (zeta* - zeta0*) = 0 (implicit function
    # theorem; phi enters through chi and chi0, zeta* ~ chi, zeta0* ~ chi0)
    z, z0 = real("_zeta"), real("_zeta0")
    F = t0 * (z - z0)
    dF_dt0 = -t0 * (-beta_dzeta0 / t0)  # d zeta0*/d tau0 = -(beta/tau0) d zeta0*/d beta
    phi_dF = sp.diff(F, z) * z * S["phi_dlnchi"] + sp.diff(F, z0) * z0 * S["phi_dlnchi0"]
    derived = (-phi_dF / dF_dt0).xreplace({z: zeta, z0: zeta0})
    # the same in a fixed arrangement (sp.factor's sign placement depends on hash order)
    phiDph_e = t0 * (zeta0 * S["phi_dlnchi0"] - zeta * S["phi_dlnchi"]) / beta_dzeta0
    assert sp.cancel(derived - phiDph_e) == 0
    phiDph = define("phi_Delta_phi0", phiDph_e, "", latex=r"\phi\Delta_{\phi,0}")
    Phi = define("Phi_n", zeta * (1 + S["phi_dlnchi"]), latex=r"\Phi")  # n dzeta/dn / nu

    src, k0 = _source_terms(m, sp.Integer(0), phiDph)
    X1 = define("X1", src["X1_src"] - mu * S["pstar"] + k0["X1_K"], "b16", latex="X_1^*")
    shift = zeta / 2  # -zeta T d/dT on a coefficient ~ T^(1/2)
    sysT = SonineSystem(sp.Matrix([[nu1 - shift - zeta / 2]]), sp.Matrix([X1]))
    sys0 = SonineSystem(sp.Matrix([[nu1 - shift]]), sp.Matrix([t0]))
    out = {"tau0": t0, "zeta": zeta, "zeta0": zeta0, "nu1": nu1}
    DT1 = define("DT_1", sysT.truncation(1)[0], latex=r"D^{T*}[1]")
    D01 = define("D0_1", sys0.truncation(1)[0], latex=r"D_0^*[1]")
    Y1 = define("Y1_1", Phi * DT1 + src["Y1_src"] - mu * S["dpstar"] + k0["Y1_mu0"] * S["phi_dmu0"], "b21",
                latex=r"Y_1^*[1]")
    D1 = define("D_1", SonineSystem(sys0.matrix, sp.Matrix([Y1])).truncation(1)[0], latex=r"D^*[1]")
    out.update({"D0_1": D01, "D_1": D1, "DT_1": DT1, "Phi": Phi})
    out["detT_1"] = define("detT_1", sysT.determinant(1), latex=r"\det{}_T[1]")  # pole of D^T*[1] at 0
    _segregation(m, out, 1, DT1, D01, D1)
    return SimpleNamespace(steps=m.steps, outputs=out, symbols=S, systems={"DT": sysT, "D0": sys0})


GENERAL_DOC = """Tracer diffusion coefficients of a moderately dense granular suspension, d = 3.

First (``*_1``) and second (``*_2``) Sonine approximations of the reduced coefficients
D0*, D*, D^T*, D_U* (4.8-4.9), with the steady state theta = T/T_ex (2.18), tau0 = T0/T
(2.29), gamma* = lambda theta^(-1/2), gamma0* = lambda0 theta^(-1/2), zeta* (2.17),
zeta0* (2.27) and the collision frequencies nu1*..nu6* (Appendix C).  Closures 5.1-5.3,
2.10, 2.21-2.22.  Paper: ../shared/paper/000_2d0c5526e7e48afd.txt; corrections of its
misprints: docs/errata.md."""

DILUTE_DOC = """Dilute limit (phi -> 0 at fixed lambda) of the tracer diffusion coefficients, d = 3.

Same outputs as the general scene.  Input ``lam`` is lambda of 2.20; then
gamma* = lam theta^(-1/2) and gamma0* = (omega/mu) lam theta^(-1/2) (3.10b with
R0/R -> 1), chi = chi0 = 1, p* = 1.  Terms proportional to phi vanish except
phi*Delta_phi0, which stays finite because phi dln(lambda)/dphi -> -1."""


@lru_cache(maxsize=None)  # scenes are not mutated; limits reuse their parent
def general_scene() -> Scene:
    ns = build(general_closure())
    inputs = [PARAMS[k] for k in ("mu", "omega", "alpha", "alpha0", "phi", "tex")]
    return Scene("tracer_d3", GENERAL_DOC, inputs, ns.steps, ns.outputs, outputs.docs(ns.outputs))


DRY_DOC = """Dry granular mixture (no gas phase), tracer limit, d = 3, first Sonine approximation.

The reference for the dashed lines of the paper's Figs. 13-17: the homogeneous cooling
state, tau0 = T0/T fixed by zeta0* = zeta*, the time derivative of the reference state
acting on the unknowns (derivation: docs/dry_reference.md).  Outputs D0*[1], D*[1],
D^T*[1] reduced as in 4.8-4.9, Lambda_1 + g* Lambda_g_1 of 8.3.  At alpha = alpha0 = 1 it
is the elastic molecular mixture (the suspension scene with gamma* = gamma0* = 0)."""


@lru_cache(maxsize=None)
def dry_scene() -> Scene:
    ns = build_dry(dry_closure())
    inputs = [PARAMS[k] for k in ("mu", "omega", "alpha", "alpha0", "phi")]
    return Scene("tracer_dry_d3", DRY_DOC, inputs, ns.steps, ns.outputs, outputs.docs(ns.outputs))


SEGREGATION_KEYS = ["theta", "tau0", "gamma", "gamma0", "zeta", "nu1", "D0_1", "D_1", "DT_1", "relax_ratio", "Phi",
                    "detT_1", "pstar", "xi", "Lambda_1", "Lambda_g_1"]


@lru_cache(maxsize=None)
def segregation_scene() -> Scene:
    """The general scene cut to what a first-Sonine phase diagram needs (DESIGN.md,
    principle 4): Lambda_1, Lambda_g_1, the coefficients and denominators of 8.3-8.4 and
    the validity inputs; nu2..nu6, the host's a*, c* and the 2x2 systems are pruned."""
    g = general_scene()
    return Scene("segregation_d3", SEGREGATION_DOC, g.inputs, g.steps, {k: g.outputs[k] for k in SEGREGATION_KEYS},
                 outputs.docs(SEGREGATION_KEYS))


STATE_KEYS = ["chi", "chi0", "R", "R0", "theta", "tau0", "gamma", "gamma0", "relax_A", "relax_C"]

STATE_DOC = """Steady state and closures of the general d = 3 suspension, for the fast paths beside the
Sonine modules: the N-th Sonine runtime (chi0, theta, tau0, gamma0*) and the DSMC (contact
values, drags R, R0 and the relaxation rates A, C that size its runs).  Same inputs and
values as tracer_d3; everything else is pruned."""


@lru_cache(maxsize=None)
def state_scene() -> Scene:
    """The general scene cut to its steady state and closure values (DESIGN.md, principle 4):
    the runtime and the simulation take these from generated code, never from the reference."""
    g = general_scene()
    outs = {k: g.outputs[k] if k in g.outputs else g.step(k).name for k in STATE_KEYS}
    return Scene("state_d3", STATE_DOC, g.inputs, g.steps, outs, outputs.docs(STATE_KEYS))


SEGREGATION_DOC = """Segregation scene: the first-Sonine segregation factor Lambda (8.3) of the general d = 3
suspension, Lambda = Lambda_1 + g* Lambda_g_1, with D0*[1], D*[1], D^T*[1], p*, xi and what
sonine_gen.validity needs (relax_ratio, detT_1, nu1*, gamma0*).  Same inputs and values as
tracer_d3; everything else is pruned (used by sonine_gen.marginal_curve)."""


DISK_DOC = """Tracer diffusion coefficients of a moderately dense granular suspension of hard disks, d = 2.

Outputs as the d = 3 scene except D* (no consistent tracer chemical potential for disks is
at hand; see ``disk_closure``).  Inputs ``lam``, ``lam0``: the reduced drags lambda,
lambda0 (gamma* = lam theta^(-1/2), gamma0* = lam0 theta^(-1/2)); R(phi) is not known for
disks.  Contact values: Henderson (chi), Jenkins-Mancini tracer limit (chi0)."""


def disk_scene() -> Scene:
    ns = build(disk_closure(), dim=2)
    inputs = [PARAMS[k] for k in ("mu", "omega", "alpha", "alpha0")] + [
        Param(phi, 0.0, 0.8, doc="solid area fraction (2.9, d = 2); the contact values diverge at 1"),
        PARAMS["lam"], PARAMS["lam0"]]
    kept = {k: v for k, v in ns.outputs.items() if not k.startswith(("D_", "Lambda", "xi", "Phi"))}
    return Scene("tracer_d2", DISK_DOC, inputs, ns.steps, kept, outputs.docs(kept))


@lru_cache(maxsize=None)  # scenes are not mutated; limits reuse their parent
def dilute_scene() -> Scene:
    ns = build(dilute_closure())
    inputs = [PARAMS[k] for k in ("mu", "omega", "alpha", "alpha0", "lam")]
    return Scene("tracer_dilute_d3", DILUTE_DOC, inputs, ns.steps, ns.outputs, outputs.docs(ns.outputs))


@lru_cache(maxsize=None)  # scenes are not mutated; limits reuse their parent
def dilute_elastic_scene() -> Scene:
    """Dilute, elastic (alpha = alpha0 = 1): theta = tau0 = 1, checked symbolically."""
    from sonine_gen.engine.limits import restrict

    base = dilute_scene()
    return restrict(base, "limits_dilute_elastic_d3",
                    "Dilute elastic limit (alpha = alpha0 = 1, phi -> 0 at fixed lambda), d = 3: theta = tau0 = 1;\n"
                    "gamma* = lam, gamma0* = (omega/mu) lam.  4.18 (corrected, E4) and 4.19 in closed form.",
                    {alpha: 1, alpha0: 1}, {pos("u_theta"): 0, real("tau0_m1"): 0})


@lru_cache(maxsize=None)  # scenes are not mutated; limits reuse their parent
def dilute_equivalent_scene() -> Scene:
    """Dilute, mechanically equivalent tracer (mu = omega = 1, alpha0 = alpha): tau0 = 1."""
    from sonine_gen.engine.limits import restrict

    base = dilute_scene()
    return restrict(base, "limits_dilute_equivalent_d3",
                    "Dilute limit for a mechanically equivalent tracer (mu = omega = 1, alpha0 = alpha), d = 3:\n"
                    "tau0 = 1, gamma0* = gamma*; 4.16 and 4.17 in closed form.",
                    {mu: 1, omega: 1, alpha0: alpha}, {real("tau0_m1"): 0})


@lru_cache(maxsize=None)  # scenes are not mutated; limits reuse their parent
def elastic_scene() -> Scene:
    """Elastic suspension at finite density (alpha = alpha0 = 1): theta = tau0 = 1, checked
    symbolically; Delta_theta0 stays finite (the l'Hopital value of d4 at zeta* = zeta0* = 0)."""
    from sonine_gen.engine.limits import restrict

    return restrict(general_scene(), "limits_elastic_d3",
                    "Elastic suspension at finite density (alpha = alpha0 = 1), d = 3: theta = tau0 = 1;\n"
                    "Delta_theta0 finite.",
                    {alpha: 1, alpha0: 1}, {pos("u_theta"): 0, real("tau0_m1"): 0})


def equivalent_scene() -> Scene:
    """Mechanically equivalent tracer at finite density (mu = omega = 1, alpha0 = alpha):
    tau0 = 1, gamma0* = gamma*, and Delta_theta0 = phi Delta_phi0 = 0 (d4, d5) symbolically."""
    from sonine_gen.engine.limits import restrict

    return restrict(general_scene(), "limits_equivalent_d3",
                    "Mechanically equivalent tracer at finite density (mu = omega = 1, alpha0 = alpha), d = 3:\n"
                    "tau0 = 1; D^T* = D_U* = 0 and D0* = -D* (4.15, Sec. VIII A).",
                    {mu: 1, omega: 1, alpha0: alpha}, {real("tau0_m1"): 0})


COEFFICIENTS = ["D0_1", "D0_2", "D_1", "D_2", "DT_1", "DT_2", "DU_1", "DU_2"]


def mass_ratio_scene() -> Scene:
    """Elastic suspension at finite density, leading order of every coefficient for a light
    tracer (Lorentz, mu -> 0) and a heavy one (Brownian, mu -> oo).  With the bath, gamma0* =
    (omega/mu)(R0/R) lambda grows as 1/mu, so the Lorentz limit is friction-dominated:
    D0*[k] -> 1/gamma0* in both approximations (unlike the bath-free 13/12)."""
    from sonine_gen.engine.limits import asymptotic

    return asymptotic(elastic_scene(), "limits_mass_ratio_d3",
                      "Elastic suspension at finite density, d = 3: leading order of each coefficient as mu -> 0\n"
                      "(suffix _lorentz) and mu -> oo (suffix _brownian); the coefficient of mu^k in the other quantities.",
                      mu, [(0, "lorentz"), (sp.oo, "brownian")], COEFFICIENTS)


def weakly_inelastic_scene() -> Scene:
    """Dilute, mechanically equivalent, to first order in 1 - alpha (theta from the implicit
    function theorem on 2.18 at alpha = 1, where u_theta = 0)."""
    from sonine_gen.engine.limits import first_order

    return first_order(dilute_equivalent_scene(), "limits_weakly_inelastic_d3",
                       "Dilute, mechanically equivalent tracer, d = 3, to first order in 1 - alpha: value at alpha = 1\n"
                       "plus (alpha - 1) * slope (outputs <key> and <key>_slope).",
                       alpha, 1, {pos("u_theta"): 0}, ["theta", "D0_1", "D0_2", "D_1", "D_2"])


def elastic_bath_free_scene() -> Scene:
    """Dilute, elastic and without bath (lambda -> 0): the classical elastic hard-sphere
    mixture in the tracer limit (Chapman-Cowling), theta = tau0 = 1, gamma* = gamma0* = 0."""
    from sonine_gen.engine.limits import restrict

    base = dilute_elastic_scene()
    return restrict(base, "limits_elastic_bath_free_d3",
                    "Dilute elastic tracer without bath (lambda -> 0), d = 3: the classical elastic hard-sphere\n"
                    "mixture; D0*[2]/D0*[1] = 1/(1 - 1/(30 mu^2 + 16 mu + 13)) (4.18 at gamma0* = 0).",
                    {lam: 0})


#: every generated scene: (file stem under generated/, scene factory, section title of the formula sheet)
SCENES = [
    ("tracer_d3", general_scene, "General scene: suspension at finite density, $d=3$"),
    ("limits_elastic_d3", elastic_scene, r"Elastic: $\alpha=\alpha_0=1$, finite density"),
    ("limits_equivalent_d3", equivalent_scene,
     r"Mechanically equivalent: $\mu=\omega=1$, $\alpha_0=\alpha$, finite density"),
    ("tracer_dilute_d3", dilute_scene, r"Dilute limit $\phi\to0$ at fixed $\lambda$, $d=3$"),
    ("limits_dilute_elastic_d3", dilute_elastic_scene, r"Dilute and elastic: $\alpha=\alpha_0=1$"),
    ("limits_dilute_equivalent_d3", dilute_equivalent_scene,
     r"Dilute, mechanically equivalent: $\mu=\omega=1$, $\alpha_0=\alpha$"),
    ("limits_elastic_bath_free_d3", elastic_bath_free_scene,
     r"Dilute, elastic, bath-free: $\gamma^*,\gamma_0^*\to0$"),
    ("limits_mass_ratio_d3", mass_ratio_scene,
     r"Elastic, finite density: Lorentz ($\mu\to0$) and Brownian ($\mu\to\infty$) leading orders"),
    ("limits_weakly_inelastic_d3", weakly_inelastic_scene,
     r"Dilute, mechanically equivalent, first order in $1-\alpha$"),
    ("tracer_d2", disk_scene, "Hard disks, $d=2$"),
    ("tracer_dry_d3", dry_scene, r"Dry granular mixture (no gas phase): homogeneous cooling state, first Sonine"),
    ("segregation_d3", segregation_scene, r"Segregation: first-Sonine $\Lambda$ of the general scene only"),
    ("state_d3", state_scene, r"Steady state and closures of the general scene (runtime, DSMC)"),
]
