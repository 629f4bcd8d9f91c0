"""Limit scenes (sonine_gen.limits): symbolic identity with the paper's closed forms read
from its LaTeX, and numerical identity of the generated limit modules with their parent.

The closed forms 4.16-4.19 are compared *symbolically*: the limit scene's output with every
definition inlined minus the parsed equation simplifies to exactly 0.
"""

import numpy as np
import pytest
import sympy as sp

import sonine_gen
from sonine_gen import paper
from sonine_gen.generated import limits_dilute_elastic_d3 as EL
from sonine_gen.generated import limits_dilute_equivalent_d3 as EQ

from _model import ROOT  # noqa: F401

import limits_table as LT
import model


@pytest.fixture(scope="module")
def elastic():
    return model.dilute_elastic_scene()


@pytest.fixture(scope="module")
def equivalent():
    return model.dilute_equivalent_scene()


def _inline(scene, key):
    return scene.inline(scene.outputs[key])


def _values_for(scene):
    """The paper's symbols in terms of the scene's inputs and roots."""
    names = {}
    for k, meaning in paper.NAMES.items():
        if meaning in scene.outputs:
            names[k] = _inline(scene, meaning)
        else:
            try:
                step = scene.step(meaning)
                names[k] = scene.inline(step.name)
            except KeyError:
                for p in scene.inputs:
                    if p.symbol.name == meaning:
                        names[k] = p.symbol
    return names


def _identity(scene, label, key, patch=None):
    rhs = paper.parse(label, patch=patch)[1]
    vals = _values_for(scene)
    for s in rhs.free_symbols:
        if s.name not in vals:  # fixed by the limit
            vals[s.name] = {"mu": 1, "omega": 1, "alpha_o": sp.Symbol("alpha", positive=True), "tau_o": 1,
                            "M": sp.Rational(1, 2), "M_o": sp.Rational(1, 2)}[s.name]
    e = rhs.xreplace({s: vals[s.name] for s in rhs.free_symbols})
    diff = sp.cancel(sp.together(e - _inline(scene, key)))
    # the paper eliminates theta with the steady state: reduce modulo the theta equation
    for r in scene.roots():
        num = sp.expand(sp.numer(diff))
        eq = sp.expand(sp.numer(sp.together(scene.inline(r.residual))))
        if num.has(r.name) and num.is_polynomial(r.name) and eq.is_polynomial(r.name):
            diff = sp.rem(num, eq, r.name)
    return sp.simplify(diff)


@pytest.mark.parametrize("label,key", [("4.16", "D0_2"), ("4.17", "D0_1")])
def test_equivalent_closed_forms_symbolically(equivalent, label, key):
    assert _identity(equivalent, label, key) == 0


def test_elastic_closed_forms_symbolically(elastic):
    assert _identity(elastic, "4.19", "D0_1") == 0
    patch = dict((c[0], c[3]) for c in LT.CASES)["4.18"][1]
    assert _identity(elastic, "4.18", "D0_2", patch=patch) == 0  # corrected (E4)
    assert _identity(elastic, "4.18", "D0_2") != 0  # as printed


def test_limit_modules_match_their_parent():
    rng = np.random.default_rng(2)
    mu, om, lam = 10 ** rng.uniform(-2, 2, 50), rng.uniform(0.2, 5, 50), 10 ** rng.uniform(-2, 2, 50)
    a = EL.evaluate(mu=mu, omega=om, lam=lam)
    b = sonine_gen.evaluate_dilute(mu=mu, omega=om, alpha=1.0, alpha0=1.0, lam=lam)
    for k in a:  # zeta0 vanishes here: compare it on the scale of nu1
        assert np.allclose(a[k], b[k], rtol=1e-13, atol=1e-13 * np.abs(b["nu1"]).max()), k
    al = rng.uniform(0.3, 1, 50)
    c = EQ.evaluate(alpha=al, lam=lam)
    e = sonine_gen.evaluate_dilute(mu=1.0, omega=1.0, alpha=al, alpha0=al, lam=lam)
    for k in c:  # D^T*, D_U* vanish here: compare on the scale of D0*.  rtol 1e-11 (the
        # parent's accuracy bound): at small lambda the parent's D*[2] has cancellation to ~4e-13,
        # the simplified limit scene does not.
        atol = 1e-12 if k.startswith(("DT", "DU")) else 1e-13 * np.abs(e["D0_1"]).max()  # exact zeros here
        assert np.allclose(c[k], e[k], rtol=1e-11, atol=atol), (k, c[k], e[k])
    assert set(EL._PARAMS) == {"mu", "omega", "lam"} and set(EQ._PARAMS) == {"alpha", "lam"}


def test_elastic_bath_free_classical_results():
    """The bath-free elastic dilute scene is the classical tracer in an elastic hard-sphere
    gas: D0*[2]/D0*[1] = 1/(1 - 1/(30 mu^2 + 16 mu + 13)) exactly, -> 13/12 for the Lorentz
    gas (mu -> 0) and -> 1 for the Rayleigh gas (mu -> oo), symbolically."""
    scene = model.elastic_bath_free_scene()
    mu = next(p.symbol for p in scene.inputs if p.symbol.name == "mu")
    ratio = sp.simplify(_inline(scene, "D0_2") / _inline(scene, "D0_1"))
    assert sp.simplify(ratio - 1 / (1 - 1 / (30 * mu**2 + 16 * mu + 13))) == 0
    assert sp.limit(ratio, mu, 0) == sp.Rational(13, 12)
    assert sp.limit(ratio, mu, sp.oo) == 1
    assert {p.symbol.name for p in scene.inputs} == {"mu", "omega"}
    assert _inline(scene, "gamma") == 0 and _inline(scene, "theta") == 1
