"""Regenerate everything under generated/ from the scenes of derivations/model.py.

Run by `make` (default target).  Output is byte-for-byte reproducible: hash
randomisation is switched off (the script re-executes itself with PYTHONHASHSEED=0) and
files are written atomically and only when their content changes.
"""

from __future__ import annotations

import os
import sys
from pathlib import Path

if os.environ.get("PYTHONHASHSEED") != "0":  # deterministic set iteration inside SymPy
    os.environ["PYTHONHASHSEED"] = "0"
    os.execv(sys.executable, [sys.executable, *sys.argv])

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent
sys.path.insert(0, str(HERE))

import sympy  # noqa: E402
from tqdm import tqdm  # noqa: E402

import model  # noqa: E402
from sonine_gen import ccodegen, codegen, sheet  # noqa: E402

PRODUCER = "derivations/build.py (sonine_gen.codegen, sonine_gen.ccodegen, sonine_gen.sheet)"
#: scenes that also get a C source for the optional compiled backend (docs/performance.md)
C_SCENES = ("tracer_d3", "segregation_d3", "tracer_dilute_d3")
INIT = '''"""Generated evaluators (see derivations/build.py). Import only numpy."""
'''


def write(path: Path, text: str) -> bool:
    if path.exists() and path.read_text() == text:
        return False
    tmp = path.with_suffix(path.suffix + ".tmp")
    tmp.write_text(text)
    tmp.replace(path)
    return True


def main(argv: list[str] | None = None) -> int:
    import argparse

    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--out", type=Path, default=ROOT / "generated", help="output folder (default generated/)")
    out = ap.parse_args(argv).out
    out.mkdir(parents=True, exist_ok=True)
    changed = [write(out / "__init__.py", INIT), write(out / "_runtime.py", codegen.runtime_module(PRODUCER))]
    sh = sheet.Sheet()
    for name, make_scene, title in tqdm(model.SCENES, desc="scenes", unit="scene"):
        scene = make_scene()
        changed.append(write(out / f"{name}.py", codegen.numpy_module(scene, PRODUCER)))
        if name in C_SCENES:  # the optional compiled backend (sonine_gen.compiled), same plan
            changed.append(write(out / f"{name}.c", ccodegen.c_source(scene, PRODUCER)))
        head = codegen.HEADER.format(producer=PRODUCER, scene=name, sympy_version=sympy.__version__)
        tex = sheet.tex_comment(head) + sh.section(scene, title)
        changed.append(write(out / f"{name}.tex", tex))
    head = codegen.HEADER.format(producer=PRODUCER, scene="all scenes", sympy_version=sympy.__version__)
    changed.append(write(out / "formulas.tex", sheet.document(sh, [j[0] for j in model.SCENES], head)))
    print(f"{out}: {sum(changed)} file(s) rewritten, {len(changed) - sum(changed)} unchanged")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
