"""The GPS-era planning results as text and CSV for a person or a program."""

from __future__ import annotations

import csv
import io
from collections.abc import Mapping

from ..core.savings import BASELINE_PARTS
from ..project.numbers import money, number, percent
from ..project.units import us_length
from .camera import CameraPosition
from .flightplan import FLIGHT_INPUTS, ControlRow, FlightPlan

__all__ = ["flightplan_text", "positions_csv", "savings_text"]


def flightplan_text(
    plan: FlightPlan,
    control: dict[str, list[ControlRow]],
    values: dict,
    title: str = "Flight plan (Iowa DOT HR-342 §4.5)",
    us: bool = False,
    meanings: Mapping[str, str] | None = None,
) -> str:
    """The plan, its inputs and its control plan, under ``title``; a US job's lengths (its
    [bid] units) in miles, feet and inches beside their metres; ``meanings``: an input's
    words where they are not the plan's own (the model's flight: the extent flown)."""

    def length(metres: float, digits: int = 6, along: bool = False) -> str:
        shown = f"{number(metres, digits)} m"
        if not us:
            return shown
        if metres < 1:  # the camera's focal length and format: mm, as a camera is named
            return f"{us_length(metres, lambda x: number(x, 3), 'in')} ({number(metres * 1000)} mm)"
        unit = "mi" if along else "ft"  # along the lines: miles
        return f"{us_length(metres, lambda x: number(x, digits), unit)} ({shown})"

    lines = [title]
    for k, (meaning, unit, *_) in FLIGHT_INPUTS.items():
        meaning = (meanings or {}).get(k, meaning)
        shown = length(values[k], along=k == "L") if unit == "m" else f"{number(values[k])} {unit}"
        lines.append(f"  {k:>3} = {shown}: {meaning}")
    lines += [
        "",
        f"  photo ground side F = H/f·D   {length(plan.F, 5)}",
        f"  photo scale f/H               1 : {plan.scale**-1:,.0f}",
        f"  strips                        {number(plan.strips_exact, 4)} → {plan.strips}",
        f"  photos per strip              {number(plan.photos_per_strip_exact, 4)} → "
        f"{plan.photos_per_strip}",
        f"  photos in all                 {plan.photos:,}",
        f"  flight-line length            {length(plan.line_length, along=True)}",
        "  (counts are whole numbers in practice: rounded up)",
    ]
    for name, rows in control.items():
        lines += ["", f"Control plan, {name} (conventional → with GPS)"]
        lines += [f"  {r.item:<48} {r.conventional:>6,} → {r.gps:>6,}   {r.rule}" for r in rows]
    return "\n".join(lines)


def positions_csv(positions: list[CameraPosition], method: str) -> str:
    out = io.StringIO()
    writer = csv.writer(out, lineterminator="\n")
    writer.writerow(["time", "x", "y", "z", f"{method}_minus_other_m"])
    for p in positions:
        writer.writerow(
            [repr(p.time), f"{p.x:.5f}", f"{p.y:.5f}", f"{p.z:.5f}", f"{p.method_difference:.5f}"]
        )
    return out.getvalue()


def savings_text(table: dict[str, dict[str, float]], currency: str = "$") -> str:
    """The savings table, in the scenario's ``currency``."""
    base = sum(table["conventional"].values())
    head = (
        f"  {'scenario':<28}"
        + "".join(f"{c:>22}" for c in BASELINE_PARTS)
        + f"{'total':>12}{'saving':>9}"
    )
    lines = ["What GPS saves (Iowa DOT HR-342's estimates; planning percentages)", head]
    for name, parts in table.items():
        total = sum(parts.values())
        lines.append(
            f"  {name:<28}"
            + "".join(f"{money(parts[c], currency):>22}" for c in BASELINE_PARTS)
            + f"{money(total, currency):>12}{percent(100 * (1 - total / base)):>9}"
        )
    return "\n".join(lines)
