"""``photocost new``: the teaching template as a new scenario, with the interview's answers.

The template (``templates/blank.toml``) explains every input; an answer replaces one input's
line, so the explanation above it stays. Answers carry a sigma of :data:`INTERVIEW_SIGMA` of
the value unless the question fixes it (an accuracy class is a requirement, known exactly):
an educated guess, marked "E", that the surveyor should refine.
"""

from __future__ import annotations

import json
import math
import re
from collections.abc import Mapping
from dataclasses import dataclass

from ..core.catalogue import INPUT_SYMBOLS, input_spec
from ..core.errors import LocatedError, Problem
from ..core.plausibility import PLAUSIBLE, broken_text
from ..core.validation import check_value
from .bid_terms import bid_terms
from .scenario import read_project, template_path

__all__ = [
    "INTERVIEW_SIGMA",
    "QUESTIONS",
    "Answer",
    "Question",
    "answer",
    "blank_template",
    "default_for",
    "filled_template",
    "money_default",
    "project_answer",
    "still_to_fill",
    "typed",
]

TEMPLATE = "blank.toml"
#: the sigma an interview's answer gets, as a share of its value
INTERVIEW_SIGMA = 0.10


@dataclass(frozen=True)
class Answer:
    """One input as the interview gave it: value, sigma (None: INTERVIEW_SIGMA of the value)
    and the unit typed (None: the model's unit)."""

    value: float
    sigma: float | None = None
    unit: str | None = None


def blank_template() -> str:
    """The teaching template's text."""
    return template_path(TEMPLATE).read_text(encoding="utf-8")


def _entry(answer: Answer) -> str:
    sigma = abs(answer.value) * INTERVIEW_SIGMA if answer.sigma is None else answer.sigma
    parts = [f"value = {answer.value!r}", f"sigma = {float(f'{sigma:.6g}')!r}"]
    if answer.unit:
        parts.append(f"unit = {json.dumps(answer.unit)}")
    how = "0: a requirement" if answer.sigma == 0 else f"{INTERVIEW_SIGMA:.0%} of the value"
    parts += ['source = "E"', f'note = "photocost new --interview; sigma {how}: refine it"']
    return "{ " + ", ".join(parts) + " }"


def filled_template(
    answers: Mapping[str, Answer], project: Mapping[str, str | int] | None = None
) -> str:
    """The template with each answered input's line replaced, and the project's name, client
    and cost year and the bid's currency filled in."""
    text = blank_template()
    for symbol, answer in answers.items():
        if symbol not in INPUT_SYMBOLS or not math.isfinite(answer.value):
            raise ValueError(f"{symbol}: not an input with a finite value")
        pattern = re.compile(rf"^{symbol} = \{{.*\}}$", re.M)
        text, count = pattern.subn(lambda m, a=answer, s=symbol: f"{s} = {_entry(a)}", text)
        if count != 1:
            raise ValueError(f"{symbol}: the template has no line for it")
    for key, value in (project or {}).items():
        # the first line of the key (the [project] table's; currency is the [bid] table's), a
        # comment after it kept
        line = re.compile(rf'^{key} = (?:"[^"\n]*"|\d+)', re.M)
        text, count = line.subn(
            lambda m, k=key, v=value: f"{k} = {json.dumps(v, ensure_ascii=False)}", text, 1
        )
        if count != 1:
            raise ValueError(f"{key}: the template has no line for it")
    return text


def still_to_fill(text: str) -> list[str]:
    """The inputs a scenario text still marks ``nan``, in catalogue order."""
    found = set(re.findall(r"^(\w+) = \{ value = nan\b", text, re.M))
    return [s for s in INPUT_SYMBOLS if s in found]


@dataclass(frozen=True)
class Question:
    """One question of the interview: the input it answers, how it is asked, a default as a
    person types it (a number and maybe a unit)."""

    symbol: str
    text: str
    default: str

    @property
    def example(self) -> str:
        """How the answer is typed, as the question shows it ("e.g. 20 km")."""
        shown = re.search(r"\((e\.g\. [^)]*)\)", self.text)
        return shown.group(1) if shown else f"e.g. {self.default}"

    @property
    def prompt(self) -> str:
        """The question with the unit its bare number is read in (the model's, from the
        catalogue; the accuracy as 1:N)."""
        unit = "as 1:N" if self.symbol == "AE" else input_spec(self.symbol).unit
        return f"{self.text}, {unit}"


#: the interview: the inputs that differ most from project to project, in a surveyor's order
QUESTIONS = (
    Question("A", "Project area (e.g. 30 km2, 3000 ha, 12 sq mi)", "30 km2"),
    Question("AE", "Accuracy between adjacent points (e.g. 1:50,000)", "1:50,000"),
    Question("NSJ", "New points to position", "60"),
    Question("NSI", "Existing control points you can use", "10"),
    Question("SD", "Spacing between the new points (e.g. 700 m, 0.7 km)", ""),
    Question("DGT", "Road distance, office to the project, one way (e.g. 50 km, 30 mi)", "50 km"),
    Question("DAC", "Air distance, airfield to the project's centre (e.g. 20 km)", "20 km"),
    Question("CAH", "Aircraft cost per hour", "1000"),
    Question("DCTC", "Targeting crew cost per day", "450"),
    Question("CPOP", "Photogrammetric office cost per person-day", "180"),
)

_TYPED = re.compile(r"^\s*([-+]?(?:\d{1,3}(?:,\d{3})+|\d+)(?:\.\d+)?(?:[eE][-+]?\d+)?)\s*(.*?)\s*$")


def typed(text: str) -> tuple[float, str | None]:
    """A number and its unit as a person types them: ``30 km2`` → (30.0, "km2"), ``50000`` →
    (50000.0, None); thousands separators are commas, the decimal point a point."""
    match = _TYPED.match(text)
    if not match:
        raise ValueError(f"{text!r} is not a number with an optional unit (30 km2, 1.5, 12,000)")
    number, unit = match.groups()
    if re.match(r"^,\d", unit):
        raise ValueError(f"{text!r} is not a number: write the decimal point (0.5), not a comma")
    return float(number.replace(",", "")), unit or None


_ONE_IN = re.compile(r"^\s*1\s*:\s*")


def answer(question: Question, text: str) -> Answer:
    """The answer ``text`` gives ``question`` (ValueError with the reason when it gives none).

    The rules are the scenario's own (:func:`~photocost.core.validation.check_value`, on the
    value in the model's unit), and a value that looks like a unit mistake (the estimate's
    plausibility warning) is asked again too: the interview is where it is cheapest to fix.
    """
    from .units import UnitError, to_model_unit

    symbol = question.symbol
    if symbol == "AE":  # asked as 1:N, an accuracy class: exact
        n, unit = typed(_ONE_IN.sub("", text, count=1))
        if unit is not None or n < 1:
            raise ValueError("give the accuracy as 1:N, N a number of at least 1 (1:50,000)")
        value, unit, model_value, sigma = 1 / n, None, 1 / n, 0.0
    else:
        value, unit = typed(text)
        model_value, sigma = value, None
        if unit is not None:
            try:
                model_value = to_model_unit(symbol, value, 0.0, unit)[0]
            except UnitError as exc:
                raise ValueError(str(exc)) from exc
    problems: list[Problem] = []
    check_value(symbol, model_value, problems)
    if problems:
        raise ValueError(f"{problems[0].rule}: {text!r} is not one")
    if symbol in PLAUSIBLE and (mistake := broken_text(symbol, model_value)):
        raise ValueError(f"{mistake} Type it again with its unit ({question.example}).")
    return Answer(value, sigma, unit)


def project_answer(key: str, text: str) -> str | int:
    """An answer about the project (``cost_year``) or the bid (``currency``), checked by the
    scenario's own readers (ValueError with their rule)."""
    problems: list[Problem] = []
    if key == "cost_year":
        value: str | int = int(text) if re.fullmatch(r"\s*\d+\s*", text) else text
        read_project({"cost_year": value}, problems)
    else:
        value = text.strip()
        bid_terms({key: value}, problems)
    if problems:
        raise ValueError(f"{problems[0].rule}: {text!r} is not one")
    return value


#: the year of the interview's money defaults: the paper's Ada County rates
DEFAULTS_YEAR = 1978


def money_default(question: Question, cost_year: int) -> tuple[str, str] | None:
    """A money question's default in the cost year's money and the words that mark it so: the
    paper's 1978 rate escalated by the CPI-U (to the index's latest year when the cost year
    is beyond it); ``None`` for a question that is not money."""
    if not input_spec(question.symbol).unit.startswith("$"):
        return None
    from .escalation import index_value, latest_year

    to_year = min(cost_year, latest_year())
    try:
        factor = index_value(to_year) / index_value(DEFAULTS_YEAR)
    except LocatedError:  # a year the index does not hold: the paper's rate, said so
        return question.default, f"the paper's {DEFAULTS_YEAR} rate"
    beyond = ", the index's latest year" if to_year < cost_year else ""
    words = f"the paper's {DEFAULTS_YEAR} rate in {to_year} money by the CPI-U{beyond}"
    return f"{float(question.default) * factor:.0f}", words


def default_for(
    question: Question, answers: Mapping[str, Answer], cost_year: int | None = None
) -> str:
    """A question's default; the spacing's follows from the area and the points (√(A/n)); a
    money question's is in the ``cost_year``'s money (:func:`money_default`)."""
    if cost_year is not None and (money := money_default(question, cost_year)) is not None:
        return money[0]
    if question.symbol != "SD" or "A" not in answers or "NSJ" not in answers:
        return question.default
    from .units import to_model_unit

    area = answers["A"]
    m2 = to_model_unit("A", area.value, 0.0, area.unit)[0] if area.unit else area.value
    points = max(answers["NSJ"].value, 1)
    return f"{math.sqrt(m2 / points):.0f} m"
