"""The rewrite mechanism on a small scene: applied once before pruning, checked, and loud
when a rule stops matching or is not an identity."""

import pytest
import sympy as sp

from sonine_gen.engine.rewriting import Rewrite
from sonine_gen.engine.scene import Def, Param, Scene

a, b = sp.symbols("a b", positive=True)
y, z = sp.Symbol("y", real=True), sp.Symbol("z", real=True)


def _scene(rewrites):
    steps = [Def(y, 1 - a**2), Def(z, y * b)]
    return Scene("toy", "", [Param(a, 0.0, 1.0), Param(b, 0.0, 2.0)], steps, {"z": z}, {"z": "z"}, tuple(rewrites))


def _factor(e):
    return e.replace(lambda q: q == 1 - a**2, lambda q: (1 - a) * (1 + a))


GOOD = Rewrite("one_minus_square", "1 - a^2 as (1 - a)(1 + a)", _factor, ("y",))


def test_applied_once_to_the_named_step_and_proved():
    sc = _scene([GOOD]).rewritten()
    assert sc.step("y").expr == (1 - a) * (1 + a) and sc.rewrites == ()
    (rw, name, before, after), = sc.applied
    assert name == "y" and rw.check(_scene([]), before, after) < 1e-30
    assert _scene([GOOD]).pruned().step("y").expr == (1 - a) * (1 + a)


def test_a_false_rewrite_fails_its_check():
    bad = Rewrite("wrong", "1 - a^2 as (1 - a)^2", lambda e: e.replace(lambda q: q == 1 - a**2, lambda q: (1 - a)**2),
                  ("y",))
    (rw, _, before, after), = _scene([bad]).rewritten().applied
    assert rw.check(_scene([]), before, after) > 1e-3


def test_a_rule_that_stops_matching_raises():
    stale = Rewrite("stale", "", lambda e: e, ("y",))
    with pytest.raises(ValueError, match="changes none of its steps"):
        _scene([stale]).pruned()
