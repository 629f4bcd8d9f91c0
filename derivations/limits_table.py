"""`make limits`: the paper's limiting closed forms, read from its LaTeX, against the model.

Each labelled equation is extracted and parsed by ``sonine_gen.paper`` (no hand
transcription) and evaluated at the dilute scene's own intermediate values (gamma*,
gamma0*, nu1*, theta, tau0, Delta_theta0, ...) at 20 random rational parameter points, 40
digits; the scene's output must agree to 1e-25.  Status: PASS (the printed form agrees),
ERRATUM Ek (the printed form fails and the correction of docs/errata.md, stated as a patch
of the LaTeX source, agrees), FAIL (neither: exit status 1).
"""

from __future__ import annotations

import random
import sys
import zlib
from pathlib import Path

import mpmath as mp
import sympy as sp

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))

import model  # noqa: E402
from sonine_gen import paper  # noqa: E402
from sonine_gen.scene_mp import evaluate_scene  # noqa: E402

N_POINTS = 20
TOL = mp.mpf("1e-25")


def _q(rng, lo, hi, den=1000):
    return sp.Rational(rng.randint(int(lo * den), int(hi * den)), den)


def general_dilute(rng):
    return dict(mu=_q(rng, 0.05, 20), omega=_q(rng, 0.2, 5), alpha=_q(rng, 0.3, 1), alpha0=_q(rng, 0.3, 1),
                lam=_q(rng, 0.01, 20))


def equivalent_dilute(rng):
    a = _q(rng, 0.3, 1)
    return dict(mu=1, omega=1, alpha=a, alpha0=a, lam=_q(rng, 0.01, 20))


def elastic_dilute(rng):
    return dict(mu=_q(rng, 0.05, 20), omega=_q(rng, 0.2, 5), alpha=1, alpha0=1, lam=_q(rng, 0.01, 20))


#: label, output key, sampler, known erratum (id, (printed LaTeX, corrected LaTeX)) or None
CASES = [
    ("4.14.0", "DT_1", general_dilute, None),
    ("4.14.1", "D0_1", general_dilute, None),
    ("4.14.2", "D_1", general_dilute,
     ("E8", (r"\frac{\zeta^* D^{T^*}[1]-m_0/m}", r"\frac{\zeta^* D^{T^*}[1]+\phi\Delta_{\phi,0}-m_0/m}"))),
    ("4.16", "D0_2", equivalent_dilute, None),
    ("4.17", "D0_1", equivalent_dilute, None),
    ("4.18", "D0_2", elastic_dilute, ("E4", (r"\frac{3}{2}\mu", r"\frac{3}{2\sqrt{\pi}}\mu"))),
    ("4.19", "D0_1", elastic_dilute, None),
]


def _values(scene, sampler, seed):
    rng = random.Random(seed)
    out = []
    for _ in range(N_POINTS):
        p = sampler(rng)
        env = evaluate_scene(scene, {k: mp.mpf(sp.Rational(v).p) / sp.Rational(v).q for k, v in p.items()},
                             intermediates=True)
        out.append({(k.name if isinstance(k, sp.Symbol) else k): v for k, v in env.items()})
    return out


def _worst(rhs, key, points):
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


def check(label, key, sampler, erratum, scene, cache):
    with mp.workdps(40):
        if sampler not in cache:
            cache[sampler] = _values(scene, sampler, seed=zlib.crc32(sampler.__name__.encode()))
        pts = cache[sampler]
        printed = _worst(paper.parse(label)[1], key, pts)
        if printed <= TOL:
            return "PASS", printed, None
        if erratum:
            corrected = _worst(paper.parse(label, patch=erratum[1])[1], key, pts)
            if corrected <= TOL:
                return f"ERRATUM {erratum[0]}", printed, corrected
            return "FAIL", printed, corrected
        return "FAIL", printed, None


def main() -> int:
    scene = model.dilute_scene()
    cache: dict = {}
    print(f"{'label':<8} {'limit':<34} {'method':<28} {'status':<11} printed-form error")
    bad = 0
    for label, key, sampler, erratum in CASES:
        status, err, corr = check(label, key, sampler, erratum, scene, cache)
        bad += status == "FAIL"
        extra = f" (corrected: {mp.nstr(corr, 2)})" if corr is not None else ""
        print(f"{label:<8} {sampler.__name__ + ' -> ' + key:<34} {'40 digits, 20 rational pts':<28} {status:<11} "
              f"{mp.nstr(err, 2)}{extra}")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
