"""A bid's alternates (issue 46, item 4): ``[bid] alternates`` offers each alternative plan as
an additive or deductive alternate, priced on the same trials, on the PDF, the xlsx and the
CSV; the Pricing sheet holds its figures, and verify prices it again.

The expected amounts come from another path: each plan's own bid (``photocost bid`` of the
alternative's file, a whole process), whose total less the base's is what the alternate must
add or deduct; and two plans that differ only in a dearer rate are dearer in every trial.
"""

from __future__ import annotations

import re
import subprocess
from pathlib import Path

import openpyxl
import pytest

from photocost.project.alternates import alternate_prices
from photocost.project.scenario import load_scenario, template_path
from photocost.workbook import layout as L
from photocost.workbook.build import workbook_estimate

from ..conftest import ada_text, run
from ..harness import require_libreoffice
from ..lo_edit import libreoffice_type

AIRBORNE = template_path("gps_control_2024.toml").read_text(encoding="utf-8")
#: the base offers these; each a whole plan of its own
ALTERNATES = {
    "airborne-gps.toml": ada_text() + "\n" + AIRBORNE,
    "dearer-office.toml": ada_text(CPOP="value = 220, sigma = 20"),
    "the-same.toml": ada_text(),
}


def _job(folder: Path, names: tuple[str, ...] = tuple(ALTERNATES)) -> Path:
    for name in names:
        (folder / name).write_text(ALTERNATES[name], encoding="utf-8")
    listed = ", ".join(f'"{n}"' for n in names)
    text = ada_text().replace("[bid]\n", f"[bid]\nalternates = [{listed}]\n", 1)
    (folder / "job.toml").write_text(text, encoding="utf-8")
    return folder / "job.toml"


def _csv_total(path: Path) -> float:
    rows = path.read_text(encoding="utf-8").splitlines()[1:]
    return sum(float(r.rsplit(",", 2)[-2]) for r in rows if ",alternate:" not in r)


@pytest.fixture(scope="module")
def job(tmp_path_factory) -> Path:
    return _job(tmp_path_factory.mktemp("alternates"))


@pytest.fixture(scope="module")
def priced(job):
    return alternate_prices(workbook_estimate(load_scenario(job)))


def test_each_alternate_is_its_own_bid_less_the_base_s(job, priced):
    """The amount is what the alternative's own bid (its file through ``photocost bid``, the
    same terms) costs more or less than the base's, to the unit."""
    base_csv = job.with_name("base.csv")
    assert run("bid", job, "-o", base_csv).exit_code == 0
    for alternate in priced:
        own = job.with_name(f"own-{alternate.number}.csv")
        assert run("bid", job.with_name(alternate.file), "-o", own).exit_code == 0
        assert alternate.amount == pytest.approx(_csv_total(own) - _csv_total(base_csv), abs=0.005)


def test_kinds_and_paired_trials(priced):
    by_file = {a.file: a for a in priced}
    airborne, dearer, same = (by_file[n] for n in ALTERNATES)
    assert airborne.kind == "deductive" and airborne.method == "airborne GPS"
    assert dearer.kind == "additive" and dearer.chance_cheaper == 0.0  # dearer in every trial
    assert same.amount == 0 and same.kind == "no change" and same.chance_cheaper == 0.0
    assert dearer.trials == airborne.trials == 1000


def test_the_csv_lists_each_alternate_after_the_tax(job, priced):
    out = job.with_name("bid.csv")
    result = run("bid", job, "-o", out, "--force")
    assert result.exit_code == 0, result.output
    rows = out.read_text(encoding="utf-8").splitlines()
    tail = rows[-len(priced) :]
    assert ",tax," in rows[-len(priced) - 1]
    for row, alternate in zip(tail, priced, strict=True):
        assert f",alternate:{alternate.number}," in row
        assert row.rsplit(",", 2)[-2] == f"{alternate.amount:.2f}"
    assert "deduct $" in result.output and "(additive)" in result.output


def test_the_workbook_holds_the_figures_and_the_client_bid_shows_them(job, priced, tmp_path):
    book, client = tmp_path / "firm.xlsx", tmp_path / "client.xlsx"
    assert run("bid", job, "-o", book, "--internal").exit_code == 0
    assert run("bid", job, "-o", client).exit_code == 0
    saved = openpyxl.load_workbook(book, data_only=True)
    pricing = saved[L.PRICING]
    for alternate in priced:
        row = L.alternate_row(alternate.number)
        assert pricing[f"{L.AMOUNT_COL}{row}"].value == alternate.amount
        assert pricing[f"C{row}"].value == pytest.approx(alternate.direct, rel=1e-14)
    bid = openpyxl.load_workbook(client)[L.BID]  # values only: the client's file
    for alternate in priced:
        row = L.CLIENT_ROWS[f"alternate {alternate.number}"]
        assert bid[f"A{row}"].value.startswith(f"Alternate {alternate.number} ({alternate.kind})")
        assert bid[f"C{row}"].value == abs(alternate.amount)
    assert run("verify", book).exit_code == 0


def test_without_alternates_the_workbook_is_as_before(tmp_path):
    scenario = load_scenario(template_path("ada_county_1978.toml"))
    out = tmp_path / "plain.xlsx"
    assert run("build", template_path("ada_county_1978.toml"), "-o", out).exit_code == 0
    wb = openpyxl.load_workbook(out)
    assert L.ALTERNATES not in wb.sheetnames and scenario.alternates == ()
    rows = [L.CLIENT_ROWS[p] for p in ("alternates", *L.CLIENT_ALTERNATES, "alternates gap")]
    assert all(wb[L.BID].row_dimensions[r].hidden for r in rows)
    assert wb[L.PRICING][f"A{L.ALTERNATES_HEADER_ROW}"].value is None


def _tampered(book: Path, out: Path, edit) -> str:
    wb = openpyxl.load_workbook(book)
    edit(wb)
    wb.save(out)
    result = run("verify", out)
    assert result.exit_code != 0 and "Traceback" not in result.output
    return result.output


def test_verify_prices_the_alternates_again(job, priced, tmp_path):
    book = tmp_path / "firm.xlsx"
    assert run("bid", job, "-o", book, "--internal").exit_code == 0
    row = L.alternate_row(1)
    out = _tampered(
        book, tmp_path / "a.xlsx", lambda wb: wb[L.PRICING].__setitem__(f"D{row}", 100.0)
    )
    assert f"Pricing!D{row}" in out

    def cheaper_plan(wb):  # the kept plan's CGR, lowered: its figures no longer its own
        ws = wb[L.ALTERNATES]
        for (cell,) in ws.iter_rows(min_col=1, max_col=1, min_row=L.ALTERNATE_PLAN_FIRST_ROW):
            if isinstance(cell.value, str) and cell.value.startswith("CGR = "):
                cell.value = "CGR = { value = 20.0, sigma = 5.0 }"

    out = _tampered(book, tmp_path / "b.xlsx", cheaper_plan)
    assert f"Pricing!C{row}" in out
    out = _tampered(
        book,
        tmp_path / "c.xlsx",
        lambda wb: wb[L.ALTERNATES].__setitem__(f"A{L.ALTERNATE_PLAN_FIRST_ROW + 1}", "x = ["),
    )
    assert "not a plan" in out


def test_extract_writes_each_plan_beside_it_and_builds_again(job, tmp_path):
    book = tmp_path / "firm.xlsx"
    assert run("build", job, "-o", book).exit_code == 0
    back = tmp_path / "back" / "job.toml"
    back.parent.mkdir()
    result = run("extract", book, "-o", back)
    assert result.exit_code == 0, result.output
    for name in ALTERNATES:
        assert (back.parent / name).is_file(), result.output
    again = tmp_path / "again.xlsx"
    assert run("build", back, "-o", again).exit_code == 0
    assert run("verify", again).exit_code == 0
    before = openpyxl.load_workbook(book, data_only=True)[L.PRICING]
    after = openpyxl.load_workbook(again, data_only=True)[L.PRICING]
    for k in range(1, len(ALTERNATES) + 1):
        cell = f"{L.AMOUNT_COL}{L.alternate_row(k)}"
        assert after[cell].value == before[cell].value


@pytest.mark.parametrize(
    ("alternates", "files", "says"),
    [
        ('["missing.toml"]', {}, "missing.toml"),
        ('["a.toml", "a.toml"]', {"a.toml": ada_text()}, "each alternate once"),
        ('["a.xlsx"]', {}, "a scenario file of the alternative plan"),
        ('["a.toml", "b.toml", "c.toml", "d.toml"]', {}, "at most 3 items"),
        (
            '["nested.toml"]',
            {"nested.toml": ada_text().replace("[bid]\n", '[bid]\nalternates = ["x.toml"]\n')},
            "own [bid] alternates are not read",
        ),
        ('["bad.toml"]', {"bad.toml": ada_text(CPOP="value = -5, sigma = 1")}, "bad.toml: CPOP"),
    ],
)
def test_a_wrong_alternate_is_refused_by_name(tmp_path, alternates, files, says):
    for name, text in files.items():
        (tmp_path / name).write_text(text, encoding="utf-8")
    job = tmp_path / "job.toml"
    job.write_text(
        ada_text().replace("[bid]\n", f"[bid]\nalternates = {alternates}\n", 1), encoding="utf-8"
    )
    result = run("bid", job, "-o", tmp_path / "bid.csv")
    assert result.exit_code != 0 and "Traceback" not in result.output
    assert "bid.alternates" in result.output and says in result.output, result.output
    assert not (tmp_path / "bid.csv").exists()


@pytest.mark.slow
@pytest.mark.libreoffice
def test_the_pdf_and_a_libreoffice_edit(job, priced, tmp_path):
    """The PDF lists each alternate; in LibreOffice, a new overhead reprices the alternates
    live, and a new seed makes their amounts #N/A (not priced on these trials); both verify."""
    require_libreoffice()
    pdf = tmp_path / "bid.pdf"
    assert run("bid", job, "-o", pdf).exit_code == 0
    words = subprocess.run(
        ["pdftotext", "-layout", pdf, "-"], capture_output=True, text=True, check=True
    ).stdout
    for alternate in priced:
        assert f"Alternate {alternate.number} ({alternate.kind})" in words
    airborne = next(a for a in priced if a.kind == "deductive")
    assert re.search(rf"deduct\s+\$?{abs(airborne.amount):,.2f}", words), words
    book = tmp_path / "firm.xlsx"
    assert run("bid", job, "-o", book, "--internal").exit_code == 0
    over = (L.PRICING, f"{L.SETTING_COL}{L.OVERHEAD_ROW}", "0.2")
    seed = (L.RISK, L.RISK_SEED_CELL, "7")
    percentile = (L.PRICING, f"{L.SETTING_COL}{L.PERCENTILE_ROW}", "90")
    typed = libreoffice_type(
        [
            (book, tmp_path / "over.xlsx", [over]),
            (book, tmp_path / "seed.xlsx", [seed]),
            (book, tmp_path / "p90.xlsx", [percentile]),
        ]
    )
    for path in typed:
        result = run("verify", path)
        assert result.exit_code == 0, result.output
    pricing = openpyxl.load_workbook(typed[0], data_only=True)[L.PRICING]
    base = load_scenario(job)
    row = L.alternate_row(airborne.number)
    direct, reserve = pricing[f"C{row}"].value, pricing[f"D{row}"].value
    expected = round((direct + reserve) * 1.2 * (1 + base.bid.profit)) - round(
        pricing[f"{L.AMOUNT_COL}{L.TOTAL_ROW}"].value
    )
    assert pricing[f"{L.AMOUNT_COL}{row}"].value == expected
    for path in typed[1:]:  # another seed, another percentile: not the alternates' own
        changed = openpyxl.load_workbook(path, data_only=True)
        assert changed[L.PRICING][f"{L.AMOUNT_COL}{row}"].value == "#N/A"
        assert "Build the bid again" in changed[L.PRICING][f"A{L.ALTERNATES_NOTE_ROW}"].value
        assert changed[L.BID][f"C{L.CLIENT_ROWS['alternate 1']}"].value == "#N/A"


def test_estimate_names_the_alternates_the_bid_prices(job):
    result = run("estimate", job)
    assert result.exit_code == 0
    assert f"the bid offers alternates ({', '.join(ALTERNATES)}): photocost bid" in result.output
