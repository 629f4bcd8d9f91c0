"""Command line: ``sonine-gen eval`` (also ``python -m sonine_gen eval``).

Prints the outputs of the general scene (or, with ``--lam``, of the dilute scene) at one
parameter point as a table, or as one JSON object with ``--json``.  Defaults are the
system of the paper's Figs. 1-4 (mu = 4, omega = 2, phi = 0.1, T_ex* = 0.1) at
alpha = alpha0 = 0.8.
"""

from __future__ import annotations

import argparse
import json
import sys

DEFAULTS = {"mu": 4.0, "omega": 2.0, "alpha": 0.8, "alpha0": 0.8, "phi": 0.1, "tex": 0.1}

DESCRIPTIONS = {
    "theta": "T/T_ex (2.18)",
    "tau0": "T0/T (2.29)",
    "gamma": "gamma* = lambda theta^-1/2",
    "gamma0": "gamma0* = lambda0 theta^-1/2",
    "zeta": "zeta* (2.17)",
    "zeta0": "zeta0* (2.27)",
    **{f"nu{i}": f"nu{i}* (c{i})" for i in range(1, 7)},
    "D0_1": "D0* tracer diffusion, 1st Sonine",
    "D0_2": "D0* tracer diffusion, 2nd Sonine",
    "D_1": "D* mutual diffusion, 1st Sonine",
    "D_2": "D* mutual diffusion, 2nd Sonine",
    "DT_1": "D^T* thermal diffusion, 1st Sonine",
    "DT_2": "D^T* thermal diffusion, 2nd Sonine",
    "DU_1": "D_U* velocity diffusion, 1st Sonine",
    "DU_2": "D_U* velocity diffusion, 2nd Sonine",
    "relax_ratio": "C/A, relaxation rates tau0/theta (pole of D^T*, D*, Lambda at 1)",
    "Lambda_1": "Lambda segregation factor (8.3) at g* = 0, 1st Sonine",
    "Lambda_2": "Lambda segregation factor (8.3) at g* = 0, 2nd Sonine",
    "Lambda_g_1": "dLambda/dg* (8.3), 1st Sonine",
    "Lambda_g_2": "dLambda/dg* (8.3), 2nd Sonine",
}


def _parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="sonine-gen", description=__doc__.split("\n\n")[0])
    sub = p.add_subparsers(dest="command", required=True)
    e = sub.add_parser("eval", help="evaluate all coefficients at one parameter point")
    for k, v in DEFAULTS.items():
        e.add_argument(f"--{k}", type=float, default=v, help=f"(default {v})")
    e.add_argument("--lam", type=float, default=None,
                   help="use the dilute scene (phi -> 0 at fixed lambda of 2.20); --phi, --tex are ignored")
    e.add_argument("--order", type=int, default=2,
                   help="Sonine order N (default 2); N > 2 adds D0_3..D0_N, DU_3..DU_N (general scene)")
    e.add_argument("--json", action="store_true", help="print one JSON object")
    return p


def main(argv: list[str] | None = None) -> int:
    args = _parser().parse_args(argv)
    import sonine_gen

    try:
        if args.lam is not None:
            params = {k: getattr(args, k) for k in ("mu", "omega", "alpha", "alpha0")} | {"lam": args.lam}
            out = sonine_gen.evaluate_dilute(**params)
            scene = "tracer_dilute_d3"
        else:
            params = {k: getattr(args, k) for k in DEFAULTS}
            out = sonine_gen.evaluate(**params, order=args.order)
            scene = "tracer_d3"
    except ValueError as exc:
        print(f"sonine-gen: error: {exc}", file=sys.stderr)
        return 2
    values = {k: float(v) for k, v in out.items()}
    if "relax_ratio" in out:
        from .resonance import warnings

        for msg in warnings(out):
            print(f"sonine-gen: warning: {msg}", file=sys.stderr)
    if args.json:
        print(json.dumps(values))
        return 0
    print(f"scene {scene}: " + ", ".join(f"{k}={v:g}" for k, v in params.items()))
    width = max(map(len, values))
    for k, v in values.items():
        desc = DESCRIPTIONS.get(k) or (f"{k[:2]}* Sonine order {k.split('_')[1]}" if "_" in k else "")
        print(f"  {k:<{width}}  {v: .15e}  {desc}")
    return 0
