"""A probe workbook (issue 45 item 4): each function and construct the generator writes, alone
in a cell, with its expected value worked out here (scipy, the standard library, or by hand),
and each engine's answer to it.

The engines are the programs a workbook of ours is opened or embedded in: ``formulas`` (the
tests' Python engine), LibreOffice and Gnumeric (whole programs), IronCalc and formualizer
(spreadsheet engines that other programs embed, from PyPI), and HyperFormula (the engine
behind Handsontable, from npm, run by node with SheetJS reading the file: its settings in
``tests/hyperformula/compute.js``). ``python scripts/probe_engines.py`` writes what each
engine gives into ``tests/engine_probes.json``; the README's compatibility
table is generated from that file, and ``test_engine_probes`` fails when an engine's answers
are no longer the file's (so the table stays true).
"""

from __future__ import annotations

import math
import statistics
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from scipy import stats

#: the Data sheet's columns the probes read (A has a blank in A3)
DATA: dict[str, list[float | None]] = {
    "A": [1, 3, None, 4, 2],
    "B": [2, 4, 6, 8, 10],
    "C": [5, 1, 4, 2],
    "D": [2, 3, 1, 7],
    "E": [0.1, 0.5, 0.9],
}
C, D = DATA["C"], DATA["D"]


@dataclass(frozen=True)
class Probe:
    """One function or construct: its formula and what it must give (one value a cell, a
    tuple for a CSE array formula over ``cells`` cells down)."""

    name: str
    formula: str
    expected: Any
    cells: int = 0  # a CSE (Ctrl+Shift+Enter) array formula over this many cells; 0: plain


def _rank_down(values: list[float], x: float) -> int:
    """RANK(x, values): 1 for the largest."""
    return 1 + sum(v > x for v in values)


PROBES: tuple[Probe, ...] = (
    Probe("ABS", "=ABS(-2.5)", 2.5),
    Probe("AND", "=AND(1>0,2>1)", True),
    Probe("AVERAGE", "=AVERAGE(Data!C1:C4)", statistics.mean(C)),
    Probe("BETAINV", "=BETAINV(0.3,2,3)", float(stats.beta.ppf(0.3, 2, 3))),
    Probe("CHAR", "=CHAR(34)", '"'),
    Probe("CORREL", "=CORREL(Data!C1:C4,Data!D1:D4)", float(stats.pearsonr(C, D)[0])),
    Probe("COSH", "=COSH(1)", math.cosh(1)),
    Probe("COUNT", "=COUNT(Data!A1:A5)", 4),
    Probe("COUNTBLANK", "=COUNTBLANK(Data!A1:A5)", 1),
    Probe("COUNTIF", '=COUNTIF(Data!A1:A5,">2")', 2),
    Probe("COUNTIFS", '=COUNTIFS(Data!A1:A5,">1",Data!B1:B5,"<9")', 2),
    Probe("CRITBINOM", "=CRITBINOM(10,0.5,0.6)", float(stats.binom.ppf(0.6, 10, 0.5))),
    Probe("EXP", "=EXP(1)", math.e),
    Probe("FIXED", "=FIXED(1234.567,1)", "1,234.6"),
    Probe("FIXED, half away from zero", "=FIXED(-2.5,0)", "-3"),
    Probe("FLOOR", "=FLOOR(7.3,2)", 6),
    Probe("IF", "=IF(1>2,1,2)", 2),
    Probe("IFERROR", "=IFERROR(1/0,7)", 7),
    Probe("INDEX", "=INDEX(Data!C1:C4,3)", C[2]),
    Probe("INT", "=INT(-2.5)", -3),
    Probe("ISBLANK", "=ISBLANK(Data!A3)", True),
    Probe("ISNUMBER", "=ISNUMBER(Data!A1)", True),
    Probe("LEFT", '=LEFT("photocost",5)', "photo"),
    Probe("LN", "=LN(10)", math.log(10)),
    Probe("LOG10", "=LOG10(1000)", 3),
    Probe("MATCH", "=MATCH(4,Data!C1:C4,0)", C.index(4) + 1),
    Probe("MAX", "=MAX(Data!C1:C4)", max(C)),
    Probe("MID", '=MID("photocost",6,4)', "cost"),
    Probe("MIN", "=MIN(Data!C1:C4)", min(C)),
    Probe("MOD", "=MOD(-7,3)", 2),  # the divisor's sign, as Excel's
    Probe("NA", "=IFERROR(NA(),5)", 5),
    Probe("NORMINV", "=NORMINV(0.8,10,2)", float(stats.norm.ppf(0.8, 10, 2))),
    # Φ as NORMDIST with its flag: HyperFormula's NORMSDIST wants a flag Excel 2010's has not
    Probe("NORMDIST", "=NORMDIST(1.5,0,1,TRUE())", float(stats.norm.cdf(1.5))),
    Probe("NORMSDIST", "=NORMSDIST(1.5)", float(stats.norm.cdf(1.5))),
    Probe("NORMSINV", "=NORMSINV(0.975)", float(stats.norm.ppf(0.975))),
    Probe("NOT", "=NOT(1>2)", True),
    Probe("OFFSET", "=SUM(OFFSET(Data!C1:C4,0,0))", sum(C)),  # the generator's volatile range
    # the same range from its first cell and size: what HyperFormula takes, formulas not
    Probe("OFFSET of a cell, sized", "=SUM(OFFSET(Data!C1,0,0,4,1))", sum(C)),
    Probe("OR", "=OR(1>2,2>1)", True),
    Probe("PERCENTILE", "=PERCENTILE(Data!C1:C4,0.8)", float(stats.scoreatpercentile(C, 80))),
    Probe("PI", "=PI()", math.pi),
    Probe("RANK", "=RANK(Data!C3,Data!C1:C4)", _rank_down(C, C[2])),
    Probe("ROUND, half away from zero", "=ROUND(-2.5,0)", -3),
    Probe("ROUNDUP", "=ROUNDUP(-2.01,0)", -3),
    Probe("SIN", "=SIN(1)", math.sin(1)),
    Probe("SINH", "=SINH(1)", math.sinh(1)),
    Probe("SMALL", "=SMALL(Data!C1:C4,2)", sorted(C)[1]),
    Probe("SQRT", "=SQRT(2)", math.sqrt(2)),
    Probe("STDEV", "=STDEV(Data!C1:C4)", statistics.stdev(C)),
    Probe("SUM", "=SUM(Data!A1:A5)", 10),
    Probe("SUMPRODUCT", "=SUMPRODUCT((Data!C1:C4>2)*1)", sum(c > 2 for c in C)),
    Probe("TODAY", "=TODAY()>45000", True),  # a date after 2023
    # constructs
    Probe("a defined name", "=PROBE_X*2", 2 * DATA["A"][0]),
    Probe("a defined name of a range", "=SUM(PROBE_RANGE)", sum(C)),
    # candidates for a volatile read of a range that every engine takes (issue 45): a
    # volatile test around the range, in the formula or in a name
    Probe("NOW", "=NOW()>45000", True),
    Probe("IF(NOW()) of a range", "=SUM(IF(NOW()>0,Data!C1:C4))", sum(C)),
    Probe("a defined name of IF(NOW()) of a range", "=SUM(PROBE_VOLATILE)", sum(C)),
    Probe("TRUE", "=AND(TRUE,1>0)", True),
    Probe("TRUE()", "=AND(TRUE(),1>0)", True),
    Probe("a comparison in arithmetic", "=(1>0)+(2>1)", 2),
    Probe('an empty text ""', '=IF(1<2,"","x")', ""),
    Probe("a quote inside a text", '="say ""x"""', 'say "x"'),
    Probe(
        "an array formula, one cell",
        "=SUM(Data!C1:C4*Data!D1:D4)",
        sum(c * d for c, d in zip(C, D, strict=True)),
        cells=1,
    ),
    Probe("an array formula over cells", "=Data!C1:C3*2", tuple(2 * c for c in C[:3]), cells=3),
    Probe("MOD in an array", "=MOD(Data!C1:C3,3)", tuple(c % 3 for c in C[:3]), cells=3),
    Probe("ROUND in an array", "=ROUND(Data!C1:C3/3,2)", (1.67, 0.33, 1.33), cells=3),
    Probe(
        "NORMSINV in an array",
        "=NORMSINV(Data!E1:E3)",
        tuple(float(stats.norm.ppf(p)) for p in DATA["E"]),
        cells=3,
    ),
    Probe(
        "RANK of a range in an array",
        "=RANK(Data!C1:C3,Data!C1:C4)",
        tuple(_rank_down(C, c) for c in C[:3]),
        cells=3,
    ),
    Probe(
        'COUNTIF with "<"& a range in an array',
        '=COUNTIF(Data!C1:C4,"<"&Data!C1:C3)',
        tuple(sum(v < c for v in C) for c in C[:3]),
        cells=3,
    ),
    Probe(
        "ISNUMBER of a range in an array",
        "=ISNUMBER(Data!A1:A3)*1",
        (1, 1, 0),
        cells=3,
    ),
)

#: the generator's functions no engine here can have: the add-in's (blank without it)
ADDIN_ONLY = frozenset(
    {
        "PHOTOCOST_CONTRIBUTIONS",
        "PHOTOCOST_MONTECARLO",
        "PHOTOCOST_SIGMA",
        "PHOTOCOST_VALUE",
        "PHOTOCOST_WARNINGS",
    }
)
SHEET, FIRST_ROW = "Probes", 2


def probe_cells(probes: tuple[Probe, ...] = PROBES) -> dict[str, list[str]]:
    """Each probe's cells (column B), in order, one row after another's last."""
    cells, row = {}, FIRST_ROW
    for p in probes:
        n = max(1, p.cells)
        cells[p.name] = [f"B{row + k}" for k in range(n)]
        row += n
    return cells


def write_probe_workbook(path: Path, probes: tuple[Probe, ...] = PROBES) -> Path:
    """The probe workbook: a probe a row (its name, its formula, what it must give), the
    Data sheet it reads, and the names PROBE_X, PROBE_RANGE and PROBE_VOLATILE. Saved without
    values, so an engine that shows a number computed it."""
    import openpyxl
    from openpyxl.workbook.defined_name import DefinedName
    from openpyxl.worksheet.formula import ArrayFormula

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = SHEET
    ws["A1"], ws["B1"], ws["C1"] = "probe", "formula", "expected"
    data = wb.create_sheet("Data")
    for column, values in DATA.items():
        for k, v in enumerate(values, 1):
            if v is not None:
                data[f"{column}{k}"] = v
    wb.defined_names["PROBE_X"] = DefinedName("PROBE_X", attr_text="Data!$A$1")
    wb.defined_names["PROBE_RANGE"] = DefinedName("PROBE_RANGE", attr_text="Data!$C$1:$C$4")
    volatile = "IF(NOW()>0,Data!$C$1:$C$4)"
    wb.defined_names["PROBE_VOLATILE"] = DefinedName("PROBE_VOLATILE", attr_text=volatile)
    for p, cells in zip(probes, probe_cells(probes).values(), strict=True):
        first = cells[0]
        ws[f"A{first[1:]}"] = p.name
        if p.cells:
            ws[first] = ArrayFormula(f"{first}:{cells[-1]}", p.formula)
        else:
            ws[first] = p.formula
        ws[f"C{first[1:]}"] = str(p.expected)
    wb.save(path)
    return path


def matches(got: Any, want: Any) -> bool:
    """Whether an engine's value is the probe's: numbers to 1e-9 relative (an absolute 1e-12
    near zero), texts exactly (an empty text may read as nothing), booleans as booleans."""
    if isinstance(want, bool):
        return got is True if want else got is False
    if isinstance(want, str):
        return (got or "") == want
    if isinstance(got, bool) or not isinstance(got, int | float):
        return False
    return math.isclose(float(got), float(want), rel_tol=1e-9, abs_tol=1e-12)


def verdicts(values: dict[str, list[Any]], probes: tuple[Probe, ...] = PROBES) -> dict[str, str]:
    """Each probe's verdict from an engine's ``values`` (probe → its cells' values): "ok", or
    what it gave instead."""
    out = {}
    for p in probes:
        got = values.get(p.name)
        want = list(p.expected) if p.cells > 1 else [p.expected]
        if got is not None and len(got) == len(want) and all(map(matches, got, want)):
            out[p.name] = "ok"
        else:
            shown = got if got is None or len(got) > 1 else got[0]
            out[p.name] = f"gives {shown!r}"[:80]
    return out


Engine = Callable[[Path, Path, tuple[Probe, ...]], dict[str, list[Any]]]


def _by_probe(read: Callable[[str], Any], probes: tuple[Probe, ...]) -> dict[str, list[Any]]:
    """Each probe's cells' values, ``read`` giving one cell's (its address on the sheet)."""
    return {name: [read(cell) for cell in cells] for name, cells in probe_cells(probes).items()}


def _saved(path: Path, probes: tuple[Probe, ...]) -> dict[str, list[Any]]:
    """The values a program saved in ``path``, by probe."""
    from photocost.boundary.recalc import read_values

    refs = [(SHEET, cell) for cells in probe_cells(probes).values() for cell in cells]
    values = read_values(path, refs)
    return _by_probe(lambda cell: values[(SHEET, cell)], probes)


def run_formulas(path: Path, out: Path, probes: tuple[Probe, ...]) -> dict[str, list[Any]]:
    from openpyxl.utils.cell import get_column_letter as letter
    from openpyxl.utils.cell import range_boundaries

    from photocost.boundary.formulas_package import formulas_package

    solution = formulas_package().ExcelModel().loads(str(path)).finish().calculate()
    prefix, cells = f"'[{path.name}]{SHEET.upper()}'!", {}
    for key, ranges in solution.items():  # an array formula's result is kept under its range
        if key.startswith(prefix):
            first_col, first_row, _, _ = range_boundaries(key[len(prefix) :])
            for r, row in enumerate(ranges.value):
                for c, value in enumerate(row):
                    cells[f"{letter(first_col + c)}{first_row + r}"] = value
    return _by_probe(lambda cell: _python(cells.get(cell)), probes)


def _python(value: Any) -> Any:
    """A value of the ``formulas`` package as Python's (its numbers and booleans are numpy's;
    an empty cell, an empty text or nothing: None)."""
    if hasattr(value, "item"):
        value = value.item()
    if value is None or value == "":
        return None
    return value if isinstance(value, bool | int | float | str) else str(value)


def run_libreoffice(path: Path, out: Path, probes: tuple[Probe, ...]) -> dict[str, list[Any]]:
    from photocost.boundary.recalc import libreoffice_recalculate

    return _saved(libreoffice_recalculate([path], out)[0], probes)


def run_gnumeric(path: Path, out: Path, probes: tuple[Probe, ...]) -> dict[str, list[Any]]:
    from photocost.boundary.recalc import gnumeric_recalculate

    return _saved(gnumeric_recalculate(path, out), probes)


def run_ironcalc(path: Path, out: Path, probes: tuple[Probe, ...]) -> dict[str, list[Any]]:
    import ironcalc

    model = ironcalc.load_from_xlsx(str(path), "en", "UTC")
    model.evaluate()
    return _by_probe(lambda cell: model.get_cell_value_by_ref(f"{SHEET}!{cell}"), probes)


def run_formualizer(path: Path, out: Path, probes: tuple[Probe, ...]) -> dict[str, list[Any]]:
    import formualizer
    from openpyxl.utils.cell import coordinate_to_tuple

    wb = formualizer.load_workbook(str(path))

    def read(cell: str) -> Any:
        row, col = coordinate_to_tuple(cell)
        try:
            return wb.evaluate_cell(SHEET, row, col)
        except formualizer.ExcelEvaluationError as error:  # the engine's answer: an error
            return f"error: {error}"[:60]

    return _by_probe(read, probes)


#: HyperFormula's runner (node, with the packages tests/hyperformula/package.json names,
#: which .ci/run installs with ``npm ci``)
HYPERFORMULA = Path(__file__).with_name("hyperformula")


def run_hyperformula(path: Path, out: Path, probes: tuple[Probe, ...]) -> dict[str, list[Any]]:
    import json
    import subprocess

    done = subprocess.run(
        ["node", str(HYPERFORMULA / "compute.js"), str(path), SHEET],
        capture_output=True,
        text=True,
        timeout=120,
        check=True,
    )
    values = json.loads(done.stdout)[SHEET]
    return _by_probe(lambda cell: values.get(cell), probes)


#: each engine: its runner, and the module or program it needs
ENGINES: dict[str, tuple[Engine, str]] = {
    "formulas": (run_formulas, "formulas"),
    "LibreOffice": (run_libreoffice, "soffice"),
    "Gnumeric": (run_gnumeric, "ssconvert"),
    "IronCalc": (run_ironcalc, "ironcalc"),
    "formualizer": (run_formualizer, "formualizer"),
    "HyperFormula": (run_hyperformula, "node"),
}
RESULTS = Path(__file__).with_name("engine_probes.json")


def available(engine: str) -> bool:
    """Whether ``engine``'s module or program is on this machine."""
    import importlib.util
    import shutil

    need = ENGINES[engine][1]
    if engine == "HyperFormula":  # node, and the packages installed beside its runner
        return shutil.which(need) is not None and (HYPERFORMULA / "node_modules").is_dir()
    return shutil.which(need) is not None or importlib.util.find_spec(need) is not None


#: the engines run in this process: one that cannot load the whole probe workbook (formulas
#: refused one formula holding both TRUE and TRUE()) is given each probe in a workbook of its own
IN_PROCESS = ("formulas", "IronCalc", "formualizer")


def run(engine: str, folder: Path) -> dict[str, str]:
    """``engine``'s verdict on every probe, from a probe workbook written in ``folder``."""
    folder.mkdir(parents=True, exist_ok=True)
    runner = ENGINES[engine][0]
    path = write_probe_workbook(folder / "probe.xlsx")
    try:
        return verdicts(runner(path, folder / engine, PROBES))
    except Exception:  # an engine's refusal of the workbook: find which probe it refuses
        if engine not in IN_PROCESS:
            raise
    found: dict[str, str] = {}
    for k, p in enumerate(PROBES):
        alone = write_probe_workbook(folder / f"probe{k}.xlsx", (p,))
        try:
            found |= verdicts(runner(alone, folder / engine, (p,)), (p,))
        except Exception as error:  # this probe's verdict: the engine refuses it
            found[p.name] = f"refused: {type(error).__name__}"
    return found


def table(results: dict[str, dict[str, str]]) -> str:
    """The compatibility table (Markdown): a probe a row, an engine a column; ✓ or what the
    engine gives instead; the last row how many each passes."""
    engines = list(results)
    rows = ["| probe | " + " | ".join(engines) + " |", "|---" * (len(engines) + 1) + "|"]
    for p in PROBES:
        marks = [
            "✓" if results[e][p.name] == "ok" else results[e][p.name].replace("|", "\\|")
            for e in engines
        ]
        rows.append(f"| {p.name.replace('|', chr(92) + '|')} | " + " | ".join(marks) + " |")
    passed = [sum(v == "ok" for v in results[e].values()) for e in engines]
    rows.append("| **passed** | " + " | ".join(f"{n} of {len(PROBES)}" for n in passed) + " |")
    return "\n".join(rows)


def version(engine: str) -> str:
    """The engine's version, as the results file records it."""
    import importlib.metadata
    import json
    import subprocess

    if engine == "HyperFormula":
        lock = json.loads((HYPERFORMULA / "package-lock.json").read_text(encoding="utf-8"))
        return lock["packages"]["node_modules/hyperformula"]["version"]
    program = {"LibreOffice": ["soffice", "--version"], "Gnumeric": ["ssconvert", "--version"]}
    if engine in program:
        out = subprocess.run(program[engine], capture_output=True, text=True, timeout=120)
        words = [w.strip("'") for w in (out.stdout or out.stderr).split()]
        return next((w for w in words if w[:1].isdigit()), "?")
    return importlib.metadata.version(ENGINES[engine][1])


def summary(results: dict[str, Any]) -> str:
    """The README's table: each engine, its version, the probes it passes and those it does
    not (Markdown)."""
    rows = ["| engine | version | probes passed | not passed |", "|---|---|---|---|"]
    for engine, verdict in results["verdicts"].items():
        missed = [name for name, v in verdict.items() if v != "ok"]
        rows.append(
            f"| {engine} | {results['versions'][engine]} | {len(verdict) - len(missed)} of "
            f"{len(verdict)} | {'; '.join(missed) or '–'} |"
        )
    return "\n".join(rows)
