"""Benchmark (not a test): verifying workbooks, side by side with LibreOffice's own recalculation.

    python benchmarks/verify.py [N]

Measures in one run, on copies of the default workbook: verifying one file with the default
engine (auto) against LibreOffice's headless recalculation of that file; a folder of N (50)
files, per file, against LibreOffice's recalculation of the same N in one call; and the folder
with --engine libreoffice (one soffice process for all). docs/verify.md records the figures.
"""

from __future__ import annotations

import shutil
import sys
import tempfile
import time
from pathlib import Path

from photocost import default_scenario
from photocost.boundary.recalc import find_soffice, libreoffice_recalculate
from photocost.verify.verifier import Verifier
from photocost.workbook import write_workbook


def timed(work) -> float:  # type: ignore[no-untyped-def]
    start = time.perf_counter()
    work()
    return time.perf_counter() - start


def main(n: int = 50) -> None:
    if not find_soffice():
        raise SystemExit("LibreOffice is needed to compare with")
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp) / "jobs"
        folder.mkdir()
        one = write_workbook(default_scenario(), folder / "job00.xlsx")
        for k in range(1, n):
            shutil.copyfile(one, folder / f"job{k:02d}.xlsx")
        files = sorted(folder.iterdir())

        def verify_one() -> None:
            assert Verifier().verify(one).status == 0  # a fresh verifier: nothing reused

        single = timed(verify_one)
        lo_single = timed(lambda: libreoffice_recalculate([one], Path(tmp) / "lo1"))
        many = timed(lambda: [r.status for r in Verifier().verify_all(files)])
        lo_many = timed(lambda: libreoffice_recalculate(files, Path(tmp) / "lo"))
        with_lo = timed(lambda: Verifier("libreoffice").verify_all(files))
        rows = [
            ("verify one file (auto)", single, ""),
            ("LibreOffice recalculates that file", lo_single, ""),
            ("  ratio", single / lo_single, "ratio"),
            (f"verify a folder of {n} (auto)", many, f" ({many / n:.2f} s each)"),
            (f"LibreOffice recalculates the same {n}", lo_many, f" ({lo_many / n:.2f} s each)"),
            ("  ratio per file", many / lo_many, "ratio"),
            ("verify the folder, --engine libreoffice", with_lo, f" ({with_lo / n:.2f} s each)"),
        ]
        for label, value, tail in rows:
            unit = "" if tail == "ratio" else " s" + tail
            print(f"{label + ':':44}{value:7.2f}{unit}")


if __name__ == "__main__":
    main(int(sys.argv[1]) if len(sys.argv) > 1 else 50)
