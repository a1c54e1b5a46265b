"""What docs/verify.md and the README claim of verify's speed, as a user meets it: a clean
workbook's ``photocost verify``, a whole process started cold, in at most half of the time
LibreOffice takes to recalculate the same file as its own whole process (headless, a profile
that recalculates on load, warmed once as an installed LibreOffice is), side by side in one
run, in turns, so that a slower minute of the machine falls on both."""

from __future__ import annotations

import shutil
import subprocess
import sys
import time

import pytest

from photocost.boundary.recalc import recalculating_profile, recalculation_command

from ..harness import require_libreoffice

ROUNDS = 3


@pytest.mark.slow
@pytest.mark.libreoffice
def test_a_clean_file_verifies_in_at_most_half_of_libreoffice_s_recalculation(built, tmp_path):
    soffice = require_libreoffice()
    job = tmp_path / "job.xlsx"
    shutil.copyfile(built["ada"], job)
    profile = recalculating_profile(tmp_path / "profile")
    libreoffice = recalculation_command(soffice, profile, tmp_path / "out", [job])
    subprocess.run(libreoffice, check=True, capture_output=True)  # the profile made once
    assert (tmp_path / "out" / "job.xlsx").is_file()
    verify = [sys.executable, "-m", "photocost", "verify", str(job)]
    times: dict[str, list[float]] = {"verify": [], "libreoffice": []}
    for _ in range(ROUNDS):
        for name, command in (("verify", verify), ("libreoffice", libreoffice)):
            start = time.perf_counter()
            done = subprocess.run(command, capture_output=True, text=True)
            times[name].append(time.perf_counter() - start)
            assert done.returncode == 0, done.stdout + done.stderr
    assert "job.xlsx: OK" in subprocess.run(verify, capture_output=True, text=True).stdout
    assert min(times["verify"]) <= 0.5 * min(times["libreoffice"]), times
