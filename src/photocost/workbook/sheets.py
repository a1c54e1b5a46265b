"""The workbook's sheets: one record each, in the order of the tabs (issue 44).

Each record says what the sheet is called, which function writes it and when that runs, when
the sheet is in a workbook at all, whether a person sees it, and how it prints. ``build`` makes
the workbook from it, the tests read the sheets and their pages from it, and the README's
table of printed pages is generated from it. A new sheet is its module and one line here.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

from openpyxl.worksheet.worksheet import Worksheet

from . import layout as L
from .about_sheet import about_sheet
from .addin_sheet import addin_sheet
from .alternates_sheet import alternates_sheet
from .bid_sheet import bid_sheet
from .calibration_sheet import calibration_sheet
from .checks_sheet import checks_sheet
from .costs_sheet import costs_sheet
from .flight_sheet import flight_sheet
from .inputs_sheet import inputs_sheet
from .job import Job
from .model_sheet import model_sheet
from .pricing_sheet import pricing_sheet
from .risk_sheet import risk_sheet
from .savings_sheet import savings_sheet
from .scenario_text_sheet import scenario_text_sheet
from .trials_sheet import trials_sheet
from .uncertainty_sheet import uncertainty_sheet

__all__ = [
    "ALWAYS",
    "CALIBRATED",
    "SHEETS",
    "WITH_ALTERNATES",
    "WITH_TRIALS",
    "Sheet",
    "pages_table",
    "sheet",
]

#: when a sheet is in the workbook: always; only with Monte Carlo trials (``--trials 0`` leaves
#: the Risk and Trials sheets out); only in a scenario priced with a firm's factors
ALWAYS, WITH_TRIALS, CALIBRATED = "always", "with trials", "calibrated"
#: only with the paper's conventional control: the add-in's functions price the paper's 37 and
#: the block, not a control method by GPS (its sheet would set other numbers beside these)
PAPER_CONTROL = "with the paper's control"
#: only in a bid that offers alternates (``[bid] alternates``)
WITH_ALTERNATES = "with alternates"


@dataclass(frozen=True)
class Sheet:
    """One sheet of the workbook."""

    name: str
    #: writes the sheet into its worksheet, from what the build knows
    write: Callable[[Worksheet, Job], None]
    #: the writer's turn (the saved file lists the defined names in the order they are made)
    turn: int
    #: the most pages it prints on (US letter); 0: hidden, never printed
    pages: int
    #: what its printed pages hold, in the README's words
    printout: str = ""
    when: str = ALWAYS
    #: a person does not see it until they show it (and it never prints)
    hidden: bool = False

    def wanted(
        self, trials: int, calibrated: bool, by_gps: bool = False, alternates: bool = False
    ) -> bool:
        """Whether a workbook of ``trials`` trials (calibrated or not, its control by GPS or
        the paper's, offering alternates or not) has this sheet."""
        when = {
            ALWAYS: True,
            WITH_TRIALS: trials > 0,
            CALIBRATED: calibrated,
            PAPER_CONTROL: not by_gps,
            WITH_ALTERNATES: alternates,
        }
        return when[self.when]


# fmt: off
SHEETS: tuple[Sheet, ...] = (
    Sheet(L.INPUTS_SHEET, lambda ws, job: inputs_sheet(job.wb, ws, job.est), 0, 6,
          "4, landscape: two across (three with distributions), each with the symbol, name and "
          "meaning, two down"),
    Sheet(L.COSTS, lambda ws, job: costs_sheet(ws, job.est), 4, 1, "1"),
    Sheet(L.BID,
          lambda ws, job: bid_sheet(job.wb, ws, job.est, job.trials,
                                    job.sheet.priced_at(job.est)), 6, 2,
          "1 (2 when the firm's texts are long)"),
    Sheet(L.PRICING,
          lambda ws, job: pricing_sheet(job.wb, ws, job.est, job.trials,
                                        job.sheet.priced_at(job.est)), 5, 3,
          "2 (3 with every text at its limit)"),
    Sheet(L.RISK, lambda ws, job: risk_sheet(job.wb, ws, job.est, job.sheet.chosen), 7, 2,
          "2: the price's risk and its S-curve; the histogram and what moves the cost",
          WITH_TRIALS),
    Sheet(L.CALIBRATION, lambda ws, job: calibration_sheet(job.wb, ws, job.est), 9, 3,
          "3 at most, landscape: the factors and their routine; the record they rest on",
          CALIBRATED),
    Sheet(L.MODEL, lambda ws, job: model_sheet(job.wb, ws, job.est), 1, 1, "1"),
    Sheet(L.UNCERTAINTY,
          lambda ws, job: uncertainty_sheet(job.wb, ws, job.est, job.tornado), 2, 3,
          "3, landscape: the table through its ranks (each input's label is on the charts), "
          "then the charts"),
    Sheet(L.CHECKS, lambda ws, job: checks_sheet(job.wb, ws, job.est), 3, 1, "1 (landscape)"),
    Sheet(L.TRIALS, lambda ws, job: trials_sheet(job.wb, ws, job.est), 8, 1,
          "1: a note; the trials are read on screen", WITH_TRIALS),
    Sheet(L.FLIGHT, lambda ws, job: flight_sheet(job.wb, ws, job.est, job.sheet), 10, 1, "1"),
    Sheet(L.SAVINGS, lambda ws, job: savings_sheet(ws, job.est, job.sheet), 11, 1, "1"),
    Sheet(L.ADDIN, lambda ws, job: addin_sheet(ws, job.est), 12, 1, "1", PAPER_CONTROL),
    Sheet(L.ABOUT, lambda ws, job: about_sheet(ws, job.est.scenario), 13, 1, "1"),
    Sheet(L.SCENARIO_TEXT, lambda ws, job: scenario_text_sheet(ws, job.est.scenario.text), 14,
          0, hidden=True),
    Sheet(L.ALTERNATES,
          lambda ws, job: alternates_sheet(ws, job.est, job.sheet.priced_at(job.est)), 15, 0,
          when=WITH_ALTERNATES, hidden=True),
)
# fmt: on


def sheet(name: str) -> Sheet:
    """The record of the sheet called ``name``."""
    return next(s for s in SHEETS if s.name == name)


def pages_table() -> str:
    """The README's table of the printed pages (Markdown), in tab order."""
    rows = ["| sheet | pages (US letter) |", "|---|---|"]
    notes = {
        WITH_TRIALS: " (with trials)",
        CALIBRATED: " (with a firm's factors only)",
        PAPER_CONTROL: " (with the paper's control only)",
        WITH_ALTERNATES: " (with alternates only)",
    }
    for s in SHEETS:
        if not s.hidden:
            rows.append(f"| {s.name}{notes.get(s.when, '')} | {s.printout} |")
    return "\n".join(rows)
