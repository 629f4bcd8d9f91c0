"""Printer: named tables of exact numbers to a numpy module (float64 arrays, each entry the
exact value rounded once to the nearest double, written with ``repr`` so that it reads back
bit for bit)."""

from __future__ import annotations

import sympy as sp

from sonine_gen.engine.printers.numpy_module import HEADER


def _row(values) -> str:
    """A row, or a nested list of rows (tables of more than two axes)."""
    if values and isinstance(values[0], (list, tuple)):
        return "[" + ", ".join(_row(v) for v in values) + "]"
    return "[" + ", ".join(repr(float(v)) for v in values) + "]"  # a Rational rounds once, exactly


def table_module(name: str, doc: str, tables: dict, producer: str) -> str:
    """``name``: the module's stem; ``tables``: table name -> list of rows of SymPy numbers."""
    lines = [HEADER.format(producer=producer, scene=name, sympy_version=sp.__version__)]
    lines.append('"""' + doc.strip() + '\n"""\n')
    lines.append("import numpy\n")
    for key, rows in tables.items():
        lines.append(f"{key} = numpy.array([")
        lines.extend(f"    {_row(r)}," for r in rows)
        lines.append("])")
        lines.append(f"{key}.flags.writeable = False\n")
    return "\n".join(lines)
