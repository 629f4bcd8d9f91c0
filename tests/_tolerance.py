"""Error measure shared by the comparisons against the mpmath reference.

Relative error, except for the coefficients that can vanish inside the domain (D^T*, D*,
D_U* change sign; D^T* and D_U* vanish for mechanically equivalent particles): there the
error is measured against the size of the terms whose difference forms the coefficient,
which is what a float64 evaluation can resolve.  Those sizes are, in units of the
first-Sonine denominator nu1* + gamma0*: D^T* ~ mu p* + tau0 (the terms of X1*),
D* ~ mu (p* + phi dp*/dphi) + |zeta* D^T*| (the terms of Y1*), D_U* ~ gamma* + gamma0*;
for D^T* the denominator is that of 4.11 when it is the smaller one.  zeta* and zeta0* vanish for elastic collisions: their terms
are of the size of the collision frequency nu1*.
"""

import numpy as np


def term_scale(key: str, ref: dict, mu_pstar) -> np.ndarray:
    """Absolute scale of coefficient ``key`` at the reference point(s) ``ref`` (floats);
    ``mu_pstar`` is mu * p* at the same point(s)."""
    val = np.abs(np.asarray(ref[key], dtype=float))
    base = key.split("_")[0]
    if key in ("zeta", "zeta0"):  # vanish for elastic collisions; sizes of their terms ~ nu1*
        return np.maximum(val, np.abs(ref["nu1"]))
    if base not in ("DT", "D", "DU"):
        return val
    den = np.abs(ref["nu1"]) + np.abs(ref["gamma0"])
    mu_terms = np.asarray(mu_pstar) + ref["tau0"]
    if base == "DT":  # its first-Sonine denominator nu1* + gamma0* - 2 gamma*/theta - zeta*/2 can be small
        den_T = np.abs(ref["nu1"] + ref["gamma0"] - 2 * ref["gamma"] / ref["theta"] - ref["zeta"] / 2)
        s = mu_terms / np.minimum(den, den_T)
    elif base == "D":
        s = (mu_terms + np.abs(ref["zeta"] * ref["DT_1"])) / den
    else:
        s = (ref["gamma"] + ref["gamma0"]) / den
    return np.maximum(val, s)


def error(key: str, got, ref: dict, mu_pstar) -> np.ndarray:
    return np.abs(np.asarray(got, dtype=float) - np.asarray(ref[key], dtype=float)) / term_scale(key, ref, mu_pstar)
