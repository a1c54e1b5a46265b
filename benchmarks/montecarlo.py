"""Benchmark (not a test): Monte Carlo of the full model, 1,000,000 samples.

    python benchmarks/montecarlo.py

Prints the best of five runs; the README records the figure for this machine.
"""

from __future__ import annotations

import os
import time

from photocost import default_scenario
from photocost.core.job import Job
from photocost.core.montecarlo import monte_carlo


def main() -> None:
    scenario = default_scenario()
    values, sigmas = scenario.values(), scenario.sigmas()
    times = []
    for _ in range(5):
        start = time.perf_counter()
        result = monte_carlo(Job(values, sigmas), 1_000_000, seed=1)
        times.append(time.perf_counter() - start)
    print(
        f"Monte Carlo, 1,000,000 samples of the full model, {os.cpu_count()} cores: "
        f"best {min(times):.2f} s, median {sorted(times)[2]:.2f} s "
        f"(mean ${result.mean:,.0f}, sd ${result.sd:,.0f})"
    )


if __name__ == "__main__":
    main()
