"""The toolkit's SymPy symbols, named as in the paper.

Inputs of the general scene (DESIGN.md, "Parameter space and units"):

* ``mu``     = m0/m, mass ratio tracer/grain
* ``omega``  = sigma0/sigma, diameter ratio
* ``alpha``  grain-grain coefficient of normal restitution
* ``alpha0`` tracer-grain coefficient of normal restitution
* ``phi``    solid volume fraction of the grains (2.9)
* ``tex``    reduced bath temperature T_ex* = T_ex/(m sigma^2 gamma_St^2) (2.20)
* ``lam``    lambda of 2.20 (input of the dilute scene instead of phi, tex)

State variables fixed by the steady state: ``theta`` = T/T_ex (2.18) and ``tau0`` = T0/T
(2.29).  All are positive reals, which lets SymPy simplify square roots safely.
"""

import sympy as sp

mu, omega, alpha, alpha0, phi, tex = sp.symbols("mu omega alpha alpha0 phi tex", positive=True)
lam = sp.Symbol("lam", positive=True)
theta, tau0 = sp.symbols("theta tau0", positive=True)
d = sp.Integer(3)  # dimension of the closures 5.1-5.3, 2.10, 2.21 (hard spheres)

#: LaTeX names used by the LaTeX printer (paper notation).
LATEX_NAMES = {
    "mu": r"\mu",
    "omega": r"\omega",
    "alpha": r"\alpha",
    "alpha0": r"\alpha_0",
    "phi": r"\phi",
    "tex": r"T_\mathrm{ex}^*",
    "lam": r"\lambda",
    "lam0": r"\lambda_0",
    "theta": r"\theta",
    "tau0": r"\tau_0",
}
