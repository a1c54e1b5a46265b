"""The inputs a workbook prices: the paper's 37, then the extensions its job states (the
block's sides, uncertain: the catalogue's EXTENSIONS). Every table with a row or a column per
input (the error routine, the tornado, the trials, the rank correlations) reads them here, in
this order; the layout keeps room for all of them, so its spans end at the job's own."""

from __future__ import annotations

from ..core.catalogue import INPUTS, InputSpec, input_spec
from ..project.estimate import Estimate
from ..project.scenario import InputValue

__all__ = ["priced_entries", "priced_inputs"]


def priced_inputs(est: Estimate) -> tuple[InputSpec, ...]:
    """The job's inputs in catalogue order: the 37, then each extension it states."""
    return (*INPUTS, *(input_spec(symbol) for symbol in est.scenario.extensions))


def priced_entries(est: Estimate) -> list[tuple[InputSpec, InputValue]]:
    """Each of :func:`priced_inputs` with the scenario's entry for it."""
    entries = est.scenario.entries()
    return [(spec, entries[spec.symbol]) for spec in priced_inputs(est)]
