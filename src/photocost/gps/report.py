"""The GPS-era planning results as text and CSV for a person or a program."""

from __future__ import annotations

import csv
import io

from ..project.numbers import money, number, percent
from .camera import CameraPosition
from .flightplan import FLIGHT_INPUTS, ControlRow, FlightPlan
from .savings import BASELINE_PARTS

__all__ = ["flightplan_text", "positions_csv", "savings_text"]


def flightplan_text(
    plan: FlightPlan,
    control: dict[str, list[ControlRow]],
    values: dict,
    title: str = "Flight plan (Iowa DOT HR-342 §4.5)",
) -> str:
    """The plan, its inputs and its control plan, under ``title``."""
    lines = [title]
    lines += [
        f"  {k:>3} = {number(values[k])} {FLIGHT_INPUTS[k][1]}: {FLIGHT_INPUTS[k][0]}"
        for k in FLIGHT_INPUTS
    ]
    lines += [
        "",
        f"  photo ground side F = H/f·D   {number(plan.F, 5)} m",
        f"  photo scale f/H               1 : {plan.scale**-1:,.0f}",
        f"  strips                        {number(plan.strips_exact, 4)} → {plan.strips}",
        f"  photos per strip              {number(plan.photos_per_strip_exact, 4)} → "
        f"{plan.photos_per_strip}",
        f"  photos in all                 {plan.photos:,}",
        f"  flight-line length            {plan.line_length:,.0f} m",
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
