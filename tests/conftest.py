"""Shared fixtures: the calibration scenarios and random valid input vectors; the quick
tier's marks (tests/quick_tier.py)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from click.testing import CliRunner, Result

from photocost.core.catalogue import INPUTS
from photocost.project.scenario import Scenario, load_scenario, template_path

#: the tests' folder, the project's root, and the files the tests read
TESTS = Path(__file__).resolve().parent
ROOT = TESTS.parent
FIXTURES = TESTS / "fixtures"
SCENARIOS = TESTS / "scenarios"


def pytest_collection_modifyitems(config: pytest.Config, items: list[pytest.Item]) -> None:
    """The quick tier: each slow test marked ``slow`` (tests/quick_tier.py says which)."""
    from .quick_tier import mark_slow

    mark_slow(items)


def run(*args: object, input: str | None = None) -> Result:
    """A ``photocost`` command run in this process (click's runner), each argument as text;
    an exception it raises is the test's failure, not a result."""
    from photocost.cli import cli

    return CliRunner().invoke(cli, [str(a) for a in args], input=input, catch_exceptions=False)


def run_ok(*args: object) -> str:
    """A ``photocost`` command that must succeed: its output."""
    result = run(*args)
    assert result.exit_code == 0, result.output
    return result.output


def ada_text(**changes: str) -> str:
    """The Ada County scenario's text with some inputs' entries replaced (``DCTC='value =
    450, ...'``)."""
    text = template_path("ada_county_1978.toml").read_text(encoding="utf-8")
    for symbol, entry in changes.items():
        start = text.index(f"\n{symbol} = {{") + 1
        end = text.index("}", start) + 1
        text = text[:start] + f"{symbol} = {{ {entry} }}" + text[end:]
    return text


#: one input of each distribution the scenario may name (issue 27): a lognormal day rate, a
#: triangular crew cost, a PERT adjustment factor, quantile-given production rates (bounded
#: below by the input's 0, by a min of the estimator's, and a fraction bounded by 0 and 1)
SKEWED = {
    "CAH": 'value = 1000, sigma = 150, distribution = "lognormal"',
    "DCTC": 'value = 450, distribution = "triangular", min = 400, max = 650',
    "ROP": 'value = 1500, distribution = "quantiles", p10 = 1100, p90 = 1700',
    "RA": 'value = 150, distribution = "quantiles", p10 = 130, p90 = 200, min = 100',
    "PPLD": 'value = 0.05, distribution = "quantiles", p10 = 0.03, p90 = 0.09',
    "PFAF": 'value = 1.19, distribution = "pert", min = 1.0, max = 1.8',
}
#: two groups that move together: day rates (a lognormal, a triangular and two normals) and
#: the office's production rates (a quantile-given and a normal)
DAY_RATES = '"day rates" = { inputs = ["CAH", "DCTC", "CPOP", "PR"], rank = 0.6 }\n'
GROUPS = f'\n[correlation]\n{DAY_RATES}"production" = {{ inputs = ["ROP", "RPP"], rank = 0.3 }}\n'


@pytest.fixture(scope="session")
def skewed() -> Scenario:
    """Ada County with skewed, quantile-given and correlated inputs."""
    from photocost.project.scenario import parse_scenario

    return parse_scenario(ada_text(**SKEWED) + GROUPS, "skewed.toml")


#: a firm's factors (issue 28): targeting a little under the model, measurement over it
FIRM = (
    '\n[calibration]\nsource = "an example firm, 12 jobs 2015-2024"\n\n[calibration.factors]\n'
    "targeting = { median = 0.95, log_sd = 0.08, jobs = 12, years = [2015, 2024] }\n"
    '"measurement, reduction and adjustment" = { median = 1.15, log_sd = 0.1, jobs = 12, '
    "years = [2015, 2024] }\n"
)


@pytest.fixture(scope="session")
def calibrated() -> Scenario:
    """Ada County priced with a firm's factors on two tasks."""
    from photocost.project.scenario import parse_scenario

    return parse_scenario(ada_text() + FIRM, "calibrated.toml")


@pytest.fixture(scope="session")
def ada() -> Scenario:
    return load_scenario(template_path("ada_county_1978.toml"))


@pytest.fixture(scope="session")
def brown() -> Scenario:
    return load_scenario(template_path("brown_1976.toml"))


def random_inputs(
    rng: np.random.Generator, base: dict[str, float], zeros: bool | None = None
) -> dict[str, float]:
    """A valid input vector near ``base``: each input scaled by a factor in [0.5, 1.5].

    Fractions stay in 0-1, and the 8-hour day stays positive. Zero inputs stay zero half the
    time (so both the monumentation and the no-monumentation branches are drawn); ``zeros``
    True keeps them all zero, False makes them all positive (one stratum or the other).
    """
    while True:
        x = {}
        for spec in INPUTS:
            v = base[spec.symbol]
            if v == 0:
                keep = rng.random() < 0.5 if zeros is None else zeros
                v = 0.0 if keep else rng.uniform(0.05, 1.0)
            else:
                v *= rng.uniform(0.5, 1.5)
            if spec.upper is not None:
                v = min(v, spec.upper)
            x[spec.symbol] = float(v)
        if 8 - 2 * x["DGT"] / x["R"] > 1:
            return x


@pytest.fixture(scope="session")
def built(tmp_path_factory, ada, brown):
    """The workbook built for each calibration scenario, once per session."""
    from photocost.workbook.build import write_workbook

    folder = tmp_path_factory.mktemp("built")
    return {
        "ada": write_workbook(ada, folder / "ada.xlsx"),
        "brown": write_workbook(brown, folder / "brown.xlsx"),
    }


#: tests that read the calibration workbooks through ``formulas`` share one loaded engine per
#: workbook: they are marked with this group, so pytest-xdist (``--dist loadgroup``) runs them
#: on one worker, which loads each workbook once (a load is ~5 s, an evaluation ~0.05-0.7 s)
FORMULAS_GROUP = pytest.mark.xdist_group("formulas")
#: the tests of both calibration workbooks through ``formulas``: Ada County's on the formulas
#: group's worker, Brown's (another load) in a group of its own, on whichever worker is free
CALIBRATION = [
    pytest.param("ada", marks=FORMULAS_GROUP),
    pytest.param("brown", marks=pytest.mark.xdist_group("formulas-brown")),
]


def harness_cells(path, scenario: Scenario) -> list[tuple[str, str]]:
    """The formula cells of a built workbook that ``formulas`` recomputes: all but the add-in's
    calls (no add-in there) and the tornado's two copies of the model per input (three fifths
    of the workbook's formulas; LibreOffice recomputes them against the reference's values in
    ``test_workbook_libreoffice``). What a build without the tornado also has, in short."""
    import openpyxl

    from photocost.core.montecarlo import DEFAULT_TRIALS
    from photocost.verify.structure.cell_audit import cell_formula
    from photocost.workbook import layout as L
    from photocost.workbook.build import build_workbook

    light = build_workbook(scenario, DEFAULT_TRIALS, tornado=False)
    wb = openpyxl.load_workbook(path)
    cells = []
    for ws in wb.worksheets:
        if ws.title == L.ADDIN:
            continue
        for row in ws.iter_rows():
            for cell in row:
                if cell_formula(cell) is not None and cell_formula(
                    light[ws.title][cell.coordinate]
                ):
                    cells.append((ws.title, getattr(cell.value, "ref", None) or cell.coordinate))
    return cells


@pytest.fixture(scope="session")
def engines(built, request):
    """The calibration workbooks loaded by ``formulas``, each once: name → FormulasEngine.

    Ada County's over :func:`harness_cells` (the tests ask it every sheet's questions); Brown's
    over the compared results, the Risk sheet's and the bid total, all that is asked of it.
    """
    from photocost.boundary.recalc import FormulasEngine
    from photocost.verify.numbers.compare import RESULT_REFS, RISK_RESULT_REFS
    from photocost.workbook import layout as L

    loaded: dict = {}

    def engine(name: str):
        if name not in loaded:
            if name == "ada":
                cells = harness_cells(built[name], request.getfixturevalue(name))
            else:
                cells = [*RESULT_REFS, *RISK_RESULT_REFS, L.BID_TOTAL_REF]
            loaded[name] = FormulasEngine(built[name], [], cells)
        return loaded[name]

    return engine


@pytest.fixture(scope="session")
def verifier():
    """One verifier per worker, with the default engine: the generator's workbooks are built
    once; a clean file is checked against the reference, a tampered one recomputed by
    LibreOffice."""
    from photocost.verify.verifier import Verifier

    return Verifier()


@pytest.fixture
def copy(tmp_path, built):
    """A fresh copy of the built Ada County workbook, to tamper with."""
    import shutil

    path = tmp_path / "job.xlsx"
    shutil.copyfile(built["ada"], path)
    return path


#: the trials of the small workbook: every formula of the full one, over 25 trials (a trial is
#: the same formulas in every row), for tests about something else than the trials' count
SMALL_TRIALS = 25


@pytest.fixture(scope="session")
def built_small(tmp_path_factory, ada):
    """The Ada County workbook with SMALL_TRIALS trials, built once per session."""
    from photocost.workbook.build import build_workbook

    path = tmp_path_factory.mktemp("built-small") / "small.xlsx"
    build_workbook(ada, SMALL_TRIALS).save(path)
    return path


@pytest.fixture
def small_copy(tmp_path, built_small):
    """A fresh copy of the small workbook: recomputed, re-saved and reread in a fraction of
    the full one's time."""
    import shutil

    path = tmp_path / "small.xlsx"
    shutil.copyfile(built_small, path)
    return path


#: the tests of the files LibreOffice saved (:func:`saved_by_libreoffice`) run on one worker,
#: which recalculates them once
SAVED_GROUP = pytest.mark.xdist_group("libreoffice-saved")


@pytest.fixture(scope="session")
def saved_by_libreoffice(tmp_path_factory, built, built_small):
    """The built Ada County workbook and the small one as LibreOffice recalculated and saved
    them (every value in the file), in one run: "ada" and "small" → path."""
    from photocost.boundary.recalc import libreoffice_recalculate

    from .harness import require_libreoffice

    require_libreoffice()
    folder = tmp_path_factory.mktemp("lo-saved")
    full, small = libreoffice_recalculate([built["ada"], built_small], folder)
    return {"ada": full, "small": small}


@pytest.fixture
def saved_small(saved_by_libreoffice):
    """The small workbook as LibreOffice recalculated and saved it: every value in the file."""
    return saved_by_libreoffice["small"]
