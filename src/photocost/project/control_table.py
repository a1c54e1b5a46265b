"""A scenario's ``[control]`` table: how the block's control is got, and what a method by GPS
costs (Iowa DOT HR-342; docs/model.md, "Control by GPS").

::

    [control]
    method = "airborne GPS"     # "conventional" (the paper), "GPS ground control", "airborne GPS"
    CGR = { value = 60, sigma = 15 }     # each of the method's inputs as any input is given

``"conventional"``, like no table at all, is the paper: the block tied to the NSI existing
control points. A method by GPS states its inputs (the catalogue's GPS_INPUTS; its own list in
``core.control.METHODS``): the ground control it needs (NGPS, by default the report's count)
and the airborne cut of aerial triangulation (ATC, by default the report's 25 %) may be left
out; the firm's costs and rates may not. Inputs of another method may be given too: they are
kept for the alternatives (``compare --methods``), and the method's own are priced.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field, replace
from typing import Any

from ..core.catalogue import GPS_SYMBOLS, input_spec
from ..core.control import AIRBORNE, CONVENTIONAL, GPS_CONTROL, METHODS, ground_control_needed
from ..core.errors import Problem
from ..core.validation import brief
from .fields import unknown
from .input_value import InputValue

__all__ = ["Control", "control_defaults", "missing_problems", "read_control"]

#: the table's keys: the method, then the inputs a method by GPS may state
_KEYS = ("method", *GPS_SYMBOLS)
#: the report's cut of aerial triangulation by airborne GPS (its summary, §1): 25 %; its
#: sigma is photocost's reading of a planning estimate (the report gives no range)
REPORT_CUT = 0.25
REPORT_CUT_SIGMA = 0.10


@dataclass(frozen=True)
class Control:
    """The block's control: its ``method`` and the inputs ``[control]`` gives (by symbol, each
    read as an input is)."""

    method: str = CONVENTIONAL
    given: Mapping[str, InputValue] = field(default_factory=dict)

    @property
    def inputs(self) -> dict[str, InputValue]:
        """The inputs given, and the method's defaults for those left out, in catalogue order."""
        merged = {**control_defaults(self.method), **self.given}
        return {symbol: merged[symbol] for symbol in GPS_SYMBOLS if symbol in merged}

    def priced(self) -> dict[str, InputValue]:
        """The inputs the method prices, in catalogue order: none conventionally."""
        inputs = self.inputs
        return {symbol: inputs[symbol] for symbol in METHODS[self.method] if symbol in inputs}

    def as_method(self, method: str) -> Control:
        """The same inputs under another method (its own defaults where they are left out)."""
        return Control(method, self.given)

    def missing(self) -> tuple[str, ...]:
        """The inputs the method needs that are neither given nor defaulted."""
        inputs = self.inputs
        return tuple(symbol for symbol in METHODS[self.method] if symbol not in inputs)


def missing_problems(controls: Sequence[Control]) -> list[Problem]:
    """A problem for each input one of ``controls`` needs and lacks, naming every method
    that needs it ("missing: GPS ground control and airborne GPS need ...")."""
    needs: dict[str, list[str]] = {}
    for control in controls:
        for symbol in control.missing():
            needs.setdefault(symbol, []).append(control.method)
    problems = []
    for symbol, methods in needs.items():
        spec, verb = input_spec(symbol), "needs" if len(methods) == 1 else "need"
        rule = (
            f"missing: {' and '.join(methods)} {verb} {spec.meaning} in {spec.unit} "
            "(templates/gps_control_2024.toml states each; compare --control takes such a file)"
        )
        problems.append(Problem(f"control.{symbol}", None, rule))
    return problems


def control_defaults(method: str) -> dict[str, InputValue]:
    """The inputs a method may leave out, as the report gives them: the ground control its
    block needs (HR-342 §7: six GPS points; none with GPS camera positions at the model's
    67 % coverage) and, airborne, the report's 25 % cut of aerial triangulation."""
    defaults: dict[str, InputValue] = {}
    if "NGPS" in METHODS[method]:
        points = ground_control_needed(2, 2, method)  # a block: the model flies 2 strips or more
        defaults["NGPS"] = InputValue(float(points), 0.0, note=_NGPS_NOTE[method])
    if method == AIRBORNE:
        defaults["ATC"] = InputValue(REPORT_CUT, REPORT_CUT_SIGMA, note=_CUT_NOTE)
    return defaults


_NGPS_NOTE = {
    GPS_CONTROL: "HR-342 §7: six GPS ground control points for block triangulation",
    AIRBORNE: "HR-342 §7: none with GPS camera positions at 60 % forward and lateral overlap",
}
_CUT_NOTE = "HR-342, summary: airborne GPS cuts aerial triangulation by 25 % (sigma: photocost's)"


def read_control(
    raw: Any, read_input: Callable[[str, Any, list[Problem]], Any], problems: list[Problem]
) -> Control:
    """The ``[control]`` table (the paper's conventional control without one), each input read
    by ``read_input`` (the scenario's reader of an input), problems appended."""
    if raw is None:
        return Control()
    if not isinstance(raw, Mapping):
        problems.append(
            Problem("[control]", brief(raw), 'must be a table: method = "airborne GPS", ...')
        )
        return Control()
    method = raw.get("method", CONVENTIONAL)
    if method not in METHODS:
        rule = unknown(str(method), tuple(METHODS), "method")
        problems.append(Problem("control.method", brief(method), rule))
        method = CONVENTIONAL
    inputs: dict[str, Any] = {}
    for key, entry in raw.items():
        if key == "method":
            continue
        if key not in _KEYS:
            problems.append(Problem(f"control.{key}", brief(entry), unknown(key, _KEYS, "key")))
            continue
        start = len(problems)
        parsed = read_input(key, entry, problems)
        problems[start:] = [replace(p, input=f"control.{p.input}") for p in problems[start:]]
        if parsed is not None:
            inputs[key] = parsed
    control = Control(method, inputs)
    given = {f"control.{key}" for key in raw}  # given but refused: its problem is said above
    problems += [p for p in missing_problems([control]) if p.input not in given]
    return control
