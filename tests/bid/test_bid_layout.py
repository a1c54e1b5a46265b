"""Printouts that hold any firm's texts (issue 43, items 1 and 2): the bid's rows are as tall as
their texts measure, a bid of ordinary texts is one readable page, and one of every text at its
limit (project/text_limits.py) two pages, broken between sections, without the letterhead again.

What the bid looks like is read from LibreOffice's own PDF with ``pdftotext -bbox``: every
word's box on its page, so a word printed over another is seen as the reader sees it.
"""

from __future__ import annotations

import math
import shutil
from pathlib import Path

import pytest

from photocost.core.errors import InputError
from photocost.project.scenario import parse_scenario
from photocost.workbook.font_widths import UNITS_PER_EM, WIDTHS
from photocost.workbook.text_fit import lines_in

from ..conftest import ROOT, run
from ..harness import require_libreoffice
from ..long_texts import US_JOB, longest, ordinary, scenario_with
from ..pdf_words import overprinted, pdf_words
from ..print_geometry import BOX_PER_POINT, SMALLEST_TYPE

#: the issue's firm: a 68-character registration, a three-line address, three assumptions
ISSUE_TEXTS = {
    "registration": "Idaho PLS Corp. Reg. C-1182 · ASPRS Certified Photogrammetrist #1456",
    "assumptions": [
        "Right of entry is granted by the client.",
        "The client provides the design control already set on the corridor, with its "
        "coordinates and descriptions.",
        "Flights are made in leaf-off conditions between March and May.",
    ],
}
#: the parts of the bid a page may begin with, as their headings print
HEADINGS = ("Assumptions", "Exclusions", "Schedule", "Terms", "Acceptance")


def test_the_width_table_is_the_fonts():
    from matplotlib import get_data_path
    from matplotlib.ft2font import FT2Font, LoadFlags

    fonts = [
        FT2Font(str(Path(get_data_path()) / "fonts" / "ttf" / name))
        for name in ("DejaVuSans.ttf", "DejaVuSans-Bold.ttf")
    ]
    assert fonts[0].units_per_EM == UNITS_PER_EM
    for ch, widths in WIDTHS.items():
        measured = tuple(f.load_char(ord(ch), flags=LoadFlags.NO_SCALE).horiAdvance for f in fonts)
        assert widths == measured, ch


def test_lines_are_counted_by_hand():
    digit = WIDTHS["0"][0] * 1.04  # a digit's advance, and the measure's margin
    room = (20 - 0.5) * WIDTHS["0"][0]  # a cell 20 digits wide, less its padding
    per_line = math.floor(room / digit)  # 18 digits
    assert per_line == 18
    assert lines_in("0" * per_line, 20) == 1
    assert lines_in("0" * (per_line + 1), 20) == 2  # one word broken where it must be
    assert lines_in("00000 00000 00000", 20) == 1  # 17 digits and spaces: one line
    assert lines_in("00000 00000 00000 00000", 20) == 2
    assert lines_in("a\nb\nc", 20) == 3  # each line break a line


def test_a_text_over_its_limit_is_refused_in_one_line(tmp_path):
    text = US_JOB.read_text(encoding="utf-8")
    over = text.replace('name = "Snake River Geomatics, LLC"', f'name = "{"x" * 71}"')
    with pytest.raises(InputError) as refused:
        parse_scenario(over)
    assert "firm.name" in str(
        refused.value
    ) and "71 characters on 1 line: at most 70 characters" in str(refused.value)
    items = text.replace('assumptions = ["Right', f'assumptions = ["{"y" * 161}", "Right')
    with pytest.raises(InputError) as refused:
        parse_scenario(items)
    assert "161 characters: at most 160 an item" in str(refused.value)


@pytest.mark.libreoffice
def test_bids_lay_out_cleanly_on_one_page_or_two(tmp_path):
    require_libreoffice()
    assert shutil.which("pdftotext"), "poppler's pdftotext reads the bid"
    jobs = {
        "default": ROOT / "templates" / "ada_county_2024.toml",
        "corridor": US_JOB,
        "issue": scenario_with(
            tmp_path / "issue.toml",
            {
                "firm.registration": ISSUE_TEXTS["registration"],
                "bid.assumptions": ISSUE_TEXTS["assumptions"],
            },
        ),
        "ordinary": scenario_with(tmp_path / "ordinary.toml", ordinary()),
        "longest": scenario_with(tmp_path / "longest.toml", longest()),
    }
    problems = []
    for name, scenario in jobs.items():
        pdf = tmp_path / f"{name}.pdf"
        result = run("bid", str(scenario), "-o", str(pdf))
        assert result.exit_code == 0, result.output
        pages = pdf_words(pdf)
        for k, words in enumerate(pages):
            problems += [
                f"{name} p{k + 1}: {a!r} over {b!r}" for a, b in overprinted(words, share=0.4)
            ]
            heights = sorted(y1 - y0 for _, y0, _, y1, _ in words)
            # 7 pt type on paper, measured as a word's box (print_geometry.BOX_PER_POINT)
            assert heights[len(heights) // 2] >= SMALLEST_TYPE * BOX_PER_POINT, (name, k)
        texts = [[w[4] for w in page] for page in pages]
        if name == "longest":
            assert len(pages) == 2, name
            printed = {w for page in texts for w in page}
            joined = "".join(w for page in texts for w in page)  # a word broken over lines
            for field, value in longest().items():  # no text cut at its cell's edge
                for item in value if isinstance(value, list) else [value]:
                    if field != "project.notes":  # the Pricing sheet's, not the bid's
                        last = item.split()[-1]
                        assert last in printed or (" " not in item and last in joined), field
            second = " ".join(texts[1])
            assert sum(h in texts[1] for h in HEADINGS) >= 2, second[:300]
            assert "BID" not in texts[1]  # the letterhead once; the footer names the bid
        else:
            assert len(pages) == 1, name
        for words in texts:  # a heading is never the last thing on its page
            last_lines = " ".join(words[-12:])
            assert not any(last_lines.rstrip().endswith(h) for h in HEADINGS), name
    assert problems == []
