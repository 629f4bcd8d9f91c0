"""Output helpers shared by the report scripts: markdown tables and CSV files."""

from __future__ import annotations

import csv
from pathlib import Path


def row(cells) -> str:
    """One markdown table row of already formatted cells."""
    return "| " + " | ".join(cells) + " |"


def table(header, rows) -> list[str]:
    """The lines of a markdown table: ``header`` cells, the rule, then ``rows`` of cells
    (already formatted)."""
    return [row(header), "|" + "---|" * len(header)] + [row(r) for r in rows]


def write_csv(path: Path, header, rows, fmt=str):
    """``rows`` (sequences in the order of ``header``) as CSV, each cell written as ``fmt(cell)``."""
    with open(path, "w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(header)
        for r in rows:
            w.writerow([fmt(x) for x in r])
