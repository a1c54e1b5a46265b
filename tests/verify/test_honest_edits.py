"""Nothing honest fails (issue 26, item 4): random valid inputs typed into a built workbook,
recalculated and saved by LibreOffice (30 cases, one run) and by Gnumeric (30 cases), each
verify clean, sigmas and zero inputs included (two inputs with a 0 % share tie in the
Uncertainty sheet's ranks: the formula breaks the tie in input order, whatever the last bit).

In LibreOffice the values are typed through its UNO API, as text a user types
(:func:`.lo_edit.libreoffice_type`), and LibreOffice recalculates and saves the file. Gnumeric
has no such interface from outside: its values are written into the sheet's XML, and Gnumeric
recalculates and saves. Either way the file then holds the program's own spelling of every
part, formula and saved value.
"""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np
import pytest
from openpyxl import load_workbook

from photocost.boundary.recalc import gnumeric_recalculate
from photocost.core.catalogue import INPUT_SYMBOLS
from photocost.project.scenario import parse_scenario, template_path
from photocost.verify.verifier import Verifier
from photocost.workbook import layout as L
from photocost.workbook.build import build_workbook, write_workbook

from ..conftest import random_inputs
from ..harness import INPUT_REFS, input_vector, require_gnumeric, require_libreoffice
from ..lo_edit import libreoffice_type
from ..verify.test_verify_trust import _with_parts
from ..workbook.test_window_recalc import ZOO, _scenario

CASES = 30
#: the trials of the edited workbooks (every formula of the full one, in fewer rows)
TRIALS = 30


def _cases(ada, seed: int) -> list[tuple[dict[str, float], dict[str, float]]]:
    """CASES random valid inputs and sigmas (the scenario's sigmas scaled, a fifth set to 0:
    ties at a 0 % share)."""
    rng = np.random.default_rng(seed)
    cases = []
    for _ in range(CASES):
        values = random_inputs(rng, ada.values())
        sigmas = {
            s: 0.0 if rng.random() < 0.2 else ada.sigmas()[s] * rng.uniform(0.5, 1.5)
            for s in INPUT_SYMBOLS
        }
        cases.append((values, sigmas))
    return cases


@pytest.fixture(scope="module")
def small(tmp_path_factory, ada):
    folder = tmp_path_factory.mktemp("honest")
    return write_workbook(ada, folder / "built.xlsx", trials=TRIALS)


def _with_inputs(small: Path, path: Path, values: dict, sigmas: dict) -> Path:
    """A copy of the small workbook with these inputs and sigmas written into its Inputs
    sheet's cells (the generator writes it first, each input a number: ``<v>``), the rest of
    the package byte for byte (an openpyxl load and save of each copy took half a second;
    Gnumeric recalculates every formula on opening it, its saved values the old inputs')."""
    new = dict(zip((cell for _, cell in INPUT_REFS), input_vector(values, sigmas), strict=True))
    written = set()

    def typed(match: re.Match) -> str:
        if match.group(2) not in new:
            return match.group(0)
        written.add(match.group(2))
        return f"{match.group(1)}{new[match.group(2)]!r}{match.group(3)}"

    def edit(name: str, data: bytes) -> bytes:
        if name != "xl/worksheets/sheet1.xml":
            return data
        return re.sub(r'(<c r="([A-Z]+[0-9]+)"[^>]*t="n"[^>]*><v>)[^<]*(</v>)', typed,
                      data.decode()).encode()  # fmt: skip

    _with_parts(small, path, {}, edit)
    assert written == set(new), set(new) - written  # every input written
    return path


@pytest.fixture(scope="module")
def edited(small, ada):
    """CASES copies of a small workbook, each with its own random valid inputs and sigmas."""
    cases = enumerate(_cases(ada, 2026))
    return [_with_inputs(small, small.parent / f"edit{k:02d}.xlsx", v, s) for k, (v, s) in cases]


def _unclean(paths) -> dict[str, list[str]]:
    verifier = Verifier()
    found = {}
    for path in paths:
        report = verifier.verify(path)
        if {f.kind for f in report.findings} == {"unpriced"}:
            continue  # random inputs whose bid no trial prices: said so, honestly (test_unpriced)
        if report.status != 0:
            found[path.name] = [f.message for f in report.findings][:3] or [report.refused]
    return found


@pytest.mark.libreoffice
def test_inputs_typed_in_libreoffice_verify_clean(small, ada, tmp_path):
    require_libreoffice()
    jobs = []
    for k, (values, sigmas) in enumerate(_cases(ada, 2027)):
        typed = [
            (sheet, cell, repr(float(v)))
            for (sheet, cell), v in zip(INPUT_REFS, input_vector(values, sigmas), strict=True)
        ]
        jobs.append((small, tmp_path / f"typed{k:02d}.xlsx", typed))
    saved = libreoffice_type(jobs)
    assert _unclean(saved) == {}
    # the typing took: a file holds its own inputs, as numbers LibreOffice parsed
    for (sheet, cell, typed), path in ((jobs[k][2][k], saved[k]) for k in (0, CASES - 1)):
        value = load_workbook(path)[sheet][cell].value
        assert isinstance(value, (int, float)) and value == pytest.approx(float(typed))


@pytest.mark.filterwarnings("ignore:Workbook contains no default style")
def test_gnumeric_edits_verify_clean(edited, ada, tmp_path):
    require_gnumeric()
    saved = [gnumeric_recalculate(path, tmp_path / path.stem) for path in edited]
    assert _unclean(saved) == {}
    # the edits took: each file Gnumeric saved holds its own inputs
    cases = _cases(ada, 2026)
    for k in (0, CASES - 1):
        (sheet, cell), want = INPUT_REFS[k], input_vector(*cases[k])[k]
        assert load_workbook(saved[k])[sheet][cell].value == pytest.approx(want)


@pytest.mark.filterwarnings("ignore:Workbook contains no default style")
@pytest.mark.parametrize("name", ZOO)
def test_every_scenario_saved_by_gnumeric_verifies_clean(name, tmp_path):
    # Gnumeric writes a one-cell array's range as "F14" where the generator writes "F14:F14"
    # (the quantiles' metalog cells): the same array, compared by the cells it covers
    require_gnumeric()
    path = tmp_path / "built.xlsx"
    build_workbook(_scenario(name), TRIALS).save(path)
    saved = gnumeric_recalculate(path, tmp_path / "saved")
    assert _unclean([saved]) == {}


@pytest.mark.libreoffice
def test_an_input_typed_with_a_unit_edited_in_libreoffice_verifies_clean(tmp_path):
    # the "as entered" cell's decimals were fixed from the built value (906.5 km2: one), so
    # the value typed anew (1,234.567 km2: three) made its formula differ from the generator's
    require_libreoffice()
    text = (
        template_path("ada_county_1978.toml")
        .read_text(encoding="utf-8")
        .replace(
            "A = { value = 9.065e8, sigma = 1e8 }",
            'A = { value = 906.5, sigma = 100, unit = "km2" }',
        )
    )
    path = tmp_path / "units.xlsx"
    build_workbook(parse_scenario(text, "units.toml"), TRIALS).save(path)
    assert _unclean([path]) == {}
    row = INPUT_REFS[0][1][1:]  # A's row
    typed = [(L.INPUTS_SHEET, f"{L.VALUE_COL}{row}", "1234567000")]
    (saved,) = libreoffice_type([(path, tmp_path / "typed.xlsx", typed)])
    assert _unclean([saved]) == {}
    shown = load_workbook(saved, data_only=True)[L.INPUTS_SHEET][f"{L.ENTERED_COL}{row}"].value
    assert shown == "1,234.567 ± 100 km2"


@pytest.mark.libreoffice
def test_a_group_moved_in_step_in_libreoffice_verifies_clean(tmp_path):
    # rank 1: 2·sin(π/6) was 0.9999999999999999, the members apart by noise the reference and
    # LibreOffice rounded their own ways, and "what moves the cost" ordered the tie differently
    from photocost.core.draws import Group

    assert Group("in step", ("CAH", "DCTC"), 1.0).normal == 1.0
    require_libreoffice()
    path = tmp_path / "groups.xlsx"
    build_workbook(_scenario("ada_county_risk.toml"), 200).save(path)
    rank = (L.INPUTS_SHEET, f"{L.CORRELATION_RANK_COL}{L.correlation_row(1)}", "1")
    (saved,) = libreoffice_type([(path, tmp_path / "in-step.xlsx", [rank])])
    assert load_workbook(saved)[rank[0]][rank[1]].value == 1
    assert _unclean([saved]) == {}


@pytest.mark.libreoffice
def test_the_names_a_footer_prints_edited_in_libreoffice_verify_clean(tmp_path):
    # a footer holds no formula: the project's and the firm's names and the bid's number
    # retyped leave the footers as built, which verify reads from the Scenario sheet's text;
    # a footer naming anything else is a finding (the tamper catalogue's footer cases)
    require_libreoffice()
    path = tmp_path / "named.xlsx"
    text = template_path("ada_county_1978.toml").read_text(encoding="utf-8")
    # long names, which a footer cuts at a word (issue 43): the cut names verify alike too
    text = text.replace(
        '"Example Aerial Survey Co."', '"Crossfield & Sons Photogrammetric Surveys"'
    )
    text = text.replace('"EX-2026-001"', '"2026-014"')
    build_workbook(parse_scenario(text, "named.toml"), TRIALS).save(path)
    built = load_workbook(path)
    assert "Crossfield && Sons" in built[L.COSTS].oddFooter.right.text
    assert "bid 2026-014" in built[L.BID].oddFooter.right.text
    edits = [
        (L.PRICING, L.bid_meta_cell("project"), "Boise corridor design control, phase two"),
        (L.PRICING, L.detail_cell("firm"), "Crossfield Surveys and Photogrammetry Partners"),
        (L.PRICING, L.detail_cell("bid number"), "2027-001"),
    ]
    (saved,) = libreoffice_type([(path, tmp_path / "renamed.xlsx", edits)])
    footer = load_workbook(saved)[L.BID].oddFooter.right.text
    assert "2026-014" in footer and "Crossfield && Sons" in footer  # as built: LibreOffice's
    assert _unclean([saved]) == {}
