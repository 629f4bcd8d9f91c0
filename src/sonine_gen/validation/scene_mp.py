"""Evaluate a scene's symbolic steps directly at high precision (mpmath), step by step.

Independent of the code generator, the CSE and the float64 Newton solver: each Def is
evaluated from its SymPy expression, each Root with ``mpmath.findroot`` started at the
scene's own start point.  Used to check the generated modules of scenes that have no
separate physics reference (d = 2), and to evaluate the paper's closed forms at the
scene's own intermediate values (``make limits``).
"""

import mpmath as mp
import sympy as sp

from sonine_gen.engine.scene import Def


def evaluate_scene(scene, values: dict, dps: int = 40, *, intermediates: bool = False) -> dict:
    """Outputs (and, with ``intermediates``, every step by name) at ``values`` (input name ->
    number) as mpmath numbers."""
    scene = scene.pruned()
    with mp.workdps(dps):
        env = {p.symbol: mp.mpf(values[p.symbol.name]) for p in scene.inputs}
        for s in scene.steps:
            if isinstance(s, Def):
                env[s.name] = sp.lambdify(list(env), s.expr, modules="mpmath")(*env.values())
            else:
                args = list(env)
                f = sp.lambdify(args + [s.name], s.residual, modules="mpmath")
                x0 = sp.lambdify(args, s.start, modules="mpmath")(*env.values())
                vals = list(env.values())
                if f(*vals, x0) == 0:
                    env[s.name] = x0
                else:
                    env[s.name] = mp.findroot(lambda t: f(*vals, t), x0)
        out = {}
        for k, e in scene.outputs.items():
            out[k] = sp.lambdify(list(env), e, modules="mpmath")(*env.values())
        if intermediates:
            out = {s.name: v for s, v in env.items()} | out
        return out
