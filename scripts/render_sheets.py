"""Render the README's pictures of the workbook: the default workbook's sheets, printed by
LibreOffice as a user's printer would print them.

python scripts/render_sheets.py     # writes docs/{inputs,costs,uncertainty,risk}-sheet.png,
                                    # and docs/risk-trials-sheet.png: the Risk sheet's second
                                    # page for templates/ada_county_risk.toml, and
                                    # docs/calibration{,-record}-sheet.png: the Calibration
                                    # sheet's pages for templates/ada_county_calibrated.toml
                                    # (needs soffice and pdftoppm)
"""

from __future__ import annotations

import subprocess
import tempfile
from pathlib import Path

from photocost.boundary.recalc import libreoffice_recalculate
from photocost.project.scenario import load_scenario, template_path
from photocost.workbook import layout as L
from photocost.workbook.build import build_workbook

DOCS = Path(__file__).resolve().parents[1] / "docs"
#: picture's name in docs/ → the template, the sheet and the printed page it shows
PICTURES = {
    "inputs-sheet": ("ada_county_1978.toml", L.INPUTS_SHEET, 1),
    "costs-sheet": ("ada_county_1978.toml", L.COSTS, 1),
    "uncertainty-sheet": ("ada_county_1978.toml", L.UNCERTAINTY, 1),
    "risk-sheet": ("ada_county_1978.toml", L.RISK, 1),
    "risk-trials-sheet": ("ada_county_risk.toml", L.RISK, 2),
    "calibration-sheet": ("ada_county_calibrated.toml", L.CALIBRATION, 1),
    "calibration-record-sheet": ("ada_county_calibrated.toml", L.CALIBRATION, 2),
}


def main() -> None:
    with tempfile.TemporaryDirectory() as tmp:
        sources = []
        for picture, (template, sheet, _) in PICTURES.items():
            wb = build_workbook(load_scenario(template_path(template)))
            for ws in wb.worksheets:  # print this sheet alone
                if ws.title != sheet:
                    ws.sheet_state, ws.print_area = "hidden", None
            wb.active = wb.sheetnames.index(sheet)
            sources.append(Path(tmp) / f"{picture}.xlsx")
            wb.save(sources[-1])
        pdfs = libreoffice_recalculate(sources, Path(tmp) / "out", to="pdf")
        for pdf in pdfs:
            target, page = DOCS / pdf.stem, str(PICTURES[pdf.stem][2])
            subprocess.run(
                ["pdftoppm", "-png", "-r", "80", "-singlefile", "-f", page, pdf, target],
                check=True,
            )
            print(f"wrote {target}.png")


if __name__ == "__main__":
    main()
