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
