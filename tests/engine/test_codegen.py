"""Generated code: importable without SymPy, deterministic, with a provenance header."""

import ast
import filecmp
import json
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
GEN = ROOT / "generated"
MODULES = ["tracer_d3.py", "tracer_dry_d3.py", "segregation_d3.py", "tracer_dilute_d3.py", "tracer_d2.py", "limits_dilute_elastic_d3.py",
           "limits_dilute_equivalent_d3.py", "limits_elastic_bath_free_d3.py", "limits_elastic_d3.py",
           "limits_equivalent_d3.py", "limits_mass_ratio_d3.py", "limits_weakly_inelastic_d3.py"]


@pytest.mark.parametrize("name", MODULES + ["_runtime.py"])
def test_imports_only_numpy(name):
    """numpy, and the shared generated runtime (which imports numpy only)."""
    tree = ast.parse((GEN / name).read_text())
    imported = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            imported |= {a.name.split(".")[0] for a in node.names}
        elif isinstance(node, ast.ImportFrom):
            imported.add("." * node.level + (node.module or "").split(".")[0])
    assert imported == ({"numpy"} if name == "_runtime.py" else {"numpy", "._runtime"})


def test_runs_with_sympy_and_mpmath_unavailable():
    code = (
        "import sys; sys.modules['sympy'] = None; sys.modules['mpmath'] = None\n"
        "from sonine_gen.generated import tracer_d3, tracer_dilute_d3, tracer_d2\n"
        "import sonine_gen\n"
        "r = sonine_gen.evaluate(mu=4, omega=2, alpha=0.8, alpha0=0.8, phi=0.1, tex=0.1)\n"
        "assert 0 < r['D0_2'] < 1\n"
        "print('ok')\n"
    )
    res = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert res.returncode == 0, res.stderr
    assert res.stdout.strip() == "ok"


@pytest.mark.parametrize("name", MODULES + [m.replace(".py", ".tex") for m in MODULES])
def test_header_names_the_producer(name):
    head = (GEN / name).read_text().splitlines()[:5]
    assert any("GENERATED FILE - DO NOT EDIT" in line for line in head)
    assert any("sonine_gen.build" in line and "SymPy" in line for line in head)


def test_regeneration_is_deterministic_and_matches_committed(tmp_path):
    """A build with hash seed 1 (set explicitly, so the build keeps it) equals the committed
    files, which `make` writes with seed 0: two seeds, one output.  `make test` does exactly
    this build before the suite (check-generated: seed 1, then git diff) and records it; when
    that record is for these sources and these generated files, the build is not repeated."""
    from sonine_gen import build

    record = ROOT / ".venv" / "generated-check.json"
    if record.exists():
        rec = json.loads(record.read_text())
        if rec["inputs"] == build.inputs_digest() and rec["outputs"] == build.outputs_digest(GEN):
            assert rec["hashseed"] not in ("0", "random")
            return
    out = tmp_path / "seed1"
    res = subprocess.run([sys.executable, "-m", "sonine_gen.build", "--out", str(out)], capture_output=True,
                         text=True, env={"PATH": "/usr/bin:/bin", "PYTHONHASHSEED": "1"})
    assert res.returncode == 0, res.stderr
    names = sorted(p.name for p in out.iterdir())
    assert names == sorted(p.name for p in GEN.iterdir() if p.suffix in (".py", ".tex", ".c"))
    match, mismatch, errors = filecmp.cmpfiles(out, GEN, names, shallow=False)
    assert not mismatch and not errors, f"generated/ is stale: {mismatch}"