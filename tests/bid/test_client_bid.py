"""The client's bid: what a client reads (and must not read), its prices and tax by hand, its
dates, how it prints, and exports that follow it (PDF, CSV, a rerun that changes nothing)."""

from __future__ import annotations

import datetime
import math
import re
import shutil
import subprocess
import zipfile
from pathlib import Path

import openpyxl
import pytest
from openpyxl.utils.datetime import to_excel

from photocost.bid.pdf import same_pdf
from photocost.boundary.recalc import libreoffice_recalculate, read_values
from photocost.core.catalogue import TASKS
from photocost.core.errors import InputError
from photocost.project.bid_terms import BidTerms, Firm, bid_terms, firm
from photocost.project.client_prices import client_bid
from photocost.project.estimate import run_estimate
from photocost.project.scenario import load_scenario, parse_scenario, template_path
from photocost.workbook import layout as L
from photocost.workbook.build import build_workbook

from ..conftest import run
from ..harness import require_libreoffice

#: a bid with every field of [firm] and [bid] the client reads filled in
FULL = """
[firm]
name = "Snake River Photogrammetry LLC"
address = "42 Orchard Road\\nNampa, ID 83651"
registration = "Idaho PLS licence 17-0042"
contact = "(208) 555-0199 · office@snakeriver.example"

[bid]
number = "SRP-2026-117"
estimator = "J. Okafor"
date = 2026-12-01
date_format = "DMY"
valid_days = 45
tax_name = "Idaho sales tax"
tax_rate = 0.06
scope = "Includes a site visit before targeting."
schedule = "Targeting starts within 10 working days of acceptance."
payment_terms = "40 % on acceptance, the balance on delivery."
assumptions = ["Flight window: April to June."]
exclusions = ["Night work.", "Hazardous-area access."]
"""

#: words that give away the firm's internal pricing: none may reach the client by default
INTERNAL = ("overhead", "profit", "contingency", "sigma", "P80", "Monte Carlo", "15.0%", "15.0 %")


def ada_with(extra: str) -> str:
    """The Ada County scenario with its example [firm] and [bid] replaced by ``extra``."""
    text = template_path("ada_county_1978.toml").read_text()
    start, end = text.index("\n[firm]\n") + 1, text.index("\n[inputs]\n") + 1
    return text[:start] + extra.strip() + "\n\n" + text[end:]


def pdf_text(path: Path) -> str:
    return subprocess.run(
        ["pdftotext", "-layout", path, "-"], capture_output=True, text=True, check=True
    ).stdout


def pages(path: Path) -> int:
    info = subprocess.run(["pdfinfo", path], capture_output=True, text=True, check=True).stdout
    return int(re.search(r"^Pages:\s+(\d+)$", info, re.M).group(1))


def by_hand(scenario, show_markups: bool = False) -> tuple[list[float], float, float]:
    """The client's lines, tax and total from the trials by hand: the Monte Carlo P80 bid
    (TPCOST + (P80 − TPCOST)) · 1.15 · 1.10 spread over the tasks by cost, each line rounded
    half up to whole units but the first, which takes the bid rounded less the others, tax on
    their sum to the cent."""
    est = run_estimate(scenario, mc_samples=1_000)
    outcomes = sorted(est.monte_carlo.outcomes)
    rank = 0.8 * (len(outcomes) - 1)
    k = int(rank)
    p80 = outcomes[k] + (rank - k) * (outcomes[k + 1] - outcomes[k])
    overhead = 0.15 * p80
    profit = 0.10 * (p80 + overhead)
    bid = p80 + overhead + profit
    costs = [sum(parts.values()) for parts in est.task_costs().values()]
    if show_markups:
        amounts = [*costs, p80 - est.total, overhead, profit]
    else:
        amounts = [c * bid / sum(costs) for c in costs]
    lines = [math.floor(a + 0.5) for a in amounts]
    lines[0] = math.floor(bid + 0.5) - sum(lines[1:])  # the stated rule: the residue on line 1
    tax = math.floor(sum(lines) * scenario.bid.tax_rate * 100 + 0.5) / 100
    return lines, tax, sum(lines) + tax


@pytest.fixture(scope="module")
def full(tmp_path_factory):
    path = tmp_path_factory.mktemp("full") / "full.toml"
    path.write_text(ada_with(FULL))
    return path


@pytest.fixture(scope="module")
def full_pdf(tmp_path_factory, full):
    require_libreoffice()
    out = tmp_path_factory.mktemp("pdf") / "bid.pdf"
    result = run("bid", full, "-o", out)
    assert result.exit_code == 0, result.output
    return out


def test_every_field_is_read_from_the_scenario(full):
    s = load_scenario(full)
    assert s.firm.name == "Snake River Photogrammetry LLC"
    assert s.firm.address == "42 Orchard Road\nNampa, ID 83651"
    b = s.bid
    assert (b.number, b.date, b.date_format, b.valid_days) == (
        "SRP-2026-117",
        "2026-12-01",
        "DMY",
        45,
    )
    assert (b.tax_name, b.tax_rate, b.show_markups) == ("Idaho sales tax", 0.06, False)
    assert b.assumptions == ("Flight window: April to June.",)
    assert b.exclusions == ("Night work.", "Hazardous-area access.")


@pytest.mark.parametrize(
    ("table", "words"),
    [
        ("[bid]\nvalid_days = 0\n", "bid.valid_days = 0: must be a whole number from 1 to 3650"),
        ("[bid]\nvalid_days = 30.5\n", "bid.valid_days = 30.5"),
        ('[bid]\ndate = "15/12/2026"\n', "bid.date = '15/12/2026': must be a date such as"),
        (
            '[bid]\ndate_format = "US"\n',
            "bid.date_format = 'US': must be one of ISO, DMY, MDY, long",
        ),
        ("[bid]\ntax_rate = 6\n", "bid.tax_rate = 6: must be a fraction between 0 and 1"),
        ('[bid]\nshow_markups = "yes"\n', "bid.show_markups = 'yes': must be true or false"),
        ('[bid]\nassumptions = "dry weather"\n', "bid.assumptions = 'dry weather': must be a list"),
        (
            "[bid]\nexclusions = [" + '"x", ' * 7 + "]\n",
            "bid.exclusions = '7 items': at most 6",
        ),
        ('[bid]\nnumber = "A\\nB"\n', "bid.number = 'A\\nB': holds the control character U+000A"),
        ('[firm]\nlicence = "17"\n', "firm.licence = '17': unknown key"),
        ("[firm]\nname = 3\n", "firm.name = 3: must be text"),
    ],
)
def test_bad_bid_content_is_refused_by_name(table, words):
    with pytest.raises(InputError) as caught:
        parse_scenario(ada_with(table))
    assert words in str(caught.value)


@pytest.mark.parametrize("show_markups", [False, True])
def test_prices_tax_and_total_match_a_hand_calculation(full, show_markups):
    scenario = load_scenario(full)
    if show_markups:
        scenario = parse_scenario(
            full.read_text().replace("[bid]\n", "[bid]\nshow_markups = true\n")
        )
    lines, tax, total = by_hand(scenario, show_markups)
    priced = client_bid(run_estimate(scenario, mc_samples=1_000), scenario.bid)
    assert [amount for _, _, amount in priced.lines] == lines
    assert priced.tax == pytest.approx(tax, abs=1e-9) and priced.total == pytest.approx(
        total, abs=1e-9
    )
    assert len(priced.lines) == len(TASKS) + (3 if show_markups else 0)


def test_the_workbook_saves_the_clients_prices_and_dates(full):
    scenario = load_scenario(full)
    wb = build_workbook(scenario)
    saved = wb.cached[L.BID]
    lines, tax, total = by_hand(scenario)
    first = L.CLIENT_FIRST_PRICE_ROW
    got = [saved[f"C{first + i}"] for i in range(len(TASKS))]
    assert got == lines
    assert saved[f"C{L.CLIENT_ROWS['tax']}"] == pytest.approx(tax, abs=1e-9)
    assert saved[f"C{L.CLIENT_ROWS['total']}"] == pytest.approx(total, abs=1e-9)
    # the markups' rows hide: the client reads no line for them
    for row in range(first + len(TASKS), L.CLIENT_ROWS["subtotal"]):
        assert wb[L.BID].row_dimensions[row].hidden
    # the date as typed, valid until 45 days later, both in the scenario's format
    date, until = (L.CLIENT_HEAD_CELLS[k] for k in ("date", "valid until"))
    excel_day = (datetime.date(2026, 12, 1) - datetime.date(1899, 12, 30)).days
    assert saved[date] == excel_day and saved[until] == excel_day + 45
    assert wb[L.BID][date].number_format == wb[L.BID][until].number_format == "dd/mm/yyyy"


def _text_of_every_part(path: Path) -> str:
    with zipfile.ZipFile(path) as zf:
        return "\n".join(zf.read(n).decode("utf-8", "replace") for n in zf.namelist())


def test_the_clients_workbook_is_the_bid_alone_as_values(tmp_path, full):
    out = tmp_path / "bid.xlsx"
    assert run("bid", full, "-o", out).exit_code == 0
    wb = openpyxl.load_workbook(out)
    assert wb.sheetnames == [L.BID] and list(wb.defined_names) == []
    ws = wb[L.BID]
    # what the client reads is what the firm's workbook shows, cell by cell, as values
    scenario = load_scenario(full)
    firm = build_workbook(scenario)
    shown = firm.cached[L.BID]
    lines, tax, total = by_hand(scenario)
    first = L.CLIENT_FIRST_PRICE_ROW
    assert [ws[f"C{first + i}"].value for i in range(len(TASKS))] == lines
    assert ws[f"C{L.CLIENT_ROWS['total']}"].value == pytest.approx(total, abs=1e-9)
    assert ws[f"C{L.CLIENT_ROWS['tax']}"].value == pytest.approx(tax, abs=1e-9)
    for row in ws.iter_rows():
        for cell in row:
            assert not (isinstance(cell.value, str) and cell.value.startswith("=")), cell
            if cell.coordinate in shown and not ws.row_dimensions[cell.row].hidden:
                value = cell.value  # a date reads back as a date, saved as its serial
                value = to_excel(value) if isinstance(value, datetime.datetime) else value
                assert value == shown[cell.coordinate], cell.coordinate
    # nothing of the firm's pricing anywhere in the package: hidden rows, names, strings
    everything = _text_of_every_part(out)
    for word in (*INTERNAL, L.PRICING, L.TRIALS, L.RISK, "TPCOST", "<f>"):
        assert word not in everything, word
    assert not re.search(r'<definedName name="(?!_xlnm\.Print_)', everything)  # print setup only
    assert "Subtotal" in everything and scenario.firm.name in everything  # it did look


def test_the_firms_workbook_is_asked_for_by_name(tmp_path, full):
    out = tmp_path / "firm.xlsx"
    result = run("bid", full, "-o", out, "--internal")
    assert result.exit_code == 0 and "not for the client" in result.output
    wb = openpyxl.load_workbook(out)
    assert L.PRICING in wb.sheetnames and L.TRIALS in wb.sheetnames
    assert "overhead" in _text_of_every_part(out)  # the check above can see the firm's words


@pytest.mark.parametrize("suffix", [".pdf", ".csv"])
def test_internal_is_refused_for_a_client_format_not_ignored(tmp_path, full, suffix):
    # issue 40: bid --internal -o firm.pdf silently wrote the client's bid
    out = tmp_path / f"firm{suffix}"
    result = run("bid", str(full), "-o", str(out), "--internal")
    assert result.exit_code == 2 and not out.exists()
    assert f"--internal writes the firm's workbook, an .xlsx; a {suffix} bid" in result.output
    assert "Traceback" not in result.output


def test_nothing_on_the_clients_sheet_is_shaded_editable_or_a_hint(built):
    ws = openpyxl.load_workbook(built["ada"])[L.BID]
    assert ws.protection.sheet
    for row in ws.iter_rows():
        for cell in row:
            assert cell.protection.locked, cell.coordinate  # the firm edits the Pricing sheet
            fill = cell.fill.fgColor.rgb if cell.fill.fill_type else None
            assert fill in (None, "00D9E1F2"), (cell.coordinate, fill)  # only the header tint
            if isinstance(cell.value, str):
                assert not re.search(r"(?i)yellow|editable|edit ", cell.value), cell.coordinate


@pytest.mark.libreoffice
def test_the_pdf_holds_every_field_and_no_internal_rate(full_pdf, full):
    text = pdf_text(full_pdf)
    flat = " ".join(text.split())
    scenario = load_scenario(full)
    for field in (
        "Snake River Photogrammetry LLC",
        "42 Orchard Road",
        "Nampa, ID 83651",
        "Idaho PLS licence 17-0042",
        "(208) 555-0199 · office@snakeriver.example",
        "SRP-2026-117",
        "01/12/2026",  # the date, day first
        "15/01/2027",  # valid until: 45 days later
        "National Ocean Survey (NOS)",
        "Ada County, Idaho (NOS, 1978)",
        "Includes a site visit before targeting.",
        "Targeting starts within 10 working days of acceptance.",
        "40 % on acceptance, the balance on delivery.",
        "Flight window: April to June.",
        "Night work.",
        "Hazardous-area access.",
        "Idaho sales tax (6.0 %)",
        "J. Okafor",
        "valid for 45 days",
    ):
        assert field in flat, field
    # the scope from the model: area, scale, photos, points and the accuracy class
    est = run_estimate(scenario)
    for fact in (
        "906.5 km²",
        f"1:{round(1 / est.outputs['S']):,}",
        f"about {round(est.outputs['NPPC'])} photographs",
        "346 new points",
        "17 existing control points",
        "1:32,258",
        "Monumentation: the new points are marked by targets only.",  # TSM = 0
    ):
        assert fact in flat, fact
    lines, tax, total = by_hand(scenario)
    for amount in [*lines, tax, total]:
        if amount:
            assert f"${amount:,.2f}" in flat, amount
    for word in INTERNAL:
        assert word not in flat, word
    assert "2026-12-15" not in flat and "12/15/2026" not in flat  # one date format only
    assert pages(full_pdf) == 1


@pytest.mark.libreoffice
def test_markups_reach_the_client_only_when_asked(tmp_path, full):
    require_libreoffice()
    path = tmp_path / "open.toml"
    path.write_text(full.read_text().replace("[bid]\n", "[bid]\nshow_markups = true\n"))
    out = tmp_path / "open.pdf"
    assert run("bid", path, "-o", out).exit_code == 0
    flat = " ".join(pdf_text(out).split())
    lines, _, total = by_hand(load_scenario(path), show_markups=True)
    for word, amount in zip(("Contingency", "Overhead", "Profit"), lines[-3:], strict=True):
        assert re.search(rf"{word} \${amount:,.2f}", flat), word
    assert f"${total:,.2f}" in flat
    assert "one standard deviation" in flat


@pytest.mark.libreoffice
def test_a_long_firm_text_takes_a_second_page_with_the_firm_on_it(tmp_path, full):
    require_libreoffice()
    path = tmp_path / "long.toml"
    long = " ".join(["Our field crews carry survey-grade GNSS receivers on every site."] * 8)
    items = ", ".join(f'"{long[:150]} ({k})"' for k in range(6))  # six long ones of each
    text = full.read_text().replace('scope = "', f'scope = "{long} ', 1)
    text = re.sub(r"^assumptions = .*$", f"assumptions = [{items}]", text, count=1, flags=re.M)
    path.write_text(
        re.sub(r"^exclusions = .*$", f"exclusions = [{items}]", text, count=1, flags=re.M)
    )
    out = tmp_path / "long.pdf"
    assert run("bid", path, "-o", out).exit_code == 0
    assert pages(out) == 2
    second = subprocess.run(
        ["pdftotext", "-f", "2", "-l", "2", out, "-"], capture_output=True, text=True, check=True
    ).stdout
    # the letterhead printed once (issue 43); the second page's footer names the bid and firm
    assert "Snake River Photogrammetry…" in second and "bid " in second


@pytest.mark.libreoffice
def test_a_rerun_with_nothing_changed_is_not_refused(tmp_path, full):
    require_libreoffice()
    out = tmp_path / "bid.pdf"
    assert run("bid", full, "-o", out).exit_code == 0
    before = out.read_bytes()
    again = run("bid", full, "-o", out)
    assert again.exit_code == 0, again.output
    assert "unchanged" in again.output and out.read_bytes() == before
    # a change the client would read is refused without --force
    changed = tmp_path / "changed.toml"
    changed.write_text(full.read_text().replace("valid_days = 45", "valid_days = 60"))
    refused = run("bid", changed, "-o", out)
    assert refused.exit_code == 2 and "--force" in refused.output
    assert out.read_bytes() == before


def test_same_pdf_ignores_only_the_time_stamps_and_the_id(tmp_path):
    body = b"%PDF-1.7\n1 0 obj<</Title(Bid SRP-2026-117)>>endobj\n"
    a, b, c = tmp_path / "a.pdf", tmp_path / "b.pdf", tmp_path / "c.pdf"
    a.write_bytes(body + b"/CreationDate(D:20261215002507Z')/ID [ <AB12> <AB12> ]\n%%EOF\n")
    b.write_bytes(body + b"/CreationDate(D:20261216104411Z')/ID [ <CD34> <CD34> ]\n%%EOF\n")
    c.write_bytes(body.replace(b"117", b"118") + b"/CreationDate(D:20261215002507Z')\n%%EOF\n")
    assert same_pdf(a, b)
    assert not same_pdf(a, c)
    (tmp_path / "d.pdf").write_bytes(b"not a pdf")
    assert not same_pdf(tmp_path / "d.pdf", tmp_path / "d.pdf")


@pytest.mark.libreoffice
def test_editing_the_bid_in_the_workbook_updates_the_client_sheet(tmp_path, built):
    require_libreoffice()
    path = tmp_path / "edited.xlsx"
    shutil.copyfile(built["ada"], path)
    wb = openpyxl.load_workbook(path)
    ws = wb[L.PRICING]
    ws[L.detail_cell("firm")] = "Boise Aerial Control Inc."
    ws[L.detail_cell("tax rate")] = 0.08
    ws[L.detail_cell("exclusion 2")] = "Winter access."
    ws[L.bid_meta_cell("date")] = datetime.date(2027, 3, 1)
    wb.save(path)
    (out,) = libreoffice_recalculate([path], tmp_path / "out")
    date, until = (L.CLIENT_HEAD_CELLS[k] for k in ("date", "valid until"))
    refs = [
        (L.BID, "A1"),
        (L.BID, f"A{L.CLIENT_ROWS['exclusions'] + 1}"),
        (L.BID, f"C{L.CLIENT_ROWS['subtotal']}"),
        L.BID_PAYABLE_REF,
    ]
    got = read_values(out, refs)
    assert got[refs[0]] == "Boise Aerial Control Inc."
    assert "• Winter access." in got[refs[1]]
    assert "Permits, traffic control" not in got[refs[1]]  # the slot the edit replaced
    subtotal = got[refs[2]]
    assert got[L.BID_PAYABLE_REF] == pytest.approx(subtotal + math.floor(subtotal * 8 + 0.5) / 100)
    dates = openpyxl.load_workbook(out, data_only=True)[L.BID]
    assert dates[date].value.date() == datetime.date(2027, 3, 1)
    assert dates[until].value.date() == datetime.date(2027, 3, 31)


def test_an_undated_bid_is_dated_the_day_it_is_printed(built):
    ws = openpyxl.load_workbook(built["ada"])[L.BID]
    formula = ws[L.CLIENT_HEAD_CELLS["date"]].value
    assert "TODAY()" in formula and L.bid_meta_ref("date") in formula


def test_the_blank_template_documents_every_key_with_its_default():
    import tomllib

    data = tomllib.loads(template_path("blank.toml").read_text())
    problems: list = []
    assert bid_terms(data["bid"], problems) == BidTerms() and problems == []
    assert firm(data["firm"], problems) == Firm() and problems == []
    # every key a scenario may give is in the template (the terms' fields, the contingency
    # as the file spells it)
    fields = {f for f in vars(BidTerms()) if not f.startswith("contingency_")} | {"contingency"}
    assert set(data["bid"]) == fields
    assert set(data["firm"]) == set(vars(Firm()))


def test_the_currency_is_applied_everywhere(tmp_path):
    path = tmp_path / "euro.toml"
    path.write_text(ada_with('[bid]\ncurrency = "€"\n'))
    scenario = load_scenario(path)
    wb = build_workbook(scenario, 20)
    formats = {
        (ws.title, cell.coordinate): cell.number_format
        for ws in wb.worksheets
        if ws.title in (L.COSTS, L.BID, L.PRICING, L.RISK, L.UNCERTAINTY, L.INPUTS_SHEET)
        for row in ws.iter_rows()
        for cell in row
        if "#,##0" in cell.number_format
    }
    money = [f for f in formats.values() if '"' in f]
    assert money and all('"€"' in f for f in money), {k: f for k, f in formats.items() if "$" in f}
    units = [wb[L.INPUTS_SHEET][f"D{L.input_row(i)}"].value for i in range(37)]
    assert "€/h" in units and not any("$" in u for u in units)
    assert (
        "€" in wb.cached[L.PRICING][f"A{L.WORDS_ROW}"]
        and "$" not in wb.cached[L.PRICING][f"A{L.WORDS_ROW}"]
    )
    report = run("estimate", path)
    assert "€127,754 ± €16,623" in report.output and "$" not in report.output
    savings = run("gps-savings", path).output
    assert "€" in savings and "$" not in savings
    out = tmp_path / "euro.csv"
    assert run("bid", path, "-o", out).exit_code == 0
    assert all(line.endswith(",€") for line in out.read_text().splitlines()[1:])


@pytest.mark.parametrize("show_markups", [False, True])
def test_the_clients_lines_add_up_to_the_bid_in_whole_units(ada, brown, show_markups):
    # the stated rule: each line rounded, the residue on the first; so the client's subtotal is
    # the Pricing sheet's BID TOTAL as it shows (whole units), for any project
    from dataclasses import replace

    from photocost.project.client_prices import client_bid
    from photocost.project.contingency import markups, terms_of

    for scenario in (ada, brown, replace(ada, bid=replace(ada.bid, overhead=0.1234567))):
        est = run_estimate(scenario, mc_samples=1_000)
        terms = replace(terms_of(est), show_markups=show_markups)
        priced = client_bid(est, terms)
        bid = est.total + sum(markups(est, terms))
        assert sum(amount for _, _, amount in priced.lines) == priced.subtotal
        assert priced.subtotal == math.floor(bid + 0.5)
        assert all(float(amount).is_integer() for _, _, amount in priced.lines)


def _schedule_and_tax(scenario) -> tuple[str, str, str]:
    wb = build_workbook(scenario, 25)
    saved, ws = wb.cached[L.BID], wb[L.BID]
    schedule = str(saved[f"A{L.CLIENT_ROWS['schedule'] + 1}"])
    tax_row = L.CLIENT_ROWS["tax"]
    return schedule, str(saved[f"A{tax_row}"]), ws[f"C{tax_row}"].number_format


def test_no_zero_tax_line_and_no_zero_days(ada):
    from dataclasses import replace

    schedule, tax_words, tax_format = _schedule_and_tax(ada)  # no tax: the line is empty
    assert tax_words == "" and tax_format.endswith(";")  # its zero amount shows nothing
    assert "3 days of picking up the targets" in schedule
    taxed = replace(ada, bid=replace(ada.bid, tax_rate=0.06, tax_name="Sales tax"))
    assert _schedule_and_tax(taxed)[1] == "Sales tax (6.0 %)"
    near = dict(ada.inputs)
    near["DGT"] = replace(ada.inputs["DGT"], value=1.0)  # the office beside the project
    near["NSJ"] = replace(ada.inputs["NSJ"], value=2.0)
    close = replace(ada, inputs=near)
    tpud = run_estimate(close).outputs["TPUD"]
    assert tpud < 0.5  # it would read "0 days of picking up the targets"
    schedule = _schedule_and_tax(close)[0]
    assert "picking up" not in schedule
    # the days in the grammar of their number (issue 43: "1 days")
    n, noun = re.search(
        r"about ([\d,]+) (days?) of targeting before the flight\.", schedule
    ).groups()
    assert noun == ("day" if n == "1" else "days"), schedule


@pytest.mark.parametrize(
    ("chosen", "shown"),
    [
        ("plain", "large enough to cover the cost of the work in"),
        ("none", ""),
        ("Our price is fixed: the risk of the weather is ours.", "Our price is fixed"),
    ],
)
def test_the_risk_statement_is_the_firms_choice(ada, chosen, shown, tmp_path):
    from dataclasses import replace

    from photocost.boundary.open_workbook import load_untrusted
    from photocost.workbook.read import scenario_from_workbook

    scenario = replace(ada, bid=replace(ada.bid, risk_statement=chosen))
    wb = build_workbook(scenario, 25)
    saved = wb.cached[L.BID][f"A{L.CLIENT_ROWS['risk']}"]
    assert (saved == "") if not shown else shown in saved
    assert not any(word in saved for word in INTERNAL)
    wb.save(tmp_path / "bid.xlsx")  # the choice is a detail on the Pricing sheet, read back
    back = scenario_from_workbook(load_untrusted(tmp_path / "bid.xlsx"), "bid.xlsx")
    assert back.bid.risk_statement == chosen


def test_the_clients_address_and_attention_line(ada, tmp_path):
    from dataclasses import replace

    from photocost.boundary.open_workbook import load_untrusted
    from photocost.workbook.read import scenario_from_workbook

    plain = build_workbook(ada, 25).cached[L.BID][L.CLIENT_TO_CELL]
    assert plain == "To: National Ocean Survey (NOS)"  # nothing more when neither is given
    project = replace(
        ada.project,
        attention="J. Smith, Chief Geodesist",
        client_address="1315 East-West Hwy\nSilver Spring, MD",
    )
    scenario = replace(ada, project=project)
    wb = build_workbook(scenario, 25)
    assert wb.cached[L.BID][L.CLIENT_TO_CELL] == (
        "To: National Ocean Survey (NOS)\nAttention: J. Smith, Chief Geodesist\n"
        "1315 East-West Hwy\nSilver Spring, MD"
    )
    wb.save(tmp_path / "bid.xlsx")  # kept on the Pricing sheet, read back
    back = scenario_from_workbook(load_untrusted(tmp_path / "bid.xlsx"), "bid.xlsx").project
    assert (back.attention, back.client_address) == (project.attention, project.client_address)


# ---- the client's text in US units ----------------------------------------------------------

#: Ada County's scope in US units, by hand: 906,500,000 m² / 4,046.8564224 m² an acre; H =
#: 75,000 · 1,610 · 0.000031 = 3,743.25 m / 0.3048 m a foot; SD = 1,610 m; EE = 0.04991 m /
#: 0.0254 m an inch
US_WORDS = (
    "Survey area of 224,001 acres.",
    "from a flying height of 12,281 ft:",
    "about 5,282 ft apart.",
    "(an expected error of 2.0 in).",
)
METRIC_WORDS = ("Survey area of 906.5 km².", "flying height of 3,743 m:", "about 1,610 m apart.")


def _us(ada):
    from dataclasses import replace

    return replace(ada, bid=replace(ada.bid, units="US"))


def test_units_are_read_and_refused():
    assert bid_terms({"units": "us"}, []).units == "US"
    problems = []
    bid_terms({"units": "imperial"}, problems)
    assert [str(p) for p in problems] == ['bid.units = \'imperial\': must be "metric" or "US"']


def test_the_scope_in_us_units(tmp_path, ada):
    path = tmp_path / "us.xlsx"
    build_workbook(_us(ada), 0).save(path)
    scope = read_values(path, [(L.BID, L.CLIENT_SCOPE_CELL)])[(L.BID, L.CLIENT_SCOPE_CELL)]
    assert all(words in scope for words in US_WORDS), scope
    assert " m " not in scope and "km" not in scope
    from photocost.workbook.read import scenario_from_workbook

    back = scenario_from_workbook(openpyxl.load_workbook(path), str(path))
    assert back.bid.units == "US"  # extract and build --from keep the choice


@pytest.mark.libreoffice
def test_the_units_switch_live_in_libreoffice(tmp_path, ada):
    require_libreoffice()
    path, metric = tmp_path / "us.xlsx", tmp_path / "metric.xlsx"
    build_workbook(_us(ada), 0).save(path)
    wb = openpyxl.load_workbook(path)
    wb[L.PRICING][L.detail_cell(L.UNITS_DETAIL)] = "metric"  # the estimator's choice, edited
    wb.save(metric)
    us_out, metric_out = libreoffice_recalculate([path, metric], tmp_path / "out")
    ref = (L.BID, L.CLIENT_SCOPE_CELL)
    us_scope, metric_scope = read_values(us_out, [ref])[ref], read_values(metric_out, [ref])[ref]
    assert all(words in us_scope for words in US_WORDS), us_scope
    assert all(words in metric_scope for words in METRIC_WORDS), metric_scope


# ---- the schedule of quantities (quantity × unit price) -------------------------------------


def _scheduled(scenario):
    from dataclasses import replace

    return replace(scenario, bid=replace(scenario.bid, unit_prices=True))


def test_unit_prices_multiply_out_and_add_up(ada):
    scenario = _scheduled(ada)
    est = run_estimate(scenario, mc_samples=1_000)
    priced = client_bid(est, scenario.bid)
    whole = client_bid(est, ada.bid)  # the same bid without the schedule
    assert priced.subtotal == whole.subtotal and priced.total == whole.total
    assert sum(amount for _, _, amount in priced.lines) == pytest.approx(priced.subtotal, abs=1e-9)
    # by hand: NPPC = 291.95 → 292 photos; NS = 17 + 346 = 363 stations and points
    photos, targeting, planning, monuments, measurement = priced.schedule
    assert (photos[:2], targeting[:2], measurement[:2]) == (
        (292, "photos"),
        (363, "stations"),
        (363, "points"),
    )
    assert planning is None and monuments is None  # a lump sum; no monumentation (TSM = 0)
    bid = whole.subtotal / est.total  # each task's price: its cost × bid ÷ direct cost
    costs = [sum(parts.values()) for parts in est.task_costs().values()]
    lines = [priced.lines[i] for i in (0, 1, 4)]
    for (q, _, unit), cost, (_, _, amount) in zip(
        (photos, targeting, measurement), (costs[0], costs[1], costs[4]), lines, strict=True
    ):
        assert abs(unit - cost * bid / q) <= 0.005 + 1e-6  # to the cent (bid: to the unit)
        assert amount == pytest.approx(round(q * unit, 2), abs=1e-9)
    # the residue of the cents on the lump sum, within a cent a unit of each quantity
    assert abs(priced.lines[2][2] - costs[2] * bid) <= 0.005 * (292 + 363 + 363) + 0.5


def test_the_csv_carries_the_schedule(tmp_path, ada):
    from photocost.bid.lines import bid_csv

    scenario = _scheduled(ada)
    est = run_estimate(scenario, mc_samples=1_000)
    rows = list(csv_rows(bid_csv(est, scenario.bid)))
    header, photos, planning = rows[0], rows[1], rows[3]
    assert header[4:7] == ["quantity", "unit", "unit_price"]
    assert photos[4:6] == ["292", "photos"] and planning[4:7] == ["", "", ""]
    assert float(photos[7]) == pytest.approx(292 * float(photos[6]), abs=0.005)


def csv_rows(text):
    import csv
    import io

    return csv.reader(io.StringIO(text))


@pytest.mark.libreoffice
def test_the_schedule_recomputed_by_libreoffice_after_an_edit(tmp_path, ada):
    require_libreoffice()
    from dataclasses import replace

    path, edited = tmp_path / "schedule.xlsx", tmp_path / "edited.xlsx"
    build_workbook(_scheduled(ada)).save(path)
    wb = openpyxl.load_workbook(path)
    wb[L.INPUTS_SHEET][f"{L.VALUE_COL}{L.input_row(3)}"] = 20  # NSI: 3 more stations
    wb.save(edited)
    outs = libreoffice_recalculate([path, edited], tmp_path / "out")
    first = L.CLIENT_FIRST_PRICE_ROW
    refs = [(L.BID, f"{c}{first + i}") for i in range(len(TASKS)) for c in "BC"]
    inputs = dict(ada.inputs)
    inputs["NSI"] = replace(inputs["NSI"], value=20.0)
    for out, scenario in zip(outs, (ada, replace(ada, inputs=inputs)), strict=True):
        scenario = _scheduled(scenario)
        priced = client_bid(run_estimate(scenario, mc_samples=1_000), scenario.bid)
        got = read_values(out, refs)
        for i, ((_, _, amount), each) in enumerate(zip(priced.lines, priced.schedule, strict=True)):
            assert got[(L.BID, f"C{first + i}")] == pytest.approx(amount, abs=1e-6)
            if each is not None:
                q, unit, price = each
                assert got[(L.BID, f"B{first + i}")] == f"{q:,.0f} {unit} at ${price:,.2f}"
    assert read_values(outs[1], refs)[(L.BID, f"B{first + 1}")].startswith("366 stations")
