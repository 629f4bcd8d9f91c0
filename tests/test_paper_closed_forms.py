"""The paper's limiting closed forms, read from its LaTeX source, against the model.

The same check as `make limits` (derivations/limits_table.py), one test per label.  The two
known errata are asserted as such: the printed form must fail and the corrected one (a
patch of the LaTeX source, docs/errata.md) must pass.
"""

import pytest

from _model import ROOT  # noqa: F401  (derivations/ on the path)

import limits_table as LT
import model
from sonine_gen import paper

EXPECTED = {"4.14.2": "ERRATUM E8", "4.18": "ERRATUM E4"}


@pytest.fixture(scope="module")
def state():
    return model.dilute_scene(), {}


@pytest.mark.parametrize("case", LT.CASES, ids=lambda c: c[0])
def test_closed_form(case, state):
    scene, cache = state
    label, key, sampler, erratum = case
    status, err, corr = LT.check(label, key, sampler, erratum, scene, cache)
    assert status == EXPECTED.get(label, "PASS"), (label, status, err, corr)


def test_reader_finds_every_label_and_normalises():
    eqs = paper.equations()
    for lab in ("2.18", "2.29", "4.14.0", "4.16", "4.18", "8.5", "c10", "d4"):
        assert lab in eqs
    assert paper.normalise(r"\al(1+\al)") == r"\alpha \cdot (1+\alpha)"  # a product, not a call
    lhs, rhs = paper.parse("4.17")
    assert str(lhs) == "D_o" and {s.name for s in rhs.free_symbols} == {"alpha", "gamma_s"}
    with pytest.raises(ValueError, match="not found"):
        paper.parse("4.17", patch=("no such text", ""))
