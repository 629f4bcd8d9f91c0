"""The runtime (numpy only): evaluation at every Sonine order, segregation, validity,
sweeps and the compiled loader, all over the committed ``sonine_gen.generated`` modules.
Imports neither SymPy nor mpmath, and never :mod:`sonine_gen.validation`
(tests/runtime/test_contract.py checks it in a fresh interpreter)."""
