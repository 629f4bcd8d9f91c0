"""The formula sheet (generated/formulas.tex and one section per scene).

* the committed sections are exactly what the printer emits now;
* every emitted equation parses back (SymPy's LaTeX parser) to the expression printed;
* with the kappa_n sub-expressions put back, each equation is the scene's own step, so the
  sheet shows what the generated code computes;
* the PDF compiles without errors or overfull boxes, and twice to the same bytes.
"""

import shutil
from collections import Counter
from functools import lru_cache

import pytest
import sympy as sp

from _model import ROOT
from derivations.scenes import SCENES
from sonine_gen.engine.printers import latex_sheet as sheet
from conftest import SHEET

pytestmark = pytest.mark.xdist_group(SHEET)  # one worker derives it (tests/conftest.py)
GEN = ROOT / "generated"
STEMS = [s[0] for s in SCENES]


@lru_cache(maxsize=None)
def built():
    sh = sheet.Sheet()
    scenes = {}
    for stem, factory, title in SCENES:
        scene = factory()
        sh.section(scene, title)
        scenes[stem] = scene
    return sh, scenes


@pytest.mark.parametrize("stem", STEMS)
def test_committed_section_is_what_the_printer_emits(stem):
    sh, scenes = built()
    committed = sheet.blocks((GEN / f"{stem}.tex").read_text())
    now = [sheet.blocks(sh.render(eq))[0] for eq in sh.sections[scenes[stem].name]]
    assert len(committed) == len(now) > 5
    assert committed == now


@pytest.mark.parametrize("stem", STEMS)
def test_every_equation_round_trips_through_parse_latex(stem):
    sh, scenes = built()
    eqs = sh.sections[scenes[stem].name]
    committed = sheet.blocks((GEN / f"{stem}.tex").read_text())
    how = Counter()
    for eq, block in zip(eqs, committed):
        parsed = sheet.parse_equation(block, sh.symbols)
        if parsed == eq.expr:
            how["identical"] += 1
        else:  # a different but equal tree (e.g. a re-associated product)
            assert sp.simplify(parsed - eq.expr) == 0, f"{eq.lhs}: {block[:200]}"
            how["simplify"] += 1
    assert how["identical"] >= 0.9 * len(eqs), how


def _aux_definitions(sh, eqs):
    """aux symbol -> its expression with every earlier aux put back."""
    out = {}
    for eq in eqs:
        sym = sh.symbols.get(eq.lhs)
        if sym is not None and sym.name.startswith("_aux"):
            out[sym] = eq.expr.xreplace(out)
    return out


@pytest.mark.parametrize("stem", STEMS)
def test_sheet_equations_are_the_scene_steps(stem):
    sh, scenes = built()
    scene = scenes[stem].pruned()
    eqs = sh.sections[scene.name]
    aux = _aux_definitions(sh, eqs)
    by_macro = {eq.lhs: eq for eq in eqs}
    for step in scene.steps:
        if getattr(step, "aid", False):  # a root's start or guess: not on the sheet
            assert sheet.macro(step.name.name) not in by_macro
            continue
        eq = by_macro[sheet.macro(step.name.name)]
        want = step.expr if hasattr(step, "expr") else step.residual
        got = eq.expr.xreplace(aux)
        assert got == want or sp.simplify(got - want) == 0, step.name


def test_macro_names_are_unique():
    sh = sheet.Sheet()
    sh.name(sp.Symbol("a1"), "a_1")
    with pytest.raises(ValueError, match="both"):
        sh.name(sp.Symbol("aone"), "a_{one}")


def test_width_model_counts_fractions_by_their_wider_part():
    x, y = sp.symbols("x y")
    assert sheet.width(x / y) < sheet.width(x * y) + 1
    long = sum(sp.Symbol(f"s{i}") for i in range(20))
    assert sheet.width(long / x) > sheet.width(long) - 1 > 40


def test_pdf_compiles_cleanly_and_reproducibly(tmp_path):
    assert shutil.which("pdflatex"), "pdflatex missing: .ci/run installs Debian's texlive-latex-base"
    a = sheet.compile_pdf(GEN, tmp_path / "a.pdf")
    assert a.errors == [], a.errors
    assert a.overfull == [], f"equations wider than the text block: {a.overfull} pt"
    assert a.pages >= 10
    b = sheet.compile_pdf(GEN, tmp_path / "b.pdf")
    assert (tmp_path / "a.pdf").read_bytes() == (tmp_path / "b.pdf").read_bytes()
