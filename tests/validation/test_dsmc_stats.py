"""The null distribution of chi^2/n with block errors, and the theory-free same-state chi^2
(``validation.dsmc_stats``, used by docs/nongaussian.md)."""

import math

import numpy as np
import pytest

from sonine_gen.validation import dsmc_stats


def test_chi2n_null_has_the_student_t_mean():
    # z ~ t_19: E[z^2] = 19/17 and Var[z^2] = 2 nu^2 (nu - 1)/((nu - 2)^2 (nu - 4)); with 20 blocks
    # taken as 20 degrees of freedom the mean would be 20/18, 7 Monte Carlo sigmas away
    nu, n, samples = 19, 26, 100_000
    null = dsmc_stats.chi2n_null(n, nu + 1, samples=samples)
    var = 2 * nu**2 * (nu - 1) / ((nu - 2) ** 2 * (nu - 4))
    assert null["mean"] == pytest.approx(19 / 17, rel=1e-15)
    assert abs(null["samples"].mean() - 19 / 17) < 4 * math.sqrt(var / n / samples)
    assert null["lo"] < 19 / 17 < null["hi"]


def test_chi2n_null_tends_to_chi2_with_many_blocks():
    # with exact errors z is Gaussian: P(chi^2/n >= x) = P(chi^2_n >= n x)
    n, samples = 11, 100_000
    null = dsmc_stats.chi2n_null(n, 10**7, samples=samples)
    for x in (0.6, 1.3, 2.0):
        p = dsmc_stats.chi2_sf(n * x, n)
        assert abs(dsmc_stats.p_above(null, x) - p) < 4 * math.sqrt(p * (1 - p) / samples)


def test_chi2n_null_rejects_too_few_blocks():
    with pytest.raises(ValueError, match="n_blocks"):
        dsmc_stats.chi2n_null(5, 3)


def test_same_state_by_hand():
    # group "a": 0 +- 1 and 3 +- 2 have the weighted mean 0.6: chi^2 = 0.36 + 5.76/4 = 1.8;
    # group "b": 1 +- 1 and 3 +- 1, mean 2, chi^2 = 2; "c" alone adds no degree of freedom
    chi2, dof = dsmc_stats.same_state([0, 3, 1, 3, 7], [1, 2, 1, 1, 5], ["a", "a", "b", "b", "c"])
    assert chi2 == pytest.approx(3.8, rel=1e-14)
    assert dof == 2


def test_same_state_of_gaussian_runs_is_chi2():
    # 400 states of 3 runs with exact errors: chi^2 ~ chi^2_800, whose sd is 40
    rng = np.random.default_rng(3)
    errs = rng.uniform(0.5, 2.0, 1200)
    vals = np.repeat(rng.normal(size=400), 3) + errs * rng.normal(size=1200)
    chi2, dof = dsmc_stats.same_state(vals, errs, np.repeat(np.arange(400), 3))
    assert dof == 800
    assert abs(chi2 - 800) < 4 * 40
