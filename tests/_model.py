"""Access to the symbolic model (derivations/model.py, scenes in derivations/scenes.py) from the tests."""

from functools import lru_cache
from pathlib import Path

import sympy as sp

from derivations import closures, model

ROOT = Path(__file__).resolve().parents[1]  # tests/ lies at the top of the checkout


@lru_cache(maxsize=None)
def general():
    return model.build(closures.general_closure())


def numeric_chain(ns, values: dict, targets) -> dict:
    """Evaluate the model's definitions in order from the given base ``values`` (symbol name
    -> number); names present in ``values`` override the model's definition."""
    known = {}
    env = {sp.Symbol(k, positive=True): v for k, v in values.items()}
    env |= {sp.Symbol(k, real=True): v for k, v in values.items()}
    for s in ns.steps:
        n = s.name.name
        if n in values:
            known[n] = values[n]
            continue
        if not hasattr(s, "expr"):
            continue
        free = s.expr.free_symbols
        if all(f in env for f in free):
            v = float(s.expr.xreplace(env).evalf(30))
            known[n] = v
            env[s.name] = v
    return {t: known[t] for t in targets}
