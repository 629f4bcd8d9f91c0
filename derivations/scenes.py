"""The scenes: the generated use cases of the model (file stems under generated/), their
docs, and the keys of the cut scenes.  Each factory builds (``derivations.model.build``,
``derivations.dry.build_dry``) or restricts a parent scene; ``SCENES`` lists them for
``python -m sonine_gen.build``.
"""

from __future__ import annotations

from functools import lru_cache

import sympy as sp

from derivations import outputs
from derivations.closures import PARAMS, dilute_closure, disk_closure, dry_closure, general_closure, pos, real
from derivations.dry import build_dry
from derivations.model import build
from sonine_gen.engine.scene import Param, Scene
from sonine_gen.engine.symbols import alpha, alpha0, lam, mu, omega, phi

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
    return Scene("tracer_d3", GENERAL_DOC, inputs, ns.steps, ns.outputs, outputs.docs(ns.outputs), ns.rewrites)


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
    return Scene("tracer_dry_d3", DRY_DOC, inputs, ns.steps, ns.outputs, outputs.docs(ns.outputs), ns.rewrites)


SEGREGATION_KEYS = ["theta", "tau0", "gamma", "gamma0", "zeta", "nu1", "D0_1", "D_1", "DT_1", "relax_ratio", "Phi",
                    "detT_1", "pstar", "xi", "Lambda_1", "Lambda_g_1"]


@lru_cache(maxsize=None)
def segregation_scene() -> Scene:
    """The general scene cut to what a first-Sonine phase diagram needs (DESIGN.md,
    principle 4): Lambda_1, Lambda_g_1, the coefficients and denominators of 8.3-8.4 and
    the validity inputs; nu2..nu6, the host's a*, c* and the 2x2 systems are pruned."""
    g = general_scene()
    return Scene("segregation_d3", SEGREGATION_DOC, g.inputs, g.steps, {k: g.outputs[k] for k in SEGREGATION_KEYS},
                 outputs.docs(SEGREGATION_KEYS), g.rewrites)


STATE_KEYS = ["chi", "chi0", "R", "R0", "theta", "tau0", "gamma", "gamma0", "relax_A", "relax_C",
              "zeta", "Phi", "Delta_theta0", "phi_Delta_phi0", "phi_dmu0", "pstar", "xi",
              "phi_dlnchi", "phi_dlnchi0", "phi_dlnR", "phi_dlnlam", "phi_dlnlam0"]
#: the state of the dilute scene that the N-th order runtime needs (chi0 = R0/R = 1 there)
STATE_DILUTE_KEYS = ["theta", "tau0", "gamma", "gamma0", "zeta", "Phi", "Delta_theta0", "phi_Delta_phi0",
                     "phi_dmu0", "pstar", "xi"]

STATE_DOC = """Steady state and closures of the general d = 3 suspension, for the fast paths beside the
Sonine modules: the N-th Sonine runtime (chi0, theta, tau0, gamma0*, and for D^T*, D* the
derivatives of tau0, p*, xi, phi d(mu0/T)/dphi and Phi; the closures' density derivatives for the
non-Gaussian state's) and the DSMC (contact values, drags
R, R0 and the relaxation rates A, C that size its runs).  Same inputs and values as
tracer_d3; everything else is pruned."""

STATE_DILUTE_DOC = """Steady state of the dilute d = 3 scene for the N-th Sonine runtime (evaluate_dilute(order=N)):
chi0 = 1 and R0/R = 1 there.  Same inputs and values as tracer_dilute_d3."""


@lru_cache(maxsize=None)
def state_scene() -> Scene:
    """The general scene cut to its steady state and closure values (DESIGN.md, principle 4):
    the runtime and the simulation take these from generated code, never from the reference."""
    return _cut(general_scene(), "state_d3", STATE_DOC, STATE_KEYS)


HOST_KEYS = ["theta", "gamma", "zeta", "chi", "phi_dlnchi", "Phi", "n_sigma_d", "nu_kappa", "a_star", "c_star"]
HOST_DILUTE_KEYS = ["theta", "gamma", "zeta", "Phi", "nu_kappa", "a_star", "c_star"]

HOST_DOC = """The grains alone (the host) of the general d = 3 suspension: their steady state, the inputs
of their first-order Chapman-Enskog problem at Sonine order N (derivations/host_sonine.py,
sonine_gen.host) and its second-Sonine solution a* (a5), c* (a6).  Inputs alpha, phi, tex;
same values as tracer_d3."""

HOST_DILUTE_DOC = """The grains alone (the host) in the dilute limit (phi -> 0 at fixed lambda), d = 3: steady
state, nu_kappa*, Phi and the second-Sonine a* (a5), c* (a6) (sonine_gen.host_dilute).
chi = 1 and no collisional transfer.  Same values as tracer_dilute_d3."""


def _cut(parent: Scene, name: str, doc: str, keys: list, inputs=None, extra=None) -> Scene:
    """``parent`` cut to the outputs ``keys`` (its outputs, or its steps of that name, or
    ``extra`` expressions), with the inputs named in ``inputs`` (default: the parent's)."""
    extra = extra or {}
    outs = {k: extra[k] if k in extra else parent.outputs[k] if k in parent.outputs else parent.step(k).name
            for k in keys}
    ins = parent.inputs if inputs is None else [PARAMS[k] for k in inputs]
    return Scene(name, doc, ins, parent.steps, outs, outputs.docs(keys), parent.rewrites)


@lru_cache(maxsize=None)
def host_scene() -> Scene:
    """The general scene cut to the host (DESIGN.md, principle 4)."""
    return _cut(general_scene(), "host_d3", HOST_DOC, HOST_KEYS, ["alpha", "phi", "tex"],
                 {"n_sigma_d": 6 * phi / sp.pi})


@lru_cache(maxsize=None)
def host_dilute_scene() -> Scene:
    """The dilute scene cut to the host."""
    return _cut(dilute_scene(), "host_dilute_d3", HOST_DILUTE_DOC, HOST_DILUTE_KEYS, ["alpha", "lam"])


STATE_DRY_KEYS = ["tau0", "zeta", "chi0", "Phi", "phi_Delta_phi0", "phi_dmu0", "pstar", "xi"]
STATE_DRY_DOC = """State of the dry reference (homogeneous cooling state, d = 3) for its N-th Sonine runtime
(evaluate_dry(order=N)).  Same inputs and values as tracer_dry_d3."""


@lru_cache(maxsize=None)
def state_dry_scene() -> Scene:
    return _cut(dry_scene(), "state_dry_d3", STATE_DRY_DOC, STATE_DRY_KEYS)


@lru_cache(maxsize=None)
def state_dilute_scene() -> Scene:
    return _cut(dilute_scene(), "state_dilute_d3", STATE_DILUTE_DOC, STATE_DILUTE_KEYS)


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
    return Scene("tracer_d2", DISK_DOC, inputs, ns.steps, kept, outputs.docs(kept), ns.rewrites)


@lru_cache(maxsize=None)  # scenes are not mutated; limits reuse their parent
def dilute_scene() -> Scene:
    ns = build(dilute_closure())
    inputs = [PARAMS[k] for k in ("mu", "omega", "alpha", "alpha0", "lam")]
    return Scene("tracer_dilute_d3", DILUTE_DOC, inputs, ns.steps, ns.outputs, outputs.docs(ns.outputs), ns.rewrites)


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


NONGAUSSIAN_DOC = """The rates of the non-Gaussian steady state, d = 3 (issue 17; derivations/nongaussian.py):
zeta*, C4* of the grains and zeta0*, C40*, nu1* of the tracer as coefficients of 1, a2 and
a2_0 (first order in the fourth cumulants), with the tau0-derivatives that Newton's method
needs.  Inputs mu, alpha, alpha0 and tau0_m1 = tau0 - 1; sonine_gen.runtime.nongaussian solves
the steady state with them.  Host coefficients are per chi, tracer ones per chi0 sbar^2."""


@lru_cache(maxsize=None)
def nongaussian_scene() -> Scene:
    """The first-order Sonine rates (derivations.nongaussian.coefficients_d3) as a scene of
    plain definitions: M, M0 and 1 - alpha0 named as in the model, the rest folded."""
    from derivations import nongaussian
    from sonine_gen.engine.scene import Def

    x = nongaussian.tau0_m1
    inputs = [PARAMS["mu"], PARAMS["alpha"], PARAMS["alpha0"],
              Param(x, -1.0, float("inf"), doc="tau0 - 1, tau0 = T0/T the temperature ratio (2.29)")]
    steps = [Def(nongaussian.M_s, 1 / (1 + mu), doc="m/(m+m0)"), Def(nongaussian.M0_s, mu / (1 + mu), doc="m0/(m+m0)"),
             Def(nongaussian.one_m_alpha0, 1 - alpha0)]
    outs = nongaussian.coefficients_d3()
    docs = {**nongaussian.COEFFICIENTS,
            **{f"{k}_x": f"d/d tau0 of {k}: {nongaussian.COEFFICIENTS[k]}" for k in nongaussian.TAU0_DEPENDENT}}
    return Scene("nongaussian_d3", NONGAUSSIAN_DOC, inputs, steps, dict(outs), {k: docs[k] for k in outs})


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
    ("state_dilute_d3", state_dilute_scene, r"Steady state of the dilute scene (runtime)"),
    ("state_dry_d3", state_dry_scene, r"State of the dry reference (runtime)"),
    ("host_d3", host_scene, r"The grains alone: steady state and second-Sonine $a^*$, $c^*$ (host at order $N$)"),
    ("host_dilute_d3", host_dilute_scene, r"The grains alone, dilute: steady state and $a^*$, $c^*$"),
    ("nongaussian_d3", nongaussian_scene,
     r"Non-Gaussian steady state: the rates as coefficients of $a_2$, $a_{2,0}$ (first order)"),
]
