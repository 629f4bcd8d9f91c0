"""The runtime's contract (docs/architecture.md): evaluation at every order, segregation,
validity, sweeps and the compiled loader import neither SymPy nor mpmath, and never the
validation package.  Checked in a fresh interpreter, so that nothing imported by other tests
can hide a violation."""

import json
import subprocess
import sys

import pytest


USE = {
    "evaluate order 2": "sonine_gen.evaluate(mu=4, omega=2, alpha=0.8, alpha0=0.8, phi=0.1, tex=0.1)",
    "evaluate order 4": "sonine_gen.evaluate(mu=4, omega=2, alpha=0.8, alpha0=0.8, phi=0.1, tex=0.1, order=4)",
    "Sonine state at order 6": "sonine_gen.evaluate(mu=4, omega=2, alpha=0.8, alpha0=0.8, phi=0.1, tex=0.1, order=6,"
                               " reference_state='sonine')",
    "dilute, disks, dry": "(sonine_gen.evaluate_dilute(mu=4, omega=2, alpha=0.8, alpha0=0.8, lam=1.0),"
                          " sonine_gen.evaluate_disks(mu=4, omega=2, alpha=0.8, alpha0=0.8, phi=0.1, lam=1, lam0=1),"
                          " sonine_gen.evaluate_dry(mu=4, omega=2, alpha=0.8, alpha0=0.8, phi=0.1))",
    "segregation and validity": "(sonine_gen.segregation(mu=8, omega=2, alpha=0.8, alpha0=0.8, phi=0.1, tex=0.1, g=-1),"
                                " sonine_gen.validity(sonine_gen.evaluate(mu=8, omega=2, alpha=0.8, alpha0=0.8,"
                                " phi=0.1, tex=0.1)))",
    "marginal curve": "sonine_gen.marginal_curve([0.5, 1.0, 2.0], alpha=1, alpha0=1, phi=0.2, tex=0.1, g=0)",
    "host at order 6": "(sonine_gen.host(0.8, 0.2, 1.0, order=6), sonine_gen.host_dilute(0.8, 1.0, order=6))",
    "sweep": "__import__('sonine_gen.runtime.sweep').runtime.sweep.sweep(chunks=2, progress=False, mu=[1.0, 2.0],"
             " omega=2.0, alpha=0.9, alpha0=0.9, phi=0.1, tex=1.0)",
    "compiled loader": "__import__('sonine_gen.runtime.compiled').runtime.compiled.load('segregation_d3')",
    "physical units": "sonine_gen.physical(1e-4, 2500, 2e-4, 2500, 0.3, 1.8e-5, 1e-11, 0.9, 0.9)",
}


def _imported_after(code: str) -> list[str]:
    prog = (f"import sys, json, sonine_gen\n_ = {code}\n"
            f"print(json.dumps(sorted(m for m in sys.modules if m.split('.')[0] in {{'sympy', 'mpmath', 'derivations'}}"
            f" or m.startswith(('sonine_gen.validation', 'sonine_gen.engine')))))")
    res = subprocess.run([sys.executable, "-c", prog], capture_output=True, text=True)
    assert res.returncode == 0, res.stderr
    return json.loads(res.stdout.strip().splitlines()[-1])


@pytest.mark.parametrize("use", USE)
def test_runtime_imports_no_engine_or_validation(use, tmp_path, monkeypatch):
    monkeypatch.setenv("SONINE_GEN_CACHE", str(tmp_path))  # the compiled loader builds into it
    assert _imported_after(USE[use]) == []


def test_the_check_sees_a_violation():
    """The probe itself works: importing the reference is reported."""
    got = _imported_after("__import__('sonine_gen.validation.reference')")
    assert "mpmath" in got and "sonine_gen.validation.reference" in got
