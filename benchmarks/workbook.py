"""Benchmark (not a test): building the workbook and recomputing it with both engines.

    python benchmarks/workbook.py

Measures, in one run on the same file: the build, a recompute of sigma and TPCOST with the
``formulas`` package (load what they depend on, compile and calculate, as a one-off check
does), a re-evaluation of the compiled model (as the harness does per input vector), and
LibreOffice's headless recalculation (start, load with recalculation forced, save).
docs/internals.md records the figures for this machine.
"""

from __future__ import annotations

import statistics
import tempfile
import time
from pathlib import Path

from photocost import default_scenario
from photocost.boundary.recalc import FormulasEngine, find_soffice, libreoffice_recalculate
from photocost.workbook import layout as L
from photocost.workbook.build import write_workbook


def timed(fn, repeat: int = 3) -> float:
    """Median seconds of ``repeat`` calls."""
    times = []
    for _ in range(repeat):
        start = time.perf_counter()
        fn()
        times.append(time.perf_counter() - start)
    return statistics.median(times)


def main() -> None:
    scenario = default_scenario()
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "photocost.xlsx"
        build = timed(lambda: write_workbook(scenario, path, force=True))
        inputs = [(L.INPUTS_SHEET, f"{L.VALUE_COL}{L.input_row(i)}") for i in range(37)]
        outputs = [L.SIGMA_CELL, (L.MODEL, f"{L.MODEL_VALUE_COL}{L.output_row(31)}")]
        engine = None

        def full() -> None:
            nonlocal engine
            engine = FormulasEngine(path, inputs, outputs)
            engine.evaluate_as_saved()

        formulas_full = timed(full, repeat=2)
        values = list(scenario.values().values())
        formulas_eval = timed(lambda: engine.evaluate(values))
        print(f"build (openpyxl):                      {build:6.2f} s")
        print(f"formulas: load, compile, calculate:    {formulas_full:6.2f} s")
        print(f"formulas: re-evaluate compiled model:  {formulas_eval:6.2f} s")
        if find_soffice() is None:
            print("LibreOffice: not installed")
            return
        out = Path(tmp) / "out"
        lo = timed(lambda: libreoffice_recalculate([path], out), repeat=3)
        print(f"LibreOffice headless recalculation:    {lo:6.2f} s")
        print(f"ratio formulas full / LibreOffice:     {formulas_full / lo:6.2f}")
        print(f"ratio formulas re-evaluate / LibreOffice: {formulas_eval / lo:6.2f}")


if __name__ == "__main__":
    main()
