"""What each output of the scenes means: the one table the generated ``OUTPUTS``, the CLI and
the docs print (equation labels of the paper in parentheses).

Keys ``<base>_<k>`` are the k-th Sonine approximation of ``<base>``; the limit scenes derive
their keys' meanings from these (:mod:`sonine_gen.engine.limits`).
"""

from __future__ import annotations

import re

BASE = {
    "theta": "theta = T/T_ex, granular temperature over bath temperature (2.18)",
    "tau0": "tau0 = T0/T, tracer over granular temperature (2.29)",
    "gamma": "gamma* = lambda theta^(-1/2), reduced drag of the grains (2.20)",
    "gamma0": "gamma0* = lambda0 theta^(-1/2), reduced drag of the tracer (3.10b)",
    "zeta": "zeta*, reduced cooling rate of the grains (2.17)",
    "zeta0": "zeta0*, reduced cooling rate of the tracer (2.25, 2.27)",
    "nu1": "nu1*, reduced collision frequency (b3)",
    "nu2": "nu2*, reduced collision frequency (b4)",
    "nu3": "nu3*, reduced collision frequency (b5)",
    "nu4": "nu4*, reduced collision frequency (b11)",
    "nu5": "nu5*, reduced collision frequency (b12)",
    "nu6": "nu6*, reduced collision frequency (b13)",
    "D0": "D0*, reduced tracer diffusion coefficient (4.8)",
    "D": "D*, reduced mutual diffusion coefficient (4.8)",
    "DT": "D^T*, reduced thermal diffusion coefficient (4.8)",
    "DU": "D_U*, reduced velocity diffusion coefficient (4.9)",
    "chi": "chi, contact value of the grains' pair distribution (5.1)",
    "chi0": "chi0, contact value of the tracer-grain pair distribution (5.2)",
    "R": "R(phi), drag of the gas on a grain over its Stokes value (2.10)",
    "R0": "R0(phi, omega), drag of the gas on the tracer over its Stokes value (2.21)",
    "relax_A": "A, linear relaxation rate of theta at the steady state, per nu (docs/resonance.md)",
    "relax_C": "C, linear relaxation rate of tau0 at the steady state, per nu (docs/resonance.md)",
    "relax_ratio": "C/A, relaxation rate of tau0 over that of theta; D^T*, D*, Lambda have a pole at 1 "
                   "(docs/resonance.md)",
    "Phi": "Phi, the coupling of D* to D^T* (b21)",
    "Delta_theta0": "Delta_theta0 = d tau0/d theta, the tracer's temperature ratio response (d4)",
    "phi_Delta_phi0": "phi Delta_phi0 = phi d tau0/d phi at fixed theta (d5)",
    "phi_dmu0": "phi d(mu0/T)/dphi, density derivative of the tracer's chemical potential (5.3)",
    "phi_dlnchi": "phi dln chi/dphi, density derivative of the grains' contact value (5.1)",
    "phi_dlnchi0": "phi dln chi0/dphi, density derivative of the tracer-grain contact value (5.2)",
    "phi_dlnR": "phi dln R/dphi, density derivative of the grains' drag (2.10)",
    "phi_dlnlam": "phi dln lambda/dphi, density derivative of the grains' reduced drag lambda (2.20)",
    "phi_dlnlam0": "phi dln lambda0/dphi, density derivative of the tracer's reduced drag lambda0 (3.10b)",
    "n_sigma_d": "n sigma^d = 6 phi/pi, reduced density of the grains (2.9)",
    "nu_kappa": "nu_kappa*, reduced collision frequency of the grains' heat flux (a7)",
    "a_star": "a* = nu T^2 a, the grains' thermal Sonine coefficient, 2nd Sonine (a5)",
    "c_star": "c* = nu n T c, the grains' density Sonine coefficient, 2nd Sonine (a6)",
    "detT_1": "nu1* + gamma0* - 2 gamma*/theta - zeta*/2, the first-Sonine D^T* rate (<= 0: D^T* in doubt)",
    "detT_2": "determinant of the 2x2 D^T* Sonine system (b15)",
    "det0_2": "determinant of the 2x2 D0*, D*, D_U* Sonine system (b18.1)",
    "decay": "tracer-mode decay rate per k^2 (6.7)",
    "pstar": "p*, reduced pressure (3.15)",
    "xi": "xi = p* + phi dp*/dphi (Sec. VIII)",
    "Lambda": "Lambda at g* = 0, segregation factor Lambda = Lambda_k + g* Lambda_g_k (8.3)",
    "Lambda_g": "dLambda/dg*, segregation factor Lambda = Lambda_k + g* Lambda_g_k (8.3)",
}
ORDINAL = {1: "1st", 2: "2nd", 3: "3rd"}


def describe(key: str) -> str:
    """The meaning of an output key: ``BASE[key]``, or ``BASE[base]`` with its Sonine order
    for ``<base>_<k>``.  KeyError for a key no table entry covers."""
    if key in BASE:
        return BASE[key]
    m = re.fullmatch(r"(.+)_(\d+)", key)
    if m and m.group(1) in BASE:
        k = int(m.group(2))
        return f"{BASE[m.group(1)]}, {ORDINAL.get(k, f'{k}th')} Sonine"
    raise KeyError(f"no description of the output {key!r} in derivations/outputs.py")


def docs(keys) -> dict[str, str]:
    """key -> meaning, for a scene's outputs."""
    return {k: describe(k) for k in keys}
