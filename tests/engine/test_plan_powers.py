"""The power rule acts once, on the evaluation plan: its decisions are identities (40 digits),
it expands what it should and nothing else, and both printers spell the plan's decisions."""

import sympy as sp

from sonine_gen.engine.plan import evaluation_plan
from sonine_gen.engine.printers import c_module, numpy_module
from sonine_gen.engine.rewriting import POWER_EXPANSION, Product
from sonine_gen.engine.scene import Def, Param, Scene

p, q = sp.symbols("p q", positive=True)
y = sp.Symbol("y", real=True)


def _scene():
    steps = [Def(y, p**3 + q**sp.Rational(-5, 2) + p**sp.Rational(1, 3) + q**9)]
    return Scene("toy", "", [Param(p, 0.0, 1.0), Param(q, 0.0, 2.0)], steps, {"y": y * p**-4}, {"y": "y"})


def test_decisions_are_identities_and_cover_the_reciprocals():
    plan = evaluation_plan(_scene())
    got = {(str(k.base), k.exp): v for k, v in plan.products.items()}
    assert got[("p", 3)] == Product(3, False, False)
    assert got[("q", sp.Rational(-5, 2))] == Product(2, True, True)
    assert got[("q", sp.Rational(5, 2))] == Product(2, True, False)  # printed as a denominator
    assert ("q", 9) not in got and ("p", sp.Rational(1, 3)) not in got  # beyond the rule / not half-integer
    assert POWER_EXPANSION.check(plan.products) < 1e-35


def test_a_wrong_decision_fails_the_check():
    assert POWER_EXPANSION.check({p**3: Product(2, True, False)}) > 1e-3


def test_no_rule_no_products_and_both_printers_spell_the_plan():
    assert evaluation_plan(_scene(), None).products == {}
    py = numpy_module.numpy_module(_scene(), "tests")
    c = c_module.c_source(_scene(), "tests")
    assert "(p*p*p)" in py and "(p*p*p)" in c
    assert "(q*q*numpy.sqrt(q))" in py and "(q*q*sqrt(q))" in c
    assert "q**9" in py and "pow(q, 9.0)" in c
    c_off = c_module.c_source(_scene(), "tests", expand_powers=False)
    assert "pow(p, 3.0)" in c_off and "(p*p*p)" not in c_off
