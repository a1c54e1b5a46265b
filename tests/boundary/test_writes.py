"""Every output goes through one careful write: no clobbering, no race, no leftovers."""

from __future__ import annotations

import json
import os
import re
import signal
import stat
import subprocess
import sys
import textwrap
import time

import pytest

from photocost.boundary.atomic_write import OutputExistsError, atomic_write, write_text
from photocost.core.errors import LocatedError
from photocost.project.scenario import template_path

from ..conftest import run


def test_a_new_file_is_created_exclusively(tmp_path, monkeypatch):
    # another run takes the name at the last moment, after every check: it is not replaced
    import photocost.boundary.atomic_write as module

    target = tmp_path / "out.txt"
    chmod = os.chmod

    def race(path, mode):
        chmod(path, mode)
        target.write_text("first")

    monkeypatch.setattr(module.os, "chmod", race)
    with pytest.raises(OutputExistsError, match="appeared while this was being written"):
        atomic_write(target, lambda tmp: tmp.write_text("second"))
    assert target.read_text() == "first"
    assert [p.name for p in tmp_path.iterdir()] == ["out.txt"]  # no temporary file left


def test_force_keeps_the_mode_and_refuses_a_symlink(tmp_path):
    target = tmp_path / "out.txt"
    target.write_text("old")
    target.chmod(0o600)
    write_text(target, "new", force=True)
    assert target.read_text() == "new" and stat.S_IMODE(target.stat().st_mode) == 0o600
    link = tmp_path / "link.txt"
    link.symlink_to(target)
    with pytest.raises(LocatedError, match="is a symbolic link"):
        write_text(link, "via the link", force=True)
    assert link.is_symlink() and target.read_text() == "new"


def test_a_folder_nobody_may_write_is_a_clear_error():
    result = run("build", "-o", "/proc/photocost-job.xlsx")  # not even root writes there
    assert result.exit_code == 2 and "cannot be written" in result.output
    assert "Traceback" not in result.output


def test_a_parent_that_is_a_file_is_a_clear_error(tmp_path):
    (tmp_path / "file").write_text("x")
    result = run("build", "-o", tmp_path / "file" / "job.xlsx")
    assert result.exit_code == 2 and "cannot be written" in result.output
    assert "Traceback" not in result.output


def test_an_input_of_the_run_is_never_the_output_even_with_force(tmp_path):
    scenario = tmp_path / "job.toml"
    scenario.write_text(template_path("ada_county_1978.toml").read_text())
    before = scenario.read_bytes()
    result = run("bid", scenario, "-o", scenario.with_suffix(".csv"))
    assert result.exit_code == 0
    workbook = tmp_path / "job.xlsx"
    assert run("build", scenario, "-o", workbook).exit_code == 0
    for args in (
        ("extract", workbook, "-o", workbook, "--force"),
        ("build", "--from", workbook, "-o", workbook, "--force"),
    ):
        result = run(*args)
        assert result.exit_code == 2 and "is an input of this run" in result.output, args
    assert scenario.read_bytes() == before


def test_a_sigterm_while_writing_leaves_no_temporary_file(tmp_path):
    script = textwrap.dedent(
        f"""
        import time
        from pathlib import Path
        from photocost.boundary.atomic_write import atomic_write

        def slow(tmp):
            tmp.write_text("partial")
            print("writing", flush=True)
            time.sleep(30)

        atomic_write(Path({str(tmp_path / "out.txt")!r}), slow)
        """
    )
    child = subprocess.Popen([sys.executable, "-c", script], stdout=subprocess.PIPE, text=True)
    assert child.stdout.readline().strip() == "writing"
    time.sleep(0.2)
    child.send_signal(signal.SIGTERM)
    assert child.wait(timeout=20) == 128 + signal.SIGTERM
    assert list(tmp_path.iterdir()) == []


def formula_cells(path) -> set[tuple[str, str]]:
    """Every (sheet part, cell) that holds a formula in the file's XML."""
    import zipfile

    found = set()
    with zipfile.ZipFile(path) as z:
        for name in z.namelist():
            if name.startswith("xl/worksheets/sheet"):
                xml = z.read(name).decode()
                for cell in re.finditer(r'<c r="([A-Z]+[0-9]+)"[^>]*>(?:(?!</c>).)*?<f', xml, re.S):
                    found.add((name, cell.group(1)))
    return found


def test_metadata_that_looks_like_a_formula_is_written_as_text(tmp_path):
    from photocost.boundary.open_workbook import load_untrusted
    from photocost.project.scenario import parse_scenario
    from photocost.workbook.build import write_workbook
    from photocost.workbook.read import scenario_from_workbook

    hostile = {
        "name": '=HYPERLINK("http://example.invalid/"&Inputs!E5,"open")',
        "client": "=cmd|' /C calc'!A0",
        "notes": "+1+1",
    }
    text = template_path("ada_county_1978.toml").read_text()
    for key, value in hostile.items():
        text = re.sub(rf'^{key} = ".*"$', f"{key} = {json.dumps(value)}", text, count=1, flags=re.M)
    text = text.replace(
        "A = { value = 9.065e8, sigma = 1e8 }",
        'A = { value = 9.065e8, sigma = 1e8, note = "=1+1" }',
    )
    scenario = parse_scenario(text)
    plain = write_workbook(
        parse_scenario(template_path("ada_county_1978.toml").read_text()), tmp_path / "plain.xlsx"
    )
    built = write_workbook(scenario, tmp_path / "hostile.xlsx")
    assert len(formula_cells(plain)) > 1_000
    assert formula_cells(built) == formula_cells(plain)  # no <f> beyond the generator's own
    back = scenario_from_workbook(load_untrusted(built), str(built))
    assert (back.project.name, back.project.client) == (hostile["name"], hostile["client"])
    assert back.inputs["A"].note == "=1+1"


@pytest.mark.parametrize(
    "args",
    [
        ("antenna", "--angular", "inf"),
        ("antenna", "--relative", "nan"),
        ("flightplan", "--length", "1e308"),
        ("flightplan", "--forward", "1"),
        ("flightplan", "--height", "-5"),
    ],
)
def test_planning_options_refuse_meaningless_numbers(args):
    result = run(*args)
    assert result.exit_code == 2 and "Invalid value" in result.output


def test_a_folder_s_leftover_temporary_files_are_not_verified(tmp_path, built):
    import shutil

    from photocost.verify.discovery import workbook_files

    shutil.copyfile(built["ada"], tmp_path / "job.xlsx")
    (tmp_path / ".job.k2j3.tmp.xlsx").write_bytes(b"half a workbook")
    (tmp_path / "~$job.xlsx").write_bytes(b"Excel's lock")
    assert [p.name for p in workbook_files([tmp_path])] == ["job.xlsx"]
