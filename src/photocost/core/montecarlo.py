"""Monte Carlo: the distribution of a model output when the inputs are independent normals.

The linear sigma of :mod:`photocost.core.uncertainty` is exact only for a model that is linear over
the inputs' spread; Monte Carlo shows what the non-linear model does with the same inputs, and
the two are compared (a difference over 10 % is worth a warning).

Samples that break a limit of validity the model's equations cannot survive (fewer than one
monument fitting the 8-hour day, where [23] gives negative or runaway monumentation days) are
counted and excluded from the statistics, with the rule that excluded them.

Inputs whose physical range is bounded (costs and counts ≥ 0, speeds > 0, fractions 0–1) are
drawn from the normal truncated to that range: a draw outside it is redrawn. The result counts
the samples in which at least one input was redrawn.
"""

from __future__ import annotations

import os
import sys
from collections.abc import Callable, Mapping
from concurrent.futures import ThreadPoolExecutor
from contextlib import nullcontext
from dataclasses import dataclass

import numpy as np

from .catalogue import input_spec
from .errors import SamplingError
from .limits import MONUMENT_DAY_RULE, monument_day_broken
from .model import evaluate

__all__ = ["PERCENTILES", "MonteCarloResult", "monte_carlo", "sample_inputs"]

PERCENTILES = (10, 50, 80, 90)
#: Samples evaluated in one call; bounds memory, and fixes how a seed maps to samples.
CHUNK = 125_000
#: Redraw rounds before an input is declared impossible to sample within its range.
MAX_REDRAWS = 200
#: The relative difference of Monte Carlo and linear sigma above which the result warns.
SIGMA_TOLERANCE = 0.10


@dataclass(frozen=True)
class MonteCarloResult:
    """Summary of ``n`` samples of one output."""

    output: str
    n: int
    seed: int | None
    mean: float
    sd: float
    percentiles: Mapping[float, float]
    truncated: Mapping[str, int]  # redrawn draws per input
    samples_affected: int  # samples in which at least one input was redrawn
    undefined: int  # samples where the output is undefined (NaN)
    excluded: int = 0  # samples that broke a limit of validity, left out of the statistics
    exclusion_rule: str = MONUMENT_DAY_RULE

    def summary(self) -> dict[str, float]:
        """``mean``, ``sd`` and each percentile as ``p10``, ``p50``, ... (those asked for)."""
        out = {"mean": self.mean, "sd": self.sd}
        out.update({f"p{p:g}": v for p, v in self.percentiles.items()})
        return out

    def sigma_warning(self, linear_sigma: float) -> str | None:
        """A sentence when Monte Carlo and linear sigma differ by more than 10 %."""
        if linear_sigma == 0 and self.sd == 0:
            return None
        reference = linear_sigma if linear_sigma else self.sd
        difference = abs(self.sd - linear_sigma) / reference
        if difference <= SIGMA_TOLERANCE:
            return None
        return (
            f"Monte Carlo sigma of {self.output} ({self.sd:,.0f}) differs from the linear sigma "
            f"({linear_sigma:,.0f}) by {difference:.0%}: the model is not linear over the inputs' "
            "spread, so quote the Monte Carlo percentiles"
        )


def _bounds(symbol: str) -> tuple[float, bool, float | None]:
    spec = input_spec(symbol)
    return spec.lower, spec.lower_open, spec.upper


def _outside(draw: np.ndarray, lower: float, lower_open: bool, upper: float | None) -> np.ndarray:
    bad = draw <= lower if lower_open else draw < lower
    if upper is not None:
        bad |= draw > upper
    return bad


def sample_inputs(
    values: Mapping[str, float],
    sigmas: Mapping[str, float],
    n: int,
    rng: np.random.Generator,
) -> tuple[dict[str, float | np.ndarray], dict[str, int], np.ndarray]:
    """Draw ``n`` samples: inputs with a sigma become arrays, the others stay scalars.

    Returns the samples, the number of redrawn draws per input, and a boolean mask of the
    samples in which something was redrawn.
    """
    samples: dict[str, float | np.ndarray] = {}
    redrawn: dict[str, int] = {}
    affected = np.zeros(n, dtype=bool)
    for symbol, mean in values.items():
        sigma = sigmas[symbol]
        if sigma == 0:
            samples[symbol] = mean
            continue
        draw = mean + sigma * rng.standard_normal(n)
        lower, lower_open, upper = _bounds(symbol)
        bad = _outside(draw, lower, lower_open, upper)
        count = int(bad.sum())
        if count:
            affected |= bad
            for _ in range(MAX_REDRAWS):
                idx = np.flatnonzero(bad)
                if idx.size == 0:
                    break
                draw[idx] = mean + sigma * rng.standard_normal(idx.size)
                bad[idx] = _outside(draw[idx], lower, lower_open, upper)
            else:
                raise SamplingError(symbol, mean, sigma, input_spec(symbol).rule)
        redrawn[symbol] = count
        samples[symbol] = draw
    return samples, redrawn, affected


def monte_carlo(
    values: Mapping[str, float],
    sigmas: Mapping[str, float],
    n: int = 100_000,
    seed: int | None = None,
    output: str = "TPCOST",
    progress: Callable[[int], None] | None = None,
    percentiles: tuple[float, ...] = PERCENTILES,
) -> MonteCarloResult:
    """Sample the inputs ``n`` times and summarise ``output``; ``progress(k)`` after each chunk.

    ``percentiles`` (0-100) are the ones reported, P10, P50, P80 and P90 by default.
    """
    if n < 2:
        raise ValueError(f"n = {n}: Monte Carlo needs at least 2 samples")
    bad = [p for p in percentiles if not 0 < p < 100]
    if bad:
        raise ValueError(f"percentile {bad[0]:g}: a percentile must be between 0 and 100")
    results = np.empty(n)
    broken = np.zeros(n, dtype=bool)
    redrawn: dict[str, int] = {}
    affected = 0
    starts = range(0, n, CHUNK)
    # one generator per chunk, spawned from the seed: the samples do not depend on how many
    # threads run the chunks or in which order they finish
    streams = np.random.SeedSequence(seed).spawn(len(starts))

    def run_chunk(k: int) -> tuple[int, int, dict[str, int], int]:
        start = starts[k]
        size = min(CHUNK, n - start)
        rng = np.random.Generator(np.random.PCG64DXSM(streams[k]))
        samples, chunk_redrawn, chunk_affected = sample_inputs(values, sigmas, size, rng)
        results[start : start + size] = np.broadcast_to(evaluate(samples)[output], (size,))
        broken[start : start + size] = np.broadcast_to(monument_day_broken(samples), (size,))
        return start, size, chunk_redrawn, int(chunk_affected.sum())

    # numpy releases the GIL while it draws and computes, so chunks run in parallel on threads;
    # in the browser (Pyodide, xlwings Lite) there are no threads
    workers = 1 if sys.platform == "emscripten" else min(len(starts), os.cpu_count() or 1)
    with ThreadPoolExecutor(max_workers=workers) if workers > 1 else nullcontext() as pool:
        mapped = (pool.map if pool is not None else map)(run_chunk, range(len(starts)))
        for _, size, chunk_redrawn, chunk_affected in mapped:
            for symbol, count in chunk_redrawn.items():
                redrawn[symbol] = redrawn.get(symbol, 0) + count
            affected += chunk_affected
            if progress is not None:
                progress(size)
    undefined = np.isnan(results)
    defined = results[~undefined & ~broken]
    if defined.size >= 2:
        mean, sd = float(defined.mean()), float(defined.std(ddof=1))
        pct = {
            p: float(v)
            for p, v in zip(percentiles, np.percentile(defined, percentiles), strict=True)
        }
    else:
        mean = sd = float("nan")
        pct = dict.fromkeys(percentiles, float("nan"))
    return MonteCarloResult(
        output=output,
        n=n,
        seed=seed,
        mean=mean,
        sd=sd,
        percentiles=pct,
        truncated={k: v for k, v in redrawn.items() if v},
        samples_affected=affected,
        undefined=int(undefined.sum()),
        excluded=int((broken & ~undefined).sum()),
    )
