"""``evaluate`` at every Sonine order and the other scenes' entry points (numpy only).

Orders 1 and 2 are the generated modules; order N > 2 adds the N-th Sonine D0*, D_U*, D^T*,
D* and Lambda of :mod:`sonine_gen.runtime.higher_order`, at the steady state of the
generated ``state_d3`` (``state_dilute_d3``) scene and with the host at the same order
(:mod:`sonine_gen.runtime.host`), never the validation's reference.
"""

from __future__ import annotations

import numpy as np

import warnings

from sonine_gen.generated import host_d3, host_dilute_d3, sonine_tables_d3, state_d3, state_dilute_d3, state_dry_d3
from sonine_gen.generated import lambda_orders_d3, tracer_orders_d3
from sonine_gen.generated import tracer_d2 as _disks
from sonine_gen.generated import tracer_d3 as _general
from sonine_gen.generated import tracer_dilute_d3 as _dilute
from sonine_gen.generated import tracer_dry_d3 as _dry
from sonine_gen.runtime import higher_order, host, nongaussian, normal_solution
from sonine_gen.runtime.domain import check

OUTPUT_KEYS = _general.OUTPUT_KEYS
#: highest Sonine order of ``evaluate(order=N)``: the size of the generated exact tables
#: (derivations/sonine_tables.N_MAX, written there once)
MAX_ORDER = sonine_tables_d3.LAGUERRE.shape[0]
#: highest order of the generated N-th Sonine scenes (derivations/tracer_orders.N_ORDERS)
GENERATED_ORDER = tracer_orders_d3.N_ORDERS
#: how ``evaluate(order=N)`` forms the N-th orders: the generated scenes, the per-point
#: quadrature of the matrix elements (the independent check), the generated ones where
#: they exist and the quadrature, with a warning, above them, or the generated scenes'
#: compiled C version (runtime.compiled_orders; needs a C compiler, suspension only)
METHODS = ("auto", "generated", "quadrature", "compiled")


def _check_method(method, order, scene="full") -> str:
    """The path of :func:`_higher_orders` for ``method`` at ``order`` ("generated",
    "generated-lambda", "compiled", "compiled-lambda" or "quadrature"; ValueError if none)."""
    if method not in METHODS:
        raise ValueError(f"method must be one of {METHODS}, got {method!r}")
    if scene not in SCENES:
        raise ValueError(f"scene must be one of {SCENES}, got {scene!r}")
    if method == "compiled":
        if order > GENERATED_ORDER:
            raise ValueError(f"order {order}: method='compiled' exists for the generated orders 1..{GENERATED_ORDER}; "
                             f"orders {GENERATED_ORDER + 1}..{MAX_ORDER} need method='quadrature'")
        return "compiled-lambda" if scene == "lambda" else "compiled"
    if scene == "lambda":
        if method == "quadrature" or order > GENERATED_ORDER:
            raise ValueError(f"scene='lambda' is the generated Lambda-only scene: orders 1..{GENERATED_ORDER}, "
                             f"method 'auto' or 'generated' (got order {order!r}, method {method!r})")
        return "generated-lambda"
    if method == "quadrature":
        return "quadrature"
    if order <= GENERATED_ORDER:
        return "generated"
    if method == "generated":
        raise ValueError(f"order {order}: the generated N-th Sonine scenes exist for orders 1..{GENERATED_ORDER}; "
                         f"orders {GENERATED_ORDER + 1}..{MAX_ORDER} need method='quadrature'")
    warnings.warn(f"order {order} is above the generated orders 1..{GENERATED_ORDER}: the per-point quadrature "
                  "path is used (seconds per point; method='quadrature' says so explicitly)", stacklevel=3)
    return "quadrature"


def _check_order(order) -> None:
    host.check_order(order, 1, MAX_ORDER)


#: what ``evaluate(order=N, scene=...)`` forms at the N-th orders: every order 1..N, or only
#: the order-N keys that Lambda, the residual of 8.4 and the validity masks need (the
#: generated Lambda-only scene; host at order N only)
SCENES = ("full", "lambda")
LAMBDA_KEYS = ("Lambda", "Lambda_g", "D0", "DT", "D", "detT", "rateT")


#: the steady states ``evaluate`` can rest on: the paper's (both species Maxwellian) or the
#: first-order Sonine one with the fourth cumulants a2, a2_0 (runtime.nongaussian, issue 17)
REFERENCE_STATES = ("gaussian", "sonine")


def evaluate(mu, omega, alpha, alpha0, phi, tex, order=2, method="auto", scene="full", reference_state="gaussian",
             domain="tested"):
    """All outputs of the general d = 3 scene (see :mod:`sonine_gen.generated.tracer_d3`).

    Parameters broadcast like numpy arrays: ``mu`` = m0/m, ``omega`` = sigma0/sigma,
    ``alpha``, ``alpha0`` coefficients of restitution in (0, 1], ``phi`` volume fraction in
    (0, 0.6), ``tex`` = T_ex* > 0.  Returns a dict of float64 arrays with the keys
    ``OUTPUT_KEYS``; raises ValueError naming the parameter for invalid input.

    ``relax_ratio`` flags the Delta_theta0 resonance: D^T*, D* and Lambda have a pole where it
    is 1; :func:`validity` gives the masks, :func:`mask_affected` NaNs them out
    (docs/resonance.md).  ``Lambda_k + g* Lambda_g_k`` is the segregation factor 8.3.

    ``order`` = N > 2 adds ``D0_3 .. D0_N``, ``DU_3 .. DU_N`` and, up to the host's highest
    order ``host.MAX_HOST_ORDER``, ``DT_n``, ``D_n``, ``Lambda_n``, ``Lambda_g_n``: the n-th
    Sonine approximations of :mod:`sonine_gen.runtime.higher_order` with the host at order n
    (quadrature of the matrix elements, per point), and ``detT_n``, ``rateT_n``: the
    determinant and the slowest rate of the n-th order D^T* system per its Gram matrix
    (``transport_from_moments``; detT_1 is the first-Sonine rate).  ``order`` = 1 drops the
    second-Sonine keys.

    ``method`` (:data:`METHODS`): ``"auto"`` takes orders up to ``GENERATED_ORDER`` from the
    generated scenes (``generated/tracer_orders_d3.py``: closed-form moments, batched solves,
    tens of microseconds per point) and higher ones from the per-point quadrature of
    :mod:`sonine_gen.runtime.higher_order` with a warning; ``"generated"`` raises ValueError
    above ``GENERATED_ORDER``; ``"quadrature"`` always takes the quadrature (the independent
    check of the generated scenes; seconds per point); ``"compiled"`` takes the generated
    orders from their C version (``generated/tracer_orders_d3.c``, compiled with the system C
    compiler on first use and cached; :mod:`sonine_gen.runtime.compiled_orders`): the same
    numbers to ~1e-15, about half the cost at N = 8 (docs/nth_order_scenes.md), suspension
    only.  ``scene="lambda"`` (:data:`SCENES`):
    of the N-th orders only ``Lambda_N``, ``Lambda_g_N``, ``D0_N``, ``DT_N``, ``D_N``,
    ``detT_N``, ``rateT_N`` (:data:`LAMBDA_KEYS`; what ``marginal_curve`` needs), from the
    Lambda-only generated scene, about a third of the full cost.

    ``reference_state`` (:data:`REFERENCE_STATES`): ``"gaussian"`` is the paper's steady state
    (both species Maxwellian); ``"sonine"`` solves theta, tau0 and the fourth cumulants ``a2``,
    ``a2_0`` together (:func:`sonine_gen.runtime.nongaussian.state`, docs/non_gaussian_state.md) and returns the keys
    that are derived on it: :data:`SONINE_KEYS`, ``D0_n``, ``DU_n`` for n = 1..order
    (generated orders only) and the first Sonine order of D^T*, D* and Lambda (``DT_1``,
    ``D_1``, ``Lambda_1``, ``Lambda_g_1``, ``detT_1``) with the normal solution's derivatives
    of the four-equation state (:data:`SONINE_FIRST_ORDER_KEYS`,
    :mod:`sonine_gen.runtime.normal_solution`).  Their higher orders need the grains' own
    first-order distribution on that state and are not formed.

    ``domain`` (:data:`sonine_gen.runtime.domain.DOMAINS`): with ``"tested"`` (the default),
    inputs outside the tested float64 domain (:data:`sonine_gen.runtime.domain.TESTED`) raise
    ValueError naming the parameter and its range; ``"any"`` admits the scene's whole
    mathematical domain (limits such as T_ex* -> oo), untested far out.
    """
    check(domain, mu=mu, omega=omega, alpha=alpha, alpha0=alpha0, phi=phi, tex=tex)
    return _evaluate(mu, omega, alpha, alpha0, phi, tex, order, method, scene, reference_state)


def _evaluate(mu, omega, alpha, alpha0, phi, tex, order=2, method="auto", scene="full", reference_state="gaussian"):
    """:func:`evaluate` with ``domain="any"`` (the runtime's own searches, e.g. marginal_curve's
    secant steps, which may leave the box between grid points)."""
    _check_order(order)
    if reference_state not in REFERENCE_STATES:
        raise ValueError(f"reference_state must be one of {REFERENCE_STATES}, got {reference_state!r}")
    path = _check_method(method, order, scene)
    if reference_state == "sonine":
        return _on_sonine_state(dict(mu=mu, omega=omega, alpha=alpha, alpha0=alpha0, phi=phi, tex=tex), order, path)
    out = _general.evaluate(mu=mu, omega=omega, alpha=alpha, alpha0=alpha0, phi=phi, tex=tex)
    if order == 2:
        return out
    if order < 2:
        return {k: v for k, v in out.items() if not k.endswith("_2")}
    state = state_d3.evaluate(mu=mu, omega=omega, alpha=alpha, alpha0=alpha0, phi=phi, tex=tex)
    hs = host_d3.evaluate(alpha=alpha, phi=phi, tex=tex)
    inputs = dict(mu=mu, omega=omega, alpha=alpha, alpha0=alpha0, phi=phi)
    return _higher_orders(order, out, inputs, state, hs, path=path)


def _higher_orders(order: int, out: dict, inputs: dict, state: dict, hs: dict, dry: bool = False,
                   path: str = "generated") -> dict:
    """``out`` with the orders 3..``order`` (see :func:`evaluate`; from 2 for ``dry``): the
    host vectors for all points at once, then the tracer's systems, for all points at once
    (``path`` "generated") or per point ("quadrature")."""
    shape = out["tau0"].shape
    full = {k: np.broadcast_to(np.asarray(v, dtype=float), shape) for k, v in inputs.items()}
    host_state = {k: np.broadcast_to(hs[k], shape) if k in hs else np.zeros(shape)
                  for k in host.STATE_KEYS}
    if "chi" not in hs:  # dilute: chi = 1, no collisional transfer
        host_state["chi"] = np.ones(shape)
    n_host = min(order, host.MAX_HOST_ORDER)
    keys = [k for k in higher_order.STATE_KEYS if k != "chi0"]  # chi0 = 1 where the scene lacks it
    if dry:  # no bath, no Delta_theta0 (docs/dry_reference.md)
        state = {**state, **{k: np.zeros(shape) for k in ("gamma", "gamma0", "Delta_theta0")}, "theta": np.ones(shape)}
    if path == "generated-lambda":
        return _lambda_scene(order, out, full, state, keys, host_state, dry)
    if path.startswith("compiled"):
        return _compiled(order, out, full, state, host_state, dry, path == "compiled")
    vectors = host.solve_orders(range(2, n_host + 1), alpha=full["alpha"], **host_state, dry=dry) if n_host > 1 else {}
    if path == "generated":
        st = {k: state[k] for k in keys}
        st["chi0"] = state["chi0"] if "chi0" in state else np.ones(shape)
        gen = tracer_orders_d3.evaluate_unchecked(**{k: full[k] for k in ("mu", "omega", "alpha0", "phi")}, **st,
                                        host=vectors, order=order, dry=dry)
        res = {k: np.stack([gen[f"{k}_{n}"] for n in range(1, order + 1)]) for k in ("D0", "DT", "D", "detT", "rateT")}
        return _fill(order, out, res, dry, n_host)
    res = {k: np.zeros((order,) + shape) for k in ("D0", "DT", "D", "detT", "rateT")}
    for idx in np.ndindex(shape):
        p = {k: float(full[k][idx]) for k in ("mu", "omega", "alpha0", "phi")}
        st = {k: float(state[k][idx]) for k in keys}
        st["chi0"] = float(state["chi0"][idx]) if "chi0" in state else 1.0
        hv = {n: (a[idx], c[idx]) for n, (a, c) in vectors.items()}
        r = higher_order.transport_orders(order, hv, **p, **st, dry=dry)
        for k in res:
            res[k][(slice(0, len(r[k])),) + idx] = r[k]
    return _fill(order, out, res, dry, n_host)


#: the keys of ``evaluate(reference_state="sonine")`` besides D0_n, DU_n (runtime.nongaussian)
SONINE_KEYS = nongaussian.STATE_KEYS
#: and its first-order D^T*, D*, Lambda with the normal solution's derivatives (runtime.normal_solution)
SONINE_FIRST_ORDER_KEYS = normal_solution.KEYS


def _on_sonine_state(inputs: dict, order: int, path: str) -> dict:
    """:data:`SONINE_KEYS`, :data:`SONINE_FIRST_ORDER_KEYS`, ``D0_1..D0_order`` and
    ``DU_1..DU_order`` on the Sonine state."""
    if path != "generated":
        raise ValueError(f"reference_state='sonine' is formed from the generated scenes: scene='full', method "
                         f"'auto' or 'generated', orders 1..{GENERATED_ORDER} (got path {path!r}, order {order})")
    flat, parts = nongaussian.solve_flat(**inputs)
    shape = flat.pop("shape")
    out = {k: flat[k].reshape(shape) for k in SONINE_KEYS}
    out.update({k: v.reshape(shape) for k, v in normal_solution.transport(flat, parts).items()})
    if order > 1:
        d0, du = nongaussian.d0_orders(flat, parts["mu"], parts["omega"], parts["alpha0"], order)
    else:  # the first order's sources are the Maxwellian's on any isotropic state (4.12)
        d0, du = [flat["D0_1"]], [((flat["gamma0"] - flat["gamma"]) / flat["tau0"]) * flat["D0_1"]]
    for n, (v, u) in enumerate(zip(d0, du), 1):
        out[f"D0_{n}"], out[f"DU_{n}"] = v.reshape(shape), u.reshape(shape)
    return out


def _lambda_scene(order, out, full, state, keys, host_state, dry) -> dict:
    """``out`` with the order-``order`` keys of the Lambda-only scene (:data:`LAMBDA_KEYS`)."""
    shape = out["tau0"].shape
    st = {k: state[k] for k in keys}
    st["chi0"] = state["chi0"] if "chi0" in state else np.ones(shape)
    vectors = host.solve_orders((order,), alpha=full["alpha"], **host_state, dry=dry) if order > 1 else {}
    gen = lambda_orders_d3.evaluate_unchecked(**{k: full[k] for k in ("mu", "omega", "alpha0", "phi")}, **st, host=vectors,
                                    order=order, dry=dry)
    out.update(gen)
    return out


def _compiled(order, out, full, state, host_state, dry, all_orders) -> dict:
    """``out`` with the N-th orders of the compiled C scene (runtime.compiled_orders): every
    order as :func:`_fill`, or the Lambda-only scene's keys at ``order``."""
    if dry:
        raise ValueError("method='compiled' is the suspension's scene; the dry mixture needs method 'auto' or 'generated'")
    from sonine_gen.runtime import compiled_orders

    st = dict(state)
    st.setdefault("chi0", np.ones(out["tau0"].shape))
    res = compiled_orders.transport(order, full, st, host_state, all_orders)
    if all_orders:
        return _fill(order, out, {k: [v[n] for n in range(1, order + 1)] for k, v in res.items()}, dry, order)
    for k in ("D0", "DT", "D", "detT", "rateT"):
        out[f"{k}_{order}"] = res[k][order]
    out[f"Lambda_{order}"], out[f"Lambda_g_{order}"] = segregation_factors(
        res["DT"][order], res["D0"][order], res["D"][order], state["pstar"], state["xi"])
    return out


def _fill(order: int, out: dict, res: dict, dry: bool, n_host: int) -> dict:
    """``out`` with the keys of orders 3..``order`` (2.. for ``dry``) from ``res`` (per
    quantity, the orders stacked on the first axis)."""
    # D_U*[N] = (gamma0* - gamma*)/tau0 D0*[N] at every order (higher_order's docstring); the
    # ratio from the first order, whose gamma0* - gamma* the model forms without cancellation
    first = 2 if dry else 3
    for n in range(first, order + 1):
        out[f"D0_{n}"] = res["D0"][n - 1]
        if "DU_1" in out:
            out[f"DU_{n}"] = out["DU_1"] / out["D0_1"] * res["D0"][n - 1]
    for n in range(first, n_host + 1):
        out[f"DT_{n}"], out[f"D_{n}"] = res["DT"][n - 1], res["D"][n - 1]
        out[f"detT_{n}"], out[f"rateT_{n}"] = res["detT"][n - 1], res["rateT"][n - 1]
        out[f"Lambda_{n}"], out[f"Lambda_g_{n}"] = segregation_factors(
            out[f"DT_{n}"], out[f"D0_{n}"], out[f"D_{n}"], out["pstar"], out["xi"])
    return out


def segregation_factors(DT, D0, D, pstar, xi):
    """(Lambda_k, Lambda_g_k) of 8.3 from the k-th Sonine D^T*, D0*, D*:
    Lambda = [xi D^T* - (D0* + D*) p*]/(xi D0*) + g* [-(D0* + D*)/(xi D0*)]."""
    return (xi * DT - (D0 + D) * pstar) / (xi * D0), -(D0 + D) / (xi * D0)


#: meanings of the N-th order keys that have no second-order counterpart of the same form
ORDER_N = {
    "detT": "determinant of G0^-1 R_T, the n x n D^T* system in the Laguerre basis per its Gram matrix "
            "(its zeros are the poles of D^T*[n]), Sonine order {n}",
    "rateT": "smallest real part of the eigenvalues of G0^-1 R_T: the slowest relaxation of the tracer's velocity "
             "moments against the growth of grad T (<= 0: D^T* in doubt), Sonine order {n}",
}


def describe(key: str) -> str:
    """What an output key of :func:`evaluate` means (the generated ``OUTPUTS``; the N-th
    order keys take the meaning of their second-order key, or of :data:`ORDER_N`; a2, a2_0:
    runtime.nongaussian.CUMULANTS)."""
    if key in _general.OUTPUTS:
        return _general.OUTPUTS[key]
    if key in nongaussian.CUMULANTS:
        return nongaussian.CUMULANTS[key]
    if key in state_d3.OUTPUTS:
        return state_d3.OUTPUTS[key]
    base, _, n = key.rpartition("_")
    if n.isdigit() and base in ORDER_N:
        return ORDER_N[base].format(n=n)
    second = _general.OUTPUTS.get(f"{base}_2", "")
    return second.replace(", 2nd Sonine", f", Sonine order {n}") if n.isdigit() and second else ""


def evaluate_dilute(mu, omega, alpha, alpha0, lam, order=2, method="auto", scene="full"):
    """All outputs of the dilute scene (phi -> 0 at fixed lambda of 2.20); same keys, and
    ``order``, ``method``, ``scene`` as in :func:`evaluate`."""
    _check_order(order)
    path = _check_method(method, order, scene)
    out = _dilute.evaluate(mu=mu, omega=omega, alpha=alpha, alpha0=alpha0, lam=lam)
    if order == 2:
        return out
    if order < 2:
        return {k: v for k, v in out.items() if not k.endswith("_2")}
    state = state_dilute_d3.evaluate(mu=mu, omega=omega, alpha=alpha, alpha0=alpha0, lam=lam)
    hs = host_dilute_d3.evaluate(alpha=alpha, lam=lam)
    return _higher_orders(order, out, dict(mu=mu, omega=omega, alpha=alpha, alpha0=alpha0, phi=0.0), state, hs,
                          path=path)


def evaluate_disks(mu, omega, alpha, alpha0, phi, lam, lam0):
    """Hard disks (d = 2), see :mod:`sonine_gen.generated.tracer_d2`: inputs as the d = 3
    scene but the reduced drags ``lam``, ``lam0`` instead of T_ex* (R(phi) is not known for
    disks), ``phi`` in (0, 0.8); all keys except ``D_1``, ``D_2``."""
    return _disks.evaluate(mu=mu, omega=omega, alpha=alpha, alpha0=alpha0, phi=phi, lam=lam, lam0=lam0)


def evaluate_dry(mu, omega, alpha, alpha0, phi, order=1, method="auto", scene="full"):
    """The dry granular mixture (no gas phase; homogeneous cooling state), first Sonine:
    ``tau0, zeta, zeta0, nu1, D0_1, D_1, DT_1, Phi, detT_1, pstar, xi, Lambda_1, Lambda_g_1``
    (:mod:`sonine_gen.generated.tracer_dry_d3`, docs/dry_reference.md).  ``order`` = N >= 2
    adds ``D0_n``, ``DT_n``, ``D_n``, ``Lambda_n``, ``Lambda_g_n``, ``detT_n``, ``rateT_n``
    for n = 2..N (N <= host.MAX_HOST_ORDER for D^T*, D*) with the dry host at order n
    (:func:`sonine_gen.runtime.host.host_dry`); ``method``, ``scene`` as in :func:`evaluate`."""
    _check_order(order)
    path = _check_method(method, order, scene)
    out = _dry.evaluate(mu=mu, omega=omega, alpha=alpha, alpha0=alpha0, phi=phi)
    if order == 1:
        return out
    state = state_dry_d3.evaluate(mu=mu, omega=omega, alpha=alpha, alpha0=alpha0, phi=phi)
    return _higher_orders(order, out, dict(mu=mu, omega=omega, alpha=alpha, alpha0=alpha0, phi=phi), state,
                          host.dry_state(alpha, phi), dry=True, path=path)
