"""Float64 error of the generated evaluators against the mpmath reference (issue 7).

One error measure for every output, shared by the tests, ``make accuracy`` and the stability
maps (``make maps``, docs/accuracy.md):

* outputs that keep one sign over the whole domain (theta, tau0, gamma*, the nu's except nu6*,
  D0*, det0, the rates, p*, xi, Phi, ...) are measured by their **relative** error; a value
  that is exactly 0 in both (zeta* at alpha = 1) has error 0;
* outputs that change sign inside the domain (D^T*, D*, D_U*, nu6*, the D^T* determinants,
  Lambda) are measured against the **size of the terms** whose difference forms them -- what a
  float64 evaluation can resolve: relative error where they are large, absolute error in units
  of their terms where they pass through zero.  In units of the first-Sonine denominator
  nu1* + gamma0*: D^T* ~ mu p* + tau0 (the terms of X1*; the D^T* denominator
  nu1* + gamma0* - 2 gamma*/theta - zeta*/2 where it is the smaller), D* ~ mu (p* + phi dp*/dphi)
  + |zeta* D^T*| (the terms of Y1*), D_U* ~ gamma* + gamma0*; nu6* by its two brackets of c6;
  the determinants by the sum of the moduli of their products; Lambda by its two terms of 8.3.
  zeta* and zeta0* vanish for elastic collisions but keep their sign: relative error (the
  generated code forms them without cancellation, docs/accuracy.md); for zeta0*, whose
  reference value comes from a root, below 1e-30 nu1* (the reference's resolution) absolute.

The reference values come from :func:`sonine_gen.validation.reference.reference` with ``internals``
(the term sizes need its intermediate quantities).
"""

from __future__ import annotations

import numpy as np

#: outputs that change sign inside the domain: measured against the size of their terms
SIGNED = ("nu6", "D_1", "D_2", "DT_1", "DT_2", "DU_1", "DU_2", "detT_1", "detT_2",
          "Lambda_1", "Lambda_g_1", "Lambda_2", "Lambda_g_2")


def reference_arrays(points: dict, *, dilute: bool = False, progress: str | None = None, dps: int = 50) -> dict:
    """The mpmath reference (with internals) at every point of ``points`` (dict of equal-length
    arrays: mu, omega, alpha, alpha0 and phi, tex -- or lam with ``dilute``), as float arrays."""
    from sonine_gen.validation import reference as ref_mod
    n = len(next(iter(points.values())))
    it = range(n)
    if progress:
        from tqdm import tqdm

        it = tqdm(it, desc=progress, unit="pt")
    rows = []
    for i in it:
        p = {k: float(np.asarray(v).flat[i]) for k, v in points.items()}
        rows.append(ref_mod.reference(**p, dps=dps, internals=True))
    keys = [k for k, v in rows[0].items() if not isinstance(v, str)]
    out = {k: np.array([float(r[k]) for r in rows]) for k in keys}
    out["mu"] = np.asarray(points["mu"], dtype=float).ravel()
    return out


def term_scale(key: str, ref: dict, mu_pstar=None) -> np.ndarray:
    """Absolute scale against which the error of output ``key`` is measured at the reference
    point(s) ``ref`` (float arrays, :func:`reference_arrays`); ``mu_pstar`` = mu p* (default:
    from ``ref``)."""
    val = np.abs(np.asarray(ref[key], dtype=float))
    if key == "zeta0":  # 0 at an elastic point; the reference resolves it to ~1e-40 nu1* only (root by findroot)
        return np.maximum(val, 1e-30 * np.abs(ref["nu1"]))
    if key not in SIGNED:
        return val
    if mu_pstar is None:
        mu_pstar = ref["mu"] * ref["pstar"]
    base = key.split("_")[0]
    den = np.abs(ref["nu1"]) + np.abs(ref["gamma0"])
    mu_terms = np.asarray(mu_pstar) + ref["tau0"]
    if key == "nu6":
        s = ref.get("nu6_scale", val)  # relative where the reference's term size is not at hand
    elif key == "detT_1":
        s = np.abs(ref["nu1"]) + np.abs(ref["gamma0"]) + 2 * ref["gamma"] / ref["theta"] + ref["zeta"]
    elif key == "detT_2":
        s = ref["detT_scale"]
    elif key.startswith("Lambda_g"):
        k = key[-1]
        s = (np.abs(ref[f"D0_{k}"]) + np.abs(ref[f"D_{k}"])) / np.abs(ref["xi"] * ref[f"D0_{k}"])
    elif key.startswith("Lambda"):  # its terms xi D^T* and (D0* + D*) p*, D^T* and D* by their own term sizes
        k = key[-1]
        s = (ref["xi"] * term_scale(f"DT_{k}", ref, mu_pstar)
             + (np.abs(ref[f"D0_{k}"]) + term_scale(f"D_{k}", ref, mu_pstar)) * ref["pstar"]) \
            / np.abs(ref["xi"] * ref[f"D0_{k}"])
    elif base == "DT":
        den_T = np.abs(ref["nu1"] + ref["gamma0"] - 2 * ref["gamma"] / ref["theta"] - ref["zeta"] / 2)
        s = mu_terms / np.minimum(den, den_T)
    elif base == "D":
        s = (mu_terms + np.abs(ref["zeta"] * ref["DT_1"])) / den
    else:  # DU
        s = (ref["gamma"] + ref["gamma0"]) / den
    return np.maximum(val, s)


def error(key: str, got, ref: dict, mu_pstar=None) -> np.ndarray:
    """|got - ref| in units of :func:`term_scale` (0 where both are exactly 0)."""
    diff = np.abs(np.asarray(got, dtype=float) - np.asarray(ref[key], dtype=float))
    scale = term_scale(key, ref, mu_pstar)
    with np.errstate(invalid="ignore", divide="ignore"):
        e = diff / scale
    return np.where(diff == 0, 0.0, e)


def worst(got: dict, ref: dict, keys=None) -> dict:
    """Max error per output key."""
    keys = keys or [k for k in got if k in ref]
    return {k: float(np.max(error(k, got[k], ref))) for k in keys}


# --------------------------------------------------------------------- stability-map grids
def alpha_mu_grid(n_alpha: int = 13, n_mu: int = 17, omega: float = 1.0, phi: float = 0.1, tex: float = 1.0,
                  alpha0: float | None = None) -> dict:
    """Points of a stability map over (1 - alpha, mu), both log-spaced: 1 - alpha from 1e-12 to
    0.7, mu from 1e-4 to 1e4 (issue 7).  alpha0 = alpha unless given (both collisions nearly
    elastic: the hardest case for cancellation).  Arrays of shape (n_alpha, n_mu)."""
    one_minus = 10 ** np.linspace(-12, np.log10(0.7), n_alpha)
    mus = 10 ** np.linspace(-4, 4, n_mu)
    om, mu = np.meshgrid(one_minus, mus, indexing="ij")
    alpha = 1 - om
    a0 = alpha if alpha0 is None else np.full_like(alpha, alpha0)
    full = np.full_like(alpha, 1.0)
    return {"mu": mu, "omega": omega * full, "alpha": alpha, "alpha0": a0, "phi": phi * full, "tex": tex * full}


def alpha0_mu_grid(n_alpha: int = 13, n_mu: int = 17, alpha: float = 1.0, **kw) -> dict:
    """As :func:`alpha_mu_grid` with the tracer's 1 - alpha0 on the first axis at fixed alpha."""
    g = alpha_mu_grid(n_alpha, n_mu, **kw)
    g["alpha0"], g["alpha"] = g["alpha"], np.full_like(g["alpha"], alpha)
    return g


def signed_offsets(n: int) -> np.ndarray:
    """0 and +-10^k for n exponents k from -12 to -1 (ascending)."""
    mag = 10 ** np.linspace(-12, -1, n)
    return np.concatenate([-mag[::-1], [0.0], mag])


def equivalent_grid(n: int = 6, alpha: float = 0.9, phi: float = 0.1, tex: float = 1.0) -> dict:
    """Points around the mechanically equivalent point: mu - 1 and omega - 1 in
    :func:`signed_offsets` (exactly 0 included), alpha0 = alpha.  Shape (2n+1, 2n+1)."""
    dm, do = np.meshgrid(signed_offsets(n), signed_offsets(n), indexing="ij")
    full = np.ones_like(dm)
    return {"mu": 1 + dm, "omega": 1 + do, "alpha": alpha * full, "alpha0": alpha * full,
            "phi": phi * full, "tex": tex * full}


#: points exactly at the limits (issue 7 check): alpha = 1, mu = omega = 1, phi -> 0
EXACT_POINTS = [
    dict(mu=3.0, omega=2.0, alpha=1.0, alpha0=1.0, phi=0.1, tex=1.0),
    dict(mu=3.0, omega=2.0, alpha=1.0, alpha0=0.8, phi=0.1, tex=1.0),
    dict(mu=0.2, omega=0.5, alpha=0.8, alpha0=1.0, phi=0.1, tex=1.0),
    dict(mu=1.0, omega=1.0, alpha=0.9, alpha0=0.9, phi=0.1, tex=1.0),
    dict(mu=1.0, omega=1.0, alpha=1.0, alpha0=1.0, phi=0.1, tex=1.0),
    dict(mu=1.0, omega=1.0, alpha=0.5, alpha0=0.5, phi=0.4, tex=0.01),
    dict(mu=4.0, omega=2.0, alpha=0.9, alpha0=0.7, phi=1e-12, tex=1.0),
    dict(mu=4.0, omega=2.0, alpha=1.0, alpha0=1.0, phi=1e-12, tex=1.0),
]
#: the dilute scene (phi = 0 at fixed lambda) at the same kind of points
EXACT_DILUTE = [
    dict(mu=3.0, omega=2.0, alpha=1.0, alpha0=1.0, lam=0.5),
    dict(mu=3.0, omega=2.0, alpha=1.0, alpha0=0.8, lam=0.5),
    dict(mu=1.0, omega=1.0, alpha=0.9, alpha0=0.9, lam=0.5),
    dict(mu=1.0, omega=1.0, alpha=1.0, alpha0=1.0, lam=2.0),
    dict(mu=1e-4, omega=0.1, alpha=0.9, alpha0=0.9, lam=0.5),
    dict(mu=1e4, omega=10.0, alpha=1 - 1e-12, alpha0=1 - 1e-12, lam=0.5),
]


def stack(points: list[dict]) -> dict:
    """A list of parameter dicts as a dict of 1-d arrays."""
    return {k: np.array([p[k] for p in points], dtype=float) for k in points[0]}


def flat(points: dict) -> dict:
    return {k: np.asarray(v, dtype=float).ravel() for k, v in points.items()}
