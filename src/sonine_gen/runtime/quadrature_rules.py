"""Product quadrature rules shared by the N-th Sonine runtime (:mod:`higher_order`) and the
direct quadratures of the validation (:mod:`sonine_gen.validation.quadrature`)."""

import numpy as np


def rules(n_herm: int, n_rad: int, n_cos: int, n_az: int, r_max: float):
    """Gauss-Hermite (n_herm), Gauss-Legendre on [0, r_max] (n_rad) and on [0, 1] (n_cos) nodes
    and weights, and n_az equispaced azimuths: ((x, w), (r, w), (c, w), (az, w))."""
    xh, wh = np.polynomial.hermite.hermgauss(n_herm)
    xr, wr = np.polynomial.legendre.leggauss(n_rad)
    r = 0.5 * r_max * (xr + 1.0)
    wr = 0.5 * r_max * wr
    xc, wc = np.polynomial.legendre.leggauss(n_cos)
    c = 0.5 * (xc + 1.0)
    wc = 0.5 * wc
    az = 2.0 * np.pi * np.arange(n_az) / n_az
    waz = np.full(n_az, 2.0 * np.pi / n_az)
    return (xh, wh), (r, wr), (c, wc), (az, waz)
