"""The engine (needs SymPy): scenes, the moment engine in general d, Sonine truncations,
l'Hopital derivatives of the steady state, limit scenes, the shared evaluation plan and its
printers (numpy, C, LaTeX).  Knows no figure and no closure: the physics is in
``derivations/``.  May import SymPy, numpy and :mod:`sonine_gen.runtime`'s interface
modules (the C ABI, the generated runtime it copies); never validation or simulation."""
