"""The identities the model's floating-point rewrites rest on (formerly build-time asserts).

derivations/ writes several quantities in forms chosen for floating point: the tau0 residual
in x = tau0 - 1 with the bracket of 2.27 formed from x (steady_state.elastic_bracket,
tau0_residual), the collision frequencies in s0 = 2 - M (1 + beta)(1 + alpha0)
(tracer.in_s0), the start of the dry tau0 root on the prefactor of 2.27 (dry.hcs_prefactor)
and phi d tau0/d phi of the dry mixture in a fixed arrangement.  Each is proved here to be
the same function as the defining form, exactly or to 1e-25 at rational points (30 digits),
and each check is shown to fail on a perturbed form.
"""

from functools import lru_cache

import pytest
import sympy as sp

from derivations import closures, dry, steady_state, tracer
from derivations.steps import Steps
from sonine_gen.engine.symbols import alpha0, mu, omega

R = sp.Rational
#: (mu, x, alpha0, chi0): the points of the former build-time check, one with x < 0
RESIDUAL_POINTS = [(R(7, 3), R(1, 3), R(3, 4), R(1, 5)), (R(1, 9), R(-2, 7), R(1, 2), R(3, 2))]
CASES = {"general_d3": (closures.general_closure, 3), "disk_d2": (closures.disk_closure, 2)}


@lru_cache(maxsize=None)
def staged(case: str):
    """The model up to the collision frequencies (closures, steady state, frequencies)."""
    make, dim = CASES[case]
    closure = make()
    m = Steps(closure, dim)
    closures.closure_steps(m, closure)
    ss = steady_state.steady_state(m, closures.drag_steps(m, closure))
    fr = tracer.collision_frequencies(m, ss.tau0, ss.zeta0_of_beta, ss.beta_, ss.x)
    return m, ss, fr


def _step(m, name):
    return next(s for s in m.steps if s.name.name == name)


def _rewritten(m, name):
    """The step's expression after the model's registered rewrites (as the scene applies them)."""
    e = _step(m, name).expr
    for rw in m.rewrites:
        if name in rw.steps:
            e = rw(e)
    return e


def _at(m, ss, pt):
    """A rational point in (mu, x, alpha0, chi0) with the named M, M0, 1 - alpha0 consistent."""
    S, mu_ = m.S, pt[0]
    return dict(zip((mu, ss.x, alpha0, S["chi0"]), pt)) | {
        S["one_m_alpha0"]: 1 - pt[2], S["M"]: 1 / (1 + mu_), m.M0sym: mu_ / (1 + mu_), omega: R(3, 2)}


def _small(e, at) -> bool:
    return abs(sp.N(e.xreplace(at), 30)) < 1e-25


@pytest.mark.parametrize("case", CASES)
def test_tau0_residual_pieces(case):
    """(1 + x) zeta0* = P(x) [(1 - alpha0) + a x] with P = Kp sqrt(mu + 1 + x), Kp free of x."""
    m, ss, _ = staged(case)
    r, x, one = ss.tau0_residual, ss.x, m.S["one_m_alpha0"]
    assert not r.Kp.has(x)
    assert not r.P.has(one)
    lhs = (1 + x) * r.zeta0_x - r.P * (one + r.a_lin * x)
    for pt in RESIDUAL_POINTS:
        assert _small(lhs, _at(m, ss, pt))
        assert not _small(lhs + x * r.zeta0_x / 10**6, _at(m, ss, pt))  # the check can fail


@pytest.mark.parametrize("case", CASES)
def test_elastic_bracket_keeps_zeta0(case):
    """zeta0* with the bracket of 2.27 written in x equals zeta0*(beta = mu/(1 + x))."""
    m, ss, _ = staged(case)
    x = ss.x
    zeta0 = ss.zeta0_of_beta.subs(ss.beta_, mu / (1 + x))
    diff = ss.tau0_residual.zeta0_x - zeta0
    assert ss.tau0_residual.zeta0_x != zeta0  # the bracket was rewritten
    for pt in RESIDUAL_POINTS:
        assert _small(diff, _at(m, ss, pt))
        assert not _small(diff.xreplace({m.S["one_m_alpha0"]: 1 - 2 * alpha0}), _at(m, ss, pt))


@pytest.mark.parametrize("case", CASES)
def test_tau0_residual_is_2_29(case):
    """The residual of the tau0 root is tau0 zeta0*(tau0) + 2 gamma0* (tau0 - 1/theta) at
    tau0 = 1 + x, theta = (1 + u)^-2, for any lambda0 and theta."""
    m, ss, _ = staged(case)
    x, u, th = ss.x, ss.u, ss.theta
    lam0 = m.S["lambda0"]
    gamma0 = lam0 / sp.sqrt(th)
    t0 = 1 + x
    defining = t0 * ss.zeta0_of_beta.subs(ss.beta_, mu / t0) + 2 * gamma0 * (t0 - (1 + u) ** 2)
    for pt in RESIDUAL_POINTS:
        at = _at(m, ss, pt) | {u: R(2, 7), lam0: R(5, 3), th: R(4, 9)}
        assert _small(ss.tau0_residual.residual - defining, at)
        assert not _small(ss.tau0_residual.residual - defining + x / 10**6, at)


def test_elastic_bracket_raises_where_it_does_not_apply():
    m, ss, _ = staged("general_d3")
    with pytest.raises(ValueError, match="bracket"):
        steady_state.elastic_bracket(mu + alpha0, m, ss.beta_, ss.x, 1 + ss.x)


@pytest.mark.parametrize("case", CASES)
def test_s0_is_the_bracket_of_2_27(case):
    """The step s0, formed from x, is 2 - M (1 + beta)(1 + alpha0) at beta = mu/tau0."""
    m, ss, fr = staged(case)
    S, x = m.S, ss.x
    phys = {S["one_m_alpha0"]: 1 - alpha0, S["M"]: 1 / (1 + mu), m.M0sym: mu / (1 + mu), ss.tau0: 1 + x}
    s0 = _step(m, "s0").expr.xreplace(phys)
    assert sp.cancel(s0 - (2 - S["M"] * (1 + mu / ss.tau0) * (1 + alpha0)).xreplace(phys)) == 0


def _s0_back(m, fr, e, raw):
    return sp.simplify((e - raw).xreplace({fr.s0: 2 - m.S["M"] * (1 + fr.beta) * (1 + alpha0)}))


@pytest.mark.parametrize("case", CASES)
@pytest.mark.parametrize("name", ["zeta0", "beta_dzeta0", "nu1", "nu2", "nu3", "nu4", "nu5", "nu6"])
def test_s0_form_is_the_same_function(case, name):
    """Each collision frequency in (beta, s0) equals the engine's in (M, beta), exactly."""
    m, _, fr = staged(case)
    e = _rewritten(m, name)
    assert _s0_back(m, fr, e, fr.raw[name]) == 0
    if e.has(fr.s0):
        assert _s0_back(m, fr, e.xreplace({fr.s0: fr.s0 / 2}), fr.raw[name]) != 0  # the check can fail


def test_s0_form_leaves_no_sum_with_M():
    """The point of the rewrite: no sum in nu5* (b12) contains M (M stays a factor)."""
    m, _, fr = staged("general_d3")

    def sums_with_M(e):
        return [z for z in sp.preorder_traversal(e) if z.is_Add and z.has(m.S["M"])]

    assert sums_with_M(fr.raw["nu5"]) and not sums_with_M(_rewritten(m, "nu5"))


@lru_cache(maxsize=None)
def dry_model():
    return dry.build_dry(closures.dry_closure())


@pytest.mark.parametrize("pt", [(R(1, 3), R(7, 5), R(4, 5), R(3, 2), 2), (R(3, 4), R(1, 7), R(1, 2), R(6, 5), R(1, 3))])
def test_dry_start_rests_on_the_2_27_prefactor(pt):
    """zeta0* = K sqrt((1 + beta)/beta)(1 - c M (1 + beta)) (2.27) on the engine's zeta0*."""
    ns = dry_model()
    S, st = ns.symbols, ns.stages
    at = dict(zip((S["M"], st.beta_, alpha0, S["chi0"], omega), pt)) | {S["M0"]: 1 - pt[0]}
    assert _small(st.zeta0_of_beta - st.hcs.zeta0_form, at), "2.27 prefactor"
    assert not _small(st.zeta0_of_beta - st.hcs.zeta0_form.xreplace({alpha0: alpha0 / 2}), at)


def test_dry_phi_dtau0_is_the_implicit_function_theorem():
    """phi d tau0/d phi of the dry model (a fixed arrangement) equals its derivation."""
    ns = dry_model()
    S = ns.symbols
    derived = dry.phi_dtau0_implicit(sp.Symbol("tau0", positive=True), S["zeta"], S["zeta0"], S["beta_dzeta0"],
                                     S["phi_dlnchi"], S["phi_dlnchi0"])
    typed = _step(ns, "phi_Delta_phi0").expr
    assert sp.cancel(derived - typed) == 0
    assert sp.cancel(derived - typed.xreplace({S["phi_dlnchi"]: 0})) != 0
