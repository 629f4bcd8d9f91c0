"""The Delta_theta0 resonance (issue: where the normal solution fails; docs/resonance.md).

* relax_ratio = C/A of the generated code against the mpmath reference, whose rates come
  from numerical differentiation of Omega*, Omega0* (d2) at 50 digits;
* at a pole found by root-finding (Fig. 13's parameters, sigma0/sigma = 1.9), D^T* and
  Lambda grow like 1/(relax_ratio - 1): fitted exponent -1 within 1 %;
* the sign-change classifier reports that pole as a pole and the zero before it as a zero;
* mechanically equivalent particles: Delta_theta0 = 0 and nothing diverges.
"""

import io
from contextlib import redirect_stderr

import numpy as np
import pytest

import sonine_gen
from sonine_gen import cli
from sonine_gen.runtime import resonance
from sonine_gen.validation.reference import reference

from conftest import sample_box

FIG13 = dict(omega=1.9, alpha=1.0, alpha0=1.0, phi=0.2, tex=0.1)


def test_relax_ratio_against_the_reference():
    pts = sample_box(12, seed=11)
    got = sonine_gen.evaluate(**pts)["relax_ratio"]
    for i in range(12):
        ref = reference(**{k: float(v[i]) for k, v in pts.items()}, internals=True)
        assert abs(got[i] / float(ref["relax_ratio"]) - 1) <= 1e-10, i


def test_relaxation_rates_are_negative_and_lambda_matches_reference():
    p = dict(mu=4.0, omega=2.0, alpha=0.8, alpha0=0.8, phi=0.1, tex=0.1)
    ref = reference(**p, internals=True)
    assert ref["relax_A"] < 0 and ref["relax_C"] < 0
    out = sonine_gen.evaluate(**p)
    assert abs(float(out["relax_ratio"]) - 0.9453) < 1e-3  # the "about 0.95"
    for k in ("Lambda_1", "Lambda_2", "Lambda_g_1", "Lambda_g_2"):
        assert abs(float(out[k]) / float(ref[k]) - 1) < 1e-11, k


def _ratio_along_mu(mu):
    return float(sonine_gen.evaluate(mu=mu, **FIG13)["relax_ratio"])


def _fitted_exponents(params, lo, hi, keys, eps=np.logspace(-4, -7, 7)):
    f = lambda m: float(sonine_gen.evaluate(mu=m, **params)["relax_ratio"])  # noqa: E731
    mu_p = resonance.find_pole(f, lo, hi)
    res = {}
    for side in (1, -1):
        out = sonine_gen.evaluate(mu=mu_p * (1 + side * eps), **params)
        x = np.log(np.abs(out["relax_ratio"] - 1))
        res[side] = {k: np.polyfit(x, np.log(np.abs(out[k])), 1)[0] for k in keys}
    return mu_p, res


def test_pole_of_DT_and_Lambda_is_simple():
    """Fig. 13 (elastic): D^T* and Lambda ~ 1/(relax_ratio - 1).  D* stays finite there: at
    alpha = alpha0 = 1, Phi = 0 and phi Delta_phi0 = 0, so Delta_theta0 does not reach Y1*."""
    mu_p, res = _fitted_exponents(FIG13, 4.0, 5.0, ("DT_1", "DT_2", "Lambda_1", "Lambda_2", "D_1", "D0_1"))
    assert 4.3 < mu_p < 4.5  # the m0/m ~ 4.42 at sigma0/sigma = 1.9
    for side, slopes in res.items():
        for k in ("DT_1", "DT_2", "Lambda_1", "Lambda_2"):
            assert abs(slopes[k] + 1) < 0.01, (k, side, slopes[k])
        assert abs(slopes["D_1"]) < 0.01 and abs(slopes["D0_1"]) < 0.01, slopes


def test_pole_reaches_D_when_collisions_are_inelastic():
    params = dict(FIG13, alpha=0.8, alpha0=0.8)
    _, res = _fitted_exponents(params, 4.1, 4.2, ("DT_1", "D_1", "D_2", "Lambda_1"), eps=np.logspace(-6, -9, 7))
    for side, slopes in res.items():
        for k, v in slopes.items():
            assert abs(v + 1) < 0.01, (k, side, v)


def test_sign_change_classifier_separates_zero_from_pole():
    mu = np.linspace(3.0, 6.0, 61)
    out = sonine_gen.evaluate(mu=mu, **FIG13)
    kinds = resonance.sign_changes(mu, out["Lambda_1"], resonance.denominators(out, 1))
    assert [k for k, *_ in kinds].count("resonance") == 1, kinds
    i = [k for k, *_ in kinds].index("resonance")
    (zk, zl, zr), (_, pl, pr) = kinds[i - 1], kinds[i]
    assert zk == "zero" and pl - zr < 0.3  # the genuine zero just before the pole (issue 8)
    assert pl < resonance.find_pole(_ratio_along_mu, 4.0, 5.0) < pr


def test_sign_change_classifier_keeps_a_zero_in_the_cell_of_its_pole():
    """(x - 1)/(x - 1.05) on a grid too coarse to separate them: Lambda itself does not change
    sign across the cell, its regularised product does."""
    x = np.linspace(0.0, 2.0, 4)  # the cell [2/3, 4/3] holds the zero at 1 and the pole at 1.05
    den = x - 1.05
    kinds = resonance.sign_changes(x, (x - 1) / den, {"resonance": den})
    assert kinds == [("zero", x[1], x[2]), ("resonance", x[1], x[2])]


def test_mechanically_equivalent_particles_have_no_resonance_terms():
    al = np.linspace(0.3, 1.0, 15)
    for phi in (0.05, 0.3):
        eq = sonine_gen.evaluate(mu=1.0, omega=1.0, alpha=al, alpha0=al, phi=phi, tex=0.3)
        ref = [reference(mu=1, omega=1, alpha=float(a), alpha0=float(a), phi=phi, tex=0.3, internals=True)
               for a in al[::5]]
        assert all(abs(float(r["Delta_theta0"])) < 1e-40 for r in ref)
        assert np.all(np.isfinite(eq["DT_1"])) and np.all(np.abs(eq["DT_1"]) < 1e-12)
    # approaching equivalence, D^T* -> 0 continuously (numerator and denominator behave)
    d = [abs(float(sonine_gen.evaluate(mu=1 + h, omega=1.0, alpha=0.8, alpha0=0.8, phi=0.2, tex=0.1)["DT_1"]))
         for h in (1e-2, 1e-4)]
    assert d[1] < d[0] / 50


def test_validity_masks_and_masking():
    mu = np.array([1.0, 4.42, 10.0])
    out = sonine_gen.evaluate(mu=mu, **FIG13)
    v = sonine_gen.validity(out)
    assert v["near_pole"].tolist() == [False, True, False]
    assert v["valid"][0] and not v["valid"][1]
    masked = sonine_gen.mask_affected(out)
    assert np.isnan(masked["DT_1"][1]) and np.isfinite(masked["D0_1"]).all()


@pytest.mark.parametrize("mu,expect", [(4.0, True), (1.0, False)])
def test_cli_warns_near_the_pole(mu, expect, capsys):
    args = ["eval", "--mu", str(mu), "--omega", "2", "--alpha", "0.8", "--alpha0", "0.8", "--phi", "0.1",
            "--tex", "0.1"]
    assert cli.main(args) == 0
    err = capsys.readouterr().err
    assert ("Delta_theta0 pole" in err) == expect
