"""Scenario files: one project's metadata and its 37 inputs as value ± 1-sigma.

A scenario is TOML in the shape of ``templates/ada_county_1978.toml``::

    [project]
    name = "..."
    client = "..."
    cost_year = 1978
    notes = "..."

    [inputs]
    AE = { value = 0.000031, sigma = 0.000005, source = "R" }   # source and note optional

Loading validates everything at once and refuses the scenario with one message per problem
(:class:`~photocost.core.errors.InputError`); a file that is not TOML at all is a
:class:`~photocost.core.errors.ScenarioFileError`.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field, replace
from importlib import resources
from pathlib import Path
from typing import Any

from ..boundary.untrusted import read_limited
from ..core.calibration import Calibration
from ..core.catalogue import INPUT_SYMBOLS, SIDES, InputSpec, input_spec
from ..core.distributions import (
    DISTRIBUTIONS,
    KINDS,
    NUMBERS,
    STATED,
    Spread,
    check_spread,
    standard_deviation,
)
from ..core.draws import Draws, Group
from ..core.errors import InputError, Problem, ScenarioFileError
from ..core.job import Job
from ..core.validation import (
    SIZE_ONCE,
    brief,
    check_sigma,
    check_value,
    control_character,
    unknown_rule,
    validate_inputs,
)
from .alternate_files import NESTED, Alternate, read_alternates
from .bid_terms import BidTerms, Firm, bid_terms, firm
from .block import Block, as_input, block_area, read_block
from .calibration_table import read_calibration
from .control_table import Control, read_control
from .correlation_table import read_correlation
from .fields import beside, read_text, unknown, unknown_keys
from .input_value import InputValue
from .toml_errors import explain
from .toml_read import tomllib
from .units import UnitError, to_model_unit

__all__ = [
    "DEFAULT_SCENARIO",
    "InputValue",
    "Project",
    "Scenario",
    "default_scenario",
    "load_control",
    "load_scenario",
    "missing_rule",
    "parse_scenario",
    "read_project",
    "scenario_from_mapping",
    "shown_origin",
    "template_path",
    "validate_inputs",
]

#: The embedded default scenario (the paper's first calibration project).
DEFAULT_SCENARIO = "ada_county_1978.toml"

#: Largest scenario file read, in bytes: a scenario is a few kilobytes.
MAX_SCENARIO_BYTES = 1_000_000

_SOURCES = ("R", "E")
_INPUT_KEYS = ("value", "sigma", "unit", "source", "note", "distribution", "p50", *NUMBERS)


@dataclass(frozen=True)
class Project:
    """What the estimate is for (``extra`` is kept for compatibility: unknown keys are refused)."""

    name: str = "Unnamed project"
    client: str = ""
    cost_year: int | None = None
    notes: str = ""
    client_address: str = ""  # printed under the client's name on the bid
    attention: str = ""  # the person the bid is for
    extra: Mapping[str, Any] = field(default_factory=dict)


@dataclass(frozen=True)
class Scenario:
    """A validated project: metadata plus all 37 inputs."""

    project: Project
    inputs: Mapping[str, InputValue]
    origin: str = ""
    bid: BidTerms = field(default_factory=BidTerms)
    firm: Firm = field(default_factory=Firm)
    block: Block = field(default_factory=Block)
    #: the groups of inputs that move together (``[correlation]``): none, as in the paper
    correlation: tuple[Group, ...] = ()
    #: the firm's cost factors (``[calibration]``): none, as in the paper
    calibration: Calibration | None = None
    #: the scenario file's text as read ("" when made otherwise): where extract writes the
    #: values back, its comments and layout kept; not part of what the scenario means
    text: str = field(default="", compare=False, repr=False)
    #: the block's sides given with an uncertainty of their own (BLOCK_L, BLOCK_W, in m);
    #: none, as in the paper
    sides: Mapping[str, InputValue] = field(default_factory=dict)
    #: how the block's control is got (``[control]``): the paper's conventional control
    control: Control = field(default_factory=Control)
    #: the alternative plans the bid offers (``[bid] alternates``): none
    alternates: tuple[Alternate, ...] = ()

    @property
    def extensions(self) -> dict[str, InputValue]:
        """The inputs beyond the paper's 37 the scenario states (the catalogue's EXTENSIONS),
        in catalogue order: the block's sides given as inputs, then its control method's."""
        return {**self.sides, **self.control.priced()}

    def entries(self) -> dict[str, InputValue]:
        """Every input the job prices, by symbol: the paper's 37, then its extensions."""
        return {**{s: self.inputs[s] for s in INPUT_SYMBOLS}, **self.extensions}

    def values(self) -> dict[str, float]:
        """The input values by symbol, in catalogue order."""
        return {s: self.inputs[s].value for s in INPUT_SYMBOLS}

    def sigmas(self) -> dict[str, float]:
        """The 1-sigma uncertainties by symbol, in catalogue order."""
        return {s: self.inputs[s].sigma for s in INPUT_SYMBOLS}

    @property
    def draws(self) -> Draws:
        """How the Monte Carlo draws the inputs: their distributions and groups."""
        spreads = {s: v.spread for s, v in self.entries().items() if not v.spread.is_normal}
        return Draws(spreads, self.correlation)

    @property
    def job(self) -> Job:
        """What the model, the error routine and the Monte Carlo read of it: values, sigmas
        (the paper's 37, then the extensions stated), the block's shape, the draws and the
        firm's calibration."""
        entries = self.entries()
        values = {s: e.value for s, e in entries.items()}
        sigmas = {s: e.sigma for s, e in entries.items()}
        return Job(values, sigmas, self.block.shape, self.draws, self.calibration)


def shown_origin(origin: str) -> str:
    """Where a scenario came from, as a report shows it: a shipped template by its name, not
    by the installation's path (``ada_county_1978.toml, shipped with photocost``)."""
    path = Path(origin)
    try:
        shipped = template_path(path.name)
    except ScenarioFileError:
        return origin
    same = path.is_file() and path.resolve() == shipped.resolve()
    return f"{path.name}, shipped with photocost" if same else origin


def missing_rule(spec: InputSpec) -> str:
    """What a scenario, or the workbook's check beside an input, says of an input not given."""
    return f"missing: give {spec.meaning} in {spec.unit}"


def template_path(name: str) -> Path:
    """Path of a shipped scenario template (``ada_county_1978.toml``, ``brown_1976.toml``, ...).

    Installed packages carry the templates inside the package; a source checkout (an editable
    install) reads them from the repository's ``templates/`` folder.
    """
    packaged = resources.files("photocost") / "templates" / name
    if packaged.is_file():
        return Path(str(packaged))
    checkout = Path(__file__).resolve().parents[3] / "templates" / name
    if checkout.is_file():
        return checkout
    raise ScenarioFileError(name, "no such template shipped with photocost")


def default_scenario() -> Scenario:
    """The embedded default scenario: Ada County, Idaho (NOS, 1978)."""
    return load_scenario(template_path(DEFAULT_SCENARIO))


def load_scenario(path: str | Path, plans: Callable[[str], Scenario] | None = None) -> Scenario:
    """Read, parse and validate a scenario file (``plans``: as :func:`scenario_from_mapping`)."""
    path = Path(path)
    if path.suffix.lower() in (".xlsx", ".xlsm"):
        raise ScenarioFileError(
            str(path),
            "a workbook, not a scenario file: photocost extract FILE -o job.toml writes the "
            "scenario it holds (and build --from FILE rebuilds it)",
        )
    try:
        text = read_limited(path, MAX_SCENARIO_BYTES).decode("utf-8")
    except ValueError as exc:
        if isinstance(exc, UnicodeDecodeError):
            raise ScenarioFileError(str(path), f"not UTF-8 text ({exc.reason})") from exc
        raise ScenarioFileError(str(path), f"{exc}: not a scenario file") from exc
    except UnicodeDecodeError as exc:
        raise ScenarioFileError(str(path), f"not UTF-8 text ({exc.reason})") from exc
    except OSError as exc:
        if isinstance(exc, ScenarioFileError):
            raise
        raise ScenarioFileError(str(path), exc.strerror or str(exc)) from exc
    return parse_scenario(text, origin=str(path), plans=plans)


def load_control(path: str | Path) -> Control:
    """A ``[control]`` table in a file of its own (``templates/gps_control_2024.toml``): the
    control methods' inputs that ``compare --control`` gives a plan, read and refused as a
    scenario's are; a file with any other table is refused."""
    path = Path(path)
    try:
        text = read_limited(path, MAX_SCENARIO_BYTES).decode("utf-8").removeprefix("\ufeff")
        data = tomllib.loads(text)
    except (OSError, ValueError) as exc:  # unreadable, not UTF-8, not TOML
        if isinstance(exc, tomllib.TOMLDecodeError):
            raise ScenarioFileError(str(path), explain(text, str(exc))) from exc
        raise ScenarioFileError(str(path), getattr(exc, "strerror", None) or str(exc)) from exc
    problems = [
        Problem(f"[{key}]", brief(data[key]), "a control file holds a [control] table only")
        for key in data
        if key != "control"
    ]
    if "control" not in data:
        problems.append(Problem("[control]", None, "missing: the file's [control] table"))
    control = read_control(data.get("control"), _read_input, problems)
    if problems:
        raise InputError(problems, str(path))
    return control


def parse_scenario(
    text: str, origin: str = "<scenario>", plans: Callable[[str], Scenario] | None = None
) -> Scenario:
    """Parse and validate scenario TOML given as text (``plans``: as
    :func:`scenario_from_mapping`)."""
    text = text.removeprefix("\ufeff")  # a byte-order mark, as some Windows editors write
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise ScenarioFileError(origin, explain(text, str(exc))) from exc
    except RecursionError as exc:
        raise ScenarioFileError(origin, "not a scenario: tables nested too deeply") from exc
    except ValueError as exc:  # an integer longer than Python converts (4,300 digits)
        raise ScenarioFileError(
            origin, "not a scenario: a number too long to read (more than 4,300 digits)"
        ) from exc
    return replace(scenario_from_mapping(data, origin, plans), text=text)


def scenario_from_mapping(
    data: Mapping[str, Any],
    origin: str = "<scenario>",
    plans: Callable[[str], Scenario] | None = None,
) -> Scenario:
    """Build a scenario from parsed TOML (or any mapping of the same shape), validating all;
    ``plans`` gives the plan of each alternate ``[bid] alternates`` names (by default its file,
    read beside ``origin``)."""
    problems: list[Problem] = []
    for key in data:
        if key not in TABLES:
            problems.append(Problem(f"[{key}]", brief(data[key]), unknown(key, TABLES, "table")))
    project = read_project(data.get("project", {}), problems)
    bid = bid_terms(data.get("bid"), problems)
    bidder = firm(data.get("firm"), problems)
    raw_inputs = data.get("inputs")
    if not isinstance(raw_inputs, Mapping):
        problems.append(Problem("[inputs]", raw_inputs, "the scenario needs an [inputs] table"))
        raise InputError(problems, origin)

    shape = read_block(data.get("block"), problems)
    inputs: dict[str, InputValue] = {}
    for symbol, entry in raw_inputs.items():
        if symbol not in INPUT_SYMBOLS:
            problems.append(Problem(symbol, brief(entry), unknown_rule(symbol)))
            continue
        if symbol == "A":  # with a block, its length × width (docs/model.md, "Blocks")
            entry = block_area(entry, shape, problems)
        parsed = _read_input(symbol, entry, problems)
        if parsed is not None:
            inputs[symbol] = parsed
    if "A" in inputs and shape.area is not None:  # the product itself, not its round trip
        inputs["A"] = replace(inputs["A"], value=shape.area)
    for symbol in INPUT_SYMBOLS:
        if symbol not in raw_inputs:
            spec = input_spec(symbol)
            problems.append(Problem(symbol, None, missing_rule(spec)))
    sides = _uncertain_sides(data.get("block"), shape, problems)
    if sides and "A" in inputs and inputs["A"].sigma:
        typed = raw_inputs["A"].get("sigma") if isinstance(raw_inputs["A"], Mapping) else None
        problems.append(Problem("A.sigma", typed, SIZE_ONCE))
    groups = read_correlation(data.get("correlation"), problems)
    calibration = read_calibration(data.get("calibration"), origin, problems)
    control = read_control(data.get("control"), _read_input, problems)
    alternates = read_alternates(bid.alternates, plans or _beside(origin), problems)
    if problems:
        raise InputError(problems, origin)
    return Scenario(
        project,
        inputs,
        origin,
        bid,
        bidder,
        shape,
        groups,
        calibration,
        sides=sides,
        control=control,
        alternates=alternates,
    )


def _beside(origin: str) -> Callable[[str], Scenario]:
    """An alternate's plan from its file, beside the scenario file ``origin`` (the plan's
    own alternates refused, never read: no chain, no cycle)."""
    return lambda name: load_scenario(beside(origin) / name, plans=_nested)


def _nested(name: str) -> Scenario:
    raise InputError([Problem("bid.alternates", name, NESTED)])


def _uncertain_sides(raw: Any, block: Block, problems: list[Problem]) -> dict[str, InputValue]:
    """The block's sides when either is given as an input is, with a sigma (0 too: a sigma
    to edit in the workbook) or a distribution: both inputs of their own (BLOCK_L, BLOCK_W,
    in m; such a side read as any input is, its problems named by the side's key; the other
    exact); none when neither is, which is the block as before."""
    if not block.given or not isinstance(raw, Mapping):
        return {}
    sides: dict[str, InputValue] = {}
    stated = False
    for key, symbol in SIDES.items():
        metres, unit = float(getattr(block, key)), getattr(block, f"{key}_unit")
        sides[symbol] = InputValue(metres, 0.0, unit=unit)
        entry = raw.get(key)
        if not as_input(entry):
            continue
        stated = True
        start = len(problems)
        parsed = _read_input(symbol, entry, problems)
        problems[start:] = [
            replace(p, input=p.input.replace(symbol, f"block.{key}", 1)) for p in problems[start:]
        ]
        if parsed is not None:  # the side's metres as the block holds them, to the last bit
            sides[symbol] = replace(parsed, value=metres)
    return sides if stated else {}


#: the tables a scenario may hold
TABLES = ("project", "firm", "bid", "block", "inputs", "correlation", "calibration", "control")


def read_project(raw: Any, problems: list[Problem]) -> Project:
    """The ``[project]`` table of a scenario, problems appended."""
    if not isinstance(raw, Mapping):
        problems.append(Problem("[project]", brief(raw), "must be a table of name, client, ..."))
        return Project()
    known = ("name", "client", "cost_year", "notes", "client_address", "attention")
    unknown_keys("project", raw, known, problems)
    texts = {
        key: read_text("project", raw, key, "", problems, one_line=key == "attention")
        for key in ("name", "client", "notes", "client_address", "attention")
    }
    year = raw.get("cost_year")
    if year is not None and (
        isinstance(year, bool) or not isinstance(year, int) or not 1000 <= year <= 3000
    ):
        problems.append(Problem("project.cost_year", year, "must be a whole year such as 1978"))
        year = None
    return Project(
        name=texts["name"] or Project.name,
        client=texts["client"],
        cost_year=year,
        notes=texts["notes"],
        client_address=texts["client_address"],
        attention=texts["attention"],
    )


def _read_input(symbol: str, entry: Any, problems: list[Problem]) -> InputValue | None:
    if not isinstance(entry, Mapping):
        problems.append(
            Problem(symbol, brief(entry), "must be a table { value = ..., sigma = ... }")
        )
        return None
    for key in entry:
        if key not in _INPUT_KEYS:
            problems.append(
                Problem(
                    f"{symbol}.{key}",
                    brief(entry[key]),
                    "unknown key: use value, sigma, unit, source, note, distribution, min, max, "
                    "p10, p50 or p90",
                )
            )
    start = len(problems)
    kind = _read_kind(symbol, entry.get("distribution"), problems)
    raw_value, raw_sigma, unit = entry.get("value"), entry.get("sigma"), entry.get("unit")
    raw_value = _median(symbol, kind, raw_value, entry.get("p50"), problems)
    stated = kind in STATED
    if stated and raw_sigma is None:
        raw_sigma = 0  # computed from the distribution's own numbers below
    raw_spread = {key: entry.get(key) for key in NUMBERS}
    if unit is not None:
        if not isinstance(unit, str):
            problems.append(Problem(f"{symbol}.unit", brief(unit), 'must be text such as "km2"'))
            return None
        if _is_number(raw_value) and _is_number(raw_sigma):
            try:
                raw_value, raw_sigma = to_model_unit(symbol, raw_value, raw_sigma, unit)
                raw_spread = {
                    key: to_model_unit(symbol, x, 0, unit)[0] if _is_number(x) else x
                    for key, x in raw_spread.items()
                }
            except UnitError as exc:
                problems.append(Problem(f"{symbol}.unit", unit, str(exc)))
                return None
    checked = len(problems)
    value = check_value(symbol, raw_value, problems)
    sigma = check_sigma(symbol, raw_sigma, problems)
    if unit is not None:  # each refused number in the model's unit, and as typed
        typed = {
            symbol: entry.get("value", entry.get("p50")),
            f"{symbol}.sigma": entry.get("sigma"),
        }
        problems[checked:] = [_as_typed(p, typed, unit, symbol) for p in problems[checked:]]
    spread = _read_spread(symbol, kind, raw_spread, problems)
    source = entry.get("source")
    if source is not None and source not in _SOURCES:
        problems.append(
            Problem(
                f"{symbol}.source", source, 'must be "R" (reference) or "E" (educated estimate)'
            )
        )
    note = entry.get("note")
    if note is not None and not isinstance(note, str):
        problems.append(Problem(f"{symbol}.note", note, "must be text"))
    elif note is not None and (bad := control_character(note)) is not None:
        problems.append(Problem(f"{symbol}.note", note, bad))
    if len(problems) > start or value is None or sigma is None or spread is None:
        return None
    spec = input_spec(symbol)
    typed_sigma = entry.get("sigma") if stated else sigma
    check_spread(spec, value, typed_sigma, spread, problems)
    if len(problems) > start:
        return None
    if stated:
        sigma = standard_deviation(spec, value, sigma, spread)
    return InputValue(value, sigma, source, note, unit, spread)


def _as_typed(problem: Problem, typed: Mapping[str, Any], unit: str, symbol: str) -> Problem:
    """``problem`` about a number typed in ``unit`` (the model's number, which its rule is
    about), saying how it was typed: "R.sigma = -8.04672: … (typed as -5 mph)"."""
    number = typed.get(problem.input)
    if not _is_number(number) or not _is_number(problem.value):
        return problem
    return replace(problem, rule=f"{problem.rule} (typed as {number:g} {unit})")


def _median(symbol: str, kind: str, value: Any, p50: Any, problems: list[Problem]) -> Any:
    """A quantile-given input's value is its P50: ``p50`` may stand for it, not contradict it."""
    if p50 is None:
        return value
    if not DISTRIBUTIONS[kind].p50_is_value:
        problems.append(Problem(f"{symbol}.p50", brief(p50), f"not a parameter of a {kind} input"))
    elif value is not None and value != p50:
        problems.append(
            Problem(
                f"{symbol}.p50",
                brief(p50),
                f"a quantile-given input's P50 is its value ({brief(value)}): give one of them",
            )
        )
    return p50 if value is None else value


def _read_kind(symbol: str, raw: Any, problems: list[Problem]) -> str:
    """The input's distribution's name (normal when not given)."""
    if raw is None:
        return "normal"
    if raw not in KINDS:
        problems.append(
            Problem(f"{symbol}.distribution", brief(raw), unknown(str(raw), KINDS, "distribution"))
        )
        return "normal"
    return str(raw)


def _read_spread(
    symbol: str, kind: str, raw: Mapping[str, Any], problems: list[Problem]
) -> Spread | None:
    """The distribution's numbers, each a finite number if given."""
    numbers: dict[str, float | None] = {}
    for key, x in raw.items():
        if x is None:
            numbers[key] = None
        elif not _is_number(x) or not math.isfinite(float(x)):
            problems.append(Problem(f"{symbol}.{key}", brief(x), "must be a finite number"))
            return None
        else:
            numbers[key] = float(x)
    return Spread(kind, **numbers)


def _is_number(raw: Any) -> bool:
    return isinstance(raw, (int, float)) and not isinstance(raw, bool)
