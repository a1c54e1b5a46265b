"""The workbook recomputed by the ``formulas`` package agrees with the reference at 1e-9."""

from __future__ import annotations

import numpy as np
import pytest

from photocost.boundary.recalc import FormulasEngine
from photocost.core.catalogue import INPUTS
from photocost.core.plausibility import plausibility_warnings
from photocost.workbook import layout as L

from ..conftest import CALIBRATION, FORMULAS_GROUP, random_inputs
from ..harness import (
    FLAG_REFS,
    INPUT_REFS,
    OUTPUT_REFS,
    RESULT_REFS,
    VALUE_REFS,
    error_cells,
    expected,
    input_vector,
    mismatches,
    write_inputs,
)

#: vectors through the whole workbook (Model, Uncertainty's 37 re-evaluations, Checks): ~1 s
#: each, so few, half of them with monumentation and half without (the two strata)
FULL_VECTORS = 10
#: vectors through the Model and Checks sheets alone, compiled without Uncertainty: ~0.05 s
MODEL_VECTORS = 100
MODEL_REFS = [*OUTPUT_REFS.values(), *FLAG_REFS.values()]


@pytest.fixture(scope="module")
def engine(engines):
    """The Ada County workbook as a function of its inputs, compiled once."""
    return engines("ada").function(INPUT_REFS, RESULT_REFS)


@pytest.mark.parametrize("name", CALIBRATION)
def test_calibration_workbooks_as_saved(request, engines, name):
    scenario = request.getfixturevalue(name)
    actual = engines(name).evaluate_as_saved(RESULT_REFS)
    assert error_cells(actual) == []
    assert mismatches(actual, expected(scenario.values(), scenario.sigmas()), name) == []
    # N is blank without monumentation (Ada), a number with it (Brown)
    n = actual[OUTPUT_REFS["N"]]
    assert (n is None) == (name == "ada")


def random_case(index: int, base: dict[str, float], zeros: bool | None = None):
    rng = np.random.default_rng(10_000 + index)
    values = random_inputs(rng, base, zeros)
    sigmas = {k: abs(v) * rng.uniform(0.0, 0.3) for k, v in values.items()}
    return values, sigmas


@FORMULAS_GROUP
def test_random_input_vectors_whole_workbook(engine, ada):
    problems = []
    monumented = []
    for index in range(FULL_VECTORS):
        values, sigmas = random_case(index, ada.values(), zeros=index % 2 == 0)
        actual = engine(*input_vector(values, sigmas))
        problems += mismatches(actual, expected(values, sigmas), f"vector {index}")
        monumented.append(actual[OUTPUT_REFS["N"]] is not None)
    assert problems == []
    assert monumented.count(True) == monumented.count(False)  # both strata, N blank or not


@FORMULAS_GROUP
def test_random_input_vectors_model_sheet(engines, ada):
    # the equations and the limits of validity over many more inputs: sigmas stay as saved
    model = engines("ada").function(VALUE_REFS, MODEL_REFS)
    problems = []
    for index in range(FULL_VECTORS, FULL_VECTORS + MODEL_VECTORS):
        values, _ = random_case(index, ada.values())
        actual = model(*(values[s.symbol] for s in INPUTS))
        want = {ref: e for ref, e in expected(values, ada.sigmas()).items() if ref in MODEL_REFS}
        problems += mismatches(actual, want, f"vector {index}")
    assert problems == []


@FORMULAS_GROUP
def test_warning_cases_agree(engine, ada, brown):
    # each limit of validity broken once, in both encodings
    cases = []
    # NSI = 5: below the perimeter's 13 but above the report's 4 corners; a 4 km square with
    # 2 points: above its perimeter's 1.7, below the 4 corners of its 3.1 strips
    changes = ({"NSI": 5.0}, {"AE": 0.0001}, {"A": 1.0e7}, {"A": 1.6e7, "NSI": 2.0})
    for change in changes:
        cases.append(({**ada.values(), **change}, ada.sigmas()))
    x = brown.values()
    x["DGT"] = 201.0
    cases.append((x, brown.sigmas()))
    for values, sigmas in cases:
        actual = engine(*input_vector(values, sigmas))
        want = expected(values, sigmas)
        assert sum(want[r].value for r in FLAG_REFS.values()) == 1
        assert mismatches(actual, want) == []


def test_user_edits_recompute(small_copy, ada):
    # a user types new inputs into the file; recomputing it gives the reference at those inputs
    # (a 25-trial build: the Trials sheet is not what this is about)
    path = small_copy
    values, sigmas = ada.values(), ada.sigmas()
    values.update(NSJ=500.0, CPOP=240.0, TSM=0.5, SMEC=4.0, CMM=15.0)
    sigmas.update(TSM=0.1, CPOP=30.0)
    write_inputs(path, values, sigmas)
    actual = FormulasEngine(path, INPUT_REFS, RESULT_REFS).evaluate_as_saved()
    assert mismatches(actual, expected(values, sigmas)) == []
    assert actual[OUTPUT_REFS["MD"]] > 0  # monumentation switched on by the edit


@FORMULAS_GROUP
@pytest.mark.parametrize(
    ("value", "verdict"),
    [
        (906_500_000.0, "OK"),
        (2e12, "invalid"),
        (5e-13, "invalid"),
        (-1.0, "invalid"),
        (1200.0, "A = 1200 m² is under 1 km²: did you mean km² or ha?"),
    ],
    ids=["Ada", "beyond 1e12", "below 1e-12", "negative", "km² typed as m²"],
)
def test_the_inputs_own_check_knows_the_physical_limits(engines, ada, value, verdict):
    # the workbook refuses in its own cells what the scenario reader refuses: the check cell
    # says why, and the Checks sheet counts it as a broken limit; a likely unit mistake is
    # warned of beside the input in estimate's words (issue 38), and not counted as invalid
    check = (L.INPUTS_SHEET, f"{L.CHECK_COL}{L.INPUT_FIRST_ROW}")
    function = engines("ada").function([L.VALUE_REFS[0]], [check, L.FLAG_REFS["inputs"]])
    out = function(value)
    assert out[L.FLAG_REFS["inputs"]] == (1 if verdict == "invalid" else 0)
    if verdict == "invalid":
        assert out[check].startswith("outside its valid range: must be > 0")
        assert "at most 10^12 in size, and 0 or at least 10^-12" in out[check]
        assert "e+" not in out[check]
    elif verdict == "OK":
        assert out[check] == "OK"
    else:  # the words estimate prints for the same value
        assert out[check] == "an input looks like a unit mistake: " + verdict
        (warning,) = plausibility_warnings({**ada.values(), "A": value})
        assert verdict in warning.message


def test_an_engine_loaded_for_some_cells_reads_only_those_and_refuses_others(tmp_path):
    # given outputs, formulas reads the cells they depend on, not the rest of the workbook;
    # a question about another cell is refused, never answered with a blank
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "S"
    ws["A1"], ws["B1"], ws["C1"], ws["D1"] = 3, "=A1*2", "=A1+100", "=C1*C1"
    wb.save(tmp_path / "tiny.xlsx")
    engine = FormulasEngine(tmp_path / "tiny.xlsx", [("S", "A1")], [("S", "B1")])
    assert engine.evaluate_as_saved() == {("S", "B1"): 6.0}
    assert engine.evaluate([5.0]) == {("S", "B1"): 10.0}
    loaded = {key.split("!")[-1] for key in engine._model.cells}
    assert {"A1", "B1"} <= loaded and not loaded & {"C1", "D1"}
    for ask in (
        lambda: engine.evaluate_as_saved([("S", "D1")]),
        lambda: engine.function([("S", "A1")], [("S", "C1")]),
    ):
        with pytest.raises(ValueError, match="loaded for other cells"):
            ask()
    whole = FormulasEngine(tmp_path / "tiny.xlsx")
    assert whole.evaluate_as_saved([("S", "D1")]) == {("S", "D1"): 103.0**2}
