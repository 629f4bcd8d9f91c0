"""`make limits`: the paper's limiting closed forms, read from its LaTeX, against the model.

Each labelled equation is extracted and parsed by ``sonine_gen.validation.paper`` (no hand
transcription) and checked by ``sonine_gen.validation.closed_forms`` two ways:

* **numeric**: evaluated at the dilute scene's own intermediate values (gamma*, gamma0*,
  nu1*, theta, tau0, Delta_theta0, ...) at 20 random rational parameter points, 40 digits;
  the scene's output must agree to 1e-25;
* **symbolic**: the parsed form, with the paper's symbols replaced by the limit scene's
  quantities (every definition inlined down to inputs and roots), minus the scene's output
  is reduced modulo the steady-state equations and must simplify to exactly 0.

The statements the paper makes in prose (the mechanically equivalent limit before 4.15 and
in Sec. VIII A) are read from the inline math of those passages and proved symbolically on
the finite-density equivalent scene.  Status: PASS (the printed form agrees), ERRATUM Ek
(the printed form fails and the correction of docs/errata.md, stated as a patch of the LaTeX
source, agrees), FAIL (neither: exit status 1).
"""

from __future__ import annotations

import sys

import mpmath as mp

import sonine_gen
from derivations import scenes
from sonine_gen.validation import closed_forms as CF

N_POINTS = CF.N_POINTS
TOL = CF.TOL
_q = CF.rational  # a random rational parameter in [lo, hi]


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
#: the scene each sampler's limit is proved on symbolically
SYMBOLIC_SCENE = {"general_dilute": "dilute_scene", "equivalent_dilute": "dilute_equivalent_scene",
                  "elastic_dilute": "dilute_elastic_scene"}
#: prose statements: (id, start marker, end marker, scene) -- the claims about D's and tau0
STATEMENTS = [
    ("4.15 (text)", "In the limiting case of mechanically equivalent particles", r"\label{4.15}", "equivalent_scene"),
    ("VIII A (text)", r"\subsection{Mechanically equivalent particles}", r"\subsection{Low density limit}",
     "equivalent_scene"),
]


#: segregation criteria of Sec. VIII A: (label, the output whose zero they state, sampler of
#: the other parameters, erratum).  8.5: Lambda = 0 at g* = 0; 8.6: the same, elastic; 8.7:
#: |g*| -> oo, where Lambda = 0 means D0* + D* = 0, i.e. Lambda_g = 0.  E9 (docs/errata.md):
#: all three follow from the printed 4.14.2 (E8 drops phi Delta_phi0); 8.6 also drops the
#: (1 - mu) of 8.5's right-hand side, 8.7 the sign of zeta* D^T* (D0* + D* = 0 gives
#: tau0 - mu = -zeta* D^T*[1]).
CRITERIA = [
    ("8.5", "Lambda_1", general_dilute,
     ("E9", (r"\left(\tau_0-\mu\right)\left(\nu_1^*-2", r"\left(\tau_0+\phi\Delta_{\phi,0}-\mu\right)\left(\nu_1^*-2"))),
    ("8.6", "Lambda_1", elastic_dilute,
     ("E9", (r"\left(1-\mu\right)\left(\nu_1^*-2\gamma^*+\gamma_0^*\right)" + "\n" + r"=\left(\nu_1^*+\gamma_0^*\right)\Delta_{\theta,0}",
             r"\left(1+\phi\Delta_{\phi,0}-\mu\right)\left(\nu_1^*-2\gamma^*+\gamma_0^*\right)"
             r"=\left(\nu_1^*+\gamma_0^*\right)\left(1-\mu+\Delta_{\theta,0}\right)"))),
    ("8.7", "Lambda_g_1", general_dilute,
     ("E9", (r"\tau_0-\mu=\frac{", r"\tau_0+\phi\Delta_{\phi,0}-\mu=-\frac{"))),
]
N_ROOTS = 3




def check(label, key, sampler, erratum, scene, cache):
    """(status, printed-form error, corrected-form error) of one closed form of CASES."""
    proof_scene = getattr(scenes, SYMBOLIC_SCENE[sampler.__name__])
    return CF.check_closed_form(label, key, sampler, erratum, scene, proof_scene, cache)


def criterion_status(label, key, sampler, erratum, n_roots: int = N_ROOTS):
    """(status, worst residuals, zeros found) of one criterion of CRITERIA, on the dilute scene."""
    return CF.criterion_status(label, key, sampler, erratum, scenes.dilute_scene(), sonine_gen.evaluate_dilute, n_roots)


def check_statement(start, end, scene_name, n_points: int = N_POINTS, claims=None):
    """[(LaTeX, worst error)] of the claims of one passage of STATEMENTS on ``scene_name``."""
    return CF.check_statement(start, end, getattr(scenes, scene_name)(), CF.seed_of(scene_name), n_points, claims)


def main() -> int:
    scene = scenes.dilute_scene()
    cache: dict = {}
    method = "40 digits x 20 pts + simplify"
    print(f"{'label':<14} {'limit':<34} {'method':<30} {'status':<11} printed-form error")
    bad = 0
    for label, key, sampler, erratum in CASES:
        status, err, corr = check(label, key, sampler, erratum, scene, cache)
        bad += status == "FAIL"
        extra = f" (corrected: {mp.nstr(corr, 2)})" if corr is not None else ""
        print(f"{label:<14} {sampler.__name__ + ' -> ' + key:<34} {method:<30} {status:<11} "
              f"{mp.nstr(err, 2)}{extra}")
    for label, key, sampler, erratum in CRITERIA:
        status, errs, found = criterion_status(label, key, sampler, erratum)
        bad += status == "FAIL"
        extra = f" (corrected: {mp.nstr(errs[1], 2)})" if len(errs) > 1 else ""
        print(f"{label:<14} {sampler.__name__ + ': ' + key + ' = 0':<34} {f'{found} zeros in mu, 40 digits':<30} "
              f"{status:<11} {mp.nstr(errs[0], 2)}{extra}")
    for sid, start, end, scene_name in STATEMENTS:
        for tex, err in check_statement(start, end, scene_name):
            ok = err <= TOL
            bad += not ok
            print(f"{sid:<14} {scene_name + ': ' + tex:<34} {'40 digits x 20 pts':<30} {'PASS' if ok else 'FAIL':<11} "
                  f"{mp.nstr(err, 2)}")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
