"""What the model, the error routine and the Monte Carlo read of one job, as one object.

A job is its inputs' values and sigmas (keyed by the paper's symbols), the block it is laid out
on, how its inputs are drawn (distributions and groups) and the firm's calibration. Every
argument but the first two defaults to the paper: ``Job(values, sigmas)`` is the paper's
square, independent normals, uncalibrated.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field

from .calibration import Calibration
from .draws import Draws
from .model import Shape

__all__ = ["Job"]


@dataclass(frozen=True)
class Job:
    """One job's inputs: ``values`` and ``sigmas`` by symbol, the block ``shape`` (``None``:
    the paper's square), the ``draws`` (independent normals by default) and the firm's
    ``calibration`` (``None``: the model's costs as they are)."""

    values: Mapping[str, float]
    sigmas: Mapping[str, float]
    shape: Shape | None = None
    draws: Draws = field(default_factory=Draws)
    calibration: Calibration | None = None
