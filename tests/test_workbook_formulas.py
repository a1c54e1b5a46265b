"""The workbook recomputed by the ``formulas`` package agrees with the reference at 1e-9."""

from __future__ import annotations

import numpy as np
import pytest

from photocost.io.recalc import FormulasEngine

from .conftest import random_inputs
from .harness import (
    FLAG_REFS,
    INPUT_REFS,
    OUTPUT_REFS,
    RESULT_REFS,
    error_cells,
    expected,
    input_vector,
    mismatches,
    write_inputs,
)

RANDOM_VECTORS = 200
BATCHES = 20  # so that pytest-xdist can share the vectors evenly between workers


@pytest.fixture(scope="module")
def engine(built):
    """The Ada County workbook compiled once; re-evaluated for every input vector."""
    return FormulasEngine(built["ada"], INPUT_REFS, RESULT_REFS)


@pytest.mark.parametrize("name", ["ada", "brown"])
def test_calibration_workbooks_as_saved(request, built, name):
    scenario = request.getfixturevalue(name)
    engine = FormulasEngine(built[name], INPUT_REFS, RESULT_REFS)
    actual = engine.evaluate_as_saved()
    assert error_cells(actual) == []
    assert mismatches(actual, expected(scenario.values(), scenario.sigmas()), name) == []
    # N is blank without monumentation (Ada), a number with it (Brown)
    n = actual[OUTPUT_REFS["N"]]
    assert (n is None) == (name == "ada")


def random_case(index: int, base: dict[str, float]):
    rng = np.random.default_rng(10_000 + index)
    values = random_inputs(rng, base)
    sigmas = {k: abs(v) * rng.uniform(0.0, 0.3) for k, v in values.items()}
    return values, sigmas


@pytest.mark.parametrize("batch", range(BATCHES))
def test_random_input_vectors(engine, ada, batch):
    problems = []
    per_batch = RANDOM_VECTORS // BATCHES
    for index in range(batch * per_batch, (batch + 1) * per_batch):
        values, sigmas = random_case(index, ada.values())
        actual = engine.evaluate(input_vector(values, sigmas))
        problems += mismatches(actual, expected(values, sigmas), f"vector {index}")
    assert problems == []


def test_warning_cases_agree(engine, ada, brown):
    # each limit of validity broken once, in both encodings
    cases = []
    for symbol, value in (("NSI", 3.0), ("AE", 0.0001), ("A", 1.0e7)):
        x = ada.values()
        x[symbol] = value
        cases.append((x, ada.sigmas()))
    x = brown.values()
    x["DGT"] = 201.0
    cases.append((x, brown.sigmas()))
    for values, sigmas in cases:
        actual = engine.evaluate(input_vector(values, sigmas))
        want = expected(values, sigmas)
        assert sum(want[r].value for r in FLAG_REFS.values()) == 1
        assert mismatches(actual, want) == []


def test_user_edits_recompute(tmp_path, built, ada):
    # a user types new inputs into the file; recomputing it gives the reference at those inputs
    path = tmp_path / "edited.xlsx"
    path.write_bytes(built["ada"].read_bytes())
    values, sigmas = ada.values(), ada.sigmas()
    values.update(NSJ=500.0, CPOP=240.0, TSM=0.5, SMEC=4.0, CMM=15.0)
    sigmas.update(TSM=0.1, CPOP=30.0)
    write_inputs(path, values, sigmas)
    actual = FormulasEngine(path, INPUT_REFS, RESULT_REFS).evaluate_as_saved()
    assert mismatches(actual, expected(values, sigmas)) == []
    assert actual[OUTPUT_REFS["MD"]] > 0  # monumentation switched on by the edit
