"""Shared fixtures: the calibration scenarios and random valid input vectors."""

from __future__ import annotations

import numpy as np
import pytest

from photocost.core.catalogue import INPUTS
from photocost.project.scenario import Scenario, load_scenario, template_path


@pytest.fixture(scope="session")
def ada() -> Scenario:
    return load_scenario(template_path("ada_county_1978.toml"))


@pytest.fixture(scope="session")
def brown() -> Scenario:
    return load_scenario(template_path("brown_1976.toml"))


def random_inputs(rng: np.random.Generator, base: dict[str, float]) -> dict[str, float]:
    """A valid input vector near ``base``: each input scaled by a factor in [0.5, 1.5].

    Fractions stay in 0-1, zero inputs stay zero half the time (so both the monumentation and
    the no-monumentation branches are drawn), and the 8-hour day stays positive.
    """
    while True:
        x = {}
        for spec in INPUTS:
            v = base[spec.symbol]
            if v == 0:
                v = rng.choice([0.0, rng.uniform(0.05, 1.0)])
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
    from photocost.workbook import write_workbook

    folder = tmp_path_factory.mktemp("built")
    return {
        "ada": write_workbook(ada, folder / "ada.xlsx"),
        "brown": write_workbook(brown, folder / "brown.xlsx"),
    }


#: tests that read the calibration workbooks through ``formulas`` share one loaded engine per
#: workbook: they are marked with this group, so pytest-xdist (``--dist loadgroup``) runs them
#: on one worker, which loads each workbook once (a load is ~5 s, an evaluation ~0.05-0.7 s)
FORMULAS_GROUP = pytest.mark.xdist_group("formulas")


@pytest.fixture(scope="session")
def engines(built):
    """The calibration workbooks loaded by ``formulas``, each once: name → FormulasEngine."""
    from photocost.io.recalc import FormulasEngine

    loaded: dict = {}

    def engine(name: str):
        if name not in loaded:
            loaded[name] = FormulasEngine(built[name])
        return loaded[name]

    return engine


@pytest.fixture(scope="session")
def verifier():
    """One verifier per worker, with the default engine: the generator's workbooks are built
    once; a clean file is checked against the reference, a tampered one recomputed by formulas."""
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
