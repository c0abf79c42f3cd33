"""Benchmarks: medians on this machine, each against the floor it is compared with.

Each area has a module exposing ``measure(quick: bool = False) -> list[BenchRow]``;
``python -m decomplex_bt.bench`` runs them all and prints one Markdown table
(also written to ``bench/results.md``).
"""

from __future__ import annotations

import statistics
import time
from collections.abc import Callable
from dataclasses import dataclass


@dataclass
class BenchRow:
    """One line of the results table: a measured median and the floor it is compared with."""

    area: str
    what: str
    median: float
    unit: str
    floor_name: str = ""
    floor: float | None = None
    note: str = ""

    @property
    def ratio(self) -> float | None:
        if self.floor in (None, 0):
            return None
        return self.median / self.floor


def median_time(fn: Callable[[], object], repeats: int, warmup: int = 2) -> float:
    """Median wall seconds of ``fn()`` over ``repeats`` calls after ``warmup`` calls."""
    for _ in range(warmup):
        fn()
    samples = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        fn()
        samples.append(time.perf_counter() - t0)
    return statistics.median(samples)
