"""The add-in's worksheet functions, called as xlwings calls them, without Excel."""

from __future__ import annotations

import importlib.util
import sys
from pathlib import Path

import numpy as np
import openpyxl
import pytest

from photocost.addin import udfs as sf
from photocost.addin.lite import lite_module
from photocost.core.catalogue import INPUTS, OUTPUTS
from photocost.core.job import Job
from photocost.core.model import evaluate
from photocost.core.montecarlo import monte_carlo
from photocost.core.uncertainty import model_error_budget
from photocost.workbook import layout as L

from ..conftest import CALIBRATION, ROOT, random_inputs
from ..harness import OUTPUT_REFS, RESULT_REFS, SHARE_REFS, SIGMA_REF

RTOL = 1e-12


def ranges(values: dict, sigmas: dict):
    """The Inputs sheet's symbol, value and sigma columns as xlwings passes them (ndim=2)."""
    return (
        [[s.symbol] for s in INPUTS],
        [[values[s.symbol]] for s in INPUTS],
        [[sigmas[s.symbol]] for s in INPUTS],
    )


def workbook_ranges(path: Path):
    """The same columns read from a built workbook's cells, blank cells as None."""
    wb = openpyxl.load_workbook(path)
    ws = wb[L.INPUTS_SHEET]
    first, last = L.INPUT_FIRST_ROW, L.INPUT_FIRST_ROW + len(INPUTS) - 1
    cols = ("A", L.VALUE_COL, L.SIGMA_COL)
    return tuple([[ws[f"{c}{r}"].value] for r in range(first, last + 1)] for c in cols)


def close(a, b, rtol=RTOL):
    return abs(a - b) <= rtol * max(abs(b), 1e-300)


@pytest.mark.parametrize("name", ["ada", "brown"])
def test_every_output_sigma_and_share_match_the_reference(request, name):
    scenario = request.getfixturevalue(name)
    x, s = scenario.values(), scenario.sigmas()
    symbols, values, sigmas = ranges(x, s)
    out = evaluate(x)
    for spec in OUTPUTS:
        got = sf.photocost_value(symbols, values, spec.symbol)
        if np.isnan(out[spec.symbol]):
            assert got == ""  # undefined: a blank cell
        else:
            assert close(got, out[spec.symbol]), spec.symbol
    for output in ("TPCOST", "PMRAC", "CFT"):
        budget = model_error_budget(x, s, output)
        assert close(sf.photocost_sigma(symbols, values, sigmas, output), budget.sigma)
        table = sf.photocost_contributions(symbols, values, sigmas, output)
        assert table[0] == ["input", "partial", "share %"]
        assert [row[0] for row in table[1:]] == [c.symbol for c in budget.ranked()]
        for symbol, partial, share in table[1:]:
            assert close(partial, budget.partials[symbol]) or partial == budget.partials[symbol]
            assert abs(share - budget.shares[symbol]) <= RTOL * 100


def test_flat_lists_and_aliases_and_blank_rows(ada):
    x, _s = ada.values(), ada.sigmas()
    symbols = [spec.excel_name for spec in INPUTS] + [None]  # RV for R, and a blank row
    values = [x[spec.symbol] for spec in INPUTS] + [None]
    assert close(sf.photocost_value(symbols, values), evaluate(x)["TPCOST"])


def test_monte_carlo_is_reproducible_and_is_the_package_routine(ada):
    x, s = ada.values(), ada.sigmas()
    symbols, values, sigmas = ranges(x, s)
    p80 = sf.photocost_montecarlo(symbols, values, sigmas, "P80", 20_000, 7)
    assert p80 == sf.photocost_montecarlo(symbols, values, sigmas, "P80", 20_000, 7)
    assert p80 != sf.photocost_montecarlo(symbols, values, sigmas, "P80", 20_000, 8)
    direct = monte_carlo(Job(x, s), 20_000, 7, percentiles=(80.0,))
    assert p80 == direct.percentiles[80.0]
    assert sf.photocost_montecarlo(symbols, values, sigmas, "mean", 20_000, 7) == direct.mean
    assert sf.photocost_montecarlo(symbols, values, sigmas, "sd", 20_000, 7) == direct.sd
    p10 = sf.photocost_montecarlo(symbols, values, sigmas, "p10", 20_000.0, 7.0)
    assert p10 < p80


def test_warnings_as_text(ada):
    x, s = ada.values(), ada.sigmas()
    symbols, values, _ = ranges(x, s)
    assert sf.photocost_warnings(symbols, values) == "OK"
    x["NSI"] = 2
    symbols, values, _ = ranges(x, s)
    assert sf.photocost_warnings(symbols, values).startswith("too little existing control")


@pytest.mark.parametrize(
    ("change", "words"),
    [
        (lambda sy, v, sg: (sy[:-1], v[:-1], sg[:-1]), "PFAF = (missing)"),
        (lambda sy, v, sg: (sy, [*v[:5], ["lots"], *v[6:]], sg), "CCP = 'lots': not a number"),
        (lambda sy, v, sg: (sy, v[:-1], sg), "values: 36 cells, but symbols has 37"),
        (lambda sy, v, sg: (sy, v, sg[:-2]), "sigmas: 35 cells"),
        (lambda sy, v, sg: (sy, [[0.0] if r == v[9] else r for r in v], sg), "RA = 0: must be > 0"),
        (lambda sy, v, sg: ([r * 2 for r in sy], v, sg), "must be one column or one row"),
        (lambda sy, v, sg: ([*sy[:3], ["AE"], *sy[4:]], v, sg), "AE appears twice"),
        (lambda sy, v, sg: ([*sy[:3], ["XX"], *sy[4:]], v, sg), "XX"),
    ],
)
def test_bad_arguments_give_an_error_text(ada, change, words):
    symbols, values, sigmas = change(*ranges(ada.values(), ada.sigmas()))
    result = sf.photocost_sigma(symbols, values, sigmas)
    assert isinstance(result, str) and result.startswith(sf.ERROR_PREFIX), result
    assert words in result
    assert "Traceback" not in result


@pytest.mark.parametrize(
    ("call", "words"),
    [
        (lambda a: sf.photocost_value(*a[:2], "NOPE"), "'NOPE' is not an output"),
        (lambda a: sf.photocost_sigma(*a, "TPCOST", 0), "delta: 0"),
        (lambda a: sf.photocost_sigma(*a, "TPCOST", "x"), "relative step"),
        (lambda a: sf.photocost_montecarlo(*a, "P100"), "use mean, sd, or P1 to P99"),
        (lambda a: sf.photocost_montecarlo(*a, "median"), "use mean, sd"),
        (lambda a: sf.photocost_montecarlo(*a, "P80", 10.5), "samples: 10.5"),
        (lambda a: sf.photocost_montecarlo(*a, "P80", 1), "between 2 and"),
        (lambda a: sf.photocost_montecarlo(*a, "P80", 100, -1), "seed"),
    ],
)
def test_bad_options_give_an_error_text(ada, call, words):
    result = call(ranges(ada.values(), ada.sigmas()))
    assert isinstance(result, str) and result.startswith(sf.ERROR_PREFIX), result
    assert words in result


@pytest.mark.parametrize("name", CALIBRATION)
def test_addin_equals_the_workbooks_own_formulas(built, engines, name):
    # the add-in fed the workbook's own cells gives the sigma and shares that the workbook's
    # pure formulas compute (recomputed with the formulas package)
    symbols, values, sigmas = workbook_ranges(built[name])
    sheet = engines(name).evaluate_as_saved(RESULT_REFS)
    assert close(sf.photocost_sigma(symbols, values, sigmas), sheet[SIGMA_REF], 1e-9)
    assert close(sf.photocost_value(symbols, values), sheet[OUTPUT_REFS["TPCOST"]], 1e-9)
    table = sf.photocost_contributions(symbols, values, sigmas)
    for symbol, _, share in table[1:]:
        assert abs(share - sheet[SHARE_REFS[symbol]]) <= 1e-9 * 100, symbol


def load_module(path: Path, name: str):
    spec = importlib.util.spec_from_file_location(name, path)
    module = importlib.util.module_from_spec(spec)
    sys.modules[name] = module  # dataclasses look their module up here
    spec.loader.exec_module(module)
    return module


def test_committed_lite_module_is_current():
    committed = (ROOT / "addin" / "lite" / "main.py").read_text(encoding="utf-8")
    assert committed == lite_module(), "stale: run photocost addin-lite --force"


def test_lite_module_gives_the_packages_results(ada, brown):
    lite = load_module(ROOT / "addin" / "lite" / "main.py", "photocost_lite_main")
    assert lite.photocost_value.__module__ == "photocost_lite_main"  # its own copy, not ours
    rng = np.random.default_rng(3)
    cases = [(ada.values(), ada.sigmas()), (brown.values(), brown.sigmas())]
    for _ in range(10):
        x = random_inputs(rng, ada.values())
        cases.append((x, {k: abs(v) * 0.1 for k, v in x.items()}))
    for x, s in cases:
        args = ranges(x, s)
        assert lite.photocost_value(*args[:2]) == sf.photocost_value(*args[:2])
        assert lite.photocost_sigma(*args) == sf.photocost_sigma(*args)
        assert lite.photocost_contributions(*args) == sf.photocost_contributions(*args)
        assert lite.photocost_warnings(*args[:2]) == sf.photocost_warnings(*args[:2])
        mc = (*args, "P90", 5_000, 11)
        assert lite.photocost_montecarlo(*mc) == sf.photocost_montecarlo(*mc)
    bad = ranges(ada.values(), ada.sigmas())
    assert lite.photocost_sigma(bad[0], bad[1][:-1], bad[2]) == sf.photocost_sigma(
        bad[0], bad[1][:-1], bad[2]
    )


def test_classic_module_exposes_the_functions():
    classic = load_module(ROOT / "addin" / "photocost_udfs.py", "photocost_udfs")
    names = {n for n in dir(classic) if n.startswith("photocost_")}
    assert names == {
        "photocost_value",
        "photocost_sigma",
        "photocost_contributions",
        "photocost_montecarlo",
        "photocost_warnings",
    }
    assert classic.photocost_sigma is sf.photocost_sigma


@pytest.mark.parametrize("statistic", ["P1", "P5", "P95", "P99", "p37.5"])
def test_every_percentile_from_1_to_99_is_a_number(ada, statistic):
    # P95 raised KeyError before: the Monte Carlo ignored the percentile it was asked for
    x, s = ada.values(), ada.sigmas()
    got = sf.photocost_montecarlo(*ranges(x, s), statistic, 5_000, 3)
    p = float(statistic[1:])
    assert got == monte_carlo(Job(x, s), 5_000, 3, percentiles=(p,)).percentiles[p]
    median = sf.photocost_montecarlo(*ranges(x, s), "P50", 5_000, 3)
    assert (got < median) == (p < 50)


def test_the_addin_prices_a_block_s_uncertain_sides_from_the_sheet_s_cells(tmp_path):
    # the add-in fed the Inputs sheet's own range (the block's rows and their sigmas too), as
    # the Add-in sheet feeds it: the workbook's sigma and P80 as LibreOffice recomputes them
    # (verify --engine libreoffice ties those to the reference: tests/project)
    from photocost.project.scenario import parse_scenario
    from photocost.workbook.build import build_workbook

    text = (ROOT / "tests" / "scenarios" / "us_corridor.toml").read_text(encoding="utf-8")
    text = text.replace('width = "3900 ft"', 'width = { value = 3900, sigma = 300, unit = "ft" }')
    text = text.replace('A = { value = 9490, sigma = 949, unit = "acres" }', "A = { sigma = 0 }")
    path = tmp_path / "sides.xlsx"
    build_workbook(parse_scenario(text), 200).save(path)
    saved = openpyxl.load_workbook(path, data_only=True)  # the cells' values, as Excel passes
    ws, last = saved[L.INPUTS_SHEET], max(L.BLOCK_ROWS.values())
    symbols, values, sigmas = (
        [[ws[c(r)].value] for r in range(L.INPUT_FIRST_ROW, last + 1)]
        for c in (L.INPUT_COLUMNS.symbol, L.VALUE_COL, L.SIGMA_COL)
    )
    sheet, cell = L.SIGMA_CELL
    with_sides = sf.photocost_sigma(symbols, values, sigmas)
    assert close(with_sides, saved[sheet][cell].value, 1e-9)
    width = next(k for k, row in enumerate(symbols) if row == ["width"])
    without = [row if k != width else [None] for k, row in enumerate(sigmas)]
    assert sf.photocost_sigma(symbols, values, without) < with_sides  # the width's share
    a_row = next(k for k, row in enumerate(symbols) if row == ["A"])
    twice = [row if k != a_row else [1e6] for k, row in enumerate(sigmas)]
    assert "it would count twice" in sf.photocost_sigma(symbols, values, twice)
