"""A ledger simulated from the model: completed jobs whose truth is known, for trying
``photocost calibrate`` and for testing it.

Each job is one trial of the scenario's own distributions (on a seed other than the
estimate's), each task's actual its trial cost times e^(scatter · z) and times its
``bias`` (a task's factor, 1 where none is given): a firm whose estimates miss by exactly
that.
"""

from __future__ import annotations

import math
from collections.abc import Mapping

import numpy as np

from ..core.catalogue import TASKS
from ..core.job import Job
from ..core.montecarlo import trial_table
from ..project.scenario import Scenario
from .ledger import TASK_COLUMNS

__all__ = ["simulated_ledger"]

HEADER = "id,year,scenario,actual"


def simulated_ledger(
    scenario: Scenario,
    path: str,
    jobs: int,
    bias: Mapping[str, float],
    scatter: float = 0.1,
    seed: int = 7,
    year: int | None = None,
) -> str:
    """The ledger's CSV text: ``jobs`` rows naming the scenario at ``path`` (as the ledger
    will name it), each with its actual and its tasks' (see the module's description)."""
    job = scenario.job  # its inputs (a block's uncertain sides too) as independent normals
    table = trial_table(Job(job.values, job.sigmas, job.shape), jobs, seed)
    rng = np.random.default_rng(seed)
    when = year if year is not None else (scenario.project.cost_year or 2000)
    lines = [HEADER + "," + ",".join(TASK_COLUMNS)]
    width = len(str(jobs))
    for j in range(jobs):
        tasks = []
        for task, parts in TASKS.items():
            cost = sum(float(table.outputs[symbol][j]) for symbol in parts.values())
            tasks.append(cost * bias.get(task, 1.0) * math.exp(scatter * rng.standard_normal()))
        cells = ",".join(f"{c:.2f}" for c in tasks)
        lines.append(f"job{j + 1:0{width}d},{when},{path},{sum(tasks):.2f},{cells}")
    return "\n".join(lines) + "\n"
