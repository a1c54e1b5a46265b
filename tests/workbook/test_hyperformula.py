"""HyperFormula, the engine behind Handsontable, computes the workbook's results (issue 45).

A program embedding it reads the file (SheetJS), builds HyperFormula's sheets from the cells'
formulas and constants with the host settings docs/engines.md states, and computes: every
output of the model, sigma, each input's share, the validity flags, the Risk sheet's statistics
over the trials, the contingency, the bid's total and the client's total are the reference's,
to 1e-9, on the default job, the risk template (its distributions, its groups) and a US
corridor, and again after an input is typed into its grid. What it does not compute (FIXED's
texts, the rank correlations: it has no RANK) is the probe table's (docs/engines.md).
"""

from __future__ import annotations

import json
import os
import shutil
import subprocess

import pytest

from photocost import default_scenario
from photocost.core.catalogue import INPUTS
from photocost.project.scenario import load_scenario, parse_scenario, template_path
from photocost.verify.numbers.compare import reference_cells, risk_cells
from photocost.workbook import layout as L
from photocost.workbook.build import workbook_estimate, write_workbook

from ..engine_probes import HYPERFORMULA
from ..harness import mismatches
from ..long_texts import US_JOB

CASES = {
    "default": lambda: default_scenario(),
    "risk": lambda: load_scenario(template_path("ada_county_risk.toml")),
    "US corridor": lambda: load_scenario(US_JOB),
}


def _require_hyperformula() -> None:
    if shutil.which("node") is None or not (HYPERFORMULA / "node_modules").is_dir():
        if os.environ.get("CI") or os.environ.get("PHOTOCOST_REQUIRE_LIBREOFFICE"):
            pytest.fail("HyperFormula is not installed (npm ci --prefix tests/hyperformula)")
        pytest.skip("HyperFormula is not installed (npm ci --prefix tests/hyperformula)")


def hyperformula(path, *edits: str) -> dict[tuple[str, str], object]:
    """Every cell's value as HyperFormula computes the workbook, (sheet, cell) → value, after
    the ``edits`` (``Sheet!A1=value``) are typed in."""
    done = subprocess.run(
        ["node", str(HYPERFORMULA / "compute.js"), str(path), *edits],
        capture_output=True,
        text=True,
        timeout=300,
        check=True,
    )
    return {
        (sheet, cell): value
        for sheet, cells in json.loads(done.stdout).items()
        for cell, value in cells.items()
    }


def _expected(scenario):
    est = workbook_estimate(scenario)
    return {**reference_cells(est), **risk_cells(est, 95)}


@pytest.mark.slow
@pytest.mark.parametrize("case", list(CASES))
def test_hyperformula_computes_the_results(case, tmp_path):
    _require_hyperformula()
    scenario = CASES[case]()
    path = write_workbook(scenario, tmp_path / "job.xlsx")
    want = _expected(scenario)
    got = hyperformula(path)
    assert got[L.OUTPUT_REFS["TPCOST"]] == pytest.approx(want[L.OUTPUT_REFS["TPCOST"]].value)
    assert mismatches(got, want, case) == []


@pytest.mark.slow
def test_hyperformula_follows_an_input_typed_into_its_grid(tmp_path):
    _require_hyperformula()
    path = write_workbook(default_scenario(), tmp_path / "job.xlsx")
    cell = f"{L.VALUE_COL}{L.input_row([s.symbol for s in INPUTS].index('DCTC'))}"
    text = template_path("ada_county_1978.toml").read_text(encoding="utf-8")
    edited = parse_scenario(text.replace("DCTC = { value = 450", "DCTC = { value = 520", 1))
    assert edited.values()["DCTC"] == 520
    want = _expected(edited)
    got = hyperformula(path, f"{L.INPUTS_SHEET}!{cell}=520")
    assert mismatches(got, want, "DCTC 520") == []
    before = _expected(default_scenario())[L.OUTPUT_REFS["TPCOST"]].value
    assert got[L.OUTPUT_REFS["TPCOST"]] > before  # the dearer crew day, priced
