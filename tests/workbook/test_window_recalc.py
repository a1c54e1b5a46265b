"""The workbook in a spreadsheet window: after any edit, every sheet shows the model's answer.

LibreOffice, with its default settings, neither recalculates an xlsx on opening nor takes an
array formula's saved values: every array starts dirty, and an edit's change travels only
through clean cells, so a plain cell reading the trials kept its saved value until a hard
recalculation (issue 38). The generator reads arrays from outside through a volatile reference
(``photocost.workbook.array_reads``). Two tests hold that: the rule, checked on the formulas
of every scenario of the zoo by walking the file (not by asking the generator), and
LibreOffice itself, typed into through UNO without ``calculateAll()`` and compared with the
reference's estimate of the edited scenario.
"""

from __future__ import annotations

import re
import subprocess
import zipfile

import openpyxl
import pytest
from openpyxl.formula.tokenizer import Tokenizer
from openpyxl.utils import get_column_letter
from openpyxl.utils.cell import range_boundaries
from openpyxl.worksheet.formula import ArrayFormula

from photocost.core.catalogue import INPUTS
from photocost.core.sensitivity import rank_correlations
from photocost.project.estimate import run_estimate
from photocost.project.scenario import parse_scenario, template_path
from photocost.verify.numbers.compare import RTOL, reference_cells, risk_cells
from photocost.workbook import layout as L
from photocost.workbook.build import build_workbook

from ..conftest import GROUPS, SKEWED, ada_text
from ..harness import require_gnumeric, require_libreoffice
from ..lo_edit import libreoffice_window

#: every shipped scenario, and one with each distribution and two groups
ZOO = [
    "ada_county_1978.toml",
    "ada_county_2024.toml",
    "ada_county_calibrated.toml",
    "ada_county_risk.toml",
    "brown_1976.toml",
    "brown_2024.toml",
    "skewed",
]
#: what makes a formula recalculate after every change, in Excel, LibreOffice and Gnumeric
VOLATILE = ("OFFSET(", "INDIRECT(", "NOW(", "TODAY(", "RAND(", "RANDBETWEEN(")


def _scenario(name: str, text: str | None = None):
    if name == "skewed":
        return parse_scenario(text or ada_text(**SKEWED) + GROUPS, "skewed.toml")
    source = text or template_path(name).read_text(encoding="utf-8")
    return parse_scenario(source, str(template_path(name)))


def _volatile(text: str) -> bool:
    return any(f in text.upper() for f in VOLATILE)


class _Book:
    """A saved workbook's formulas: the array formulas' ranges, the names, every formula."""

    def __init__(self, path) -> None:
        wb = openpyxl.load_workbook(path)
        self.names = {n: d.attr_text for n, d in wb.defined_names.items()}
        self.arrays: dict[str, list[tuple[tuple[int, int, int, int], str]]] = {}
        self.formulas: list[tuple[str, str, str]] = []  # sheet, cell, text (not an array's)
        for ws in wb.worksheets:
            for row in ws.iter_rows():
                for cell in row:
                    value = cell.value
                    if isinstance(value, ArrayFormula):
                        bounds = range_boundaries(value.ref)
                        self.arrays.setdefault(ws.title, []).append((bounds, value.text))
                    elif isinstance(value, str) and value.startswith("="):
                        self.formulas.append((ws.title, cell.coordinate, value))

    def reads(self, text: str, sheet: str) -> list[tuple[str, tuple[int, int, int, int], str]]:
        """The ranges ``text`` reads (names resolved), each with the text that reads it."""
        found = []
        for token in Tokenizer(text if text.startswith("=") else "=" + text).items:
            if token.type != "OPERAND" or token.subtype != "RANGE":
                continue
            if token.value in self.names:
                name_text = self.names[token.value]
                found += [(s, b, name_text) for s, b, _ in self.reads(name_text, sheet)]
                continue
            where, _, ref = token.value.rpartition("!")
            try:
                bounds = range_boundaries(ref.replace("$", ""))
            except ValueError:
                continue
            found.append((where.strip("'") or sheet, bounds, text))
        return found

    def array_at(self, sheet: str, bounds: tuple[int, int, int, int]) -> str | None:
        """The formula of an array that ``bounds`` overlaps, if any."""
        c1, r1, c2, r2 = bounds
        for (a1, b1, a2, b2), text in self.arrays.get(sheet, []):
            if not (c2 < a1 or a2 < c1 or r2 < b1 or b2 < r1):
                return text
        return None


@pytest.mark.parametrize("name", ZOO)
def test_every_reading_of_an_array_from_outside_is_volatile(tmp_path, name):
    path = tmp_path / "book.xlsx"
    build_workbook(_scenario(name), 25).save(path)
    book = _Book(path)
    stale = []
    read = 0
    for sheet, cell, text in book.formulas:
        for where, bounds, reader in book.reads(text, sheet):
            array = book.array_at(where, bounds)
            if array is None:
                continue
            read += 1
            if not (_volatile(reader) or _volatile(text) or _volatile(array)):
                stale.append(f"{sheet}!{cell}: {text[:80]}")
    assert read > 0  # the rule is exercised: the Risk sheet reads the trials
    assert stale == []


# --- LibreOffice, typed into -------------------------------------------------------------


def _input_cell(symbol: str, column: str = L.VALUE_COL) -> str:
    return f"{column}{L.input_row([s.symbol for s in INPUTS].index(symbol))}"


def _rank_cell(index: int) -> tuple[str, str]:
    """The Trials sheet's rank correlation of input ``index`` with TPCOST."""
    column = get_column_letter(L.SAMPLE_FIRST_COL + index)
    return L.TRIALS, f"{column}{L.TRIAL_PARAM_ROWS['rank correlation with TPCOST']}"


#: (label, scenario, typed (sheet, cell, content), the scenario text's (old, new) to match,
#: the seed, whether the sheets are read before typing, as a user looks before editing)
AREA_AND_RATE = [
    ("A = { value = 9.065e8", "A = { value = 1.2e9"),
    ("DCTC = { value = 450", "DCTC = { value = 520"),
]
EDITS = [
    ("default: area and day rate", "ada_county_1978.toml", "area", AREA_AND_RATE, None, False),
    ("default: looked at, then typed", "ada_county_1978.toml", "area", AREA_AND_RATE, None, True),
    ("default: the seed", "ada_county_1978.toml", [(L.RISK, L.RISK_SEED_CELL, "7")], [], 7, False),
    (
        "quantiles, triangular and groups: a P90, a max and a group's rank",
        "ada_county_risk.toml",
        [
            (L.INPUTS_SHEET, _input_cell("ROP", L.SPREAD_COLUMNS["P90"]), "1900"),
            (L.INPUTS_SHEET, _input_cell("DCTC", L.SPREAD_COLUMNS["max"]), "700"),
            (L.INPUTS_SHEET, f"{L.CORRELATION_RANK_COL}{L.correlation_row(1)}", "0.3"),
        ],
        [("p90 = 1700", "p90 = 1900"), ("max = 650", "max = 700"), ("rank = 0.6", "rank = 0.3")],
        None,
        False,
    ),
    (
        "a firm's factors: area and day rate",
        "ada_county_calibrated.toml",
        "area",
        AREA_AND_RATE,
        None,
        False,
    ),
]


def _typed_area_and_rate() -> list[tuple[str, str, str]]:
    return [
        (L.INPUTS_SHEET, _input_cell("A"), "1200000000"),
        (L.INPUTS_SHEET, _input_cell("DCTC"), "520"),
    ]


def _expected(name: str, changes: list[tuple[str, str]], seed: int | None):
    """The reference's cells for the scenario with the typed changes made in its text."""
    text = ada_text(**SKEWED) + GROUPS if name == "skewed" else template_path(name).read_text()
    for old, new in changes:
        assert old in text, old
        text = text.replace(old, new, 1)
    edited = _scenario(name, text)
    est = run_estimate(edited, mc_samples=1000, seed=seed, keep_trials=True)
    want = {ref: (e.value, e.scale) for ref, e in reference_cells(est).items()}
    want.update({ref: (e.value, e.scale) for ref, e in risk_cells(est, 95).items()})
    ranks = rank_correlations(est.trials(), edited.sigmas())
    for i, spec in enumerate(INPUTS):
        r = ranks[spec.symbol]
        want[_rank_cell(i)] = (None if r != r else r, 1.0)
    return want


@pytest.fixture(scope="module")
def window(tmp_path_factory):
    """Each edit typed into its freshly built workbook in one LibreOffice run, and what every
    compared cell then shows, with what the reference says it must."""
    require_libreoffice()
    folder = tmp_path_factory.mktemp("window")
    jobs, wants, labels = [], [], []
    for k, (label, name, typed, changes, seed, look_first) in enumerate(EDITS):
        typed = _typed_area_and_rate() if typed == "area" else typed
        path = folder / f"{k}.xlsx"
        build_workbook(_scenario(name)).save(path)
        want = _expected(name, changes, seed)
        reads = [("GET", *ref) for ref in want]
        steps = (reads if look_first else []) + [("SET", *t) for t in typed] + reads
        jobs.append((path, steps))
        wants.append(want)
        labels.append(label)
    shown = libreoffice_window(jobs)
    return [
        (label, {(s, c): v for s, c, v in reads[-len(want) :]}, want)
        for label, reads, want in zip(labels, shown, wants, strict=True)
    ]


def _differs(got, want: tuple) -> bool:
    value, scale = want
    if value is None:
        return got not in (None, "")
    if not isinstance(got, float):
        return True
    return not abs(got - value) <= RTOL * max(abs(scale), 1e-300) + 1e-12


def _wrong(shown: dict, want: dict) -> list[str]:
    """Each cell that shows another value than the model's."""
    return [
        f"{ref}: shows {shown.get(ref)!r}, the model {value!r}"
        for ref, (value, scale) in want.items()
        if _differs(shown.get(ref), (value, scale))
    ]


@pytest.mark.libreoffice
@pytest.mark.xdist_group("libreoffice-window")
@pytest.mark.parametrize("index", range(len(EDITS)), ids=[e[0] for e in EDITS])
def test_what_the_window_shows_after_typing_is_the_model_s_answer(window, index):
    _label, shown, want = window[index]
    assert len(want) > 100 and _wrong(shown, want) == []


def test_the_issue_s_example_is_what_the_reference_gives():
    # issue 38 read these in the LibreOffice window after a hard recalculation
    want = _expected("ada_county_1978.toml", EDITS[0][3], None)
    assert round(want[L.RISK_REFS["Monte Carlo mean"]][0]) == 142_122
    assert round(want[L.RISK_REFS["Monte Carlo P80"]][0]) == 157_111
    assert round(want[L.OUTPUT_REFS["TPCOST"]][0]) == 137_717


@pytest.mark.libreoffice
@pytest.mark.xdist_group("libreoffice-window")
def test_a_unit_mistake_and_a_cleared_input_are_told_beside_them(tmp_path):
    # A typed as 1200 (meant km², read m²) and the crew day rate cleared: the check beside
    # each says so where it was typed, in estimate's words; the blank is told as missing,
    # and the totals that would read it as 0 show #N/A (LibreOffice's Err:32767) instead
    require_libreoffice()
    path = tmp_path / "typed.xlsx"
    build_workbook(_scenario("ada_county_1978.toml")).save(path)
    a, dctc = _input_cell("A"), _input_cell("DCTC")
    check = {s: f"{L.CHECK_COL}{_input_cell(s)[1:]}" for s in ("A", "DCTC", "SD")}
    typed = [("SET", L.INPUTS_SHEET, a, "1200"), ("SET", L.INPUTS_SHEET, dctc, "")]
    reads = [("GET", L.INPUTS_SHEET, check[s]) for s in check]
    reads += [("GET", *L.FLAG_REFS[code]) for code in ("inputs", "units")]
    totals = [
        L.OUTPUT_REFS["TPCOST"],
        L.RISK_REFS["Monte Carlo mean"],
        L.RISK_REFS["Monte Carlo P80"],
        L.BID_TOTAL_REF,
        (L.COSTS, "F5"),  # the Costs sheet's first task's share of the total
    ]
    reads += [("GET", *ref) for ref in totals]
    (shown,) = libreoffice_window([(path, typed + reads)])
    got = {(sheet, cell): value for sheet, cell, value in shown}
    assert got[(L.INPUTS_SHEET, check["A"])] == (
        "an input looks like a unit mistake: A = 1200 m² is under 1 km²: did you mean km² or ha?"
    )
    missing = "missing: give daily targeting crew cost in $/day"
    assert got[(L.INPUTS_SHEET, check["DCTC"])] == missing
    assert got[(L.INPUTS_SHEET, check["SD"])] == "OK"
    # the Checks sheet counts the blank as invalid, the unit mistake as a warning of its own
    assert got[L.FLAG_REFS["inputs"]] == 1.0
    assert got[L.FLAG_REFS["units"]] == 1.0
    assert [got[ref] for ref in totals] == ["Err:32767"] * len(totals)


# --- Gnumeric, typed into ------------------------------------------------------------------


@pytest.fixture(scope="module")
def gnumeric_edits(tmp_path_factory):
    """Each edit made by Gnumeric to its freshly built workbook as an edit in its window
    makes it: ``ssconvert --set`` without ``--recalc`` opens the file as the window does (the
    cells whose values are missing computed, no full recalculation), sets the cells, and saves
    what the edit's recalculation leaves; read back without calculating."""
    ssconvert = require_gnumeric()
    folder = tmp_path_factory.mktemp("gnumeric-window")
    results = []
    for k, (label, name, typed, changes, seed, _look_first) in enumerate(EDITS):
        typed = _typed_area_and_rate() if typed == "area" else typed
        src, out = folder / f"{k}.xlsx", folder / f"{k}-edited.xlsx"
        book = build_workbook(_scenario(name))
        book.save(src)
        # ssconvert sets every cell on the sheet in view (its --set drops the sheet's name):
        # the file is opened at the typed cells' sheet, as a user clicks its tab
        (sheet,) = {sheet for sheet, _, _ in typed}
        _open_at(src, book.sheetnames.index(sheet))
        sets = [
            arg for sheet, cell, content in typed for arg in ("--set", f"{sheet}!{cell}={content}")
        ]
        subprocess.run(
            [ssconvert, *sets, str(src), str(out)], capture_output=True, timeout=300, check=True
        )
        wb = openpyxl.load_workbook(out, data_only=True)
        want = _expected(name, changes, seed)
        shown = {(s, c): _number(wb[s][c].value) for s, c in want}
        results.append((label, shown, want))
    return results


def _open_at(path, index: int) -> None:
    """The saved workbook at ``path`` opening at its sheet ``index`` (workbook.xml's
    activeTab, which Excel reads, and the sheet's tabSelected, which Gnumeric reads), every
    other part as it was."""
    with zipfile.ZipFile(path) as zf:
        parts = [(info, zf.read(info.filename)) for info in zf.infolist()]
    with zipfile.ZipFile(path, "w", zipfile.ZIP_DEFLATED) as zf:
        for info, data in parts:
            if info.filename == "xl/workbook.xml":
                pattern, active = r'activeTab="[0-9]+"', f'activeTab="{index}"'
                text, count = re.subn(pattern, active, data.decode("utf-8"))
                assert count == 1
                data = text.encode("utf-8")
            if info.filename == f"xl/worksheets/sheet{index + 1}.xml":  # openpyxl's order
                data = data.replace(b"<sheetView ", b'<sheetView tabSelected="1" ', 1)
            zf.writestr(info, data)


def _number(value):
    """A saved value as the comparison takes it: numbers as floats, the rest as they are."""
    return (
        float(value) if isinstance(value, (int, float)) and not isinstance(value, bool) else value
    )


@pytest.mark.gnumeric
@pytest.mark.parametrize("index", range(len(EDITS)), ids=[e[0] for e in EDITS])
def test_what_gnumeric_shows_after_an_edit_is_the_model_s_answer(gnumeric_edits, index):
    # a workbook whose Trials arrays were saved with their first cell's value only made
    # Gnumeric recompute the trials from empty cells: the Risk sheet showed #DIV/0!
    _label, shown, want = gnumeric_edits[index]
    assert len(want) > 100 and _wrong(shown, want) == []
