"""The house inside the rooms: each fact written once, each module one job.

Read from the source with ``ast`` where the rule is about the code: cell addresses come from
the layout, no workbook function does several jobs, every sheet has its one writer, the Lite
module's list is the add-in's own imports, every finding kind is a registered object. Each
rule has a twin test showing that it sees a breach.
"""

from __future__ import annotations

import ast
import importlib
import re
from pathlib import Path

import pytest

from photocost.addin.lite import LITE_MODULES
from photocost.verify.findings import KINDS, Finding
from photocost.workbook.sheets import SHEETS

from ..conftest import ROOT

PACKAGE = ROOT / "src" / "photocost"
WORKBOOK = PACKAGE / "workbook"

#: a cell or range address written out (``B2``, ``$B$12``, ``A1:``), not inside a word or a hex
#: colour; the percentiles (P10 ... P99) and the report's velocities V1, V2 are words
_ADDRESS = re.compile(r"(?<![A-Za-z0-9_])\$?[A-Z]{1,3}\$?[1-9][0-9]*(?![0-9A-Za-z_(])")
_WORDS = re.compile(r"P[1-9][0-9]?|V[12]")
#: where addresses belong (the layout), or are the subject (the name rules' examples)
_NOT_WRITERS = {"layout.py", "names.py", "formula_table.py"}


def cell_literals(source: str) -> list[tuple[int, str]]:
    """The addresses written out in a module's strings and f-strings (docstrings aside)."""
    tree = ast.parse(source)
    docstrings = {
        id(node.body[0].value)
        for node in ast.walk(tree)
        if isinstance(node, (ast.Module, ast.FunctionDef, ast.ClassDef))
        and node.body
        and isinstance(node.body[0], ast.Expr)
        and isinstance(node.body[0].value, ast.Constant)
    }
    return [
        (node.lineno, found)
        for node in ast.walk(tree)
        if isinstance(node, ast.Constant) and isinstance(node.value, str)
        and id(node) not in docstrings
        for found in _ADDRESS.findall(node.value)
        if not _WORDS.fullmatch(found)
    ]  # fmt: skip


WRITER_MODULES = sorted(p for p in WORKBOOK.glob("*.py") if p.name not in _NOT_WRITERS)


@pytest.mark.parametrize("path", WRITER_MODULES, ids=lambda p: p.name)
def test_the_workbook_takes_every_address_from_the_layout(path):
    assert cell_literals(path.read_text(encoding="utf-8")) == [], (
        f"{path.name}: put the address in workbook/layout.py"
    )


def test_the_address_check_sees_a_literal():
    source = 'ws["B2"] = 1\nlive(ws, f"A1:F{last}", "=SUM($B$12:B14)", 0)\n"P80 of #1F4E79"\n'
    assert sorted(found for _, found in cell_literals(source)) == ["$B$12", "A1", "B14", "B2"]


#: an f-string's column letters before a row (``f"B{row}"``, ``f"$C${r}"``, ``f"=E{i}-C{i}"``),
#: not inside a word (``CPI-U{...}``); ``P{...}`` is a percentile's word (P80), as above
_LETTERS_BEFORE = re.compile(r"(?<![A-Za-z0-9_.$])(?<![A-Za-z]-)\$?([A-Z]{1,3})\$?$")
#: two values side by side that spell a cell: a column's (``{col}``, ``{letter}``) or a row's
_COLUMNISH = re.compile(r"col|letter", re.IGNORECASE)
_ROWISH = re.compile(r"\b(row|rows|first|last)\b|_ROW|_row\b|\brow_")
#: where an address may be spelled: the address type itself and the layout's tables
_SPELLERS = {("workbook", "address.py"), ("workbook", "layout.py")}


def fstring_addresses(source: str) -> list[tuple[int, str]]:
    """The cell addresses a module spells in f-strings: letters before a row (``f"B{row}"``)
    or a column beside a row (``f"{col}{row}"``, ``f"{col}${row}"``); every one of them is
    a :class:`~photocost.workbook.address.Column` called with its row instead."""
    found = []
    for node in ast.walk(ast.parse(source)):
        if not isinstance(node, ast.JoinedStr):
            continue
        parts = node.values
        for k, part in enumerate(parts):
            if not isinstance(part, ast.FormattedValue) or k == 0:
                continue
            before = parts[k - 1]
            if isinstance(before, ast.Constant):
                letters = _LETTERS_BEFORE.search(before.value)
                if letters and letters.group(1) != "P":
                    found.append((node.lineno, f"{letters.group(0)}{{{ast.unparse(part.value)}}}"))
                if before.value == "$" and k >= 2:
                    before = parts[k - 2]
            if isinstance(before, ast.FormattedValue):
                column, row = ast.unparse(before.value), ast.unparse(part.value)
                if _COLUMNISH.search(column) or _ROWISH.search(row):
                    found.append((node.lineno, f"{{{column}}}{{{row}}}"))
    return found


PACKAGE_MODULES = sorted(
    p for p in PACKAGE.rglob("*.py") if (p.parent.name, p.name) not in _SPELLERS
)


def test_no_address_is_spelled_as_an_fstring():  # issue 44: one address vocabulary
    spelled = {
        str(path.relative_to(PACKAGE)): found
        for path in PACKAGE_MODULES
        if (found := fstring_addresses(path.read_text(encoding="utf-8")))
    }
    assert spelled == {}, (
        "name each cell through workbook/address.py (a layout column called with its row), "
        "not an f-string"
    )


def test_the_fstring_check_sees_an_address():
    source = (
        'ws[f"B{row}"] = 1\nref = f"$C${r}"\nf"=SUM(F{first}:F{last})-C{i}"\n'
        'ws[f"{col}{row}"]\nf"{L.VALUE_COL}${first}"\n'
        'f"P{p:g} by the CPI-U{beyond}: {sign}{currency}{value}, {name}{test}"\n'
    )
    assert sorted(found for _, found in fstring_addresses(source)) == sorted([
        "B{row}", "$C${r}", "F{first}", "F{last}", "C{i}", "{col}{row}", "{L.VALUE_COL}{first}",
    ])  # fmt: skip


def unresolved_imports(source: str, package: tuple[str, ...]) -> list[str]:
    """The package's own imports in a module of ``package`` (those inside functions too,
    which run only when the function does) that name no module, or no name of one."""
    missing = []
    for node in ast.walk(ast.parse(source)):
        if not isinstance(node, ast.ImportFrom):
            continue
        base = list(package[: len(package) - node.level + 1]) if node.level else []
        module = ".".join(base + ([node.module] if node.module else []))
        if not module.startswith("photocost"):
            continue
        if not _is_module(module):
            missing.append(f"{node.lineno}: {module}")
            continue
        found = importlib.import_module(module)
        for alias in node.names:
            if not hasattr(found, alias.name) and not _is_module(f"{module}.{alias.name}"):
                missing.append(f"{node.lineno}: {module}.{alias.name}")
    return missing


def _is_module(name: str) -> bool:
    try:
        importlib.import_module(name)
    except ModuleNotFoundError:
        return False
    return True


def test_every_import_names_a_module_that_is_there():  # a lazy import left behind by a move
    missing = {}
    for path in sorted(PACKAGE.rglob("*.py")):
        package = path.relative_to(PACKAGE.parent).with_suffix("").parts[:-1]
        if found := unresolved_imports(path.read_text(encoding="utf-8"), package):
            missing[str(path.relative_to(PACKAGE))] = found
    assert missing == {}


def test_the_import_check_sees_a_moved_module():
    source = (
        "from ..workbook import layout\n"
        "def f():\n    from ..verify.audit import audit\n    from ..verify import nothing\n"
    )
    assert unresolved_imports(source, ("photocost", "cli")) == [
        "3: photocost.verify.audit", "4: photocost.verify.nothing",
    ]  # fmt: skip


def _long_functions(path: Path, most: int = 80) -> list[str]:
    tree = ast.parse(path.read_text(encoding="utf-8"))
    return [
        f"{node.name} ({node.end_lineno - node.lineno + 1} lines)"
        for node in ast.walk(tree)
        if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef))
        and node.end_lineno - node.lineno + 1 > most
    ]


@pytest.mark.parametrize(
    "path", sorted(PACKAGE.rglob("*.py")), ids=lambda p: str(p.relative_to(PACKAGE))
)
def test_no_function_over_80_lines(path):  # the whole package (issue 44), not the workbook's
    assert _long_functions(path) == [], f"{path.name}: split it into functions of one job"


def test_the_length_check_sees_a_long_function():
    assert _long_functions(PACKAGE / "cli" / "gps.py", most=20) != []


def test_every_sheet_is_one_record_and_the_build_loops_over_them():
    names = [s.name for s in SHEETS]
    assert len(set(names)) == len(names)
    assert sorted(s.turn for s in SHEETS) == list(range(len(SHEETS)))  # each writer runs once
    written = {n for s in SHEETS for n in s.write.__code__.co_names if n.endswith("_sheet")}
    # the camera sheet is a workbook of its own (build_camera_workbook)
    assert written == {p.stem for p in WORKBOOK.glob("*_sheet.py")} - {"camera_sheet"}
    tree = ast.parse((WORKBOOK / "build.py").read_text(encoding="utf-8"))
    build = next(n for n in tree.body if getattr(n, "name", "") == "build_workbook")
    calls = {
        node.func.id
        for node in ast.walk(build)
        if isinstance(node, ast.Call) and isinstance(node.func, ast.Name)
    }
    assert not {c for c in calls if c.endswith("_sheet")}, "the writers are called by SHEETS"


def _sheet_imports(source: str) -> set[str]:
    """The sheet modules (``*_sheet``) a module's source imports from its own package."""
    return {
        node.module
        for node in ast.walk(ast.parse(source))
        if isinstance(node, ast.ImportFrom) and node.level == 1 and node.module
        if node.module.endswith("_sheet")
    }


def test_no_sheet_module_imports_another():
    # issue 44: a formula helper two sheets share lives in a formula module (sheet_formulas)
    assert _sheet_imports("from .trials_sheet import hdr_formula\nfrom . import layout") == {
        "trials_sheet"
    }
    found = {
        p.stem: _sheet_imports(p.read_text(encoding="utf-8")) for p in WORKBOOK.glob("*_sheet.py")
    }
    assert {module: used for module, used in found.items() if used} == {}


def _relative_imports(module: str) -> set[str]:
    """The package modules ``module`` (``core/model``) imports, as ``facet/name``."""
    path = PACKAGE / f"{module}.py"
    found = set()
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        if isinstance(node, ast.ImportFrom) and node.level:
            base = Path(module).parent.parts[: len(Path(module).parent.parts) - node.level + 1]
            parts = [*base, *(node.module.split(".") if node.module else [])]
            found.add("/".join(parts))
    return found


def test_the_lite_modules_are_the_add_ins_own_imports_in_dependency_order():
    # the closure of what the worksheet functions import (the version is the header's)
    needed, todo = set(), ["addin/udfs"]
    while todo:
        module = todo.pop()
        if module in needed or module == "_version":
            continue
        needed.add(module)
        todo += _relative_imports(module)
    assert set(LITE_MODULES) == needed
    for i, module in enumerate(LITE_MODULES):
        assert _relative_imports(module) - {"_version"} <= set(LITE_MODULES[:i]), module


def test_a_finding_kind_is_a_registered_object():
    finding = Finding("numbers", "Model", "F5", "TPCOST", 1.0, 2.0)
    assert finding.kind is KINDS["numbers"] and finding.kind.words in finding.message
    assert finding.to_json()["kind"] == "numbers"
    with pytest.raises(ValueError, match="not a finding kind"):
        Finding("numbrs", "Model", "F5", "TPCOST", 1.0, 2.0)


def _never_emitted(kinds: set[str], source: str) -> set[str]:
    """The finding kinds no string in ``source`` names."""
    return kinds - set(re.findall(r'"([a-z]+(?:-[a-z]+)*)"', source))


def test_every_finding_kind_is_emitted_somewhere():
    # findings.py names every kind (their table): the emitters are the other modules (issue
    # 44: read with it, the test could not fail)
    source = "\n".join(
        p.read_text(encoding="utf-8")
        for p in (PACKAGE / "verify").rglob("*.py")
        if p.name != "findings.py"
    )
    assert _never_emitted(set(KINDS), source) == set()
    assert _never_emitted({"cell-twice", "kind-no-one-emits"}, source) == {"kind-no-one-emits"}


#: where the distributions' kinds are named: their registry and its formula twin (issue 44)
_DISTRIBUTION_FILES = {"core/distributions.py", "workbook/spread_formulas.py"}


def _kind_literals(source: str, kinds: tuple[str, ...]) -> list[tuple[int, str]]:
    """Strings that are a distribution's kind name (a branch on the kind, or a table of it)."""
    return [
        (node.lineno, node.value)
        for node in ast.walk(ast.parse(source))
        if isinstance(node, ast.Constant) and node.value in kinds
    ]


def test_a_distribution_is_one_class_in_each_of_two_files():
    from photocost.core.distributions import DISTRIBUTIONS, Distribution
    from photocost.workbook.spread_formulas import TWINS, FormulaTwin

    assert list(TWINS) == list(DISTRIBUTIONS)  # each kind has its formula twin, in one order
    for kind in DISTRIBUTIONS:  # each draws its own way, in both encodings
        assert type(DISTRIBUTIONS[kind]).quantile is not Distribution.quantile, kind
        assert type(TWINS[kind]).quantile_formula is not FormulaTwin.quantile_formula, kind
    # no module outside the two names a kind ("normal" is also the contingency's basis)
    kinds = tuple(k for k in DISTRIBUTIONS if k != "normal")
    named = {
        str(path.relative_to(PACKAGE)): found
        for path in sorted(PACKAGE.rglob("*.py"))
        if str(path.relative_to(PACKAGE)) not in _DISTRIBUTION_FILES
        and (found := _kind_literals(path.read_text(encoding="utf-8"), kinds))
    }
    assert named == {}, "branch through core.distributions.DISTRIBUTIONS or spread_formulas.TWINS"


def test_the_kind_check_sees_a_branch_on_a_kind():
    source = 'if spread.kind == "pert":\n    x = 1\nlabel = "a pert input"\n'
    assert _kind_literals(source, ("pert", "triangular")) == [(1, "pert")]
