"""Render the README's pictures of the workbook: the default workbook's sheets, printed by
LibreOffice as a user's printer would print them.

python scripts/render_sheets.py     # writes docs/{inputs,costs,uncertainty,risk}-sheet.png
                                    # (needs soffice and pdftoppm)
"""

from __future__ import annotations

import subprocess
import tempfile
from pathlib import Path

from photocost import default_scenario
from photocost.boundary.recalc import libreoffice_recalculate
from photocost.workbook import layout as L
from photocost.workbook.build import build_workbook

DOCS = Path(__file__).resolve().parents[1] / "docs"
#: sheet → the picture's name in docs/ (each sheet's first printed page)
PICTURES = {
    L.INPUTS_SHEET: "inputs-sheet",
    L.COSTS: "costs-sheet",
    L.UNCERTAINTY: "uncertainty-sheet",
    L.RISK: "risk-sheet",
}


def main() -> None:
    with tempfile.TemporaryDirectory() as tmp:
        sources = []
        for sheet, picture in PICTURES.items():
            wb = build_workbook(default_scenario())
            for ws in wb.worksheets:  # print this sheet alone
                if ws.title != sheet:
                    ws.sheet_state, ws.print_area = "hidden", None
            wb.active = wb.sheetnames.index(sheet)
            sources.append(Path(tmp) / f"{picture}.xlsx")
            wb.save(sources[-1])
        pdfs = libreoffice_recalculate(sources, Path(tmp) / "out", to="pdf")
        for pdf in pdfs:
            target = DOCS / pdf.stem
            subprocess.run(
                ["pdftoppm", "-png", "-r", "80", "-singlefile", "-f", "1", pdf, target], check=True
            )
            print(f"wrote {target}.png")


if __name__ == "__main__":
    main()
