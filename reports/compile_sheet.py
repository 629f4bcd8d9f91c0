"""`make tex`: compile generated/formulas.tex into generated/formulas.pdf (kept out of git).

Fails (exit 1) on a LaTeX error or an overfull box: every equation must fit the page.
"""

from __future__ import annotations

import sys
from pathlib import Path

from sonine_gen.engine.printers import latex_sheet as sheet
GEN = Path(__file__).resolve().parents[1] / "generated"


def main() -> int:
    b = sheet.compile_pdf(GEN, GEN / "formulas.pdf")
    print(f"{b.pdf}: {b.pages} pages after {b.runs} pdflatex run(s); "
          f"{len(b.errors)} error(s), {len(b.overfull)} overfull box(es)")
    for line in b.errors:
        print("  ", line)
    for w in b.overfull:
        print(f"   overfull hbox, {w} pt too wide")
    return 1 if (b.errors or b.overfull or not b.pages) else 0


if __name__ == "__main__":
    sys.exit(main())
