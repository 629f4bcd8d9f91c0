"""Dry granular mixture (no gas phase), tracer limit, first Sonine approximation: the
homogeneous cooling state (docs/dry_reference.md), the reference of the paper's Figs. 13-17.
"""

from __future__ import annotations

from types import SimpleNamespace
from typing import NamedTuple

import sympy as sp

from derivations import closures, steady_state, tracer
from derivations.closures import pos, real, sbar_
from derivations.steps import Steps
from sonine_gen.engine.scene import Root
from sonine_gen.engine.sonine import SonineSystem
from sonine_gen.engine.symbols import alpha0, mu

pi = sp.pi


class HCSPrefactor(NamedTuple):
    """zeta0* = K sqrt((1 + beta)/beta) (1 - c M (1 + beta)) of 2.27, c = (1 + alpha0)/2;
    in x = tau0: K sqrt(1 + x/mu) (a - b/x) with a = 1 - cM, b = cM0."""

    K: sp.Expr
    a: sp.Expr
    b: sp.Expr
    zeta0_form: sp.Expr  # the form above, in the placeholder beta_ (equals the engine's zeta0*)


def hcs_prefactor(m, beta_) -> HCSPrefactor:
    """The prefactor of 2.27 the start of the tau0 root rests on (checked against the engine's
    zeta0* in tests/derivations/test_derivations_identities.py)."""
    S, d = m.S, sp.Integer(m.dim)
    M, M0, chi0 = S["M"], S["M0"], S["chi0"]
    c = (1 + alpha0) / 2
    K = 4 * pi ** ((d - 1) / 2) / (d * sp.gamma(d / 2)) * chi0 * M * sbar_ ** (d - 1) * (1 + alpha0)  # 2.27
    return HCSPrefactor(K, 1 - c * M, c * M0, K * sp.sqrt((1 + beta_) / beta_) * (1 - c * M * (1 + beta_)))


def phi_dtau0_implicit(t0, zeta, zeta0, beta_dzeta0, phi_dlnchi, phi_dlnchi0) -> sp.Expr:
    """phi d tau0/d phi at fixed T from F = tau0 (zeta* - zeta0*) = 0 (implicit function
    theorem; phi enters through chi and chi0, zeta* ~ chi, zeta0* ~ chi0).  The build uses
    the same in a fixed arrangement (tests/derivations/test_derivations_identities.py)."""
    z, z0 = real("_zeta"), real("_zeta0")
    F = t0 * (z - z0)
    dF_dt0 = -t0 * (-beta_dzeta0 / t0)  # d zeta0*/d tau0 = -(beta/tau0) d zeta0*/d beta
    phi_dF = sp.diff(F, z) * z * phi_dlnchi + sp.diff(F, z0) * z0 * phi_dlnchi0
    return (-phi_dF / dF_dt0).xreplace({z: zeta, z0: zeta0})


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
    m = Steps(closure, dim)
    S, define = m.S, m.define
    closures.closure_steps(m, closure)
    zeta, zeta0_of_beta, beta_ = steady_state.zeta_steps(m)

    # --- tau0 of the homogeneous cooling state: x (zeta0*(mu/x) - zeta*) = 0 with x = tau0.
    # With zeta0* = K sqrt(1 + x/mu) (a - b/x) (2.27; a = 1 - cM, b = cM0, c = (1+alpha0)/2)
    # the residual is convex for x > 0 and negative at x = 0+, so its one positive root is
    # approached monotonically by Newton from any x with residual >= 0; x = max(2b/a,
    # 4 mu zeta*^2/(K a)^2) is one (there zeta0* >= K sqrt(x/mu) a/2 >= zeta*).
    t0 = pos("tau0")
    hcs = hcs_prefactor(m, beta_)
    K, a_, b_ = hcs.K, hcs.a, hcs.b
    m.steps.append(Root(t0, t0 * (zeta0_of_beta.subs(beta_, mu / t0) - zeta),
                        sp.Max(2 * b_ / a_, 4 * mu * zeta**2 / (K * a_) ** 2),
                        doc="T0/T of the homogeneous cooling state (zeta0 = zeta)", label="",
                        latex=r"\tau_0"))
    fr = tracer.collision_frequencies(m, t0, zeta0_of_beta, beta_)
    zeta0, beta_dzeta0, nu1 = S["zeta0"], S["beta_dzeta0"], S["nu1"]
    # phi d tau0/d phi (phi_dtau0_implicit) in a fixed arrangement (sp.factor's sign
    # placement depends on hash order)
    phiDph_e = t0 * (zeta0 * S["phi_dlnchi0"] - zeta * S["phi_dlnchi"]) / beta_dzeta0
    phiDph = define("phi_Delta_phi0", phiDph_e, "", latex=r"\phi\Delta_{\phi,0}")
    Phi = define("Phi_n", zeta * (1 + S["phi_dlnchi"]), latex=r"\Phi")  # n dzeta/dn / nu

    src, k0 = tracer.source_terms(m, sp.Integer(0), phiDph)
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
    tracer.segregation(m, out, 1, DT1, D01, D1)
    stages = SimpleNamespace(hcs=hcs, frequencies=fr, zeta0_of_beta=zeta0_of_beta, beta_=beta_)
    return SimpleNamespace(steps=m.steps, outputs=out, symbols=S, systems={"DT": sysT, "D0": sys0}, stages=stages,
                           rewrites=tuple(m.rewrites))
