"""Benchmark (not a test): verifying workbooks, against LibreOffice's own recalculation.

    python benchmarks/verify.py

Measures in one run: verifying the default workbook with ``formulas``; verifying a folder of 20
copies; and LibreOffice's headless recalculation of the same 20 files in one call. The README
records the figures for this machine.
"""

from __future__ import annotations

import shutil
import tempfile
import time
from pathlib import Path

from photocost import default_scenario
from photocost.io.recalc import find_soffice, libreoffice_recalculate
from photocost.verify.verifier import Verifier, verify_workbook
from photocost.workbook import write_workbook


def main() -> None:
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp) / "jobs"
        folder.mkdir()
        one = write_workbook(default_scenario(), folder / "job00.xlsx")
        for k in range(1, 20):
            shutil.copyfile(one, folder / f"job{k:02d}.xlsx")
        start = time.perf_counter()
        assert verify_workbook(one).status == 0
        single = time.perf_counter() - start
        start = time.perf_counter()
        verifier = Verifier()  # as `photocost verify FOLDER` does
        reports = [verifier.verify(p) for p in sorted(folder.iterdir())]
        many = time.perf_counter() - start
        assert all(r.status == 0 for r in reports)
        print(f"verify the default workbook (formulas):   {single:6.2f} s")
        print(f"verify a folder of 20 (formulas):         {many:6.2f} s ({many / 20:.2f} s each)")
        if find_soffice():
            start = time.perf_counter()
            libreoffice_recalculate(sorted(folder.iterdir()), Path(tmp) / "lo")
            lo = time.perf_counter() - start
            print(f"LibreOffice recalculates the same 20:     {lo:6.2f} s ({lo / 20:.2f} s each)")
            print(f"ratio verify / LibreOffice recalculation: {many / lo:6.2f}")


if __name__ == "__main__":
    main()
