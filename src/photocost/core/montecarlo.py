"""Monte Carlo: the distribution of a model output over the inputs' distributions.

The linear sigma of :mod:`photocost.core.uncertainty` is exact only for a model that is linear over
the inputs' spread; Monte Carlo shows what the non-linear model does with the same inputs, and
the two are compared (a difference over 10 % is worth a warning).

Trial ``t`` draws input number ``k`` (its place in the catalogue, 1-37, then 38... for the
inputs beyond the paper's a job states: :func:`~.catalogue.variable`) from the uniform
``hdr_uniform(t, k, seed)`` of :mod:`photocost.core.hdr`, through the inverse CDF of the input's
normal truncated to its physical range (costs and counts ≥ 0, speeds > 0, fractions 0-1):

    x = value + sigma · NORMSINV(lo + u · (hi − lo)),   lo, hi = NORMSDIST((bound − value) / sigma)

The workbook's Risk sheet writes the same in formulas, so the same trials and seed give the same
draws in Python, in the add-in and in Excel or LibreOffice.

Trials that break a limit of validity the model's equations cannot survive (fewer than one
monument fitting the 8-hour day, where [23] gives negative or runaway monumentation days) are
counted and excluded from the statistics, with the rule that excluded them.

An input may instead have a distribution an estimator states, and inputs may move together in
groups (:mod:`photocost.core.draws`): drawn from the same uniforms by their own inverse CDFs.
Without them (a :class:`~.job.Job`'s default draws) every draw is the paper's independent
normal, bit for bit.

A firm's calibration (:mod:`photocost.core.calibration`) adds its factors to each trial, drawn
from their own variables of the same stream, and the output :data:`~.calibration.PRICED`
(CTPCOST, the direct cost with them); the inputs' draws do not change.
"""

from __future__ import annotations

import math
import os
import sys
from collections.abc import Callable, Mapping
from concurrent.futures import ThreadPoolExecutor
from contextlib import nullcontext
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from .calibration import PRICED
from .catalogue import SIDES, input_spec, variable
from .distributions import NORMAL, Spread, quantile, spread_mass
from .draws import FACTOR_VARIABLE, copula
from .errors import SamplingError
from .hdr import MAX_SEED, MAX_TRIAL, TrialBlock
from .job import Job
from .limits import MONUMENT_DAY_RULE, monument_day_broken
from .model import evaluate
from .normal import inv_cdf

__all__ = [
    "DEFAULT_SEED",
    "DEFAULT_TRIALS",
    "PERCENTILES",
    "MonteCarloResult",
    "TrialTable",
    "monte_carlo",
    "monte_carlo_of",
    "range_mass",
    "sample_inputs",
    "trial_table",
    "truncation",
]

PERCENTILES = (10, 50, 80, 90)
#: the seed when none is given: the workbook's Risk sheet starts with it too
DEFAULT_SEED = 1
#: the trials of the workbook's Risk sheet and of the bid's Monte Carlo contingency
DEFAULT_TRIALS = 1_000
#: trials evaluated in one block: large enough that two threads run numpy without waiting on the GIL
CHUNK = 65_536
#: a normal with less than this share inside the input's valid range cannot be sampled
MIN_MASS = 1e-6
#: the relative difference of Monte Carlo and linear sigma above which the result warns
SIGMA_TOLERANCE = 0.10


NAN = float("nan")


def counted_percentile(kept: np.ndarray, unpriced: int, p: float) -> float:
    """Percentile ``p`` (0-100) of the sorted priced outcomes ``kept`` and ``unpriced`` more
    that cost more than every one of them, interpolated as PERCENTILE does (rank (n − 1)·p
    from 0): numpy's own when every trial is priced; infinite where the percentile reaches
    an unpriced trial (the bid cannot be priced there)."""
    if not unpriced:
        return float(np.percentile(kept, p))
    n = kept.size + unpriced
    rank = (n - 1) * p / 100
    below = math.floor(rank)
    if below >= kept.size:
        return math.inf
    share = rank - below
    if share == 0:
        return float(kept[below])
    if below + 1 >= kept.size:
        return math.inf
    low, high = float(kept[below]), float(kept[below + 1])
    return low + (high - low) * share


@dataclass(frozen=True)
class MonteCarloResult:
    """Summary of ``n`` trials of one output, and the outcomes kept (sorted)."""

    output: str
    n: int
    seed: int
    mean: float
    sd: float
    percentiles: Mapping[float, float]
    truncated: Mapping[str, float]  # share of each input's normal outside its valid range
    undefined: int  # trials where the output is undefined (NaN)
    excluded: int = 0  # trials that broke a limit of validity, left out of the statistics
    exclusion_rule: str = MONUMENT_DAY_RULE
    outcomes: np.ndarray = field(default_factory=lambda: np.empty(0), repr=False, compare=False)

    def summary(self) -> dict[str, float]:
        """``mean``, ``sd`` and each percentile as ``p10``, ``p50``, ... (those asked for)."""
        out = {"mean": self.mean, "sd": self.sd}
        out.update({f"p{p:g}": v for p, v in self.percentiles.items()})
        return out

    @property
    def kept(self) -> int:
        """The trials the model priced: neither undefined nor excluded (the mean and the sd
        are over these)."""
        return int(self.outcomes.size)

    @property
    def counted(self) -> int:
        """The trials the percentiles and shares are over: the priced ones and those the model
        cannot price (:data:`MONUMENT_DAY_RULE`), which count as costing more than every
        priced one (issue 42: no outcome is dropped)."""
        return self.kept + self.excluded

    def percentile(self, p: float) -> float:
        """Percentile ``p`` (0-100) of the counted outcomes, interpolated as PERCENTILE does;
        infinite where it falls among the trials the model cannot price."""
        if not 0 <= p <= 100:
            raise ValueError(f"percentile {p:g}: a percentile must be between 0 and 100")
        return counted_percentile(self.outcomes, self.excluded, p) if self.counted else NAN

    def share_at_most(self, amount: float) -> float:
        """The share of the counted outcomes at or below ``amount`` (a bid's real coverage:
        an unpriced trial is above every amount)."""
        if not self.counted:
            return NAN
        return int(np.searchsorted(self.outcomes, amount, side="right")) / self.counted

    def share_above(self, amount: float) -> float:
        """The share of the counted outcomes above ``amount``, the unpriced ones included."""
        if not self.counted:
            return NAN
        at_most = int(np.searchsorted(self.outcomes, amount, side="right"))
        return (self.counted - at_most) / self.counted

    def sigma_warning(self, linear_sigma: float) -> str | None:
        """A sentence when Monte Carlo and linear sigma differ by more than 10 %; none when
        the trials have no sd (fewer than two priced: the summary says so)."""
        if (linear_sigma == 0 and self.sd == 0) or math.isnan(self.sd):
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


def range_mass(
    symbol: str, value: float, sigma: float, spread: Spread = NORMAL
) -> tuple[float, float]:
    """``lo, hi``: the distribution's CDF at the input's lower and upper bound (1 without one;
    0 and 1 for the distributions that lie inside the range)."""
    spec = input_spec(symbol)
    lo, hi = spread_mass(spec, value, sigma, spread)
    if hi - lo < MIN_MASS:
        raise SamplingError(symbol, value, sigma, spec.rule)
    return lo, hi


def truncation(job: Job) -> dict[str, float]:
    """The share of each uncertain input's distribution outside its valid range (those above
    0)."""
    cut = {}
    for symbol, value in job.values.items():
        if job.sigmas[symbol]:
            lo, hi = range_mass(symbol, value, job.sigmas[symbol], job.draws.spread(symbol))
            if hi - lo < 1.0:
                cut[symbol] = 1.0 - (hi - lo)
    return cut


def _check_stream(first: int, n: int, seed: int) -> None:
    if not 0 <= seed <= MAX_SEED or int(seed) != seed:
        raise ValueError(f"seed {seed}: a seed is a whole number from 0 to {MAX_SEED:,}")
    if first < 1 or first + n - 1 > MAX_TRIAL:
        raise ValueError(f"{n:,} trials: at most {MAX_TRIAL:,} (the generator's exact range)")


def sample_inputs(
    job: Job,
    trials: np.ndarray,
    seed: int = DEFAULT_SEED,
    percentiles: dict[str, np.ndarray] | None = None,
) -> dict[str, float | np.ndarray]:
    """The job's inputs in these trial numbers: uncertain ones as arrays, the others as
    scalars; each drawn from its distribution in the job's draws. Given ``percentiles``, each
    uncertain input's uniform that drew it (moved, in a group) is kept there."""
    draws, sigmas = job.draws, job.sigmas
    trials = np.asarray(trials)
    if trials.size:
        _check_stream(int(trials.min()), int(trials.max() - trials.min() + 1), seed)
    block = TrialBlock(trials)
    factors = [
        block.uniforms(FACTOR_VARIABLE + g, seed, np.empty(block.size))
        for g in range(1, len(draws.groups) + 1)
    ]
    samples: dict[str, float | np.ndarray] = {}
    for symbol, value in job.values.items():
        sigma, spread = sigmas[symbol], draws.spread(symbol)
        if sigma == 0:
            samples[symbol] = value
            continue
        lo, hi = range_mass(symbol, value, sigma, spread)
        draw = block.uniforms(variable(symbol), seed, np.empty(block.size))
        grouped = draws.group_of(symbol)
        if grouped is not None:
            draw = copula(draw, factors[grouped[0] - 1], grouped[1].normal)
        if percentiles is not None:
            percentiles[symbol] = draw.copy()
        draw *= hi - lo
        draw += lo
        if spread.is_normal:  # the paper's normal, operation for operation as it always was
            inv_cdf(draw, out=draw)
            draw *= sigma
            draw += value
        else:
            draw = quantile(input_spec(symbol), value, sigma, spread, draw)
        samples[symbol] = draw
    if SIDES["length"] in samples:  # the block's sides stated: each trial's area their product
        samples["A"] = samples[SIDES["length"]] * samples[SIDES["width"]]
    return samples


@dataclass(frozen=True)
class TrialTable:
    """Trials 1 to n in full, as the workbook's Trials sheet holds them: each input's uniform
    and draw, every output, and whether the trial broke a limit of validity."""

    uniforms: dict[str, np.ndarray]
    inputs: dict[str, np.ndarray]
    outputs: dict[str, np.ndarray]
    excluded: np.ndarray
    #: each group's common factor's uniform, by the group's name (none without groups)
    factors: dict[str, np.ndarray] = field(default_factory=dict)
    #: each input's percentile in its own distribution: the uniform that drew it (a group's
    #: member's moved with its factor), before the truncation's band
    percentiles: dict[str, np.ndarray] = field(default_factory=dict)
    #: each firm factor's draw, by its symbol (none without a calibration; the outputs then
    #: hold CTPCOST too)
    firm: dict[str, np.ndarray] = field(default_factory=dict)


def trial_table(job: Job, n: int, seed: int = DEFAULT_SEED) -> TrialTable:
    """Every quantity of the job's trials 1 to ``n`` (the same trials :func:`monte_carlo`
    summarises), with the firm's factors and CTPCOST when the job is calibrated."""
    draws, calibration = job.draws, job.calibration
    _check_stream(1, n, seed)
    trials = np.arange(1, n + 1)
    block = TrialBlock(trials)
    uniforms = {
        symbol: block.uniforms(variable(symbol), seed, np.empty(n)) for symbol in job.values
    }
    factors = {
        group.name: block.uniforms(FACTOR_VARIABLE + g, seed, np.empty(n))
        for g, group in enumerate(draws.groups, start=1)
    }
    moved: dict[str, np.ndarray] = {}
    samples = sample_inputs(job, trials, seed, moved)
    percentiles = {**uniforms, **moved}
    for group in draws.groups:  # a member without uncertainty is not drawn, but still moved
        for symbol in set(group.inputs) - set(moved):
            percentiles[symbol] = copula(uniforms[symbol], factors[group.name], group.normal)

    def full(x: Any) -> np.ndarray:
        return np.broadcast_to(np.asarray(x, dtype=float), (n,))

    outputs = {symbol: full(x) for symbol, x in evaluate(samples, job.shape).items()}
    firm = calibration.trial_draws(block, seed) if calibration else {}
    if calibration:
        outputs[PRICED] = full(calibration.total(outputs, firm))
    return TrialTable(
        uniforms,
        {symbol: full(x) for symbol, x in samples.items()},
        outputs,
        full(monument_day_broken(samples)).astype(bool),
        factors,
        percentiles,
        firm,
    )


def monte_carlo(
    job: Job,
    n: int = 100_000,
    seed: int | None = None,
    output: str = "TPCOST",
    progress: Callable[[int], None] | None = None,
    percentiles: tuple[float, ...] = PERCENTILES,
) -> MonteCarloResult:
    """The job's trials 1 to ``n`` with ``seed`` (:data:`DEFAULT_SEED` if ``None``),
    summarised for ``output`` (CTPCOST too when the job is calibrated); ``progress(k)`` after
    each block of trials; ``percentiles`` (0-100) are the ones reported, P10, P50, P80 and P90
    by default.
    """
    _check_percentiles(n, percentiles)
    seed = DEFAULT_SEED if seed is None else seed
    _check_stream(1, n, seed)
    cut = truncation(job)  # refuses an input it cannot sample, before any work
    calibration = job.calibration
    results = np.empty(n)
    broken = np.zeros(n, dtype=bool)
    starts = range(0, n, CHUNK)

    def run_chunk(start: int) -> int:
        size = min(CHUNK, n - start)
        trials = np.arange(start + 1, start + size + 1)
        samples = sample_inputs(job, trials, seed)
        outputs = evaluate(samples, job.shape)
        if calibration is not None and output == PRICED:
            firm = calibration.trial_draws(TrialBlock(trials), seed)
            outputs = {PRICED: calibration.total(outputs, firm)}
        results[start : start + size] = np.broadcast_to(outputs[output], (size,))
        broken[start : start + size] = np.broadcast_to(monument_day_broken(samples), (size,))
        return size

    # numpy releases the GIL while it computes, so blocks run in parallel on threads (the
    # draws depend on the trial numbers alone, not on the order blocks finish); in the browser
    # (Pyodide, xlwings Lite) there are no threads
    workers = 1 if sys.platform == "emscripten" else min(len(starts), os.cpu_count() or 1)
    with ThreadPoolExecutor(max_workers=workers) if workers > 1 else nullcontext() as pool:
        for size in (pool.map if pool is not None else map)(run_chunk, starts):
            if progress is not None:
                progress(size)
    return _summary(results, broken, seed, output, percentiles, cut)


def monte_carlo_of(
    table: TrialTable,
    job: Job,
    seed: int | None = None,
    output: str = "TPCOST",
    percentiles: tuple[float, ...] = PERCENTILES,
) -> MonteCarloResult:
    """What :func:`monte_carlo` says of the same trials, read from their table (made by
    :func:`trial_table` with the same job and seed) rather than run again: the workbook needs
    both."""
    _check_percentiles(table.excluded.size, percentiles)
    seed = DEFAULT_SEED if seed is None else seed
    cut = truncation(job)
    return _summary(table.outputs[output], table.excluded, seed, output, percentiles, cut)


def _check_percentiles(n: int, percentiles: tuple[float, ...]) -> None:
    if n < 2:
        raise ValueError(f"n = {n}: Monte Carlo needs at least 2 samples")
    bad = [p for p in percentiles if not 0 < p < 100]
    if bad:
        raise ValueError(f"percentile {bad[0]:g}: a percentile must be between 0 and 100")


def _summary(
    results: np.ndarray,
    broken: np.ndarray,
    seed: int,
    output: str,
    percentiles: tuple[float, ...],
    cut: dict[str, float],
) -> MonteCarloResult:
    """The statistics of one output over trials 1 to n (those undefined or broken left out)."""
    undefined = np.isnan(results)
    kept = np.sort(results[~undefined & ~broken])
    excluded = int((broken & ~undefined).sum())
    if kept.size >= 2:
        mean, sd = float(kept.mean()), float(kept.std(ddof=1))
    else:
        mean = sd = NAN
    if kept.size >= 2 and not excluded:  # the paper's case: numpy's own, bit for bit
        values = np.percentile(kept, percentiles)
        pct = {p: float(v) for p, v in zip(percentiles, values, strict=True)}
    elif kept.size + excluded >= 2:
        pct = {p: counted_percentile(kept, excluded, p) for p in percentiles}
    else:
        pct = dict.fromkeys(percentiles, NAN)
    return MonteCarloResult(
        output=output,
        n=int(results.size),
        seed=seed,
        mean=mean,
        sd=sd,
        percentiles=pct,
        truncated=cut,
        undefined=int(undefined.sum()),
        excluded=excluded,
        outcomes=kept,
    )
