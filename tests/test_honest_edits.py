"""Nothing honest fails (issue 26, item 4): random valid inputs typed into a built workbook,
recalculated and saved by LibreOffice (30 cases, one run) and by Gnumeric (30 cases), each
verify clean, sigmas and zero inputs included (two inputs with a 0 % share tie in the
Uncertainty sheet's ranks: the formula breaks the tie in input order, whatever the last bit).

The values are typed with openpyxl and the program recalculates and saves the file, as a
user's edit and save in it would: the file then holds the program's own spelling of every
part, formula and saved value.
"""

from __future__ import annotations

import shutil

import numpy as np
import pytest

from photocost.boundary.recalc import gnumeric_recalculate, libreoffice_recalculate
from photocost.core.catalogue import INPUT_SYMBOLS
from photocost.verify.verifier import Verifier
from photocost.workbook.build import write_workbook

from .conftest import random_inputs
from .harness import require_gnumeric, require_libreoffice, write_inputs

CASES = 30
#: the trials of the edited workbooks (every formula of the full one, in fewer rows)
TRIALS = 30


@pytest.fixture(scope="module")
def edited(tmp_path_factory, ada):
    """CASES copies of a small workbook, each with its own random valid inputs and sigmas."""
    folder = tmp_path_factory.mktemp("honest")
    built = write_workbook(ada, folder / "built.xlsx", trials=TRIALS)
    rng = np.random.default_rng(2026)
    paths = []
    for k in range(CASES):
        values = random_inputs(rng, ada.values())
        # sigmas: the scenario's scaled, some set to 0 (ties at a 0 % share)
        sigmas = {
            s: 0.0 if rng.random() < 0.2 else ada.sigmas()[s] * rng.uniform(0.5, 1.5)
            for s in INPUT_SYMBOLS
        }
        path = folder / f"edit{k:02d}.xlsx"
        shutil.copyfile(built, path)
        write_inputs(path, values, sigmas)
        paths.append(path)
    return paths


def _unclean(paths) -> dict[str, list[str]]:
    verifier = Verifier()
    found = {}
    for path in paths:
        report = verifier.verify(path)
        if report.status != 0:
            found[path.name] = [f.message for f in report.findings][:3] or [report.refused]
    return found


def test_libreoffice_edits_verify_clean(edited, tmp_path):
    require_libreoffice()
    saved = libreoffice_recalculate(edited, tmp_path)
    assert _unclean(saved) == {}


def test_gnumeric_edits_verify_clean(edited, tmp_path):
    require_gnumeric()
    saved = [gnumeric_recalculate(path, tmp_path / path.stem) for path in edited]
    assert _unclean(saved) == {}
