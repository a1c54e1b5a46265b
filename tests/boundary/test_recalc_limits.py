"""An engine that hangs is stopped, with every process it started."""

from __future__ import annotations

import time
from pathlib import Path

import pytest

import photocost.boundary.recalc as recalc
from photocost.boundary.recalc import MEMORY_LIMIT, LibreOfficeError, libreoffice_recalculate

from ..harness import require_libreoffice


def test_a_hanging_libreoffice_is_killed_with_its_children(tmp_path, monkeypatch):
    # a stand-in for soffice that starts a child (as soffice starts soffice.bin) and hangs
    pid_file = tmp_path / "child.pid"
    fake = tmp_path / "soffice"
    fake.write_text(f"#!/bin/sh\nsleep 300 &\necho $! > {pid_file}\nwait\n")
    fake.chmod(0o755)
    monkeypatch.setattr(recalc, "find_soffice", lambda: str(fake))
    workbook = tmp_path / "job.xlsx"
    workbook.write_bytes(b"")
    start = time.perf_counter()
    with pytest.raises(LibreOfficeError, match="no answer within 1 s; stopped"):
        recalc.libreoffice_recalculate([workbook], tmp_path / "out", timeout=1.0)
    assert time.perf_counter() - start < 10
    child = int(pid_file.read_text())
    time.sleep(0.2)
    assert not running(child)  # the grandchild is stopped too


def running(pid: int) -> bool:
    """Whether a process runs (a killed one nobody has reaped yet is a zombie: not running)."""
    try:
        state = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0]
    except FileNotFoundError:
        return False
    return state not in ("Z", "X")


@pytest.mark.libreoffice
def test_libreoffice_runs_within_a_memory_ceiling(tmp_path, built):
    # the ceiling is applied: with room for nothing, LibreOffice fails at once (a refusal,
    # not a machine out of memory); with the default it converts the workbook
    require_libreoffice()
    with pytest.raises(LibreOfficeError):
        libreoffice_recalculate([built["ada"]], tmp_path / "tiny", memory=64 * 2**20, timeout=30)
    assert MEMORY_LIMIT <= 4 * 2**30
    (out,) = libreoffice_recalculate([built["ada"]], tmp_path / "ok")
    assert out.stat().st_size > 10_000
