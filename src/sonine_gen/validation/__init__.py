"""Validation (mpmath, quadrature): the 50-digit reference from the defining equations,
direct quadratures of the collision integrals, the error measure, the paper's own LaTeX.
Independent of the fast path it checks; used by tests, benchmarks and reports only."""
