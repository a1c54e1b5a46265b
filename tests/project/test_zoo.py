"""The chain's invariants over the scenario zoo (issue 40, must-show 2): for each member of
``tests/zoo.py`` (its seed and name in every failure) ``build`` → ``verify`` exit 0;
``extract`` gives back the member's own file and ``build`` of it the same bytes; the bid's
total is the same in the report, the workbook, the PDF, the client's xlsx and the CSV; a
LibreOffice edit typed through UNO of one editable cell of each kind the member has, and a
Gnumeric round trip, each verify clean, and LibreOffice's TPCOST is the estimate of what
``extract`` writes at 1e-9. Every command runs as the user runs it, and a traceback fails the
test (``catch_exceptions=False``)."""

from __future__ import annotations

import re
import subprocess
from pathlib import Path

import openpyxl
import pytest

from photocost.boundary.recalc import gnumeric_recalculate
from photocost.project.estimate import run_estimate
from photocost.project.scenario import load_scenario, template_path
from photocost.workbook import layout as L

from ..conftest import run
from ..harness import require_gnumeric, require_libreoffice
from ..lo_edit import libreoffice_type
from ..zoo import SEED, Member, members

ZOO = members()
#: the trials of the zoo's workbooks: the bid's own 1,000, so that its total is the bid's
TRIALS = "1000"


def _run(*args: object, code: int = 0) -> str:
    result = run(*args)
    assert result.exit_code == code, f"seed {SEED}: {' '.join(map(str, args))}\n{result.output}"
    assert "Traceback" not in result.output
    return result.output


def _file(member: Member, folder: Path) -> Path:
    """The member as a user's file, beside a copy of what its template reads (a profile)."""
    folder.mkdir(parents=True, exist_ok=True)
    if "calibrated" in member.template:
        profile = template_path("example_profile.toml")
        (folder / profile.name).write_text(profile.read_text("utf-8"), "utf-8")
    for name, text in member.alternates:
        (folder / name).write_text(text, encoding="utf-8")
    path = folder / "job.toml"
    path.write_text(member.text, encoding="utf-8")
    return path


class _Built(dict):
    """Each member built by ``photocost build`` at a fixed SOURCE_DATE_EPOCH, when a test
    first asks for it (a worker builds only the members its tests take)."""

    def __init__(self, folder: Path) -> None:
        super().__init__()
        self.folder = folder

    def __missing__(self, name: str) -> Path:
        k, member = next((k, m) for k, m in enumerate(ZOO) if m.name == name)
        with pytest.MonkeyPatch.context() as mp:
            mp.setenv("SOURCE_DATE_EPOCH", "1700000000")
            source = _file(member, self.folder / f"m{k}")
            _run("build", source, "-o", source.with_suffix(".xlsx"), "--trials", TRIALS)
        self[name] = source.with_suffix(".xlsx")
        return self[name]


@pytest.fixture(scope="module")
def built(tmp_path_factory) -> _Built:
    return _Built(tmp_path_factory.mktemp("zoo"))


@pytest.mark.parametrize("member", ZOO, ids=lambda m: m.name)
def test_build_verify_extract_and_build_again(built, member, tmp_path, monkeypatch):
    monkeypatch.setenv("SOURCE_DATE_EPOCH", "1700000000")
    book = built[member.name]
    _run("verify", book)
    back = _file(member, tmp_path / "back")  # the same name, in another folder
    _run("extract", book, "-o", back, "--force")
    assert back.read_text(encoding="utf-8") == member.text, f"seed {SEED}: {member.name}"
    again = tmp_path / "again.xlsx"
    _run("build", back, "-o", again, "--trials", TRIALS)
    assert again.read_bytes() == book.read_bytes(), f"seed {SEED}: {member.name}"


def _money(text: str) -> float:
    return float(re.sub(r"[^\d.]", "", text))


@pytest.mark.parametrize("member", ZOO, ids=lambda m: m.name)
def test_the_bid_total_is_the_same_everywhere(built, member, tmp_path):
    source = _file(member, tmp_path)
    csv, xlsx, pdf = (tmp_path / f"bid.{ext}" for ext in ("csv", "xlsx", "pdf"))
    for out in (csv, xlsx, pdf):
        _run("bid", source, "-o", out)
    rows = csv.read_text(encoding="utf-8").splitlines()[1:]
    # the lines through the tax sum to the total; each alternate's row is against it
    rows = [r for r in rows if ",alternate:" not in r]
    total = round(sum(float(r.rsplit(",", 2)[-2]) for r in rows), 2)
    saved = openpyxl.load_workbook(built[member.name], data_only=True)
    sheet, cell = L.BID_PAYABLE_REF
    assert saved[sheet][cell].value == pytest.approx(total, abs=0.005), f"seed {SEED}"
    client = openpyxl.load_workbook(xlsx, data_only=True)
    assert client[sheet][cell].value == pytest.approx(total, abs=0.005), f"seed {SEED}"
    text = subprocess.run(
        ["pdftotext", "-layout", pdf, "-"], capture_output=True, text=True, check=True
    ).stdout
    shown = {round(_money(m), 2) for m in re.findall(r"\d[\d,]*\.\d\d", text)}
    assert total in shown, f"seed {SEED}: {member.name}: {total} not in the PDF"
    # the report's price before tax: the total less the tax line
    tax = float(rows[-1].rsplit(",", 2)[-2]) if "task:" not in rows[-1] else 0.0
    report = _run("estimate", source, "--mc", TRIALS)
    price = re.search(r"at the bid's price over these [\d,]+ trials, (\S+) before tax", report)
    assert price and _money(price.group(1)) == pytest.approx(total - tax, abs=0.5), report


def _edits(member: Member, book: Path) -> list[tuple[str, str, str]]:
    """One edit of each kind of editable cell the member has, as a user types it."""
    scenario = load_scenario(book.with_suffix(".toml"))
    edits = []
    # with a block A is its length × width, a formula no one types over (issue 41)
    typed = [
        s
        for s, e in scenario.inputs.items()
        if e.unit is not None and not (s == "A" and scenario.block.given)
    ]
    row = L.input_row(list(scenario.inputs).index(typed[0] if typed else "SD"))
    value = scenario.inputs[typed[0] if typed else "SD"].value
    edits.append((L.INPUTS_SHEET, f"{L.VALUE_COL}{row}", repr(value * 1.01)))
    edits.append((L.INPUTS_SHEET, f"{L.SIGMA_COL}{L.input_row(1)}", "0.000004"))  # AE's sigma
    stated = [s for s, e in scenario.inputs.items() if e.spread.max is not None]
    if stated:
        entry = scenario.inputs[stated[0]]
        cell = f"{L.SPREAD_COLUMNS['max']}{L.input_row(list(scenario.inputs).index(stated[0]))}"
        edits.append((L.INPUTS_SHEET, cell, repr(entry.spread.max * 1.05)))
    if scenario.correlation:
        edits.append((L.INPUTS_SHEET, f"{L.CORRELATION_RANK_COL}{L.correlation_row(1)}", "0.4"))
    if scenario.block.given:
        length = f"{L.VALUE_COL}{L.BLOCK_ROWS['length']}"
        edits.append((L.INPUTS_SHEET, length, repr(scenario.block.length * 1.02)))
    edits.append((L.PRICING, L.bid_meta_cell("date"), "2026-04-01"))
    edits.append((L.PRICING, f"{L.SETTING_COL}{L.OVERHEAD_ROW}", "0.16"))
    return edits


@pytest.mark.libreoffice
def test_libreoffice_edits_of_each_kind_verify_clean(built, tmp_path):
    require_libreoffice()
    jobs = [
        (built[m.name], tmp_path / f"typed{k}.xlsx", _edits(m, built[m.name]))
        for k, m in enumerate(ZOO)
    ]
    saved = libreoffice_type(jobs)
    problems = []
    for member, path in zip(ZOO, saved, strict=True):
        result = run("verify", path)
        if result.exit_code != 0:
            problems.append(f"{member.name}: {result.output[:600]}")
            continue
        out = path.with_suffix(".toml")
        _run("extract", path, "-o", out)
        back = load_scenario(out)
        if (back.bid.overhead, back.bid.date) != (0.16, "2026-04-01"):  # the typing took
            problems.append(f"{member.name}: typed {back.bid.overhead}, {back.bid.date}")
        reference = run_estimate(back).tpcost
        wb = openpyxl.load_workbook(path, data_only=True)
        sheet, cell = wb.defined_names["TPCOST"].attr_text.replace("$", "").split("!")
        if wb[sheet][cell].value != pytest.approx(reference, rel=1e-9):
            problems.append(f"{member.name}: TPCOST {wb[sheet][cell].value} != {reference}")
    assert problems == [], f"seed {SEED}"


@pytest.mark.filterwarnings("ignore:Workbook contains no default style")
@pytest.mark.parametrize("member", ZOO, ids=lambda m: m.name)
def test_a_gnumeric_round_trip_verifies_clean(built, member, tmp_path):
    require_gnumeric()
    saved = gnumeric_recalculate(built[member.name], tmp_path)
    _run("verify", saved)


@pytest.mark.parametrize("member", ZOO, ids=lambda m: m.name)
def test_every_sheet_prints_readable_type(built, member):
    # issue 43: every printed sheet at a scale that prints its 11 pt text at 7 pt or more, by
    # the widths and heights the file states (test_print reads the type off LibreOffice's PDF)
    import openpyxl

    from ..print_geometry import SMALLEST_TYPE, print_scale

    wb = openpyxl.load_workbook(built[member.name])
    sizes = {
        ws.title: round(11 * print_scale(ws), 2)
        for ws in wb.worksheets
        if ws.sheet_state == "visible" and ws.print_area
    }
    assert {sheet: size for sheet, size in sizes.items() if size < SMALLEST_TYPE} == {}, SEED
