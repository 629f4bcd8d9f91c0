"""The host's first-order problem (derivations/host_sonine.py) at N = 2 is Appendix A: nu_kappa*
(a7) and the source rows of a5 and a6, derived by the moment engine, equal the paper's forms
exactly for d = 2..5, and a form with one changed coefficient does not.  The q-polynomial
tables equal the exact engine at a numeric alpha to 40 digits."""

import mpmath as mp
import pytest
import sympy as sp

from derivations import host_sonine
from sonine_gen.engine.moments import laguerre_collision_matrix, laguerre_transfer_rows

alpha, phi, chi = sp.symbols("alpha phi chi", positive=True)


def paper(dim, wrong=False):
    """a7 and the numerators of a5, a6 per chi as printed in the paper (Appendix A)."""
    d = sp.Integer(dim)
    c = sp.Rational(3, 17) if wrong else sp.Rational(3, 16)
    nuk = 8 / (sp.sqrt(2) * (d + 2)) * sp.pi ** ((d - 1) / 2) / sp.gamma(d / 2) * (1 + alpha) / d * (
        (d - 1) / 2 + c * (d + 8) * (1 - alpha))
    src_a = 3 * 2 ** (d - 3) / (d + 2) * phi * (1 + alpha) ** 2 * (2 * alpha - 1)
    src_c = 3 * 2 ** (d - 2) / (d + 2) * phi * (1 + alpha) * alpha * (alpha - 1)
    return {"nu_kappa": nuk, "source_A": src_a, "source_C": src_c}


@pytest.mark.parametrize("dim", [2, 3, 4, 5])
def test_second_sonine_is_appendix_a(dim):
    derived = host_sonine.second_sonine(dim)
    for key, form in paper(dim).items():
        assert sp.simplify(derived[key] - form) == 0, key
    assert sp.simplify(derived["nu_kappa"] - paper(dim, wrong=True)["nu_kappa"]) != 0
    # the Fokker-Planck moment of the S mode is 3 gamma*, whatever theta: with the time
    # derivative -(2 gamma*/theta + zeta*/2) and 2.18 this is a5's gamma* - 3 zeta*/2
    assert sp.simplify(derived["fokker_planck"] - 3) == 0


def test_tables_are_the_exact_engine_at_numeric_alpha():
    n, a = 3, sp.Rational(7, 10)
    q = (1 + a) / 2
    with mp.workdps(40):
        qm = mp.mpf(q.p) / q.q
        L = host_sonine.collision_table(n)
        own = laguerre_collision_matrix(n, 1, 1, a, perturbed="tracer", dps=40)
        partner = laguerre_collision_matrix(n, 1, 1, a, perturbed="host", dps=40)
        kT, k1 = host_sonine.transfer_table(n)
        kTn = laguerre_transfer_rows(n, 1, 1, a, [sp.Rational(-3, 2), 1], dps=40)
        k1n = laguerre_transfer_rows(n, 1, 1, a, [1], dps=40)
        for k in range(n):
            for l_ in range(n):
                val = sum(c * qm**p for p, c in enumerate(L[k][l_]))
                assert abs(val + own[k, l_] + partner[k, l_]) < mp.mpf(10) ** -35 * (1 + abs(val))
            assert abs(sum(c * qm**p for p, c in enumerate(kT[k])) - kTn[k]) < mp.mpf(10) ** -35
            if k:  # stored as K^1/(1 - q), for the host's modes k >= 1
                k1v = (1 - qm) * sum(c * qm**p for p, c in enumerate(k1[k - 1]))
                assert abs(k1v - k1n[k]) < mp.mpf(10) ** -35
        # momentum is conserved: the L_0 row of the linearised operator vanishes at every q
        assert all(abs(c) < mp.mpf(10) ** -35 for l_ in range(n) for c in L[0][l_])


@pytest.mark.parametrize("dim, second, limit, tol", [(3, sp.Rational(45, 44), 1.025218, 2e-6),
                                                     (2, None, 1.0297, 1e-4)])
def test_order_n_in_general_d_is_the_hard_particle_conductivity(dim, second, limit, tol):
    """The host's collision tables at order N in d = 2 and 3 (elastic, dilute, no bath: the
    A equation is Lhat/sqrt(2) a = G e_1): a_N/a_2 is the Sonine sequence of the hard-particle
    thermal conductivity.  d = 3: 45/44 (Chapman-Cowling) towards 1.025218 (Pekeris-Alterman);
    d = 2: at N = 8 1.0297, the hard-disk factor of Gass (J. Chem. Phys. 54, 1898 (1971); the
    engine's first correction there is 39/38, which has no independent source here).  The steps
    shrink monotonically."""
    N = 8
    L = host_sonine.collision_table(N, dim=dim, dps=40)
    with mp.workdps(40):
        M = [[sum(L[k][l]) for l in range(N)] for k in range(N)]  # q = 1: the sum of the q-powers
        a = []
        for n in range(2, N + 1):
            A = mp.matrix([[M[k][l] for l in range(1, n)] for k in range(1, n)])
            a.append(mp.lu_solve(A, mp.matrix([1] + [0] * (n - 2)))[0])
        r = [x / a[0] for x in a]
        if second is not None:
            assert abs(r[1] - mp.mpf(second.p) / second.q) < mp.mpf(10) ** -35
        steps = [y - x for x, y in zip(r, r[1:])]
        assert all(s > 0 for s in steps) and all(t < s for s, t in zip(steps[1:], steps[2:]))
        assert abs(r[-1] - limit) < tol
