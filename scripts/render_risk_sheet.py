"""Render the README's picture of the Risk sheet: the default workbook, printed by LibreOffice.

python scripts/render_risk_sheet.py      # writes docs/risk-sheet.png (needs soffice, pdftoppm)
"""

from __future__ import annotations

import subprocess
import tempfile
from pathlib import Path

from photocost import default_scenario
from photocost.io.recalc import libreoffice_recalculate
from photocost.workbook import layout as L
from photocost.workbook.build import build_workbook

DOCS = Path(__file__).resolve().parents[1] / "docs"


def main() -> None:
    wb = build_workbook(default_scenario())
    for ws in wb.worksheets:  # print the Risk sheet alone
        if ws.title != L.RISK:
            ws.sheet_state, ws.print_area = "hidden", None
    wb.active = wb.sheetnames.index(L.RISK)
    with tempfile.TemporaryDirectory() as tmp:
        source = Path(tmp) / "risk-sheet.xlsx"
        wb.save(source)
        (pdf,) = libreoffice_recalculate([source], Path(tmp) / "out", to="pdf")
        target = DOCS / "risk-sheet"
        subprocess.run(["pdftoppm", "-png", "-r", "90", "-singlefile", pdf, target], check=True)
    print(f"wrote {target}.png")


if __name__ == "__main__":
    main()
