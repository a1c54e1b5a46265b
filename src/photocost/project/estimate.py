"""An estimate: a scenario run through the model, the error routine and the validity checks.

This is the "results" step of scenario → inputs → model → results → (workbook | report | bid);
everything downstream reads an :class:`Estimate` rather than calling the model itself.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Hashable
from dataclasses import dataclass, field
from typing import Any, TypeVar

from ..core.calibration import PRICED, priced_error_budget
from ..core.catalogue import (
    COMPONENTS,
    GPS_OUTPUT_SYMBOLS,
    OUTPUT_SYMBOLS,
    TASKS,
    input_spec,
    output_spec,
)
from ..core.limits import ValidityWarning, limit_warnings, metres
from ..core.model import continuous, evaluate
from ..core.montecarlo import (
    DEFAULT_SEED,
    PERCENTILES,
    MonteCarloResult,
    TrialTable,
    monte_carlo,
    monte_carlo_of,
    trial_table,
)
from ..core.plausibility import plausibility_warnings
from ..core.sensitivity import rank_correlations
from ..core.tornado import Swing, tornado
from ..core.uncertainty import DEFAULT_DELTA, ErrorBudget, model_error_budget, stepped_inputs
from .scenario import Scenario
from .units import us_length

__all__ = ["Estimate", "run_estimate"]

T = TypeVar("T")


@dataclass(frozen=True)
class Estimate:
    """Everything the model says about one scenario."""

    scenario: Scenario
    outputs: dict[str, float]
    budget: ErrorBudget
    warnings: tuple[ValidityWarning, ...]
    monte_carlo: MonteCarloResult | None = None
    #: the Monte Carlo's trials in full, when the run kept them (a workbook's Trials sheet)
    trial_table: TrialTable | None = field(default=None, repr=False, compare=False)
    #: the error routine on CTPCOST, over the inputs and the firm's factors (a calibrated
    #: scenario's; None without a calibration)
    priced_budget: ErrorBudget | None = None
    #: what has been worked out from the estimate, once (an estimate never changes): a build's
    #: seven writers read the bid's terms, the tornado and the stepped outputs from here
    _made: dict[Hashable, Any] = field(default_factory=dict, init=False, repr=False, compare=False)

    def once(self, key: Hashable, make: Callable[[], T]) -> T:
        """``make()``, worked out the first time ``key`` is asked for and kept."""
        if key not in self._made:
            self._made[key] = make()
        return self._made[key]

    @property
    def total(self) -> float:
        """The direct cost a bid prices: TPCOST, or CTPCOST with the firm's factors."""
        return self.budget.value if self.priced_budget is None else self.priced_budget.value

    @property
    def sigma(self) -> float:
        """The 1-sigma of :attr:`total` by the paper's routine."""
        return self.budget.sigma if self.priced_budget is None else self.priced_budget.sigma

    @property
    def priced(self) -> str:
        """The output the bid prices and the Monte Carlo summarises: TPCOST or CTPCOST."""
        return "TPCOST" if self.priced_budget is None else PRICED

    @property
    def tpcost(self) -> float:
        """The paper's TPCOST (the direct cost without the firm's factors)."""
        return self.outputs["TPCOST"]

    def warning_texts(self) -> list[str]:
        """Every warning as a sentence: the validity limits, then the Monte Carlo comparison."""
        texts = [w.message for w in self.warnings]
        if self.monte_carlo is not None:
            mc_warning = self.monte_carlo.sigma_warning(self.sigma)
            if mc_warning:
                texts.append(mc_warning)
        return texts

    def task_costs(self) -> dict[str, dict[str, float]]:
        """Each task's cost by component (transportation, labour, equipment), zero-filled."""
        return {
            task: {c: self.outputs[parts[c]] if c in parts else 0.0 for c in COMPONENTS}
            for task, parts in TASKS.items()
        }

    def priced_task_costs(self) -> dict[str, dict[str, float]]:
        """Each task's cost by component as the bid prices it: times the firm's factor on the
        task (its median) when the scenario has a calibration; they sum to :attr:`total`."""
        costs = self.task_costs()
        calibration = self.scenario.calibration
        if calibration is None:
            return costs
        on = calibration.factor_on()
        return {
            task: {c: v * on[task].median if task in on else v for c, v in parts.items()}
            for task, parts in costs.items()
        }

    def stepped_outputs(self) -> dict[str, dict[str, float]]:
        """For each input, every output with that input stepped (the error routine's points),
        on the block's continuous counts (core.uncertainty); worked out once."""
        return self.once("stepped outputs", self._stepped_outputs)

    def input_values(self) -> dict[str, float]:
        """The job's input values (the 37, then the extensions it states), worked out once."""
        return self.once("values", lambda: dict(self.scenario.job.values))

    def _stepped_outputs(self) -> dict[str, dict[str, float]]:
        x = self.input_values()
        points = stepped_inputs(x, self.budget.delta)
        shape = continuous(self.scenario.block.shape, x)
        return {s: {k: float(v) for k, v in evaluate(x, shape).items()} for s, x in points.items()}

    def smooth_outputs(self) -> dict[str, float]:
        """Every output at the inputs on the block's continuous counts: the point the error
        routine's partials start from (the outputs themselves without a block)."""
        x = self.input_values()
        smooth = continuous(self.scenario.block.shape, x)
        return {k: float(v) for k, v in evaluate(x, smooth).items()}

    def outputs_with(self, symbol: str, value: float) -> dict[str, float]:
        """Every output with one input moved to ``value`` (the others at theirs)."""
        x = {**self.input_values(), symbol: value}
        return {k: float(v) for k, v in evaluate(x, self.scenario.block.shape).items()}

    def tornado(self) -> tuple[Swing, ...]:
        """TPCOST with each input alone at either end of its 1-sigma band (input order);
        worked out once."""
        return self.once("tornado", lambda: tornado(self.scenario.job))

    def trials(self, most: int | None = None) -> TrialTable:
        """The Monte Carlo's trials in full (each input drawn, every output), the first
        ``most`` of them if given; needs the trials."""
        if self.monte_carlo is None:
            raise ValueError("the trials of an estimate run without Monte Carlo")
        n = self.monte_carlo.n if most is None else min(most, self.monte_carlo.n)
        if self.trial_table is not None and self.trial_table.excluded.size == n:
            return self.trial_table
        return trial_table(self.scenario.job, n, self.monte_carlo.seed)

    def rank_correlations(self) -> tuple[dict[str, float], int]:
        """Each input's rank correlation with TPCOST over the trials (core.sensitivity), and
        the trials it is over: all of them, or the first :data:`RANK_TRIALS` (ranks need every
        trial's draws in memory at once)."""
        table = self.trials(RANK_TRIALS)
        return rank_correlations(table, self.scenario.job.sigmas), int(table.excluded.size)

    def to_json(self) -> dict[str, Any]:
        """The ``--json`` object: outputs, sigma, contributions, warnings (and monte_carlo)."""
        shown = [k for k in (*OUTPUT_SYMBOLS, *GPS_OUTPUT_SYMBOLS) if k in self.outputs]
        data: dict[str, Any] = {
            "outputs": {k: _json_number(self.outputs[k]) for k in shown},
            "sigma": _json_number(self.sigma),
            "contributions": {c.symbol: _json_number(c.share) for c in self.budget.contributions},
            # ∂TPCOST/∂x in the model's units, which the report's text names (it gives them
            # per the unit typed)
            "partials": {c.symbol: _json_number(c.partial) for c in self.budget.contributions},
            "units": {
                "inputs": {c.symbol: input_spec(c.symbol).unit for c in self.budget.contributions},
                "outputs": {k: output_spec(k).unit for k in shown},
            },
            "control": self.scenario.control.method,
            "warnings": self.warning_texts(),
        }
        if self.priced_budget is not None:
            data["calibrated"] = {
                PRICED: _json_number(self.total),
                "sigma": _json_number(self.sigma),
                "contributions": {
                    c.symbol: _json_number(c.share) for c in self.priced_budget.contributions
                },
                "source": self.scenario.calibration.source,  # type: ignore[union-attr]
            }
        if self.monte_carlo is not None:
            mc = self.monte_carlo
            data["monte_carlo"] = {k: _json_number(v) for k, v in mc.summary().items()}
            data["monte_carlo_samples"] = {
                "n": mc.n,
                "seed": mc.seed,
                "excluded": mc.excluded,
                "exclusion_rule": mc.exclusion_rule,
            }
            found, over = self.rank_correlations()
            data["rank_correlations"] = {s: _json_number(r) for s, r in found.items()}
            data["rank_correlation_trials"] = over
        return data


#: the most trials the rank correlations are over (38 columns of doubles: 30 MB at 100,000)
RANK_TRIALS = 100_000


def _json_number(value: float) -> float | None:
    """A JSON-safe number: undefined values (NaN, infinities) become ``null``."""
    value = float(value)
    return value if math.isfinite(value) else None


def _us_feet(length: float) -> str:
    """A warning's length in a US job: in feet, to the foot."""
    return us_length(length, lambda feet: f"{feet:,.0f}", "ft")


def run_estimate(
    scenario: Scenario,
    delta: float = DEFAULT_DELTA,
    mc_samples: int | None = None,
    seed: int | None = None,
    progress: Callable[[int], None] | None = None,
    percentiles: tuple[float, ...] = PERCENTILES,
    keep_trials: bool = False,
) -> Estimate:
    """Run a validated scenario through the model, the error routine and the checks.

    ``keep_trials``: the Monte Carlo's trials are kept in full (:meth:`Estimate.trials`), and
    the summary read from them: what a workbook's Trials and Risk sheets need, run once.
    """
    job = scenario.job
    values, sigmas, shape, firm = job.values, job.sigmas, job.shape, job.calibration
    outputs = {k: float(v) for k, v in evaluate(values, shape).items()}
    budget = model_error_budget(values, sigmas, "TPCOST", delta, shape)
    priced = None if firm is None else priced_error_budget(values, sigmas, firm, delta, shape)
    output = "TPCOST" if firm is None else PRICED
    length = _us_feet if scenario.bid.units == "US" else metres  # the client's units
    warnings = (*limit_warnings(values, outputs, length), *plausibility_warnings(values))
    mc = table = None
    if mc_samples and keep_trials:
        chosen = DEFAULT_SEED if seed is None else seed
        table = trial_table(job, mc_samples, chosen)
        mc = monte_carlo_of(table, job, chosen, output, percentiles)
    elif mc_samples:
        mc = monte_carlo(job, mc_samples, seed, output, progress, percentiles)
    return Estimate(scenario, outputs, budget, warnings, mc, table, priced)
