"""The package's layering: facet packages import downwards only, and no module imports in a cycle.

Read from the source with ``ast`` (nothing is imported), so a new upward import fails here
before it tangles the package.
"""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

from ..conftest import ROOT

PACKAGE = ROOT / "src" / "photocost"

#: each facet package and the facets below it that it may import; ``None`` is the top level
#: (``__init__``, ``cli``), which may import everything
LAYERS: dict[str, set[str]] = {
    "core": set(),
    "boundary": {"core"},
    "project": {"core", "boundary"},
    "addin": {"core"},
    "gps": {"core", "boundary", "project"},
    "workbook": {"core", "boundary", "project", "gps", "addin"},
    "bid": {"core", "boundary", "project", "workbook"},
    "verify": {"core", "boundary", "project", "workbook"},
    "history": {"core", "boundary", "project"},
}
#: third-party packages that the model's core must never need (it is what the Lite module is)
CORE_FORBIDDEN = {"openpyxl", "formulas", "click", "defusedxml", "xlwings"}


def _module_name(path: Path) -> str:
    parts = list(path.relative_to(PACKAGE).with_suffix("").parts)
    if parts[-1] == "__init__":
        parts.pop()
    return ".".join(["photocost", *parts])


def _imports(source: str, name: str, is_package: bool) -> set[str]:
    """The absolute names of every module a source imports (package-relative ones resolved)."""
    package = name if is_package else name.rsplit(".", 1)[0]
    found: set[str] = set()
    for node in ast.walk(ast.parse(source)):
        if isinstance(node, ast.Import):
            found.update(alias.name for alias in node.names)
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = package.split(".")[: len(package.split(".")) - node.level + 1]
                target = ".".join([*base, node.module] if node.module else base)
            else:
                target = node.module or ""
            # `from . import layout` names a module, not an attribute of the package
            submodules = {f"{target}.{a.name}" for a in node.names} & MODULE_NAMES
            found |= submodules or {target}
    return found


def _upward(module: str, imports: set[str]) -> set[str]:
    """The imports of ``module`` that reach above its facet's layer."""
    facet = _facet(module)
    allowed = LAYERS[facet] | {facet}
    return {
        t
        for t in imports
        if (_facet(t) is not None and _facet(t) not in allowed)
        or t == "photocost"
        or t == "photocost.cli"
        or t.startswith("photocost.cli.")
    }


MODULES = {_module_name(p): p for p in sorted(PACKAGE.rglob("*.py"))}
MODULE_NAMES = set(MODULES)
IMPORTS = {
    m: _imports(p.read_text(encoding="utf-8"), m, p.name == "__init__.py")
    for m, p in MODULES.items()
}
GRAPH = {m: {i for i in imports if i in MODULES and i != m} for m, imports in IMPORTS.items()}


def _facet(module: str) -> str | None:
    parts = module.split(".")
    return parts[1] if len(parts) >= 2 and parts[1] in LAYERS else None


def test_every_module_lives_in_a_facet():
    top_level = {
        m
        for m in MODULES
        if _facet(m) is None and m.count(".") >= 1 and not m.startswith("photocost.cli.")
    }
    assert top_level <= {
        "photocost.__main__",
        "photocost._version",
        "photocost.cli",
    }, "a new module belongs in a facet package (or, a command, in photocost.cli)"


@pytest.mark.parametrize("module", sorted(m for m in MODULES if _facet(m)))
def test_imports_go_downwards(module):
    assert _upward(module, GRAPH[module]) == set(), f"{module} imports above its layer"


def test_core_needs_no_spreadsheet_library():
    for module, imports in IMPORTS.items():
        if _facet(module) == "core":
            third_party = {i.split(".")[0] for i in imports}
            assert third_party & CORE_FORBIDDEN == set(), module


def test_no_import_cycles():
    state: dict[str, int] = {}  # 1 on the stack, 2 done
    cycles: list[list[str]] = []

    def visit(module: str, stack: list[str]) -> None:
        state[module] = 1
        for target in sorted(GRAPH[module]):
            if state.get(target) == 1:
                cycles.append([*stack[stack.index(target) :], target])
            elif target not in state:
                visit(target, [*stack, target])
        state[module] = 2

    for module in sorted(MODULES):
        if module not in state:
            visit(module, [module])
    assert cycles == []


def test_the_checker_sees_an_upward_import():
    # the check must be able to fail: the model importing the workbook's layout is caught
    name = "photocost.core.model"
    source = MODULES[name].read_text(encoding="utf-8") + "\nfrom ..workbook import layout\n"
    assert _upward(name, _imports(source, name, False)) == {"photocost.workbook.layout"}
    assert _upward("photocost.workbook.build", {"photocost.verify.verifier"}) != set()


#: verify's stages in the order the file is read (issue 44): a stage reads the earlier ones,
#: never a later one; the case, the findings and the verifier that runs them are beside them
VERIFY_STAGES = ("package", "structure", "numbers")


def _stage(module: str) -> int | None:
    parts = module.split(".")
    if len(parts) >= 3 and parts[1] == "verify" and parts[2] in VERIFY_STAGES:
        return VERIFY_STAGES.index(parts[2])
    return None


def _later_stages(module: str, imports: set[str]) -> set[str]:
    here = _stage(module)
    return {t for t in imports if here is not None and (_stage(t) or 0) > here}


@pytest.mark.parametrize("module", sorted(m for m in MODULES if _stage(m) is not None))
def test_a_verify_stage_imports_no_later_stage(module):
    assert _later_stages(module, GRAPH[module]) == set(), f"{module} reads a later stage"


def test_every_verify_module_but_the_shared_ones_is_in_a_stage():
    shared = {"against", "case", "discovery", "engines", "findings", "formula_tree", "report"}
    loose = {
        m.split(".")[2] for m in MODULES if m.startswith("photocost.verify.") and _stage(m) is None
    }
    assert loose <= shared | {"verifier"}, "a check belongs in the stage that reads it"


def test_the_stage_check_sees_a_later_stage():
    name = "photocost.verify.structure.chart_audit"
    source = MODULES[name].read_text(encoding="utf-8") + "\nfrom ..numbers import saved_values\n"
    got = _later_stages(name, _imports(source, name, False))
    assert got == {"photocost.verify.numbers.saved_values"}
