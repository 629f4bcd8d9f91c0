"""Regenerate everything under generated/ from the scenes of :mod:`derivations.scenes`.

Run by `make` (``python -m sonine_gen.build``).  The driver that joins the two sides: it
imports the physics (``derivations``) and the engine's printers, nothing else.  Output is
byte-for-byte reproducible: SymPy iterates sets in hash order, so the script re-executes
itself with PYTHONHASHSEED=0 unless a seed is set explicitly (`make test` builds with seed 1
and diffs against the committed files, which `make` writes with seed 0; the determinism test
builds with seed 1 itself unless that check left its ``--record`` for these very sources and
outputs); files are written atomically and only when their content changes.
"""

from __future__ import annotations

import os
import sys

if __name__ == "__main__" and "PYTHONHASHSEED" not in os.environ:  # deterministic set iteration inside SymPy
    os.environ["PYTHONHASHSEED"] = "0"
    os.execv(sys.executable, [sys.executable, "-m", "sonine_gen.build", *sys.argv[1:]])

from pathlib import Path  # noqa: E402

import sympy  # noqa: E402
from tqdm import tqdm  # noqa: E402

from derivations import host_sonine, nongaussian_orders, scenes, sonine_tables, tracer_orders  # noqa: E402
from sonine_gen.engine.printers import c_module, latex_sheet, numpy_module, orders_c, orders_full_c, orders_module, table_module  # noqa: E402

ROOT = Path(__file__).resolve().parents[2]
PRODUCER = "sonine_gen.build (sonine_gen.engine.printers)"
#: scenes that also get a C source for the optional compiled backend (docs/performance.md)
C_SCENES = ("tracer_d3", "segregation_d3", "tracer_dilute_d3")
INIT = '''"""Generated evaluators (see sonine_gen/build.py). Import only numpy."""
'''


def write(path: Path, text: str) -> bool:
    if path.exists() and path.read_text() == text:
        return False
    tmp = path.with_suffix(path.suffix + ".tmp")
    tmp.write_text(text)
    tmp.replace(path)
    return True


def _digest(paths, base: Path) -> str:
    import hashlib

    h = hashlib.sha256()
    for p in sorted(paths):
        h.update(str(p.relative_to(base)).encode() + b"\0" + p.read_bytes() + b"\0")
    return h.hexdigest()


def inputs_digest() -> str:
    """sha256 of what a build reads: derivations/ and the package's sources (not its generated
    modules), with the SymPy and Python versions (which the headers and the printing depend on)."""
    src = [p for p in (ROOT / "derivations").rglob("*.py")]
    src += [p for p in (ROOT / "src" / "sonine_gen").rglob("*.py") if "generated" not in p.relative_to(ROOT).parts]
    return f"{_digest(src, ROOT)}-sympy{sympy.__version__}-py{sys.version_info[0]}.{sys.version_info[1]}"


def outputs_digest(out: Path) -> str:
    """sha256 of the generated files in ``out`` (the .py, .tex and .c a build writes)."""
    return _digest([p for p in out.iterdir() if p.suffix in (".py", ".tex", ".c")], out)


def main(argv: list[str] | None = None) -> int:
    import argparse
    import json

    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--out", type=Path, default=ROOT / "generated", help="output folder (default generated/)")
    ap.add_argument("--record", type=Path, help="write the hash seed and the input and output digests here "
                    "(`make test`: the determinism test reads it instead of building again)")
    args = ap.parse_args(argv)
    out = args.out
    out.mkdir(parents=True, exist_ok=True)
    changed = [write(out / "__init__.py", INIT), write(out / "_runtime.py", numpy_module.runtime_module(PRODUCER))]
    from concurrent.futures import ProcessPoolExecutor

    pool = ProcessPoolExecutor(max_workers=1)  # the exact N-th order integrations beside the scenes (2 cores)
    orders = pool.submit(tracer_orders.tables)
    nongaussian = pool.submit(nongaussian_orders.tables)  # after the first, in the same process
    sh = latex_sheet.Sheet()
    for name, make_scene, title in tqdm(scenes.SCENES, desc="scenes", unit="scene"):
        scene = make_scene()
        changed.append(write(out / f"{name}.py", numpy_module.numpy_module(scene, PRODUCER)))
        if name in C_SCENES:  # the optional compiled backend (sonine_gen.runtime.compiled), same plan
            changed.append(write(out / f"{name}.c", c_module.c_source(scene, PRODUCER)))
        head = numpy_module.HEADER.format(producer=PRODUCER, scene=name, sympy_version=sympy.__version__)
        tex = latex_sheet.tex_comment(head) + sh.section(scene, title)
        changed.append(write(out / f"{name}.tex", tex))
    sonine, host = sonine_tables.tables(3), host_sonine.tables(3)
    changed.append(write(out / "sonine_tables_d3.py",
                         table_module.table_module("sonine_tables_d3", sonine_tables.DOC, sonine, PRODUCER)))
    changed.append(write(out / "host_tables_d3.py",
                         table_module.table_module("host_tables_d3", host_sonine.DOC, host, PRODUCER)))
    changed.extend(_orders(out, orders, sonine, host))
    name = "nongaussian_orders_tables_d3"
    doc, N = nongaussian_orders.__doc__, tracer_orders.N_ORDERS
    changed.append(write(out / f"{name}.py", orders_module.tables_module(name, doc, nongaussian.result(), N, PRODUCER)))
    pool.shutdown()
    head = numpy_module.HEADER.format(producer=PRODUCER, scene="all scenes", sympy_version=sympy.__version__)
    changed.append(write(out / "formulas.tex", latex_sheet.document(sh, [j[0] for j in scenes.SCENES], head)))
    print(f"{out}: {sum(changed)} file(s) rewritten, {len(changed) - sum(changed)} unchanged")
    if args.record:
        args.record.write_text(json.dumps({"hashseed": os.environ["PYTHONHASHSEED"], "inputs": inputs_digest(),
                                           "outputs": outputs_digest(out)}))
    return 0


def _orders(out: Path, pending, sonine: dict, host: dict) -> list[bool]:
    """The N-th Sonine modules (issue 16): kernel, exact moment tables (``pending``: their
    computation in a second process, started with the scenes), three scenes, and the C
    versions of the D0*-only scene and of the full (and Lambda-only) one, which also needs the
    Fokker-Planck and Gram tables ``sonine`` and the host's ``host``."""
    import time

    N = tracer_orders.N_ORDERS
    t = time.perf_counter()
    print(f"order-{N} moment tables (exact integrations, second process) ...", flush=True)
    tab = pending.result()
    print(f"order-{N} moment tables: done, waited {time.perf_counter() - t:.0f} s", flush=True)
    name = "tracer_orders_tables_d3"
    changed = [write(out / "_orders.py", orders_module.kernel_module(PRODUCER)),
               write(out / f"{name}.py", orders_module.tables_module(name, tracer_orders.__doc__, tab, N, PRODUCER))]
    drift, diffusion = sonine_tables.fokker_planck_unit(N, 3)
    c_src = orders_c.d0_c_source(tab["J"], N, drift, diffusion, PRODUCER)  # the compiled D0*-only scene
    changed.append(write(out / f"{orders_c.SCENE}.c", c_src))
    c_src = orders_full_c.full_c_source(tab, N, sonine, host, PRODUCER)  # the compiled full / Lambda-only scene
    changed.append(write(out / f"{orders_full_c.SCENE}.c", c_src))
    return changed + [write(out / f"{s}.py", orders_module.scene_module(s, N, PRODUCER)) for s in orders_module.SCENES]


if __name__ == "__main__":
    raise SystemExit(main())
