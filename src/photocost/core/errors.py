"""The model's exceptions: the one base class, the inputs' and the scenario file's.

The errors of the other facets (files at the boundary, the GPS planning, bids, the add-in)
are declared where they are raised, each a :class:`PhotocostError` paired with a builtin.

Errors carry their data in fields and build their message from them, so a caller can show the
message as it is or act on the fields (the CLI prints the message; a test checks the fields).
"""

from __future__ import annotations

from dataclasses import dataclass

__all__ = [
    "InputError",
    "LocatedError",
    "PhotocostError",
    "Problem",
    "SamplingError",
    "ScenarioFileError",
]


class PhotocostError(Exception):
    """Base class of every error photocost raises on purpose.

    A subclass keeps its data in fields and builds :attr:`message` from them.
    """

    @property
    def message(self) -> str:
        return super().__str__()

    def __str__(self) -> str:
        return self.message


@dataclass(frozen=True)
class Problem:
    """One thing wrong with one input: which input, the value found, and the rule it breaks."""

    input: str
    value: object
    rule: str

    @property
    def message(self) -> str:
        return f"{self.input} = {_show(self.value)}: {self.rule}"

    def __str__(self) -> str:
        return self.message


def _show(value: object) -> str:
    if value is None:
        return "(missing)"
    if isinstance(value, str):
        return repr(value)
    if isinstance(value, float):
        return f"{value:g}"
    return str(value)


class InputError(PhotocostError, ValueError):
    """Inputs refused: every problem found, not only the first."""

    def __init__(self, problems: list[Problem] | tuple[Problem, ...], origin: str = "") -> None:
        self.problems = tuple(problems)
        self.origin = origin
        super().__init__(self.message)

    @property
    def message(self) -> str:
        where = f" in {self.origin}" if self.origin else ""
        count = len(self.problems)
        head = f"{count} problem{'s' if count != 1 else ''} with the inputs{where}:"
        return "\n".join([head, *(f"  - {p.message}" for p in self.problems)])


class LocatedError(PhotocostError):
    """An error about one thing (a file, an argument, an exposure): where, and the reason."""

    template = "{where}: {reason}"

    def __init__(self, where: str, reason: str) -> None:
        self.where = where
        self.reason = reason
        super().__init__(self.message)

    @property
    def path(self) -> str:
        """For errors about a file: its path."""
        return self.where

    @property
    def message(self) -> str:
        return self.template.format(where=self.where, reason=self.reason)


class ScenarioFileError(LocatedError, OSError):
    """A scenario file that cannot be read or parsed at all."""

    template = "cannot read scenario {where}: {reason}"


class SamplingError(PhotocostError, ValueError):
    """An input whose normal puts too little probability inside its valid range to sample."""

    def __init__(self, symbol: str, value: float, sigma: float, rule: str) -> None:
        self.symbol = symbol
        self.value = value
        self.sigma = sigma
        self.rule = rule
        super().__init__(self.message)

    @property
    def message(self) -> str:
        return (
            f"{self.symbol} = {self.value:g} ± {self.sigma:g}: too little of that normal lies "
            f"in the input's valid range ({self.rule}) for Monte Carlo to sample it"
        )
