"""Each command computes once and loads only what it uses.

The estimate, the Monte Carlo and the generator's workbook are made at most once per command
(counted by wrapping the functions where the package calls them), and ``photocost estimate``
never imports the workbook's spreadsheet library, ``formulas`` or the verifier (checked in a
process of its own, whose ``sys.modules`` is what a user's run loads).
"""

from __future__ import annotations

import json
import subprocess
import sys
from collections import Counter

import pytest

import photocost.bid.export
import photocost.core.montecarlo
import photocost.project.client_prices
import photocost.project.contingency
import photocost.project.estimate
import photocost.verify.verifier
import photocost.workbook.build
from photocost.project.scenario import template_path

from ..conftest import run, run_ok


@pytest.fixture
def calls(monkeypatch):
    """How often each expensive step runs, wherever the package calls it from."""
    counted: Counter[str] = Counter()

    def counting(module, name, label):
        original = getattr(module, name)

        def wrapper(*args, **kwargs):
            counted[label] += 1
            return original(*args, **kwargs)

        monkeypatch.setattr(module, name, wrapper)

    for module in (
        photocost.project.estimate,  # for the commands, which import it when they run
        photocost.bid.export,
        photocost.verify.verifier,
        photocost.workbook.build,
    ):
        if hasattr(module, "run_estimate"):
            counting(module, "run_estimate", "estimate")
    for module in (photocost.bid.export, photocost.verify.verifier):
        counting(module, "build_workbook", "workbook")
    counting(photocost.workbook.build, "build_workbook", "workbook")
    for name in ("monte_carlo", "trial_table"):
        counting(photocost.project.estimate, name, "monte carlo")
    counting(photocost.core.montecarlo, "trial_table", "monte carlo")
    return counted


def test_the_counter_sees_a_second_run(calls):
    # the check must be able to fail: two estimates are two
    photocost.workbook.build.build_workbook(photocost.project.scenario.default_scenario(), 25)
    photocost.workbook.build.build_workbook(photocost.project.scenario.default_scenario(), 25)
    assert calls["workbook"] == 2 and calls["estimate"] == 2 and calls["monte carlo"] == 2


def test_build_computes_once(calls, tmp_path):
    run_ok("build", str(template_path("brown_1976.toml")), "-o", str(tmp_path / "b.xlsx"))
    assert calls == {"estimate": 1, "monte carlo": 1, "workbook": 1}
    calls.clear()  # an unchanged rebuild: the same once, and nothing parsed twice
    run_ok("build", str(template_path("brown_1976.toml")), "-o", str(tmp_path / "b.xlsx"))
    assert calls == {"estimate": 1, "monte carlo": 1, "workbook": 1}


def test_bid_computes_once(calls, tmp_path):
    run_ok("bid", "-o", str(tmp_path / "bid.xlsx"))
    assert calls == {"estimate": 1, "monte carlo": 1, "workbook": 1}


def test_verify_of_a_file_computes_once(calls, tmp_path):
    scenario = template_path("brown_1976.toml")
    run_ok("build", str(scenario), "-o", str(tmp_path / "b.xlsx"), "--trials", "25")
    calls.clear()
    result = run("verify", str(tmp_path / "b.xlsx"))
    assert result.exit_code == 0, result.output
    assert calls == {"estimate": 1, "monte carlo": 1, "workbook": 1}


def _modules_of(*args: str) -> set[str]:
    code = (
        "import json, sys\n"
        "from photocost.cli import cli\n"
        f"try:\n    cli({list(args)!r})\n"
        "except SystemExit:\n    pass\n"
        "print(json.dumps(sorted(sys.modules)), file=sys.stderr)\n"
    )
    done = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, check=True, timeout=60
    )
    return set(json.loads(done.stderr.strip().splitlines()[-1]))


HEAVY = {"openpyxl", "formulas", "photocost.verify.verifier", "photocost.workbook.build"}


def test_estimate_loads_no_spreadsheet_library_nor_the_verifier():
    loaded = _modules_of("estimate", "--mc", "100")
    assert "photocost.core.model" in loaded  # it did run the model
    assert loaded & HEAVY == set()


def test_the_module_check_sees_a_heavy_import():
    # the check must be able to fail: verify does load the verifier and openpyxl
    loaded = _modules_of("verify", "--help")
    assert "photocost.verify.verifier" not in loaded  # --help alone loads no command's work
    loaded = _modules_of("camera-workbook", "-o", "/dev/null/x.xlsx")
    assert {"openpyxl", "photocost.workbook.build"} <= loaded


def test_build_and_verify_load_neither_xlwings_nor_oletools(tmp_path):
    # both are installed with the tests; importing either costs a command half a second
    out = tmp_path / "w.xlsx"
    loaded = _modules_of("build", "-o", str(out), "--trials", "25")
    assert "photocost.workbook.build" in loaded and "xlwings" not in loaded
    loaded = _modules_of("verify", str(out))
    assert "photocost.verify.verifier" in loaded
    assert not {"xlwings", "oletools"} & loaded  # an .xlsx has no VBA project to read


#: what a build works out from its estimate, which its writers read (issue 44 item 3): each
#: underlying computation, where the package makes it
PARTS = {
    "terms": (photocost.project.contingency, "_terms_of"),
    "contingency": (photocost.project.contingency, "_contingency"),
    "coverage": (photocost.project.contingency, "_coverage"),
    "markups": (photocost.project.contingency, "_markups"),
    "risk answers": (photocost.project.contingency, "_risk_answers"),
    "client prices": (photocost.project.client_prices, "_client_bid"),
    "tornado": (photocost.project.estimate, "tornado"),
    "stepped outputs": (photocost.project.estimate.Estimate, "_stepped_outputs"),
}


@pytest.fixture
def parts(monkeypatch):
    """How often each of :data:`PARTS` is worked out."""
    counted: Counter[str] = Counter()
    for label, (owner, name) in PARTS.items():
        original = getattr(owner, name)

        def wrapper(*args, _original=original, _label=label, **kwargs):
            counted[_label] += 1
            return _original(*args, **kwargs)

        monkeypatch.setattr(owner, name, wrapper)
    return counted


def test_a_build_works_out_each_part_once(parts):
    from photocost.project.scenario import default_scenario

    photocost.workbook.build.build_workbook(default_scenario(), 25)
    assert parts == {label: 1 for label in PARTS}
    # the count can fail: another estimate works everything out again
    photocost.workbook.build.build_workbook(default_scenario(), 25)
    assert parts == {label: 2 for label in PARTS}
