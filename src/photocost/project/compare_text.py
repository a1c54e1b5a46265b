"""A comparison of plans as a report: each plan's price, then each alternative's difference."""

from __future__ import annotations

from collections.abc import Sequence

from ..core.catalogue import input_spec
from .compare import Comparison, Difference
from .numbers import money, percent

__all__ = ["comparison_text"]


def _signed(value: float | None, currency: str) -> str:
    if value is None or value != value:
        return "–"
    return ("+" if value > 0 else "−" if value < 0 else "") + money(abs(value), currency)


def _shown(value: float | None, currency: str) -> str:
    return "beyond every priced trial" if value is None else money(value, currency)


def _share(value: float, base: float) -> str:
    """A difference as a signed share of the base plan's TPCOST."""
    return ("+" if value > 0 else "−" if value < 0 else "") + percent(100 * abs(value) / base)


def _difference_lines(d: Difference, currency: str, base: float) -> list[str]:
    lines = [
        f"  {d.name} − {d.against}: P10 {_signed(d.p10, currency)}, P50 "
        f"{_signed(d.p50, currency)}, P90 {_signed(d.p90, currency)} (sd {money(d.sd, currency)});"
        f" cheaper in {percent(100 * d.chance_cheaper)} of the trials",
    ]
    if d.paired < d.trials:
        lines.append(
            f"    over the {d.paired:,} trials both price ({d.trials - d.paired:,} one or both "
            "cannot: an unpriced trial costs more than every priced one)"
        )
    if d.hr342 is not None:
        lines += [
            f"    HR-342's estimate: {_signed(d.hr342, currency)} ({_share(d.hr342, base)} of the "
            f"base), against the model's P50 {_signed(d.p50, currency)} ({_share(d.p50, base)}):",
            "      its percentages (not a cost model) on the base's ground control (targeting,",
            "      planning, monumentation) and aerial triangulation (measurement, reduction, ...)",
        ]
    tasks = [f"{task} {_signed(v, currency)}" for task, v in d.by_task.items() if v]
    lines.append("    by task (the mean difference): " + ("; ".join(tasks) or "none"))
    if d.drivers:
        lines.append("    what drives it (rank correlation with the difference):")
        lines += [
            f"      {'−' if r < 0 else '+'}{abs(r):.2f}  {input_spec(s).label}"
            for s, r in d.drivers.items()
        ]
    return lines


def comparison_text(result: Comparison, currency: str = "$", notes: Sequence[str] = ()) -> str:
    """The report ``photocost compare`` prints, ``notes`` (how a plan was made) under its
    first line."""
    width = max(len(p.name) for p in result.plans)
    lines = [
        f"photocost compare: {len(result.plans)} plans on the same {result.trials:,} trials "
        f"(seed {result.seed}; every shared input drawn alike in each)",
        *(f"  ({note})" for note in notes),
        "",
        f"  {'plan':<{width}}  {'TPCOST ± sigma':>24}  {'P50':>14}  {'P80':>14}",
    ]
    for p in result.plans:
        priced = f"{money(p.tpcost, currency)} ± {money(p.sigma, currency)}"
        lines.append(
            f"  {p.name:<{width}}  {priced:>24}  {_shown(p.p50, currency):>14}  "
            f"{_shown(p.p80, currency):>14}"
        )
    lines += ["", "Each alternative less the base, trial by trial"]
    for d in result.differences:
        lines += _difference_lines(d, currency, result.plans[0].tpcost)
    return "\n".join(lines)
