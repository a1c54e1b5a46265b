"""Benchmark (not a test): the commands as a user runs them, whole processes, side by side.

    python benchmarks/commands.py [REPEAT]

Each command is started as a new process (``photocost ...`` on the PATH, as installed) and
timed from start to exit, in REPEAT (9) rounds in which the commands take turns; the median
is reported; a folder of 20 copies is verified in one process, beside LibreOffice's one run over
the same files. In the same run, on the same file, LibreOffice recalculates the workbook as its
own whole process (headless, with a profile that forces recalculation on load, warmed once
as an installed LibreOffice is), so ``verify``'s ratio compares like with like. photocost's
modules are byte-compiled first, as ``pip install`` compiles them (a machine that sets
PYTHONDONTWRITEBYTECODE would otherwise compile every module in every process); one row times
``verify`` without that, every module compiled as it starts. The README and docs/verify.md
record the figures.
"""

from __future__ import annotations

import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from collections.abc import Callable
from pathlib import Path

from photocost.boundary.recalc import (
    find_soffice,
    recalculating_profile,
    recalculation_command,
)

#: the folder verified in one process, and in how many rounds (it takes half a minute a round)
FOLDER, FOLDER_REPEAT = 20, 3
#: rounds of the files at verify's limits (each takes seconds)
BOUNDS_REPEAT = 3


def at_the_limits(job: Path, out: Path) -> Path:
    """The worst file verify still reads: ``job`` tampered up to the limits of cells and
    formulas (its trial arrays cleared, so LibreOffice may recompute it), the added cells each
    a finding. A tampered file past the recompute limit skips LibreOffice and is faster."""
    import openpyxl

    from photocost.boundary.untrusted import MAX_CELLS, MAX_FORMULAS, inspect_untrusted

    wb = openpyxl.load_workbook(job)
    trials = wb["Trials"]
    for ref in list(trials.array_formulae):
        trials[ref.split(":")[0]].value = None
    wb.save(out)
    census = inspect_untrusted(out).census
    cells, formulas = MAX_CELLS - census.cells - 50, MAX_FORMULAS - census.formulas - 50
    model = wb["Model"]
    for n in range(cells):
        row, col = divmod(n, 100)
        value = f"=F{row % 40 + 1}*{n}+Inputs!E5" if n < formulas else n * 1.5
        model.cell(200 + row, 30 + col).value = value
    wb.save(out)
    return out


def medians(
    commands: dict[str, tuple[list[str], Callable[[], None] | None]], repeat: int
) -> dict[str, float]:
    """The median wall time of each command over ``repeat`` rounds; the commands take turns
    in each round, so a slower minute of the machine falls on all of them alike. The callable
    beside a command runs before it, untimed."""
    times: dict[str, list[float]] = {label: [] for label in commands}
    for _ in range(repeat):
        for label, (command, before) in commands.items():
            if before is not None:
                before()
            start = time.perf_counter()
            subprocess.run(command, check=False, capture_output=True)
            times[label].append(time.perf_counter() - start)
    return {label: statistics.median(t) for label, t in times.items()}


def _package() -> Path:
    import photocost

    return Path(photocost.__file__).parent


def compiled() -> None:
    """photocost's modules compiled, as ``pip install`` leaves them (an editable install writes
    them on its first run, unless PYTHONDONTWRITEBYTECODE says not to)."""
    subprocess.run([sys.executable, "-m", "compileall", "-q", str(_package())], check=True)


def uncompiled() -> None:
    """None of photocost's modules compiled (what PYTHONDONTWRITEBYTECODE leaves)."""
    for cache in _package().rglob("__pycache__"):
        shutil.rmtree(cache)


def main(repeat: int = 9) -> None:
    soffice = find_soffice()
    photocost = shutil.which("photocost")
    if soffice is None or photocost is None:
        raise SystemExit("needs photocost installed (pip install .) and LibreOffice to compare")
    compiled()
    with tempfile.TemporaryDirectory() as tmp:
        work = Path(tmp)
        job = work / "job.xlsx"
        subprocess.run([photocost, "build", "-o", str(job)], check=True, capture_output=True)
        profile = recalculating_profile(work / "profile")
        lo = recalculation_command(soffice, profile, work / "lo", [job])
        subprocess.run(lo, check=True, capture_output=True)  # the profile made once
        # LibreOffice's save of it, as a surveyor's round trip returns it: every trial's value
        # written out, so the file is some ten times larger and verify reads all of it
        saved = work / "saved-by-libreoffice.xlsx"
        shutil.copyfile(work / "lo" / job.name, saved)
        new = work / "new.xlsx"
        jobs = work / "jobs"
        jobs.mkdir()
        for k in range(FOLDER):
            shutil.copyfile(job, jobs / f"job{k:02d}.xlsx")
        many = recalculation_command(soffice, profile, work / "lo-many", sorted(jobs.iterdir()))
        folder_times = medians(
            {"verify": ([photocost, "verify", str(jobs)], None), "lo": (many, None)}, FOLDER_REPEAT
        )
        folder = (folder_times["verify"], folder_times["lo"])
        big = work / "trials.xlsx"
        subprocess.run(
            [photocost, "build", "-o", str(big), "--trials", "100000"],
            check=True,
            capture_output=True,
        )
        worst = at_the_limits(job, work / "worst.xlsx")
        bounds = medians(
            {
                "the clean 100,000-trial workbook": ([photocost, "verify", str(big)], None),
                "a tampered workbook at the limits (LibreOffice recomputes it)": (
                    [photocost, "verify", str(worst)],
                    None,
                ),
            },
            BOUNDS_REPEAT,
        )
        rows = medians(
            {
                "photocost estimate": ([photocost, "estimate"], compiled),
                "photocost build (a new file)": (
                    [photocost, "build", "-o", str(new)],
                    lambda: (new.unlink(missing_ok=True), compiled()),
                ),
                "photocost build (unchanged)": ([photocost, "build", "-o", str(job)], compiled),
                "photocost verify job.xlsx": ([photocost, "verify", str(job)], compiled),
                "photocost verify job.xlsx, photocost's modules not compiled": (
                    ["env", "PYTHONDONTWRITEBYTECODE=1", photocost, "verify", str(job)],
                    uncompiled,
                ),
                "photocost verify, job.xlsx saved by LibreOffice": (
                    [photocost, "verify", str(saved)],
                    compiled,
                ),
                "LibreOffice recalculates job.xlsx": (lo, None),
            },
            repeat,
        )
        compiled()
        sizes = (job.stat().st_size, saved.stat().st_size)
    one = rows["photocost verify job.xlsx"] / rows["LibreOffice recalculates job.xlsx"]
    print(f"whole processes, median of {repeat} (the default scenario, 1,000 trials)")
    print(f"job.xlsx {sizes[0] / 1e3:,.0f} KB; saved by LibreOffice {sizes[1] / 1e3:,.0f} KB\n")
    print("| command | time |\n|---|---|")
    for label, value in rows.items():
        print(f"| `{label}` | {value:.2f} s |")
    print(f"| verify ÷ LibreOffice, one file | {one:.2f} |")
    for label, value in (
        (f"`photocost verify` of a folder of {FOLDER}", folder[0]),
        (f"LibreOffice recalculates the {FOLDER} in one run", folder[1]),
    ):
        print(f"| {label} | {value:.1f} s ({value / FOLDER:.2f} s a file) |")
    print(f"| verify ÷ LibreOffice, a folder | {folder[0] / folder[1]:.2f} |")
    for label, value in bounds.items():
        print(f"| `photocost verify`, {label} | {value:.1f} s |")


if __name__ == "__main__":
    main(int(sys.argv[1]) if len(sys.argv) > 1 else 9)
