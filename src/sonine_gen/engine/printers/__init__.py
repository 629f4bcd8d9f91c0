"""Backends over the one evaluation plan (:mod:`sonine_gen.engine.plan`): numpy modules,
C99 sources, the LaTeX formula sheet.  A new backend is one more module here."""
