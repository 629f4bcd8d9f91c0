"""The LaTeX formula sheet: every scene as a sequence of named definitions a reader can follow.

Each scene becomes one section of ``generated/formulas.tex`` (``generated/<scene>.tex``,
included by the sheet).  Design choices:

* **Names, not x17.**  Every quantity is printed through a macro (``\\sgnuone`` for
  ``nu1``) defined once in the sheet's preamble as the paper's symbol (``\\nu_1^*``).  The body
  stays unambiguous to a parser and the PDF reads like the paper.
* **Fits the page.**  A top-level sum is broken over several lines; any other sub-expression
  too wide for a line is given a name of its own, ``\\kappa_n``, and defined just before the
  quantity that uses it.  Widths are estimated from the expression tree (a fraction is as
  wide as the wider of its numerator and denominator), then checked on the compiled PDF's
  log by the tests.
* **Round trip.**  :func:`parse_equation` turns an emitted equation back into SymPy with
  SymPy's own LaTeX parser (macros become placeholder symbols ``{x_{k}}``); the tests assert
  that it equals the expression that was printed, for every equation of every scene.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from pathlib import Path

import sympy as sp
from sympy.printing.latex import LatexPrinter

from sonine_gen.engine.scene import Def, Scene
from sonine_gen.engine.symbols import LATEX_NAMES

WIDTH = 78  # estimated characters of math on one line of the sheet's A4 text block
_DIGITS = dict(zip("0123456789", "zero one two three four five six seven eight nine".split()))


def macro(name: str) -> str:
    """``nu1`` -> ``\\sgnuone``: a letters-only LaTeX command for the quantity ``name``."""
    return "\\sg" + "".join(_DIGITS.get(c, c) for c in name if c.isalnum())


def _letters(n: int, base: str) -> str:
    """0 -> 'a', 25 -> 'z', 26 -> 'ba', ... (letters only: LaTeX command names)."""
    s = ""
    while True:
        n, r = divmod(n, 26)
        s = chr(ord(base) + r) + s
        if n == 0:
            return s


def _aux_macro(section: int, n: int) -> str:
    """kappa_n of section ``section``: upper-case letters for the section, lower-case for n."""
    return "\\sgk" + _letters(section, "A") + _letters(n, "a")


# ---------------------------------------------------------------------------- width model
def width(e: sp.Basic) -> float:
    """Rough printed width of ``e`` in characters (what decides a line break)."""
    if e.is_Symbol:
        return 2.5
    if e.is_Integer:
        return len(str(abs(e)))
    if e.is_Rational:
        return max(len(str(abs(e.p))), len(str(e.q))) + 1
    if e.is_number and not e.args:
        return 1.5
    if isinstance(e, sp.Add):
        return sum(width(t) for t in e.args) + 2.5 * (len(e.args) - 1)
    if isinstance(e, sp.Mul):
        num, den = sp.fraction(e)
        if den != 1:
            return max(width(num), width(den)) + 1
        return sum(width(f) + (2 if isinstance(f, sp.Add) else 0.5) for f in e.args)
    if isinstance(e, sp.Pow):
        b, x = e.args
        if x == sp.Rational(1, 2):
            return width(b) + 1.5
        if x.is_negative:
            return width(1 / e) + 1
        return width(b) + (2 if not (b.is_Symbol or b.is_Integer) else 0) + 0.7 * width(x)
    return len(type(e).__name__) + sum(width(a) for a in e.args) + 2


def _subexpressions(e: sp.Basic):
    for a in sp.preorder_traversal(e):
        if a is not e and not a.is_Atom and not (isinstance(a, sp.Pow) and a.args[0].is_Atom):
            yield a


# ---------------------------------------------------------------------------- printing
@dataclass
class Equation:
    lhs: str  # LaTeX of the left-hand side (display only)
    expr: sp.Expr  # right-hand side (may use aux symbols)
    tag: str = ""
    root: bool = False  # "0 = residual" of a root step


class Sheet:
    """Collects the equations of several scenes and the macros they use."""

    def __init__(self):
        self.macros: dict[str, str] = {}  # macro -> display LaTeX
        self.symbols: dict[str, sp.Symbol] = {}  # macro -> symbol (for reading back)
        self.sections: dict[str, list[Equation]] = {}  # scene name -> its equations
        self.n_aux = 0
        self._names: dict[sp.Symbol, str] = {}  # symbol -> macro, over all scenes so far

    # -- names
    def name(self, sym: sp.Symbol, display: str) -> str:
        m = macro(sym.name)
        if self.symbols.setdefault(m, sym).name != sym.name:
            raise ValueError(f"macro {m} would stand for both {self.symbols[m].name} and {sym.name}")
        self.symbols[m] = sym  # the latest scene's symbol (same name, perhaps other assumptions)
        self.macros.setdefault(m, display)
        return m

    def _aux(self) -> tuple[sp.Symbol, str]:
        self.n_aux += 1
        m = _aux_macro(len(self.sections), self.n_aux)
        sym = sp.Symbol(f"_aux{len(self.sections)}_{self.n_aux}")
        self.macros[m] = rf"\kappa_{{{self.n_aux}}}"
        self.symbols[m] = sym
        return sym, m

    # -- fitting an expression on the page
    def _fit(self, e: sp.Expr, names: dict, out: list[Equation], budget: float) -> sp.Expr:
        """Name sub-expressions of ``e`` until ``e`` is narrower than ``budget`` (top-level
        sums only need each term to fit: they are broken over lines)."""
        if isinstance(e, sp.Add):
            return sp.Add(*[self._fit(t, names, out, WIDTH) for t in e.args])
        while width(e) > budget:
            subs = sorted(_subexpressions(e), key=lambda a: (-width(a), sp.default_sort_key(a)))
            big = next((a for a in subs if width(a) > 6), None)
            if big is None:
                break
            sym, m = self._aux()
            names[sym] = m
            body = self._fit(big, names, out, WIDTH - 8)
            out.append(Equation(m, body))
            e = e.xreplace({big: sym})
        return e

    def scene_equations(self, scene: Scene) -> list[Equation]:
        """The scene's equations (kappa_n numbered from 1 in each scene)."""
        scene = scene.pruned()
        self.n_aux = 0
        names: dict[sp.Symbol, str] = {}
        for p in scene.inputs:
            names[p.symbol] = self.name(p.symbol, LATEX_NAMES.get(p.symbol.name, sp.latex(p.symbol)))
        for s in scene.steps:
            names[s.name] = self.name(s.name, s.latex or LATEX_NAMES.get(s.name.name, sp.latex(s.name)))
        eqs: list[Equation] = []
        for s in scene.steps:
            if isinstance(s, Def) and s.aid:  # a root's start or guess: the solver's, not the model's
                continue
            expr = s.expr if isinstance(s, Def) else s.residual
            body = self._fit(expr, names, eqs, WIDTH - 10)
            eqs.append(Equation(names[s.name], body, s.label, root=not isinstance(s, Def)))
        for key, e in scene.outputs.items():
            e = sp.sympify(e)
            if e in names and names[e] == macro(key):
                continue  # the output is a named step, already shown
            body = self._fit(e, names, eqs, WIDTH - 10)
            eqs.append(Equation(r"\texttt{" + key.replace("_", r"\_") + "}", body))
        self._names.update(names)
        return eqs

    # -- LaTeX
    def render(self, eq: Equation) -> str:
        """One ``align*`` block; a top-level sum goes over as many lines as it needs."""
        p = LatexPrinter({"symbol_names": self._names})
        if isinstance(eq.expr, sp.Add):
            pieces = []
            for i, t in enumerate(p._as_ordered_terms(eq.expr)):
                neg = t.could_extract_minus_sign()
                s = p._print(-t if neg else t)
                sign = "- " if neg else ("" if i == 0 else "+ ")
                pieces.append((sign + s, width(-t if neg else t) + 2))
            lines, cur, w = [], "", 0.0
            for s, ws in pieces:
                if cur and w + ws > WIDTH - 8:
                    lines.append(cur)
                    cur, w = "", 0.0
                cur = (cur + " " + s).strip()
                w += ws
            lines.append(cur)
        else:
            lines = [p.doprint(eq.expr)]
        lead = f"0 &= {lines[0]}" if eq.root else f"{eq.lhs} &= {lines[0]}"
        body = " \\\\\n&\\quad ".join([lead] + lines[1:])
        tag = rf"\tag{{{eq.tag}}}" if eq.tag else r"\notag"
        note = rf" \quad\text{{(root ${eq.lhs}$)}}" if eq.root else ""
        return "\\begin{align*}\n" + body + note + " " + tag + "\n\\end{align*}"

    def section(self, scene: Scene, title: str) -> str:
        """The LaTeX of one scene (a section of the sheet)."""
        eqs = self.scene_equations(scene)
        self.sections[scene.name] = eqs  # after: the aux macros use the section's index
        out = [rf"\section{{{title}}}", rf"\label{{scene:{scene.name}}}",
               r"Scene \texttt{" + scene.name.replace("_", r"\_") + "}. "
               "Definitions in evaluation order; tags are the paper's equation labels; "
               r"$\kappa_n$ are sub-expressions of the next named quantity."]
        out += [self.render(eq) for eq in eqs]
        return "\n".join(out) + "\n"

    def roundtrip(self, eq: Equation) -> str:
        """Parse the rendered ``eq`` back; return how it matched the printed expression
        (``"identical"``: the same SymPy tree; ``"simplify"``: difference simplifies to 0).
        Raises ``ValueError`` on a mismatch."""
        (block,) = blocks(self.render(eq))
        parsed = parse_equation(block, self.symbols)
        if parsed == eq.expr:
            return "identical"
        if sp.simplify(parsed - eq.expr) == 0:
            return "simplify"
        raise ValueError(f"LaTeX round trip of {eq.lhs} failed: printed {eq.expr}, parsed {parsed}")

    def preamble_macros(self) -> str:
        return "\n".join(rf"\newcommand{{{m}}}{{{{{d}}}}}" for m, d in self.macros.items())


def tex_comment(header: str) -> str:
    """The generated-file header (``#`` comment lines) as LaTeX comments."""
    return "".join("%" + line.lstrip("#") + "\n" for line in header.splitlines())


def document(sheet: Sheet, inputs: list[str], header: str) -> str:
    """``formulas.tex``: preamble with every macro, then ``\\input`` of each scene section.
    pdfTeX is told to omit dates and the trailer ID, so with SOURCE_DATE_EPOCH set the PDF is
    reproducible to the byte."""
    out = [tex_comment(header).rstrip("\n")]
    out += [
        r"\documentclass[10pt]{article}",
        r"\usepackage{amsmath,amssymb}",
        r"\usepackage[a4paper,margin=1.5cm]{geometry}",
        r"\allowdisplaybreaks",
        r"\pdfinfoomitdate=1 \pdftrailerid{} \pdfsuppressptexinfo=-1",
        "% one macro per quantity: the body stays parseable, the PDF reads like the paper",
        sheet.preamble_macros(),
        r"\title{\texttt{sonine\_gen} formula sheet: tracer diffusion in a granular suspension}",
        r"\author{generated by \texttt{sonine\_gen.build}}",
        r"\date{}",
        r"\begin{document}",
        r"\maketitle",
        "Every coefficient the toolkit evaluates, printed from the same SymPy expressions as the "
        "generated numpy modules.  Reduced quantities carry a star as in the paper; "
        r"$D_0^*[k]$ is the $k$-th Sonine approximation.  Section~\ref{scene:tracer_d3} is the "
        "general scene; the others are its limits and the two-dimensional scene.",
        r"\tableofcontents",
    ]
    out += [rf"\input{{{name}}}" for name in inputs]
    out += [r"\end{document}", ""]
    return "\n".join(out)


# ---------------------------------------------------------------------------- reading back
_BLOCK = re.compile(r"\\begin\{align\*\}\n(.*?)\n\\end\{align\*\}", re.S)


def blocks(tex: str) -> list[str]:
    """The bodies of the ``align*`` blocks of an emitted section, in order."""
    return _BLOCK.findall(tex)


def rhs_text(block: str) -> str:
    """The right-hand side of an emitted block with the layout stripped (line breaks,
    alignment, tags, the root note): exactly the text the printer produced for the expression."""
    s = block.split("&=", 1)[1]
    s = re.sub(r"\\tag\{[^}]*\}|\\notag", "", s)
    s = re.sub(r"\\quad\\text\{\(root [^\n]*\)\}", "", s)
    s = s.replace("\\\\\n&\\quad", " ")
    return s.strip()


def parse_equation(block: str, macros: dict[str, sp.Symbol]) -> sp.Expr:
    """Parse an emitted block back into SymPy (``macros``: macro -> the symbol it stands for)."""
    from sympy.parsing.latex import parse_latex

    s = rhs_text(block)
    ph = {}
    for i, m in enumerate(sorted(macros, key=len, reverse=True)):
        token = f"x_{{{i}}}"
        ph[sp.Symbol(token)] = macros[m]
        s = re.sub(re.escape(m) + r"(?![a-zA-Z])", "{" + token + "}", s)
    e = parse_latex(s)
    e = e.xreplace({sp.Symbol("pi"): sp.pi})
    return e.xreplace(ph)


# ---------------------------------------------------------------------------- compiling
@dataclass
class Build:
    pdf: Path
    runs: int
    errors: list[str]  # "! ..." lines of the log
    overfull: list[float]  # widths (pt) by which boxes stick out of the text block
    pages: int


def compile_pdf(src_dir, out_pdf=None, max_runs: int = 3) -> Build:
    """Compile ``src_dir/formulas.tex`` with pdflatex in a scratch folder (aux files stay out
    of the source tree), rerunning until cross-references settle.  SOURCE_DATE_EPOCH and
    FORCE_SOURCE_DATE, with the primitives of :func:`document`, make the PDF reproducible to
    the byte.  Returns the log's errors and overfull boxes; copies the PDF to ``out_pdf``."""
    import os
    import shutil
    import subprocess
    import tempfile

    exe = shutil.which("pdflatex")
    if exe is None:
        raise RuntimeError("pdflatex not found: install Debian's texlive-latex-base (see .ci/run)")
    src_dir = Path(src_dir)
    env = dict(os.environ, SOURCE_DATE_EPOCH="0", FORCE_SOURCE_DATE="1", TZ="UTC")
    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        for f in src_dir.glob("*.tex"):
            shutil.copy(f, tmp / f.name)
        for runs in range(1, max_runs + 1):
            subprocess.run([exe, "-interaction=nonstopmode", "-halt-on-error", "formulas.tex"],
                           cwd=tmp, env=env, capture_output=True)
            log = (tmp / "formulas.log").read_text(errors="replace")
            if "Rerun to get" not in log:
                break
        errors = [line for line in log.splitlines() if line.startswith("!")]
        overfull = [float(w) for w in re.findall(r"Overfull \\hbox \(([0-9.]+)pt too wide\)", log)]
        pages = re.search(r"Output written on formulas\.pdf \((\d+) page", log)
        pdf = Path(out_pdf) if out_pdf else src_dir / "formulas.pdf"
        if (tmp / "formulas.pdf").exists():
            shutil.copy(tmp / "formulas.pdf", pdf)
    return Build(pdf, runs, errors, overfull, int(pages.group(1)) if pages else 0)
