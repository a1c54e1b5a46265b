"""Regenerate the generated blocks of the README and docs/ (calibration, tampers) from the code.

    python scripts/update_readme.py          # rewrite the pages in place
    python scripts/update_readme.py --check  # exit 1 when a page is stale

tests/house/test_readme.py fails when a committed page differs from what this produces.
"""

from __future__ import annotations

import re
import sys
from pathlib import Path

from photocost.project.calibration import calibration_table
from photocost.verify.findings import kinds_table
from photocost.workbook.sheets import pages_table

ROOT = Path(__file__).resolve().parents[1]
README = ROOT / "README.md"


#: Ada County's 906.5 km² laid out as the paper's square, a block and a corridor (length, width
#: in m, strip rule); None: no [block]
SHAPES = (
    ("the paper's square (no `[block]`)", None),
    ("40 km × 22.7 km block", (40_000, 22_662.5, "whole")),
    ("151 km × 6 km corridor", (151_083.3, 6_000, "whole")),
    ("the corridor flown across (6 km × 151 km)", (6_000, 151_083.3, "whole")),
    ('the corridor, `strips = "paper"`', (151_083.3, 6_000, "paper")),
)


def shapes_table() -> str:
    """The same job (Ada County's inputs and area) priced on each of :data:`SHAPES`."""
    from dataclasses import replace

    from photocost.project.block import Block
    from photocost.project.estimate import run_estimate
    from photocost.project.numbers import money, number
    from photocost.project.scenario import load_scenario, template_path

    ada = load_scenario(template_path("ada_county_1978.toml"))
    rows = [
        "| block | strips × photos = NPPC | flight CFT | measurement PMRAC | TPCOST ± sigma | "
        "warnings |",
        "|---|---|---|---|---|---|",
    ]
    for label, dims in SHAPES:
        est = run_estimate(ada if dims is None else replace(ada, block=Block(*dims)))
        y = est.outputs
        counts = f"{number(y['NST'], 4)} × {number(y['NPS'], 4)} = {number(y['NPPC'], 4)}"
        warned = "; ".join(w.code for w in est.warnings) or "–"
        rows.append(
            f"| {label} | {counts} | {money(y['CFT'])} | {money(y['PMRAC'])} | "
            f"{money(est.total)} ± {money(est.sigma)} | {warned} |"
        )
    return "\n".join(rows)


def price_table() -> str:
    """The Risk sheet's answers at the default bid's price, on its 1,000 trials."""
    from photocost.core.montecarlo import DEFAULT_TRIALS
    from photocost.project.contingency import risk_answers
    from photocost.project.estimate import run_estimate
    from photocost.project.numbers import money, percent
    from photocost.project.scenario import load_scenario, template_path

    ada = load_scenario(template_path("ada_county_1978.toml"))
    a = risk_answers(run_estimate(ada, mc_samples=DEFAULT_TRIALS), ada.bid)
    rows = [
        ("the direct cost the bid prices (TPCOST + contingency)", money(a.priced)),
        ("chance the direct cost exceeds it", percent(100 * a.exceeds)),
        ("the bid's price before tax (+ 15 % overhead, + 10 % profit)", money(a.price)),
        ("break-even direct cost: price ÷ (1 + overhead)", money(a.break_even)),
        ("chance the job loses money (direct cost + overhead above the price)",
         percent(100 * a.loses)),
        ("expected margin: price − (1 + overhead) × the trials' mean direct cost",
         money(a.margin)),
        ("95 % interval of the trials' P80 (order statistics, any distribution)",
         f"{money(a.low)} to {money(a.high)}"),
        ("trials for an interval of about P79 to P81", f"{a.trials_needed:,}"),
    ]  # fmt: skip
    return "\n".join(["| at the bid's price | Ada County |", "|---|---|"] + [
        f"| {label} | {value} |" for label, value in rows
    ])  # fmt: skip


def markdown_table(
    corner: str, heads: list[str], labels: list[str], columns: list[list[str]]
) -> str:
    """A table of one column per case (``heads``), one row per label."""
    rows = [f"| {corner} | " + " | ".join(heads) + " |", "|---" * (len(heads) + 1) + "|"]
    rows += [
        f"| {label} | " + " | ".join(c[k] for c in columns) + " |" for k, label in enumerate(labels)
    ]
    return "\n".join(rows)


def risk_table() -> str:
    """Ada County three ways, on 10,000 trials: the paper's independent normals, the shipped
    risk template's distributions alone, and with its groups moving together."""
    from dataclasses import replace

    from photocost.project.contingency import risk_answers
    from photocost.project.estimate import run_estimate
    from photocost.project.numbers import money, percent
    from photocost.project.scenario import load_scenario, template_path

    stated = load_scenario(template_path("ada_county_risk.toml"))
    ada = load_scenario(template_path("ada_county_1978.toml"))
    cases = {
        "the paper's independent normals": replace(stated, inputs=ada.inputs, correlation=()),
        "six inputs' distributions stated": replace(stated, correlation=()),
        "and two groups moving together": stated,
    }
    columns = []
    paper_break_even = None  # the direct cost the paper's bid can carry with its overhead
    for scenario in cases.values():
        est = run_estimate(scenario, mc_samples=RISK_TRIALS, keep_trials=True)
        mc, a = est.monte_carlo, risk_answers(est, scenario.bid)
        paper_break_even = paper_break_even or a.break_even
        found, _ = est.rank_correlations()
        share = est.budget.shares["DCTC"]
        columns.append(
            [
                f"{money(est.total)} ± {money(est.sigma)}",
                money(mc.mean),
                money(mc.percentiles[80]),
                money(mc.percentiles[90]),
                money(a.price),
                percent(100 * a.loses),
                percent(100 * (1 - mc.share_at_most(paper_break_even))),
                f"{percent(share, 1)} / {found['DCTC']:+.2f}",
            ]
        )
    labels = [
        "TPCOST ± sigma (the paper's routine, each input's own sd)",
        "mean direct cost over the trials",
        "P80 (the bid prices it)",
        "P90",
        "the bid's price before tax (+ 15 %, + 10 %)",
        "chance the job loses money at that price",
        "… at the paper's price (the first column's)",
        "crew day rate DCTC: linear share / rank correlation",
    ]
    return markdown_table("Ada County, 10,000 trials", list(cases), labels, columns)


#: the trials of the README's risk table
RISK_TRIALS = 10_000


def profile_table() -> str:
    """Ada County priced without and with the shipped example profile (10,000 trials), and
    both prices against 1,000 fresh jobs from the example ledger's own truth."""
    import numpy as np

    from photocost.history.simulate import simulated_ledger
    from photocost.project.contingency import risk_answers
    from photocost.project.estimate import run_estimate
    from photocost.project.numbers import money, percent
    from photocost.project.scenario import load_scenario, template_path

    sys.path.insert(0, str(ROOT))
    from scripts.example_profile import BIAS

    ada = load_scenario(template_path("ada_county_1978.toml"))
    cases = {
        "as the paper prices it": ada,
        "with `example_profile.toml`": load_scenario(template_path("ada_county_calibrated.toml")),
    }
    truth = simulated_ledger(ada, ada.origin, 1000, BIAS, seed=107)
    fresh = np.array([float(line.split(",")[3]) for line in truth.splitlines()[1:]])
    columns = []
    for scenario in cases.values():
        est = run_estimate(scenario, mc_samples=RISK_TRIALS, keep_trials=True)
        mc, a = est.monte_carlo, risk_answers(est, scenario.bid)
        columns.append(
            [
                f"{money(est.total)} ± {money(est.sigma)}",
                money(mc.percentiles[80]),
                money(a.price),
                percent(100 * a.loses),
                percent(100 * float(np.mean(fresh <= mc.percentiles[80]))),
                percent(100 * float(np.mean(fresh > a.break_even))),
            ]
        )
    labels = [
        "direct cost priced (TPCOST; CTPCOST with the factors) ± sigma",
        "P80 (the bid prices it)",
        "the bid's price before tax (+ 15 %, + 10 %)",
        "chance of a loss at that price, by its own trials",
        "1,000 fresh jobs of the firm's truth: share under the P80",
        "… share that lose money at that price",
    ]
    return markdown_table("Ada County, 10,000 trials", list(cases), labels, columns)


def text_limits_table() -> str:
    """The longest text each field of a scenario takes (project/text_limits.py)."""
    from photocost.project.text_limits import ITEM_CHARACTERS, TEXT_LIMITS

    rows = ["| field | at most |", "|---|---|"]
    for field, (characters, lines) in TEXT_LIMITS.items():
        on = f" on {lines} lines" if lines > 1 else ""
        rows.append(f"| `{field}` | {characters:,} characters{on} |")
    each = "each of `bid.assumptions`, `bid.exclusions` (6 of each)"
    rows.append(f"| {each} | {ITEM_CHARACTERS} characters |")
    return "\n".join(rows)


def compare_table() -> str:
    """The US corridor job against itself with a 10 % dearer office day, on 10,000 trials."""
    from dataclasses import replace

    import numpy as np

    from photocost.project.compare import compare
    from photocost.project.estimate import run_estimate
    from photocost.project.numbers import money, percent
    from photocost.project.scenario import load_scenario

    job = load_scenario(ROOT / "tests" / "scenarios" / "us_corridor.toml")
    inputs = dict(job.inputs)
    inputs["CPOP"] = replace(inputs["CPOP"], value=inputs["CPOP"].value * 1.1)
    dearer = replace(job, inputs=inputs)
    result = compare([job, dearer], ["the job", "a 10 % dearer office day"], 10_000)
    d = result.differences[0]
    spreads = [run_estimate(s, mc_samples=10_000).monte_carlo.sd for s in (job, dearer)]
    rows = ["| plan | TPCOST ± sigma | P50 | P80 |", "|---|---|---|---|"]
    for p in result.plans:
        cells = (f"{money(p.tpcost)} ± {money(p.sigma)}", money(p.p50), money(p.p80))
        rows.append(f"| {p.name} | " + " | ".join(cells) + " |")
    rows += [
        "",
        f"The dearer day less the job, trial by trial: P10 {money(d.p10)}, P50 {money(d.p50)}, "
        f"P90 {money(d.p90)}, sd {money(d.sd)}; cheaper in {percent(100 * d.chance_cheaper)} of "
        f"the trials. The two plans' trial spreads added would be {money(np.hypot(*spreads))}.",
    ]
    return "\n".join(rows)


def methods_table() -> str:
    """The three control methods on Ada County (2024) and the US corridor, each priced with
    templates/gps_control_2024.toml's inputs on the same 10,000 trials, beside HR-342's
    percentages on the job's own costs."""
    from dataclasses import replace

    from photocost.project.compare import by_method, compare
    from photocost.project.numbers import money, percent
    from photocost.project.scenario import load_control, load_scenario

    control = load_control(ROOT / "templates" / "gps_control_2024.toml")
    jobs = {
        "Ada County (2024)": ROOT / "templates" / "ada_county_2024.toml",
        "US-20 corridor": ROOT / "tests" / "scenarios" / "us_corridor.toml",
    }

    def signed(value: float) -> str:
        return ("−" if value < 0 else "+") + money(abs(value))

    rows = [
        "| job | method | TPCOST ± sigma | less conventional: P50 (P10 to P90) | cheaper in "
        "| HR-342's estimate |",
        "|---|---|---|---|---|---|",
    ]
    for job, path in jobs.items():
        plans = by_method(replace(load_scenario(path), control=control))
        result = compare([s for _, s in plans], [n for n, _ in plans], 10_000)
        base = result.plans[0].tpcost
        rows.append(
            f"| {job} | {result.plans[0].name} | {money(base)} ± {money(result.plans[0].sigma)}"
            " | – | – | – |"
        )
        for plan, d in zip(result.plans[1:], result.differences, strict=True):
            saving = f"{signed(d.p50)} ({signed(d.p10)} to {signed(d.p90)})"
            report = f"{signed(d.hr342)} (−{percent(100 * abs(d.hr342) / base)})"
            rows.append(
                f"| {job} | {plan.name} | {money(plan.tpcost)} ± {money(plan.sigma)} | {saving} "
                f"| {percent(100 * d.chance_cheaper)} | {report} |"
            )
    return "\n".join(rows)


def _probe_results() -> dict:
    """What each engine gave the probe workbook (tests/engine_probes.json)."""
    import json

    path = ROOT / "tests" / "engine_probes.json"
    return json.loads(path.read_text(encoding="utf-8"))


def engines_summary() -> str:
    sys.path.insert(0, str(ROOT))
    from tests.engine_probes import summary

    return summary(_probe_results())


def engines_table() -> str:
    sys.path.insert(0, str(ROOT))
    from tests.engine_probes import table

    return table(_probe_results()["verdicts"])


def blocks() -> dict[str, str]:
    """Generated block name → its Markdown."""
    sys.path.insert(0, str(ROOT))  # the tamper catalogue lives with the tests that prove it
    from tests.tamper_catalogue import table

    return {
        "calibration": calibration_table(),
        "kinds": kinds_table(),
        "tampers": table(),
        "shapes": shapes_table(),
        "price": price_table(),
        "risk": risk_table(),
        "profile": profile_table(),
        "limits": text_limits_table(),
        "compare": compare_table(),
        "methods": methods_table(),
        "pages": pages_table(),
        "engines": engines_summary(),
        "probes": engines_table(),
    }


#: the pages with generated blocks: the README and the docs it points to
PAGES = (
    README,
    ROOT / "docs" / "model.md",
    ROOT / "docs" / "verify.md",
    ROOT / "docs" / "engines.md",
)


def render_page(text: str) -> str:
    """``text`` with each of its generated blocks regenerated (a page need not hold all)."""
    for name, body in blocks().items():
        pattern = re.compile(rf"(<!-- {name}:start -->\n).*?(<!-- {name}:end -->)", re.S)
        text = pattern.sub(lambda m, body=body: m.group(1) + body + "\n" + m.group(2), text)
    return text


def main() -> int:
    stale = []
    for page in PAGES:
        current = page.read_text(encoding="utf-8")
        fresh = render_page(current)
        if fresh != current:
            stale.append(page)
            if "--check" not in sys.argv:
                page.write_text(fresh, encoding="utf-8")
    return 1 if stale and "--check" in sys.argv else 0


if __name__ == "__main__":
    sys.exit(main())
