"""photocost: Crossfield's (1985) high-precision photogrammetry cost model and its uncertainty.

The public entry points: load a scenario, run it, read the estimate.

    >>> import photocost
    >>> est = photocost.run_estimate(photocost.default_scenario())
    >>> round(est.total)
    127754
"""

from ._version import __version__
from .core.catalogue import INPUTS, OUTPUTS, input_spec
from .core.errors import InputError, PhotocostError, Problem, SamplingError, ScenarioFileError
from .core.model import evaluate
from .core.montecarlo import MonteCarloResult, monte_carlo
from .core.uncertainty import ErrorBudget, error_budget, model_error_budget
from .project.estimate import Estimate, run_estimate
from .project.scenario import Scenario, default_scenario, load_scenario, parse_scenario
from .verify.verifier import Verifier, verify_workbook
from .workbook import build_workbook, write_workbook

__all__ = [
    "INPUTS",
    "OUTPUTS",
    "ErrorBudget",
    "Estimate",
    "InputError",
    "MonteCarloResult",
    "PhotocostError",
    "Problem",
    "SamplingError",
    "Scenario",
    "ScenarioFileError",
    "Verifier",
    "__version__",
    "build_workbook",
    "default_scenario",
    "error_budget",
    "evaluate",
    "input_spec",
    "load_scenario",
    "model_error_budget",
    "monte_carlo",
    "parse_scenario",
    "run_estimate",
    "verify_workbook",
    "write_workbook",
]
