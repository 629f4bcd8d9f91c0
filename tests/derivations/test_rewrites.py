"""Every numerical rewrite of every scene is an identity where it fires: the difference of the
rewritten and the original step, with every definition inlined, vanishes to 40 digits at
random rational points (rewriting.Rewrite.check); and each rewrite fires somewhere."""

import pytest

from derivations import scenes

BUILT = {"tracer_d3": scenes.general_scene, "tracer_dilute_d3": scenes.dilute_scene,
         "tracer_d2": scenes.disk_scene, "tracer_dry_d3": scenes.dry_scene}
SUSPENSION = {"one_minus_alpha_squared", "elastic_bracket", "s0_polynomials", "phi_steady_state", "drag_difference"}
EXPECTED = {"tracer_d3": SUSPENSION, "tracer_dilute_d3": SUSPENSION, "tracer_d2": SUSPENSION,
            "tracer_dry_d3": {"one_minus_alpha_squared"}}


@pytest.mark.parametrize("name", BUILT)
def test_rewrites_are_identities(name):
    scene = BUILT[name]()
    applied = scene.rewritten().applied
    assert {rw.name for rw, *_ in applied} == EXPECTED[name]
    for rw, step, before, after in applied:
        assert rw.check(scene, before, after) < 1e-25, (rw.name, step)


def test_the_drag_difference_is_exact_at_equal_drags():
    """At mu = omega = 1 the rewritten gamma0* - gamma* is 0 symbolically (no rounded quotient
    left to cancel), which is what makes D_U* accurate relative to itself near there."""
    from sonine_gen.engine.symbols import mu, omega

    step = {s: a for rw, s, b, a in scenes.general_scene().rewritten().applied if rw.name == "drag_difference"}
    assert step["gamma0_m_gamma"].subs({mu: 1, omega: 1}) == 0
