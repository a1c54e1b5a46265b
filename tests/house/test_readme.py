"""The README's generated parts are what the code produces now, and its commands are real."""

from __future__ import annotations

import importlib.util
import re

from ..conftest import ROOT


def load_updater():
    path = ROOT / "scripts" / "update_readme.py"
    spec = importlib.util.spec_from_file_location("update_readme", path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_generated_blocks_are_fresh():
    updater = load_updater()
    names = set()
    for page in updater.PAGES:
        text = page.read_text(encoding="utf-8")
        assert updater.render_page(text) == text, (
            f"{page.name}: run python scripts/update_readme.py"
        )
        names |= set(re.findall(r"<!-- (\w+):start -->", text))
    assert names == set(updater.blocks()), "every generated block is on some page"


def test_ci_runs_the_readme_test_command():
    readme = (ROOT / "README.md").read_text(encoding="utf-8")
    match = re.search(r"<!-- test-command -->\n```sh\n(.+?)\n```", readme)
    assert match, "README lacks the marked test command"
    ci = (ROOT / ".ci/run").read_text(encoding="utf-8")
    assert match.group(1) in ci.splitlines()


def test_the_readmes_distributions_are_the_shipped_risk_templates():
    # the TOML the README shows under "Skewed inputs" reads as the template it points to says
    from photocost.project.scenario import load_scenario, parse_scenario, template_path

    from ..conftest import ada_text

    readme = (ROOT / "README.md").read_text(encoding="utf-8")
    section = readme[readme.index("### Skewed inputs") :]
    snippet = section[
        section.index("```toml") + 7 : section.index("```", section.index("```toml") + 7)
    ]
    entries = dict(re.findall(r"^(\w+)\s*= \{ (.*?) \}", snippet, re.M))
    groups = snippet[snippet.index("[correlation]") :]
    shown = parse_scenario(ada_text(**entries) + "\n" + groups)
    shipped = load_scenario(template_path("ada_county_risk.toml"))
    for symbol in entries:
        assert shown.inputs[symbol] == shipped.inputs[symbol], symbol
    assert shown.correlation[0] == shipped.correlation[0]
