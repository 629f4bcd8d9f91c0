"""Does the grains' Sonine series converge where the first-order a2 met the DSMC? (issue 17)

For every distinct grain state of docs/dsmc/strong.json (alpha = 0.5 and 0.7; the grains do not
depend on the tracer), theta and a2..aK of ``validation.host_cumulants`` at K = 2..8, and at K = 4
with the products a_j a_k kept; writes docs/host_cumulants.md (about a minute).

    python -m reports.host_cumulants
"""

from __future__ import annotations

import json

import mpmath as mp

from reports.nongaussian import STRONG, ROOT
from sonine_gen.validation import host_cumulants as hc
from sonine_gen.validation import reference as ref

OUT = ROOT / "docs" / "host_cumulants.md"
ORDERS = range(2, 9)


def bath(p: dict) -> tuple[float, float]:
    """(lam, chi) of the point: the reduced drag of 2.20 and the contact value of 5.1."""
    st = ref._State(*(mp.mpf(p[k]) for k in ("mu", "omega", "alpha", "alpha0", "phi", "tex")))
    return float(st.lam()), float(ref.chi(mp.mpf(p["phi"])))


def main() -> str:
    states = sorted({(p["alpha"], p["phi"], p["tex"]): p for p in json.loads(STRONG.read_text())}.items())
    lines = ["# The grains' Sonine series at strong inelasticity (issue 17)", "",
             "Printed by `python -m reports.host_cumulants` from `validation/host_cumulants.py`: the grains'",
             "homogeneous steady state with f = fM (1 + a2 S2 + … + aK SK), the collision moments by",
             "product-Gauss quadrature of their defining integrals, linear in the cumulants (\"K = 4, products\":",
             "every a_j a_k kept). K = 2 is step 1 of `derivations/nongaussian.py`, K = 3 step 3.", "",
             "| α | φ | T_ex* | " + " | ".join(f"a2, K = {K}" for K in ORDERS) + " | a2, K = 4, products | θ, K = 8 | a3 | a4 | a5 |",
             "|" + "---|" * (3 + len(ORDERS) + 5)]
    for (al, phi, tex), p in states:
        lam, chi = bath(p)
        s = {K: hc.steady_state(al, lam, chi, K) for K in ORDERS}
        b = hc.steady_state(al, lam, chi, 4, bilinear=True)
        top = s[max(ORDERS)]
        lines.append(f"| {al:g} | {phi:g} | {tex:g} | " + " | ".join(f"{s[K]['a2']:.6f}" for K in ORDERS)
                     + f" | {b['a2']:.6f} | {top['theta']:.6f} | {top['a3']:+.1e} | {top['a4']:+.1e} | {top['a5']:+.1e} |")
    text = "\n".join(lines) + "\n"
    OUT.write_text(text)
    print(text)
    return text


if __name__ == "__main__":
    main()
