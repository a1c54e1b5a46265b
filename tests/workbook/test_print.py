"""Every sheet prints legibly: LibreOffice prints the calibration workbooks to PDF, and the text
of each page (pdftotext) shows how many pages each sheet takes, that no header is cut and that
the numbers a person reads are formatted.
"""

from __future__ import annotations

import re
import shutil
import subprocess
from collections import Counter

import pytest

from photocost.boundary.recalc import libreoffice_recalculate
from photocost.project.estimate import run_estimate
from photocost.project.numbers import money
from photocost.project.scenario import load_scenario, template_path
from photocost.workbook import layout as L
from photocost.workbook.cached_values import fixed
from photocost.workbook.sheets import SHEETS
from photocost.workbook.sheets import sheet as sheet_record
from photocost.workbook.style import FOOTER_NAME, cut_name

from ..harness import require_libreoffice
from ..long_texts import US_JOB, longest, scenario_with
from ..pdf_words import overprinted, pdf_words
from ..print_geometry import BOX_PER_POINT, SMALLEST_TYPE

#: one worker prints both workbooks, once
pytestmark = [pytest.mark.libreoffice, pytest.mark.xdist_group("print")]

#: a page's footer: the project and the sheet's name (the client's Bid: the project alone), then
#: "Page n of N"
FOOTER = re.compile(r"^\s*(\S.*?)\s+Page \d+ of \d+", re.M)


#: the workbooks printed: the two calibration projects, one with every distribution and
#: groups (its Inputs sheet prints the distribution columns, its Risk sheet what moves the cost),
#: one priced with a firm's factors (its Calibration sheet), a US corridor job, and that job with
#: every text at its limit (issue 43)
PRINTED = ["ada", "brown", "skewed", "calibrated", "corridor", "long"]


@pytest.fixture(scope="module")
def jobs(tmp_path_factory, ada, brown, skewed) -> dict:
    """Each printed workbook's scenario: name → it."""
    folder = tmp_path_factory.mktemp("long-texts")
    return {
        "ada": ada,
        "brown": brown,
        "skewed": skewed,
        # the shipped example: its Calibration sheet prints the factors, then their record
        "calibrated": load_scenario(template_path("ada_county_calibrated.toml")),
        "corridor": load_scenario(US_JOB),
        "long": load_scenario(scenario_with(folder / "long.toml", longest())),
    }


@pytest.fixture(scope="module")
def sources(tmp_path_factory, built, jobs):
    """Each printed workbook: name → its file."""
    from photocost.workbook.build import write_workbook

    folder = tmp_path_factory.mktemp("more-print")
    more = {name: jobs[name] for name in PRINTED if name not in built}
    return {
        **built,
        **{name: write_workbook(job, folder / f"{name}.xlsx") for name, job in more.items()},
    }


def sheets_of(name: str) -> set[str]:
    """The sheets the printed workbook ``name`` has: a Calibration sheet only when priced with
    a firm's factors."""
    shown = {s.name for s in SHEETS if not s.hidden}  # a hidden sheet does not print
    return shown - (set() if name == "calibrated" else {L.CALIBRATION})


@pytest.fixture(scope="module")
def pdfs(tmp_path_factory, sources):
    """Each workbook of :data:`PRINTED` printed by LibreOffice: name → its PDF."""
    require_libreoffice()
    if shutil.which("pdftotext") is None:
        pytest.fail("pdftotext is missing: install poppler-utils")
    out = tmp_path_factory.mktemp("print")
    names = [*PRINTED, "type"]
    files = [sources[name] for name in PRINTED] + [_type_sample(out / "type.xlsx")]
    printed = libreoffice_recalculate(files, out / "pdf", to="pdf")
    return dict(zip(names, printed, strict=True))


def _type_sample(path):
    """A workbook of one line of 11 pt text printed at 100 %: the measure of a word's box."""
    import openpyxl

    wb = openpyxl.Workbook()
    wb.active["A1"] = "Measured type"
    wb.save(path)
    return path


@pytest.fixture(scope="module")
def printed(pdfs):
    """Each calibration workbook printed: name → the text of each page, in order."""
    pages = {}
    for name, pdf in pdfs.items():
        text = subprocess.run(
            ["pdftotext", "-layout", pdf, "-"], capture_output=True, text=True, check=True
        ).stdout
        pages[name] = text.split("\f")[:-1]
    return pages


#: a number printed straight into a word ("30108.1m", "6project"): a value run into its unit or
#: its label; the error routine's step column (scientific) is the one place E-notation prints
GLUED = re.compile(r"^[-−$]?\d[\d,.]*(?!(st|nd|rd|th)\b)[A-DF-Za-z≥≤]")
SCIENTIFIC = re.compile(r"^-?\d\.\d+E[-+]\d+$")


def sheet_of(page: str, project: str = "") -> str:
    match = FOOTER.search(page)
    assert match, f"a page without the footer: {page[:200]!r}"
    found = match.group(1)  # "project · sheet"; the client's Bid: the project alone (a long
    # name cut as the footer cuts it)
    bid = project and found in (project, cut_name(project, FOOTER_NAME))
    return L.BID if bid else found.rsplit(" · ", 1)[-1]


@pytest.mark.parametrize("name", PRINTED)
def test_each_sheet_prints_on_its_documented_pages(printed, name, jobs):
    project = jobs[name].project.name
    counts = Counter(sheet_of(page, project) for page in printed[name])
    assert set(counts) == sheets_of(name)
    assert {s: n for s, n in counts.items() if n > sheet_record(s).pages} == {}
    assert sum(counts.values()) <= sum(s.pages for s in SHEETS)


def _text(printed, name: str, sheet: str) -> str:
    """A sheet's printed text, whitespace collapsed (a wrapped header reads as one line)."""
    pages = [p for p in printed[name] if sheet_of(p) == sheet]
    return re.sub(r"\s+", " ", " ".join(pages))


def test_no_header_is_cut(printed):
    # each header, wrapped over two lines where it is long, prints whole; pdftotext's layout
    # puts a wrapped header's lines one above the other, so each word must print
    inputs = _text(printed, "ada", L.INPUTS_SHEET)
    for label in L.INPUT_COLUMNS:
        assert all(word in inputs for word in label.split()), label
    # the Uncertainty table prints through its ranks: each input's label is the charts'
    printed_unc = L.UNC_COLUMNS[: L.UNC_COLUMNS.index("rank") + 1]
    for sheet, labels in ((L.UNCERTAINTY, printed_unc), (L.MODEL, L.MODEL_COLUMNS.labels)):
        text = _text(printed, "ada", sheet)
        assert all(word in text for label in labels for word in label.split()), sheet


def test_numbers_print_formatted(printed, ada):
    est = run_estimate(ada, mc_samples=1000)
    inputs = _text(printed, "ada", L.INPUTS_SHEET)
    assert f"{ada.values()['A']:,.0f}" in inputs  # 906,500,000 m², with separators
    assert money(est.total) in _text(printed, "ada", L.COSTS)
    model = _text(printed, "ada", L.MODEL)
    # rounded as a spreadsheet rounds (half away from zero: H = 3,743.25 m prints 3,743.3)
    assert fixed(est.outputs["NPPC"], 2) in model  # photos, to 2 decimals
    assert fixed(est.outputs["H"], 1) in model  # metres, to 1 decimal
    assert money(est.sigma) in _text(printed, "ada", L.UNCERTAINTY)
    assert money(est.monte_carlo.percentile(80)) in _text(printed, "ada", L.RISK)
    checks = _text(printed, "ada", L.CHECKS)
    assert " no " in checks and "broken" in checks  # the warning flags in words
    for name in ("ada", "brown"):
        text = " ".join(printed[name])
        # no raw 15-digit number anywhere (7 or more significant decimals)
        assert re.findall(r"\d\.0*[1-9]\d{6,}", text) == []
        assert "###" not in text  # no number too wide for its column


def test_trials_printout_says_where_the_summary_is(printed):
    assert "the Risk sheet summarises them" in _text(printed, "ada", L.TRIALS)


@pytest.fixture(scope="module")
def boxes(pdfs):
    """Each workbook's pages as words with their boxes."""
    return {name: pdf_words(pdf) for name, pdf in pdfs.items()}


def test_the_overprint_check_sees_text_over_text():
    # two words in one place, and a number run into its unit: each is found
    page = [(10.0, 10.0, 40.0, 20.0, "1,610"), (35.0, 11.0, 60.0, 21.0, "spacing")]
    assert overprinted(page) == [("1,610", "spacing")]
    assert overprinted([(10.0, 10.0, 40.0, 20.0, "a"), (10.0, 19.0, 40.0, 29.0, "b")]) == []
    assert GLUED.match("30108.1m") and GLUED.match("6project") and not GLUED.match("$1,610")
    assert SCIENTIFIC.match("1.000E-05") and not GLUED.match("1.000E-05")


@pytest.mark.parametrize("name", PRINTED)
def test_no_text_prints_over_other_text(boxes, printed, name, jobs):
    project = jobs[name].project.name
    problems = {}
    for page, (words, text) in enumerate(zip(boxes[name], printed[name], strict=True), 1):
        sheet = sheet_of(text, project)
        glued = [w[4] for w in words if GLUED.match(w[4])]
        routine = sheet in (L.UNCERTAINTY, L.CALIBRATION)  # the error routine's steps
        scientific = [w[4] for w in words if SCIENTIFIC.match(w[4]) and not routine]
        if overprinted(words) or glued or scientific:
            problems[f"{sheet} (page {page})"] = (overprinted(words)[:5], glued[:5], scientific[:5])
    assert problems == {}


def test_a_words_box_is_measured_on_known_type(boxes):
    heights = [y1 - y0 for _, y0, _, y1, _ in boxes["type"][0]]
    assert heights and all(abs(h / 11 - BOX_PER_POINT) < 0.02 for h in heights), heights


@pytest.mark.parametrize("name", PRINTED)
def test_every_page_prints_readable_type(boxes, printed, name, jobs):
    # issue 43: the median word of every page at least 7 pt on paper (the Inputs sheet of a job
    # with distributions printed at 4.5 pt when fitted to one page wide)
    project = jobs[name].project.name
    small = {}
    for page, (words, text) in enumerate(zip(boxes[name], printed[name], strict=True), 1):
        heights = sorted(y1 - y0 for _, y0, _, y1, _ in words)
        median = heights[len(heights) // 2] / BOX_PER_POINT  # the type's size on paper
        if median < SMALLEST_TYPE:
            small[f"{sheet_of(text, project)} (page {page})"] = round(median, 1)
    assert small == {}


def test_every_text_at_its_limit_prints_whole_on_the_pricing_sheet(printed):
    # issue 43: the firm's, client's and bid's texts at their longest, each wrapped in its
    # cell on the Pricing sheet (the firm's own page of them), none cut at its cell's edge
    pages = [p for p in printed["long"] if sheet_of(p) == L.PRICING]
    assert len(pages) >= 2
    words = {w for page in pages for w in page.split()}
    joined = "".join(w for page in pages for w in page.split())  # a word broken over lines
    cut = []
    for field, value in longest().items():
        for item in value if isinstance(value, list) else [value]:
            last = str(item).split()[-1]
            if last not in words and last not in joined:
                cut.append(field)
    assert cut == []


def cut_off(path, pages: list[str], project: str, sheets: set[str]) -> dict:
    """The titles and subtitles of the ``sheets`` of the workbook at ``path`` that its printed
    ``pages`` do not hold whole (whitespace aside): a clipped cell loses its end on paper."""
    from photocost.boundary.recalc import read_values

    wanted = [(sheet, cell) for sheet in sheets for cell in (L.TITLE_CELL, L.SUBTITLE_CELL)]
    texts = read_values(path, wanted)
    printed_text: dict[str, str] = {}
    for page in pages:
        printed_text.setdefault(sheet_of(page, project), "".join(page.split()))
    return {  # each line whole (a text's lines may print beside another cell's)
        ref: text
        for ref, text in texts.items()
        if isinstance(text, str)
        and any(
            line.split() and "".join(line.split()) not in printed_text[ref[0]]
            for line in text.splitlines()
        )
    }


@pytest.mark.parametrize("name", PRINTED)
def test_no_subtitle_or_title_is_cut_off(sources, printed, name, jobs):
    project = jobs[name].project.name
    assert cut_off(sources[name], printed[name], project, sheets_of(name)) == {}


def test_the_cut_off_check_sees_a_clipped_subtitle(tmp_path, built, ada):
    # the Trials subtitle as it was: one unwrapped line, wider than the page
    import openpyxl

    path = tmp_path / "clipped.xlsx"
    wb = openpyxl.load_workbook(built["ada"])
    ws = wb[L.TRIALS]
    ws.unmerge_cells(f"{L.SUBTITLE_CELL}:{L.TRIALS_PRINTED_COL}{L.SUBTITLE_CELL[1:]}")
    ws[L.SUBTITLE_CELL].alignment = openpyxl.styles.Alignment(wrap_text=False)
    wb.save(path)
    (pdf,) = libreoffice_recalculate([path], tmp_path / "out", to="pdf")
    text = subprocess.run(
        ["pdftotext", "-layout", pdf, "-"], capture_output=True, text=True, check=True
    ).stdout
    assert list(cut_off(path, text.split("\f")[:-1], ada.project.name, sheets_of("ada"))) == [
        (L.TRIALS, L.SUBTITLE_CELL)
    ]
