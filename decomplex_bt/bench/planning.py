"""Benchmark of planning: the same instructions in the apartment and in a 200-object world.

Each instruction is a hand-built Interpretation (:mod:`decomplex_bt.planning.samples`),
so the numbers measure grounding and pyperplan only. The large world is the
apartment plus 20 generated rooms and 200 objects; the floor is the
apartment, and a ratio near 1 says the per-task problems stay small.
"""

from __future__ import annotations

import statistics
import time
from collections.abc import Callable
from functools import partial

from decomplex_bt.bench import BenchRow


def interleaved_medians(fns: list[Callable[[], object]], repeats: int, warmup: int = 2) -> list[float]:
    """Median wall seconds of each function, timed in turn so load on the machine hits all alike."""
    for _ in range(warmup):
        for fn in fns:
            fn()
    samples: list[list[float]] = [[] for _ in fns]
    for _ in range(repeats):
        for i, fn in enumerate(fns):
            t0 = time.perf_counter()
            fn()
            samples[i].append(time.perf_counter() - t0)
    return [statistics.median(s) for s in samples]


def measure(quick: bool = False) -> list[BenchRow]:
    """Median planning ms per instruction in both worlds, and over all instructions."""
    from decomplex_bt.contract.world import generate_world, load_world
    from decomplex_bt.planning import samples
    from decomplex_bt.planning.planner import plan_interpretation

    apartment = load_world("apartment")
    large = generate_world(20, 200, seed=0, base=apartment)
    repeats = 5 if quick else 31
    rows: list[BenchRow] = []
    totals = {apartment.name: 0.0, large.name: 0.0}
    for make in samples.APARTMENT_SAMPLES:
        interp = make()
        medians = interleaved_medians([partial(plan_interpretation, interp, w) for w in (apartment, large)], repeats)
        ms = {w.name: m * 1000 for w, m in zip((apartment, large), medians)}
        for name, value in ms.items():
            totals[name] += value
        n_tasks = len(interp.tasks)
        label = interp.instruction if len(interp.instruction) <= 60 else interp.instruction[:57] + "..."
        rows.append(BenchRow("planning", f"plan '{label}' (apartment)", ms[apartment.name], "ms", note=f"{n_tasks} tasks"))
        rows.append(
            BenchRow(
                "planning", f"plan '{label}' (+20 rooms, +200 objects)", ms[large.name], "ms",
                floor_name="same in apartment", floor=ms[apartment.name], note=f"{n_tasks} tasks",
            )
        )
    n = len(samples.APARTMENT_SAMPLES)
    rows.append(
        BenchRow(
            "planning", "mean of the medians (+20 rooms, +200 objects)", totals[large.name] / n, "ms",
            floor_name="apartment", floor=totals[apartment.name] / n, note=f"{n} instructions, {len(large.objects)} objects",
        )
    )
    return rows
