"""Inputs and closures of the suspension (Secs. II, V): the parameters of the scenes, the
contact values 5.1-5.2, the chemical potential 5.3, the drag functions 2.10, 2.21-2.22 and
their phi-derivatives, for the general (d = 3), dilute, disk (d = 2) and dry models.

The closures are transcribed, not derived (they are models, not results).  A closure is a
dict of SymPy expressions in the inputs (keys chi, chi0, lam, lam0_over_lam(_m1), phi_dln*,
pstar, dpstar, phi_dmu0, phi); :func:`closure_steps` and :func:`drag_steps` make steps of
them in a model under construction (``derivations.steps``).
"""

from __future__ import annotations

from typing import NamedTuple

import sympy as sp

from sonine_gen.engine.scene import Param
from sonine_gen.engine.symbols import alpha, alpha0, d, lam, mu, omega, phi, tex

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
LAM0 = sp.Symbol("lam0", positive=True)  # lambda0 of 3.10b, an input where R0(phi) is not known (disks)
PARAMS = {
    "lam0": Param(LAM0, 0.0, float("inf"),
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
        # lambda0/lambda - 1 = [omega (R0 - R) + (omega - mu) R]/(mu R) with R0 - R through
        # omega - 1 (2.21): exact differences of inputs, not (omega/mu)(R0/R) - 1, which loses
        # eps/(lambda0/lambda - 1) of D_U* near mu = omega = 1 (2.5e-10 at mu = 1 + 1e-6)
        "lam0_over_lam_m1": (omega * (Rs - 1) * (omega - 1) * (1 + (1 - a_e) * omega) + (omega - mu) * Rs)
                            / (mu * Rs),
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
        "lam0_over_lam_m1": (LAM0 - lam) / lam,
        "phi_dlnchi": UNDEFINED, "phi_dlnchi0": UNDEFINED, "phi_dlnR": UNDEFINED,
        "phi_dlnlam": UNDEFINED, "phi_dlnlam0": UNDEFINED, "dpstar": UNDEFINED, "phi_dmu0": UNDEFINED,
        "pstar": 1 + chi2 * phi * (1 + alpha),  # 3.15 with d = 2
        "phi": phi,
    }


def dry_closure() -> dict[str, sp.Expr]:
    """Closures of the dry granular mixture at finite density (d = 3): those of
    :func:`general_closure` without the gas phase (no R, lambda)."""
    return {k: v for k, v in general_closure(named=False).items()
            if k in ("chi", "chi0", "phi_dlnchi", "phi_dlnchi0", "pstar", "dpstar", "phi_dmu0", "phi")}


# ------------------------------------------------------------------ closures as steps
def closure_steps(m, closure: dict[str, sp.Expr]) -> None:
    """Closures and their phi-derivatives (5.1-5.3, 3.15, 2.10, 2.21) as steps of the model
    ``m`` (a ``derivations.steps.Steps``); numbers are folded away by the scene, unused steps
    pruned."""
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


class Drag(NamedTuple):
    """The reduced drags of the suspension and phi times their log-derivatives."""

    lam: sp.Symbol  # lambda of 2.20: gamma* = lambda theta^(-1/2)
    lam0: sp.Symbol  # lambda0 of 3.10b: gamma0* = lambda0 theta^(-1/2)
    phi_dlnR: sp.Symbol
    phi_dlnlam: sp.Symbol
    phi_dlnlam0: sp.Symbol


def drag_steps(m, closure: dict[str, sp.Expr]) -> Drag:
    """lambda (2.20), lambda0 (3.10b) and the phi-derivatives of ln R, ln lambda, ln lambda0
    as steps (the suspension only: the dry mixture has no gas phase)."""
    define = m.define
    lam_ = define("lambda_", closure["lam"], "2.20", latex=r"\lambda", kind=pos)
    lam0 = define("lambda0", closure["lam0_over_lam"] * lam_, "3.10b", latex=r"\lambda_0", kind=pos)
    phi_dlnR = define("phi_dlnR", closure["phi_dlnR"], latex=r"\phi\partial_\phi\ln R")
    phi_dlnlam = define("phi_dlnlam", closure["phi_dlnlam"], latex=r"\phi\partial_\phi\ln\lambda")
    phi_dlnlam0 = define("phi_dlnlam0", closure["phi_dlnlam0"], latex=r"\phi\partial_\phi\ln\lambda_0")
    return Drag(lam_, lam0, phi_dlnR, phi_dlnlam, phi_dlnlam0)
