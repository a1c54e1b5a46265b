"""Make the committed fixtures: the default workbook (10 trials) as LibreOffice and Gnumeric
save it, each after recalculating it.

python scripts/make_fixtures.py    # writes tests/fixtures/{libreoffice,gnumeric}-saved.xlsx
                                    # (needs soffice and ssconvert)

Like XlsxWriter's files saved by Excel, these are what another program really writes; the
tests verify them without that program. Run this again when the generator's formulas change
(the fixture tests then say so: a fixture made by an older generator has changed formulas).
"""

from __future__ import annotations

import shutil
import tempfile
from pathlib import Path

from photocost import default_scenario
from photocost.boundary.recalc import gnumeric_recalculate, libreoffice_recalculate
from photocost.workbook.build import build_workbook

FIXTURES = Path(__file__).resolve().parents[1] / "tests" / "fixtures"
#: few trials: the fixtures stay small, and verify builds the same count to compare with
TRIALS = 10


def main() -> None:
    with tempfile.TemporaryDirectory() as tmp:
        source = Path(tmp) / "photocost.xlsx"
        build_workbook(default_scenario(), TRIALS).save(source)
        (saved,) = libreoffice_recalculate([source], Path(tmp) / "lo")
        shutil.copyfile(saved, FIXTURES / "libreoffice-saved.xlsx")
        saved = gnumeric_recalculate(source, Path(tmp) / "gnumeric")
        shutil.copyfile(saved, FIXTURES / "gnumeric-saved.xlsx")
    for name in ("libreoffice-saved.xlsx", "gnumeric-saved.xlsx"):
        print(f"wrote tests/fixtures/{name}")


if __name__ == "__main__":
    main()
