"""The collector around verify's bulk work (boundary.collector): paused while the workbooks
are read, collected between a folder's files, and left alone when the process ends."""

from __future__ import annotations

import gc
import subprocess
import sys

from photocost.boundary.collector import paused
from photocost.verify.verifier import Verifier


def test_paused_restores_what_it_found():
    assert gc.isenabled()
    with paused():
        assert not gc.isenabled()
        with paused():
            assert not gc.isenabled()
        assert not gc.isenabled()  # the inner pause leaves the outer one paused
    assert gc.isenabled()


def test_a_folder_keeps_no_file_s_garbage_but_the_last(built_small, tmp_path):
    """Verified one by one with the collector paused, each file's cycles of objects (an
    openpyxl workbook is one) are collected before the next: three files leave no more
    garbage than one does."""
    copies = []
    for k in range(3):
        copies.append(tmp_path / f"copy{k}.xlsx")
        copies[-1].write_bytes(built_small.read_bytes())
    gc.collect()
    with paused():
        one = Verifier("auto").verify_all(copies[:1])
        after_one = len(gc.get_objects())
        gc.collect()
        garbage = after_one - len(gc.get_objects())
        three = Verifier("auto").verify_all(copies)
        after_three = len(gc.get_objects())
    assert [r.status for r in one + three] == [0, 0, 0, 0]
    assert garbage > 50_000  # a workbook's worth, which the pause would otherwise keep
    assert after_three - after_one < garbage / 2, (after_one, after_three, garbage)


def test_the_process_ends_without_collecting_what_is_left():
    """``photocost`` freezes what it holds as it ends: the interpreter's last collection,
    which walked every workbook object for nothing, passes it by."""
    code = (
        "import atexit, gc, sys\n"
        "atexit.register(lambda: print('frozen', gc.get_freeze_count()))\n"
        "sys.argv = ['photocost', '--version']\n"
        "from photocost.cli import main\n"
        "main()\n"
    )
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    frozen = int(done.stdout.split("frozen")[-1])
    assert frozen > 10_000, done.stdout
