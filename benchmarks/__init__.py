"""Benchmarks (``make bench``, ``make maps``, ``make accuracy``): ``python -m benchmarks.<name>``."""
