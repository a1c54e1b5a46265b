"""Write the shipped example of learning from completed jobs:

- templates/example_ledger.csv: 12 jobs simulated from Ada County's own distributions
  (photocost.history.simulate), the measurement costing 15 % more than the model says and each
  task scattered by 10 %: a firm's record to try the commands on, not a real one;
- templates/example_profile.toml: what `photocost calibrate example_ledger.csv -o
  example_profile.toml` learns from it (the factors, and the record they rest on);
- templates/ada_county_calibrated.toml: Ada County priced with that profile.

    python scripts/example_profile.py

tests/project/test_calibrated.py fails when a committed file differs from what this writes now.
"""

from __future__ import annotations

import shutil
import tempfile
from pathlib import Path

from photocost.history.backtest import backtest
from photocost.history.ledger import read_ledger
from photocost.history.profile import profile_toml
from photocost.history.simulate import simulated_ledger
from photocost.project.scenario import load_scenario, template_path

TEMPLATES = Path(__file__).resolve().parents[1] / "templates"
LEDGER, PROFILE, SCENARIO = (
    "example_ledger.csv",
    "example_profile.toml",
    "ada_county_calibrated.toml",
)
JOBS, BIAS = 12, {"measurement, reduction and adjustment": 1.15}
HEAD = (
    "# Ada County, Idaho (1978) priced with a firm profile: the factors photocost calibrate\n"
    "# learnt from templates/example_ledger.csv (12 simulated jobs whose measurement cost 15 %\n"
    "# more than the model says). The [calibration] table below is all that differs from\n"
    "# ada_county_1978.toml: name your own profile there.\n"
)


def texts() -> dict[str, str]:
    """Each example file's text, by its name in templates/."""
    ada = template_path("ada_county_1978.toml")
    ledger_text = simulated_ledger(load_scenario(ada), ada.name, JOBS, BIAS, year=1978)
    with tempfile.TemporaryDirectory() as folder:  # the ledger beside its scenario, as shipped
        shutil.copyfile(ada, Path(folder) / ada.name)
        (Path(folder) / LEDGER).write_text(ledger_text, encoding="utf-8")
        found = read_ledger(Path(folder) / LEDGER)
        result = backtest(found)
    years = [job.year for job in found.jobs]
    record = [score.past_job() for score in result.scores]
    profile = profile_toml(result.profile, LEDGER, len(found.jobs), years, record)
    scenario = HEAD + ada.read_text(encoding="utf-8") + f'\n[calibration]\nprofile = "{PROFILE}"\n'
    return {LEDGER: ledger_text, PROFILE: profile, SCENARIO: scenario}


def main() -> None:
    for name, text in texts().items():
        (TEMPLATES / name).write_text(text, encoding="utf-8")
        print(f"wrote templates/{name}")


if __name__ == "__main__":
    main()
