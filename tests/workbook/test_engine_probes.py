"""The probe workbook (issue 45 item 4): every function the generator writes has a probe, and
each engine still gives what tests/engine_probes.json (and so the README's table) says."""

from __future__ import annotations

import json
import os

import openpyxl
import pytest
from openpyxl.formula.tokenizer import Token, Tokenizer

from photocost.project.scenario import load_scenario, template_path
from photocost.workbook.build import write_workbook

from ..engine_probes import ADDIN_ONLY, ENGINES, PROBES, RESULTS, available, matches, run, verdicts
from ..long_texts import US_JOB


def _functions(formula: str) -> set[str]:
    """The worksheet functions a formula calls."""
    return {
        t.value.rstrip("(").upper()
        for t in Tokenizer(formula).items
        if t.type == Token.FUNC and t.subtype == Token.OPEN
    }


def _written(path) -> set[str]:
    """Every function the workbook at ``path`` calls, in its cells and its array formulas."""
    found: set[str] = set()
    for ws in openpyxl.load_workbook(path).worksheets:
        for row in ws.iter_rows():
            for cell in row:
                value = getattr(cell.value, "text", cell.value)
                if isinstance(value, str) and value.startswith("="):
                    found |= _functions(value)
    return found


def test_every_function_the_generator_writes_is_probed(built, tmp_path):
    probed = set().union(*(_functions(p.formula) for p in PROBES))
    books = [
        *built.values(),
        write_workbook(load_scenario(template_path("ada_county_risk.toml")), tmp_path / "r.xlsx"),
        write_workbook(load_scenario(US_JOB), tmp_path / "us.xlsx"),
        write_workbook(
            load_scenario(template_path("ada_county_calibrated.toml")), tmp_path / "c.xlsx"
        ),
    ]
    written = set().union(*map(_written, books))
    assert {"NORMSINV", "BETAINV", "SMALL"} <= written  # the scan reads the Trials' arrays
    assert written - ADDIN_ONLY - probed == set()


def test_the_verdicts_see_a_wrong_value():
    values = {p.name: list(p.expected) if p.cells > 1 else [p.expected] for p in PROBES}
    assert set(verdicts(values).values()) == {"ok"}
    first = PROBES[0]
    values[first.name] = [first.expected + 1e-6]
    assert verdicts(values)[first.name] != "ok"
    assert matches(1.0, 1.0 + 1e-12) and not matches(True, 1) and not matches("1", 1)


#: the engines that are other programs, each under its marker (the rest run in this process)
_PROGRAMS = {"LibreOffice": pytest.mark.libreoffice, "Gnumeric": pytest.mark.gnumeric}


@pytest.mark.parametrize(
    "engine", [pytest.param(e, marks=_PROGRAMS.get(e, ()), id=e) for e in ENGINES]
)
def test_each_engine_gives_what_the_table_says(engine, tmp_path):
    if not available(engine):
        if os.environ.get("CI") or os.environ.get("PHOTOCOST_REQUIRE_LIBREOFFICE"):
            pytest.fail(f"{engine} is not installed (the test extras and CI's packages hold it)")
        pytest.skip(f"{engine} is not installed")
    recorded = json.loads(RESULTS.read_text(encoding="utf-8"))["verdicts"][engine]
    assert run(engine, tmp_path) == recorded, "python scripts/probe_engines.py records anew"
