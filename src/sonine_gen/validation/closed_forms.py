"""The paper's closed forms, read from its LaTeX (:mod:`sonine_gen.validation.paper`), checked
against a scene (``make limits``, reports/limits_table.py, which holds the list of claims and
errata and passes the scenes of ``derivations.model``).

* **numeric**: a parsed form evaluated at a scene's own intermediate values (gamma*, gamma0*,
  nu1*, theta, tau0, Delta_theta0, ...) at random rational parameter points, 40 digits, must
  agree with the scene's output to :data:`TOL`;
* **symbolic**: the parsed form, with the paper's symbols replaced by a limit scene's
  quantities (every definition inlined down to inputs and roots), minus the scene's output,
  reduced modulo the steady-state equations, must simplify to exactly 0;
* **criteria** (8.5-8.7): a criterion ``a = b`` evaluated at 40-digit zeros of the scene's
  output along mu;
* **prose**: the chained equalities of a passage's inline math evaluated at a scene's values.

Status: PASS (the printed form agrees), ERRATUM Ek (the printed form fails and the
correction, a patch of the LaTeX source, agrees), FAIL (neither).
"""

from __future__ import annotations

import random
import zlib

import mpmath as mp
import sympy as sp

from sonine_gen.validation import paper
from sonine_gen.validation.scene_mp import evaluate_scene

N_POINTS = 20
TOL = mp.mpf("1e-25")


def mpf(q) -> mp.mpf:
    """A rational parameter value as an mpmath number at the working precision."""
    q = sp.Rational(q)
    return mp.mpf(q.p) / q.q


def rational(rng, lo, hi, den=1000):
    """A random rational in [lo, hi] with denominator ``den``."""
    return sp.Rational(rng.randint(int(lo * den), int(hi * den)), den)


def named(env: dict) -> dict:
    """An ``evaluate_scene(..., intermediates=True)`` result keyed by names only."""
    return {(k.name if isinstance(k, sp.Symbol) else k): v for k, v in env.items()}


def scene_values(scene, point: dict) -> dict:
    """Every step and output of ``scene`` by name at the rational ``point``, 40 digits."""
    return named(evaluate_scene(scene, {k: mpf(v) for k, v in point.items()}, intermediates=True))


# ------------------------------------------------------------------ numeric comparison
def sample_values(scene, sampler, seed, n_points: int = N_POINTS) -> list[dict]:
    rng = random.Random(seed)
    return [scene_values(scene, sampler(rng)) for _ in range(n_points)]


def worst_error(rhs, key, points):
    """Largest relative difference of ``rhs`` (paper symbols) from the output ``key`` at ``points``."""
    syms = sorted(rhs.free_symbols, key=str)
    unknown = [s.name for s in syms if s.name not in paper.NAMES]
    if unknown:
        raise ValueError(f"unmapped symbols {unknown}")
    f = sp.lambdify(syms, rhs, modules="mpmath")
    worst = mp.mpf(0)
    for v in points:
        got = f(*(v[paper.NAMES[s.name]] for s in syms))
        worst = max(worst, abs(got - v[key]) / max(abs(v[key]), mp.mpf("1e-300")))
    return worst


# ------------------------------------------------------------------ symbolic comparison
def paper_values(scene) -> dict[str, sp.Expr]:
    """The paper's symbols (names of ``paper.NAMES``) as expressions of the scene's inputs
    and roots; quantities the limit fixed (mu = 1, tau0 = 1, ...) from the scene's inputs."""
    names = {}
    for k, meaning in paper.NAMES.items():
        if meaning in scene.outputs:
            names[k] = scene.inline(scene.outputs[meaning])
            continue
        try:
            names[k] = scene.inline(scene.step(meaning).name)
            continue
        except KeyError:
            pass
        for p in scene.inputs:
            if p.symbol.name == meaning:
                names[k] = p.symbol
    return names


def symbolic_difference(scene, expr: sp.Expr, key: str | None, fixed: dict | None = None) -> sp.Expr:
    """``expr`` (paper symbols) minus the scene's output ``key`` (or minus 0), reduced modulo
    the steady-state equations the paper uses to eliminate theta, then simplified."""
    vals = paper_values(scene) | (fixed or {})
    missing = [s.name for s in expr.free_symbols if s.name not in vals]
    if missing:
        raise ValueError(f"{scene.name}: no value for paper symbols {missing}")
    e = expr.xreplace({s: vals[s.name] for s in expr.free_symbols})
    ref = scene.inline(scene.outputs[key]) if key else 0
    diff = sp.cancel(sp.together(e - ref))
    for r in scene.roots():
        num = sp.expand(sp.numer(diff))
        eq = sp.expand(sp.numer(sp.together(scene.inline(r.residual))))
        if num.has(r.name) and num.is_polynomial(r.name) and eq.is_polynomial(r.name):
            diff = sp.rem(num, eq, r.name)
    return sp.simplify(diff)


def fixed_by_limit(scene):
    """Paper symbols a limit scene has fixed to numbers or to other inputs."""
    names = {p.symbol.name for p in scene.inputs}
    out = {}
    if "mu" not in names:  # mechanically equivalent
        a = next(p.symbol for p in scene.inputs if p.symbol.name == "alpha")
        out = {"mu": 1, "omega": 1, "alpha_o": a, "tau_o": 1, "M": sp.Rational(1, 2), "M_o": sp.Rational(1, 2)}
    return out


def proves(scene, label, key, patch=None) -> bool:
    """The right-hand side of ``label`` (patched) equals the output ``key`` of ``scene`` exactly."""
    rhs = paper.parse(label, patch=patch)[1]
    return symbolic_difference(scene, rhs, key, fixed_by_limit(scene)) == 0


def check_closed_form(label, key, sampler, erratum, scene, proof_scene, cache):
    """(status, error of the printed form, error of the corrected form or None): ``label``
    against the output ``key`` of ``scene`` at the points of ``sampler`` (cached per sampler
    in ``cache``), then proved on ``proof_scene`` (a scene constructor, called per proof)."""
    with mp.workdps(40):
        if sampler not in cache:
            cache[sampler] = sample_values(scene, sampler, seed=seed_of(sampler.__name__))
        pts = cache[sampler]
        printed = worst_error(paper.parse(label)[1], key, pts)
        if printed <= TOL:
            return ("PASS" if proves(proof_scene(), label, key) else "FAIL"), printed, None
        if erratum:  # the printed form is numerically wrong: no symbolic proof needed for that
            corrected = worst_error(paper.parse(label, patch=erratum[1])[1], key, pts)
            if corrected <= TOL and proves(proof_scene(), label, key, patch=erratum[1]):
                return f"ERRATUM {erratum[0]}", printed, corrected
            return "FAIL", printed, corrected
        return "FAIL", printed, None


def seed_of(name: str) -> int:
    """The seed of a check's random points, from its name (reproducible across runs)."""
    return zlib.crc32(name.encode())


# ------------------------------------------------------------------ criteria at zeros
def parsed_forms(label, patches):
    """(symbols, lhs, rhs as mpmath functions) of ``label`` for each patch (None: as printed)."""
    forms = []
    for patch in patches:
        lhs, rhs = paper.parse(label, patch=patch)
        syms = sorted((lhs - rhs).free_symbols, key=str)
        forms.append((syms, sp.lambdify(syms, lhs, modules="mpmath"), sp.lambdify(syms, rhs, modules="mpmath")))
    return forms


def bracket_zero(evaluate, key, grid, params):
    """The first grid interval of mu holding a zero (not a pole) of output ``key`` of the
    float64 ``evaluate`` at the other parameters ``params``, or None; and the float64
    function of mu."""
    from sonine_gen.runtime.resonance import denominators, sign_changes

    out = evaluate(mu=grid, **params)
    dens = denominators(out, order=int(key.rsplit("_", 1)[1]))  # Lambda_1, Lambda_g_1: first Sonine
    zeros = [(lo, hi) for kind, lo, hi in sign_changes(grid, out[key], dens) if kind == "zero"]
    return (zeros[0] if zeros else None), (lambda m: float(evaluate(mu=m, **params)[key]))


def check_criterion(label, key, sampler, scene, evaluate, n_roots: int, patches=(None,), tries: int = 200):
    """Worst relative residual |a - b|/(|a| + |b|) of the paper's criterion ``a = b`` (each of
    ``patches``) at ``n_roots`` zeros of the output ``key`` along mu.  Zeros are bracketed on a
    grid with the float64 ``evaluate`` of ``scene`` (:func:`bracket_zero`), then polished at
    40 digits with the scene's own steps.  Returns (worst per patch, zeros found)."""
    import numpy as np

    forms = parsed_forms(label, patches)
    worst = [mp.mpf(0)] * len(forms)
    rng = random.Random(seed_of(label))
    found, n = 0, 0
    grid = np.geomspace(0.05, 20, 200)
    while found < n_roots and n < tries:
        n += 1
        p = {k: v for k, v in sampler(rng).items() if k != "mu"}
        bracket, f = bracket_zero(evaluate, key, grid, {k: float(v) for k, v in p.items()})
        if bracket is None:
            continue
        lo, hi = bracket
        base = {k: mpf(v) for k, v in p.items()}  # at the working precision outside the 40 digits

        def env(m):
            return named(evaluate_scene(scene, base | {"mu": m}, intermediates=True))

        with mp.workdps(40):
            root = mp.findroot(lambda m: env(m)[key], (mp.mpf(lo), mp.mpf(hi)), solver="illinois", verify=False)
            v = env(root) | {"mu": root}
            if not abs(v[key]) < mp.mpf("1e-25") * (1 + max(abs(f(lo)), abs(f(hi)))):
                continue  # polished onto a pole, not a zero
            for i, (syms, fa, fb) in enumerate(forms):
                args = [v[paper.NAMES.get(s.name, s.name)] for s in syms]
                a, b = fa(*args), fb(*args)
                worst[i] = max(worst[i], abs(a - b) / (abs(a) + abs(b)))
        found += 1
    return worst, found


def criterion_status(label, key, sampler, erratum, scene, evaluate, n_roots: int):
    """(status, worst residuals (printed, corrected), zeros found) of a criterion."""
    errs, found = check_criterion(label, key, sampler, scene, evaluate, n_roots,
                                  patches=(None, erratum[1]) if erratum else (None,))
    if found < n_roots:
        return "FAIL", errs, found
    if errs[0] <= TOL:
        return "PASS", errs, found
    if erratum and errs[1] <= TOL:
        return f"ERRATUM {erratum[0]}", errs, found
    return "FAIL", errs, found


# ------------------------------------------------------------------ prose statements
def statement_claims(start, end):
    """The claims of a prose passage: chained equalities whose members mention a transport
    coefficient or tau0 (the others -- m0 = m, ... -- are the passage's hypotheses)."""
    out = []
    for tex in paper.inline_statements(start, end):
        parts = paper.parse_text(tex)
        if any(s.name.startswith(("D_", "tau_o")) for p in parts for s in p.free_symbols):
            out.append((tex, parts))
    return out


def check_statement(start, end, scene, seed, n_points: int = N_POINTS, claims=None):
    """[(LaTeX, worst error)] for the claims of one prose passage, each link of a chained
    equality evaluated at the finite-density limit scene's own values, 40 digits, at
    ``n_points`` random rational points (symbolic simplification of the fully inlined
    finite-density expressions takes longer than ten minutes).  Errors are relative to D0*[1]
    (the claims include exact zeros)."""
    rng = random.Random(seed)
    fixed = fixed_by_limit(scene)
    claims = claims or statement_claims(start, end)
    worst = [mp.mpf(0)] * len(claims)
    with mp.workdps(40):
        for _ in range(n_points):
            p = {"alpha": rational(rng, 0.3, 1), "phi": rational(rng, 0.01, 0.5), "tex": rational(rng, 0.01, 10)}
            env = scene_values(scene, p)
            vals = {k: env[m] for k, m in paper.NAMES.items() if m in env}
            vals |= {k: mpf(v) if sp.sympify(v).is_number else env[str(v)] for k, v in fixed.items()}
            for i, (tex, parts) in enumerate(claims):
                for a, b in zip(parts, parts[1:]):
                    d = a - b
                    syms = sorted(d.free_symbols, key=str)
                    val = sp.lambdify(syms, d, modules="mpmath")(*(vals[s.name] for s in syms))
                    worst[i] = max(worst[i], abs(val) / abs(env["D0_1"]))
    return [(tex, w) for (tex, _), w in zip(claims, worst)]
