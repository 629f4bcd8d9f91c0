"""The host's coefficients (Appendix A): nu_kappa* (a7), the Sonine coefficients a* (a5) and
c* (a6) of the grains' distribution, and Phi (3.8), the coupling of D* to D^T*.

a* and c* are inputs from the host's own theory (GGG19a), typed in: deriving them needs the
host's integral equations (not derived here).
"""

from __future__ import annotations

from typing import NamedTuple

import sympy as sp

from derivations.closures import Drag
from sonine_gen.engine.symbols import alpha

pi = sp.pi


class Host(NamedTuple):
    nu_kappa: sp.Symbol  # a7
    a_star: sp.Symbol  # a5
    c_star: sp.Symbol  # a6
    Phi: sp.Symbol  # n d zeta/dn - 2 n gamma (1/theta - 1) d ln gamma/dn of 3.8, reduced


def host_coefficients(m, ss, drag: Drag) -> Host:
    """nu_kappa*, a*, Phi, c* as steps, for the steady state ``ss`` (``steady_state.SteadyState``)."""
    S, define = m.S, m.define
    d = sp.Integer(m.dim)
    chi, ph, gamma, zeta, phi_dlnchi = S["chi"], m.closure["phi"], ss.gamma, ss.zeta, S["phi_dlnchi"]
    nuk = define("nu_kappa", 8 / (sp.sqrt(2) * (d + 2)) * pi ** ((d - 1) / 2) / sp.gamma(d / 2)
                 * (1 + alpha) / d * chi * ((d - 1) / 2 + sp.Rational(3, 16) * (d + 8) * (1 - alpha)), "a7",
                 latex=r"\nu_\kappa^*")
    a_star = define("a_star", (1 + 3 * 2 ** (d - 3) / (d + 2) * chi * ph * (1 + alpha) ** 2 * (2 * alpha - 1))
                    / (nuk + gamma - sp.Rational(3, 2) * zeta), "a5", latex="a^*")
    # n d zeta/dn - 2 n gamma (1/theta - 1) d ln gamma/dn of 3.8, reduced (zeta* ~ chi,
    # gamma ~ R); at the steady state 2 gamma* (1/theta - 1) = zeta* (2.18), so the rewrite
    # makes it zeta* (1 + phi dln chi - phi dln R): the difference of two O(1 - alpha) terms
    # (relative error eps/(1 - alpha), 1e-3 at 1 - alpha = 1e-12) becomes one product
    printed = zeta * (1 + phi_dlnchi) - 2 * gamma * (1 / ss.theta - 1) * drag.phi_dlnR
    Phi = define("Phi_n", printed, latex=r"\Phi")
    m.rewrite("phi_steady_state", "Phi of 3.8 through the steady state 2.18: zeta* (1 + phi dln chi - phi dln R)",
              lambda e: e.replace(lambda z: z == printed, lambda z: zeta * (1 + phi_dlnchi - drag.phi_dlnR)),
              ["Phi_n"], identities={zeta: 2 * gamma * (1 / ss.theta - 1)})
    c_star = define("c_star", (a_star * Phi + 3 * 2 ** (d - 2) / (d + 2) * chi * ph * (1 + alpha)
                               * (1 + phi_dlnchi / 2) * alpha * (alpha - 1)) / (nuk + 3 * gamma), "a6", latex="c^*")
    return Host(nuk, a_star, c_star, Phi)
