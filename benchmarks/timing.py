"""Timing helpers shared by the benchmark scripts (run as ``python benchmarks/<script>.py``, so this
folder is on sys.path). The machine is shared: the best of several batches is reported."""

from __future__ import annotations

import math
import time


def best_of(fn, n: int, repeats: int = 5) -> float:
    """Seconds per call of ``fn()``: the best of ``repeats`` batches of ``n`` calls."""
    best = math.inf
    for _ in range(repeats):
        t0 = time.perf_counter()
        for _ in range(n):
            fn()
        best = min(best, (time.perf_counter() - t0) / n)
    return best


def best_of_us(fn, n: int, repeats: int = 5) -> float:
    """Microseconds per call, after one warm-up call (JIT, caches)."""
    fn()
    return best_of(fn, n, repeats) * 1e6
