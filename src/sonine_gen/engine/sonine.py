"""Sonine moment systems and their truncations.

The moment equations of a linear integral equation, projected on the first N Sonine
polynomials, form an N x N linear system ``L x = b`` (b15, b18.1, b23 for N = 2).  The
k-th Sonine approximation is the solution of the leading k x k block with the right-hand
side truncated to k rows; quantities that vanish at lower order (the host's own Sonine
coefficients a*, c*, which are zero in the first Sonine approximation) are set to zero by
the caller through ``zero``.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import sympy as sp


@dataclass(frozen=True)
class SonineSystem:
    """``matrix`` (N x N) times the unknown Sonine coefficients equals ``rhs`` (N)."""

    matrix: sp.Matrix
    rhs: sp.Matrix
    #: symbols that vanish in truncations below the given order: {symbol: order}
    zero_below: dict = field(default_factory=dict)

    @property
    def size(self) -> int:
        return self.matrix.shape[0]

    def truncation(self, order: int) -> list[sp.Expr]:
        """Solution of the leading ``order`` x ``order`` block (Cramer's rule for order <= 3,
        so that the result is a plain ratio SymPy prints compactly)."""
        if not 1 <= order <= self.size:
            raise ValueError(f"order must be in [1, {self.size}], got {order}")
        zero = {s: 0 for s, k in self.zero_below.items() if order < k}
        A = self.matrix[:order, :order].xreplace(zero)
        b = self.rhs[:order, 0].xreplace(zero)
        det = A.det(method="berkowitz") if order <= 3 else None
        if det is not None:
            sol = []
            for j in range(order):
                Aj = A.copy()
                Aj[:, j] = b
                sol.append(Aj.det(method="berkowitz") / det)
            return sol
        return list(A.LUsolve(b))

    def determinant(self, order: int) -> sp.Expr:
        return self.matrix[:order, :order].det(method="berkowitz")
