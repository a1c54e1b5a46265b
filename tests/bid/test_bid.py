"""Bid sheets: the numbers (recomputed two ways), the printed page, CSV, and nothing lost."""

from __future__ import annotations

import csv
import io
import math
import shutil
from statistics import NormalDist

import openpyxl
import pytest

from photocost.bid.lines import bid_lines, coverage
from photocost.boundary.recalc import libreoffice_recalculate, read_values
from photocost.core.catalogue import TASKS
from photocost.core.errors import InputError
from photocost.project.estimate import run_estimate
from photocost.project.scenario import parse_scenario, template_path
from photocost.workbook import layout as L

from ..conftest import CALIBRATION, run
from ..harness import require_libreoffice

TOTAL_REF = L.BID_TOTAL_REF


def with_bid(table: str, base: str = "ada_county_1978.toml") -> str:
    text = template_path(base).read_text()
    if "\n[bid]\n" not in text:
        return text + "\n[bid]\n" + table
    for line in text.split("\n[bid]\n", 1)[1].split("\n\n", 1)[0].splitlines():
        if line.split("=")[0] in {t.split("=")[0] for t in table.splitlines()}:
            text = text.replace(line + "\n", "", 1)  # the table's key replaces the template's
    return text.replace("\n[bid]\n", "\n[bid]\n" + table, 1)  # into the template's [bid]


def expected_total(scenario, z: float, overhead: float, profit: float) -> float:
    """The bid by hand: (TPCOST + z·sigma)(1 + overhead)(1 + profit)."""
    est = run_estimate(scenario)
    return (est.total + z * est.sigma) * (1 + overhead) * (1 + profit)


def trials_percentile(scenario, p: float) -> float:
    """Percentile p of the reference's 1,000 trials, interpolated by hand as PERCENTILE does."""
    outcomes = sorted(run_estimate(scenario, mc_samples=1_000).monte_carlo.outcomes)
    rank = p / 100 * (len(outcomes) - 1)
    k = int(rank)
    return outcomes[k] + (rank - k) * (outcomes[k + 1] - outcomes[k])


def expected_mc_total(scenario, p: float, overhead: float, profit: float) -> float:
    """The Monte Carlo bid by hand: TPCOST + (P − TPCOST) is the trials' percentile P."""
    return trials_percentile(scenario, p) * (1 + overhead) * (1 + profit)


@pytest.fixture
def custom(tmp_path):
    text = with_bid(
        'estimator = "R. Surveyor"\ndate = "2026-12-14"\noverhead = 0.2\n'
        'profit = 0.08\ncontingency = "1.5 sigma"\n'
    )
    path = tmp_path / "custom.toml"
    path.write_text(text)
    return path


def test_default_terms_are_monte_carlo_p80_15_and_10_percent(ada):
    est = run_estimate(ada, mc_samples=1_000)
    lines = bid_lines(est, ada.bid)
    assert sum(line.amount for line in lines) == pytest.approx(
        expected_mc_total(ada, 80, 0.15, 0.10), rel=1e-12
    )
    assert [line.code for line in lines][-3:] == ["contingency", "overhead", "profit"]
    assert "Monte Carlo P80 of 1,000 trials" in lines[-3].description
    # the contingency covers 80 % of the trials: 800 of 1,000 lie at or below P80
    assert coverage(est, ada.bid) == pytest.approx(0.80, abs=0.001)


def test_a_monte_carlo_bid_needs_the_trials(ada):
    with pytest.raises(ValueError, match="Monte Carlo"):
        bid_lines(run_estimate(ada), ada.bid)


def test_the_normal_p80_covers_less_than_it_claims(ada):
    # Ada County's cost has a long right tail: the normal P80 covers about 74 % of the trials
    terms = parse_scenario(with_bid('contingency = "P80 normal"\n')).bid
    est = run_estimate(ada, mc_samples=1_000)
    lines = bid_lines(est, terms)
    assert sum(line.amount for line in lines) == pytest.approx(
        expected_total(ada, NormalDist().inv_cdf(0.8), 0.15, 0.10), rel=1e-12
    )
    share = coverage(est, terms)
    outcomes = est.monte_carlo.outcomes
    by_hand = sum(o <= est.total + NormalDist().inv_cdf(0.8) * est.sigma for o in outcomes)
    assert share == by_hand / len(outcomes)
    assert 0.70 < share < 0.78


def test_bid_terms_from_the_scenario(custom):
    from photocost.project.scenario import load_scenario

    scenario = load_scenario(custom)
    terms = scenario.bid
    assert (terms.estimator, terms.date, terms.overhead, terms.profit) == (
        "R. Surveyor",
        "2026-12-14",
        0.2,
        0.08,
    )
    assert terms.contingency_mode == "sigmas" and terms.z == 1.5


@pytest.mark.parametrize(
    ("table", "words"),
    [
        ("overhead = 1.5\n", "bid.overhead = 1.5: must be a fraction"),
        ("profit = -0.1\n", "bid.profit = -0.1"),
        ('contingency = "P30"\n', "bid.contingency = 'P30'"),
        ('contingency = "lots"\n', "bid.contingency = 'lots'"),
        ("fee = 3\n", "bid.fee = 3: unknown key"),
    ],
)
def test_bad_bid_terms_are_refused(table, words):
    with pytest.raises(InputError) as caught:
        parse_scenario(with_bid(table))
    assert words in str(caught.value)


@pytest.mark.parametrize("name", CALIBRATION)
def test_bid_total_recomputed_with_formulas(engines, request, name):
    scenario = request.getfixturevalue(name)
    total = engines(name).evaluate_as_saved([TOTAL_REF])[TOTAL_REF]
    assert total == pytest.approx(expected_mc_total(scenario, 80, 0.15, 0.10), rel=1e-9)


@pytest.mark.libreoffice
def test_bid_total_recomputed_with_libreoffice_after_edits(tmp_path, built, ada):
    require_libreoffice()
    path = tmp_path / "edited.xlsx"
    shutil.copyfile(built["ada"], path)
    wb = openpyxl.load_workbook(path)
    from photocost.workbook.layout import BASIS_ROW, OVERHEAD_ROW, PROFIT_ROW, SIGMAS_ROW

    ws = wb[L.PRICING]
    ws[f"C{BASIS_ROW}"], ws[f"C{SIGMAS_ROW}"] = "sigmas", 2.0
    ws[f"C{OVERHEAD_ROW}"], ws[f"C{PROFIT_ROW}"] = 0.12, 0.05
    wb.save(path)
    (out,) = libreoffice_recalculate([path], tmp_path / "out")
    cover_ref = (L.PRICING, f"{L.SETTING_COL}{L.CONTINGENCY_ROW}")
    got = read_values(out, [TOTAL_REF, cover_ref])
    assert got[TOTAL_REF] == pytest.approx(expected_total(ada, 2.0, 0.12, 0.05), rel=1e-9)
    # the sheet says what share of the 1,000 trials two sigmas really cover
    est = run_estimate(ada, mc_samples=1_000)
    outcomes = est.monte_carlo.outcomes
    by_hand = sum(o <= est.total + 2.0 * est.sigma for o in outcomes) / len(outcomes)
    assert got[cover_ref] == by_hand


def test_csv_line_items_and_tax_sum_to_the_total(tmp_path):
    path = tmp_path / "taxed.toml"
    path.write_text(
        with_bid('tax_rate = 0.0725\ntax_name = "Sales tax"\ncontingency = "1.5 sigma"\n')
    )
    out = tmp_path / "bid.csv"
    assert run("bid", path, "-o", out).exit_code == 0
    rows = list(csv.DictReader(io.StringIO(out.read_text())))
    assert list(rows[0]) == [
        "project", "bid", "code", "description", "quantity", "unit", "unit_price", "amount",
        "currency",
    ]  # fmt: skip
    assert {r["quantity"] + r["unit"] + r["unit_price"] for r in rows} == {""}  # no schedule
    assert [r["code"] for r in rows] == [
        *(f"task:{t.split(',')[0].split()[0]}" for t in TASKS),
        "tax",
    ]
    assert {r["bid"] for r in rows} == {"EX-2026-001"}
    assert (
        rows[-1]["description"] == "Sales tax (7.2 %)"
        or rows[-1]["description"] == "Sales tax (7.3 %)"
    )
    # by hand: the bid (TPCOST + 1.5 sigma)(1.15)(1.10) spread over the tasks by their cost,
    # each line in whole dollars, then 7.25 % tax on their sum, to the cent
    from photocost.project.scenario import load_scenario

    scenario = load_scenario(path)
    est = run_estimate(scenario)
    bid = expected_total(scenario, 1.5, 0.15, 0.10)
    costs = [sum(parts.values()) for parts in est.task_costs().values()]
    lines = [math.floor(c * bid / sum(costs) + 0.5) for c in costs]
    assert [float(r["amount"]) for r in rows[:-1]] == lines
    tax = math.floor(sum(lines) * 0.0725 * 100 + 0.5) / 100
    assert float(rows[-1]["amount"]) == pytest.approx(tax, abs=1e-9)
    assert sum(float(r["amount"]) for r in rows) == pytest.approx(sum(lines) + tax, abs=1e-6)


def test_csv_cannot_inject_formulas(tmp_path):
    text = (
        template_path("ada_county_1978.toml")
        .read_text()
        .replace(
            'name = "Ada County, Idaho (NOS, 1978)"',
            'name = "=HYPERLINK(\\"http://x\\",\\"click\\")"',
        )
        .replace("\n[bid]\n", '\n[bid]\ncurrency = "@SUM(A1)"\n')
    )
    scenario = tmp_path / "evil.toml"
    scenario.write_text(text)
    out = tmp_path / "evil.csv"
    assert run("bid", scenario, "-o", out).exit_code == 0
    rows = list(csv.reader(io.StringIO(out.read_text())))[1:]
    assert all(r[0].startswith("'=HYPERLINK") for r in rows)
    assert all(r[-1] == "'@SUM(A1)" for r in rows)
    for cell in (c for r in rows for c in r):
        assert not cell.startswith(("=", "+", "-", "@", "\t", "\r")), cell


def test_print_setup(built):
    wb = openpyxl.load_workbook(built["ada"])
    client, pricing = wb[L.BID], wb[L.PRICING]
    for ws in (client, pricing):
        assert ws.page_setup.orientation == "portrait"
        assert ws.page_setup.fitToWidth == 1 and ws.sheet_properties.pageSetUpPr.fitToPage
        assert "&D" not in (ws.oddHeader.right.text or "")  # the print date: not the bid's
    assert client.print_area == f"'Bid'!$A$1:$C${L.CLIENT_ROWS['end']}"
    # the letterhead printed once (issue 43): a second page's footer names the bid and firm
    assert client.print_title_rows is None
    assert "bid EX-2026-001" in client.oddFooter.right.text
    assert client.page_setup.fitToHeight == 1
    assert "&P" in client.oddFooter.center.text and "EX-2026-001" in client.oddFooter.right.text


@pytest.mark.parametrize(
    "suffix", [".xlsx", ".csv", pytest.param(".pdf", marks=pytest.mark.libreoffice)]
)
def test_never_overwrites_without_force(tmp_path, suffix):
    if suffix == ".pdf":
        require_libreoffice()  # the PDF is printed by LibreOffice before the write is refused
    out = tmp_path / f"bid{suffix}"
    out.write_bytes(b"somebody's file")
    result = run("bid", "-o", out)
    assert result.exit_code == 2 and "--force" in result.output
    assert out.read_bytes() == b"somebody's file"


def test_failed_export_leaves_no_file(tmp_path, monkeypatch):
    monkeypatch.setenv("PATH", str(tmp_path / "nothing-here"))  # no LibreOffice to be found
    out = tmp_path / "bid.pdf"
    result = run("bid", "-o", out)
    assert result.exit_code == 2 and "LibreOffice" in result.output
    assert list(tmp_path.iterdir()) == []


def test_unknown_format(tmp_path):
    result = run("bid", "-o", tmp_path / "bid.docx")
    assert result.exit_code == 2 and ".xlsx, .pdf, .csv" in result.output
