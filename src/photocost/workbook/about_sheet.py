"""The About sheet: the scenario's metadata, the generator, how the paper was read, how to use
the workbook."""

from __future__ import annotations

from openpyxl.styles import Alignment
from openpyxl.worksheet.worksheet import Worksheet

from ..core.limits import NO_EFFECT_NOTE
from ..project.scenario import Scenario
from . import layout as L
from .cached_values import record
from .stamp import GENERATOR
from .style import fit_rows, printed, protect, text, title, widths

__all__ = ["ADDIN_NOTE", "SPEC_READING", "about_sheet"]

_C = L.ABOUT_COLUMNS


SPEC_READING = (
    "How the paper was read (the transcription of Crossfield 1985, §4): equation [10]'s locate "
    "term is taken literally, TLM·S/(1000·SD), so TLM has no effect on cost; TSM = 0 means no "
    "monumentation, so MD and every monumentation cost are zero and N is undefined (blank); "
    "[24] uses Table 1's form MD·(2·DGT + (N − 1)·SD/1000); in [28] (PFAF + 1) multiplies the "
    "whole measurement time, at 8 hours a day; fractions are decimals; DAC is in metres. The "
    "error routine steps each input by delta·value (delta on the Uncertainty sheet), or by "
    "delta itself when the value is zero."
)


ADDIN_NOTE = (
    "The photocost add-in (addin/ folder, xlwings) offers the same error routine, Monte Carlo "
    "and the warnings as worksheet functions; see the README. Without it this workbook is "
    "complete: every result here, the uncertainty included, is plain formulas."
)


def about_sheet(ws: Worksheet, scenario: Scenario) -> None:
    """Scenario metadata, the generator, how the paper was read, how to use it."""
    title(ws, "About this workbook")
    project = scenario.project
    shown = {  # what the Bid sheet's metadata cells hold
        "project": project.name,
        "client": project.client or "",
        "cost year": project.cost_year,
        "notes": project.notes or "",
    }
    meta = [  # the project's metadata is kept (and edited) on the Bid sheet
        (label, f'=IF({L.bid_meta_ref(label)}="","",{L.bid_meta_ref(label)})') for label in shown
    ] + [
        ("scenario file", scenario.origin.rsplit("/", 1)[-1] if scenario.origin else None),
        ("generator", GENERATOR),
        (
            "model",
            "J. K. Crossfield, A High Precision Photogrammetry Geodetic Positioning Cost "
            "Model, PE&RS 51(12):1953-1962, 1985",
        ),
    ]
    for k, (label, value) in enumerate(meta):
        row = L.ABOUT_FIRST_ROW + k
        ws[_C.item(row)] = label
        ws[_C.says(row)] = value
        ws[_C.says(row)].alignment = Alignment(horizontal="left")  # a year reads as a text does
        if label in shown:
            record(ws, _C.says(row), shown[label])
        if label == "scenario file":
            text(ws[_C.says(row)], value)  # a file name, never a formula
            assert _C.says(row) == L.ABOUT_ORIGIN_CELL
        if label == "generator":
            assert _C.says(row) == L.ABOUT_GENERATOR_CELL
    row = L.ABOUT_FIRST_ROW + len(meta) + 1
    texts = [
        (
            "how to use",
            "Edit the yellow cells of the Inputs sheet (value and sigma of each input): "
            "Costs, Bid, Model, Uncertainty and Checks recalculate. The project's metadata and "
            "the bid's markups and details are the yellow cells of the Pricing sheet (the Bid "
            "sheet, what the client reads, shows them); the relative step delta "
            "of the error routine is the yellow cell on Uncertainty; the Risk sheet's seed "
            "chooses another set of Monte Carlo trials (the Trials sheet).",
        ),
        (
            "scenario text",
            "The scenario file this workbook was built from, comments and all, is kept on the "
            "hidden Scenario sheet (Format ▸ Sheet ▸ Show): photocost extract writes the "
            "workbook's current values back into it. Nothing in the workbook reads it.",
        ),
        ("reading", SPEC_READING),
        ("TLM", NO_EFFECT_NOTE),
        ("add-in", ADDIN_NOTE),
        (
            "names",
            "Each input's value and sigma cell has a defined name: the paper's symbol "
            "(sigma_SYMBOL for the sigma), except R, which Excel forbids as a name: it "
            "is RV. The output N is N_MD (N is a worksheet function).",
        ),
    ]
    for k, (label, words) in enumerate(texts):
        ws[_C.item(row + k)] = label
        ws[_C.says(row + k)] = words
    widths(ws, _C)
    fit_rows(ws, (_C.says,), L.ABOUT_FIRST_ROW, row + len(texts) - 1)
    printed(ws, _C.says(row + len(texts) - 1))
    protect(ws)
