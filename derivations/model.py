"""Tracer diffusion in a granular suspension: the model of the paper in SymPy.

Reads like Secs. II-V and Appendices A-D of the paper; equation labels in brackets.  The
engine (``sonine_gen``) provides the scene container, the moment engine, the Sonine
truncations, the l'Hopital derivatives of the steady state and the printers; the modules of
``derivations`` hold the physics, and :func:`build` chains their stages:

* ``closures``: inputs (PARAMS), closures 5.1-5.3, 2.10, 2.21-2.22, lambda, lambda0;
* ``steady_state``: zeta*, theta (2.18), tau0 (2.29), then Delta_theta0, phi Delta_phi0 and
  the relaxation rates (d1-d5);
* ``tracer``: the collision frequencies at the root, the source terms, the Sonine systems
  of D0*, D*, D^T*, D_U*, segregation (8.3);
* ``host``: nu_kappa*, a*, c*, Phi;
* ``dry`` (the homogeneous cooling state) and ``scenes`` (the generated use cases).

Where each ingredient comes from, and how it is checked (tests/ and docs/errata.md):

* closures 5.1-5.3, 2.10, 2.21-2.22 (d = 3): transcribed (they are models, not results);
* collision frequencies nu1..nu6 (b3-b5, b11-b13), zeta0 (2.25), the K0 moments (b7b,
  b14, the mu0 terms of b21/b22.2), the Fokker-Planck entries and the moments of the source
  terms 3.11, 3.13: *derived* in general d by ``collision.py`` with the moment engine; they
  equal Appendix C (with c10's lambda read as xi), b9/b15 (b15 right) and b16, b22.1,
  b22.2 exactly, and X2* of b17 gains theta*Delta_theta0/tau0^2; every collision moment is
  also checked against a direct quadrature (``tests/test_collision_integrals.py``);
* Delta_theta0 and Delta_phi0: derived here from d1-d2 by l'Hopital's rule
  (``sonine_gen.engine.steady``), identical to d4, d5;
* host coefficients a*, c* (a5-a7): inputs from the host's own theory (GGG19a), which
  needs the host's integral equations (not derived here);
* the rewrites for floating point (tau0 residual in x, s0 form, the 2.27 bracket): proved
  to be the same functions in ``tests/derivations/test_derivations_identities.py``.
"""

from __future__ import annotations

from types import SimpleNamespace

import sympy as sp

from derivations import closures, host, steady_state, tracer
from derivations.steps import Steps


def build(closure: dict[str, sp.Expr], dim: int = 3) -> SimpleNamespace:
    """All steps of the model for a closure in dimension ``dim``; returns a namespace with
    steps, outputs, symbols (name -> symbol), the Sonine systems and the stage records
    (``stages``: drag, steady, frequencies, derivatives, host)."""
    m = Steps(closure, dim)
    closures.closure_steps(m, closure)
    drag = closures.drag_steps(m, closure)
    ss = steady_state.steady_state(m, drag)
    fr = tracer.collision_frequencies(m, ss.tau0, ss.zeta0_of_beta, ss.beta_, ss.x)
    der = steady_state.derivatives(m, ss, drag)
    hc = host.host_coefficients(m, ss, drag)
    tr = tracer.transport(m, ss, der, hc)
    stages = SimpleNamespace(drag=drag, steady=ss, frequencies=fr, derivatives=der, host=hc)
    return SimpleNamespace(steps=m.steps, outputs=tr.outputs, symbols=m.S, systems=tr.systems, stages=stages,
                           rewrites=tuple(m.rewrites))
