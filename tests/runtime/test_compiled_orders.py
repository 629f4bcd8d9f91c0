"""The compiled full and Lambda-only N-th order scene (generated/tracer_orders_d3.c,
engine/printers/orders_full_c.py; ``evaluate(order=N, method="compiled")``) against the numpy
scenes on box points and the hard corners, its fallback to LAPACK for uncertified rates, and
its errors.  Against the 40-digit engine it is checked at the corners in
tests/runtime/test_generated_orders.py.

Both run the same tables and formulas; they differ in the order of the sums (BLAS against a
sparse loop) and in the eliminations (LAPACK's getrf against a textbook partial pivoting),
so by rounding amplified by the conditioning of each output.  The measures are those of
validation.orders_accuracy (term sizes where a coefficient changes sign); detT and rateT
relative.  Tolerance 1e-12 away from the Delta_theta0 and D^T*[1] poles (``validity``'s
near_pole: 96 % of these points; worst seen 4.7e-13, detT_8 = -98 formed by cancellation,
D* 3.4e-15, the rest below 3e-13), 1e-9 everywhere (worst seen 1.3e-12: D^T* and Lambda at a
pole, where both paths carry the same amplified rounding).
"""

import numpy as np
import pytest

import sonine_gen
from sonine_gen.generated import state_d3
from sonine_gen.runtime import compiled_orders
from sonine_gen.runtime.evaluate import GENERATED_ORDER
from sonine_gen.runtime.sweep import sample_box
from sonine_gen.validation.orders_accuracy import CORNERS

TOL_REGULAR = 1e-12
TOL_ALL = 1e-9


@pytest.fixture(scope="module", autouse=True)
def private_cache(tmp_path_factory):
    """Compile into a fresh cache (a real compile, not a library left by another run)."""
    mp = pytest.MonkeyPatch()
    mp.setenv("SONINE_GEN_CACHE", str(tmp_path_factory.mktemp("orders_c_cache")))
    compiled_orders._LOADED.clear()
    yield
    compiled_orders._LOADED.clear()
    mp.undo()


@pytest.fixture(scope="module")
def points():
    pts = sample_box(1500, seed=24)
    for name, p in CORNERS.items():
        for k in pts:
            pts[k] = np.append(pts[k], p[k])
    return pts


def _errors(got, ref, pts, order, orders):
    """{key: |got - ref| / term size} (module docstring)."""
    s = state_d3.evaluate(**pts)
    scale_T = np.abs(s["tau0"] + s["theta"] * s["Delta_theta0"]) + pts["mu"] * s["pstar"]
    out = {}
    for n in orders:
        D0, DT, D = ref[f"D0_{n}"], ref[f"DT_{n}"], ref[f"D_{n}"]
        terms = (np.abs(s["xi"]) * scale_T + np.abs((D0 + D) * s["pstar"])) / np.abs(s["xi"] * D0)
        scales = {"D0": np.abs(D0), "DT": scale_T, "D": np.abs(D) + np.abs(s["Phi"] * DT), "Lambda": terms,
                  "Lambda_g": (np.abs(D0) + np.abs(D)) / np.abs(s["xi"] * D0), "detT": np.abs(ref[f"detT_{n}"]),
                  "rateT": np.abs(ref[f"rateT_{n}"])}
        for q, sc in scales.items():
            out[f"{q}_{n}"] = np.abs(got[f"{q}_{n}"] - ref[f"{q}_{n}"]) / sc
    return out


@pytest.mark.parametrize("order", [3, 8, GENERATED_ORDER])
@pytest.mark.parametrize("scene", ["full", "lambda"])
def test_compiled_scene_is_the_numpy_scene(points, order, scene):
    ref = sonine_gen.evaluate(**points, order=order, scene=scene)
    got = sonine_gen.evaluate(**points, order=order, scene=scene, method="compiled")
    assert set(got) == set(ref)
    orders = range(3, order + 1) if scene == "full" else (order,)
    err = _errors(got, ref, points, order, orders)
    regular = ~sonine_gen.validity(ref)["near_pole"]
    assert regular.mean() > 0.9
    bad = {k: (float(e[regular].max()), float(e.max())) for k, e in err.items()
           if not (e[regular].max() <= TOL_REGULAR and e.max() <= TOL_ALL)}
    assert not bad, bad
    for k in ref:  # the second-order keys pass through untouched
        if not any(k == f"{q}_{n}" for q in ("D0", "DU", "DT", "D", "Lambda", "Lambda_g", "detT", "rateT")
                   for n in orders):
            np.testing.assert_array_equal(got[k], ref[k])


def test_uncertified_rates_are_lapacks(points, monkeypatch):
    """Where the C routine cannot certify its root, the point's rateT_n is the numpy scene's
    (its own routine or LAPACK): forced here on every third point."""
    real = compiled_orders.scene()

    class Doubtful:
        PARAMS = real.PARAMS

        def unchecked(self, **args):
            out = real.unchecked(**args)
            for k in out:
                if k.startswith("certT_"):
                    out[k][::3] = 0.0
                if k.startswith("rateT_"):
                    out[k][::3] = -1e300  # must not survive
            return out

    monkeypatch.setitem(compiled_orders._LOADED, compiled_orders.SCENE, Doubtful())
    got = sonine_gen.evaluate(**points, order=6, method="compiled")
    ref = sonine_gen.evaluate(**points, order=6)
    for n in range(3, 7):
        np.testing.assert_allclose(got[f"rateT_{n}"][::3], ref[f"rateT_{n}"][::3], rtol=1e-13)


def test_compiled_method_errors():
    p = CORNERS["generic"]
    with pytest.raises(ValueError, match=r"method='compiled' exists for the generated orders 1\.\.10"):
        sonine_gen.evaluate(**p, order=GENERATED_ORDER + 1, method="compiled")
    with pytest.raises(ValueError, match="suspension"):
        sonine_gen.evaluate_dry(**{k: p[k] for k in ("mu", "omega", "alpha", "alpha0", "phi")}, order=4,
                                method="compiled")
    with pytest.raises(ValueError, match="method must be one of"):
        sonine_gen.segregation(**p, order=4, method="fortran")
    with pytest.raises(ValueError, match="reference_state='sonine'"):
        sonine_gen.evaluate(**p, order=4, method="compiled", reference_state="sonine")


def test_marginal_curve_compiled_is_the_numpy_one():
    """A plane of Fig. 17's kind at order 4 on a coarse grid: the same zeros from either scene,
    to 1e-9 in m0/m.  Zeros within 1e-3 (relative) of a pole of D^T* are left out: there a
    zero and a pole nearly coincide, the residual of 8.4 is ~5e-11 on either path, against
    ZERO_TOL = 1e-10, and rounding decides whether the point counts as confirmed."""
    kw = dict(alpha=0.8, alpha0=0.8, phi=0.1, tex=1.0, order=4, mu_range=(0.2, 20.0), n_mu=60)
    curves = [sonine_gen.marginal_curve([0.5, 1.5], **kw, method=m) for m in ("auto", "compiled")]

    def clear(c):
        poles = np.array([[om, mu] for om, mu, _ in c.poles])
        z = c.zeros
        near = [(np.abs(poles[:, 0] - om) == 0) & (np.abs(poles[:, 1] / mu - 1) < 1e-3) for om, mu in z[:, 1:3]]
        return z[~np.array([n.any() for n in near])][:, 1:3]

    a, b = (clear(c) for c in curves)
    assert a.shape == b.shape and a.shape[0] >= 3
    np.testing.assert_allclose(b, a, rtol=1e-9)
    np.testing.assert_allclose([p[:2] for p in curves[1].poles], [p[:2] for p in curves[0].poles], rtol=1e-9)


def test_dilute_scene_compiled_is_the_numpy_one():
    """evaluate_dilute (chi = chi0 = 1, no collisional transfer) through the same C scene."""
    p = dict(mu=np.array([0.3, 4.0, 50.0]), omega=np.array([1.0, 2.0, 0.7]), alpha=np.array([0.8, 0.9, 0.6]),
             alpha0=np.array([0.9, 0.7, 0.8]), lam=np.array([0.5, 2.0, 10.0]))
    a = sonine_gen.evaluate_dilute(**p, order=6)
    b = sonine_gen.evaluate_dilute(**p, order=6, method="compiled")
    assert set(a) == set(b)
    for n in range(3, 7):
        for q in ("D0", "DT", "D", "Lambda", "detT", "rateT"):
            np.testing.assert_allclose(b[f"{q}_{n}"], a[f"{q}_{n}"], rtol=1e-12, err_msg=f"{q}_{n}")
