"""What the README and the outputs cite exists: the spec's sections, the commands and options."""

from __future__ import annotations

import re
import shlex

import pytest

from photocost.cli import cli

from ..conftest import ROOT, run

CITE = re.compile(r"(docs/spec/[\w.-]+\.md) §(\d+)")
DOCS = [ROOT / "README.md", *sorted((ROOT / "docs").glob("*.md"))]


def cited() -> set[tuple[str, str]]:
    found = set()
    for path in [*ROOT.joinpath("src").rglob("*.py"), *DOCS]:
        found |= set(CITE.findall(path.read_text(encoding="utf-8")))
    return found


def test_the_docs_cite_the_spec_in_the_repository():
    assert len(cited()) >= 2
    for name, section in sorted(cited()):
        spec = ROOT / name
        assert spec.is_file(), name
        headings = re.findall(r"^##+ (\d+)\. ", spec.read_text(encoding="utf-8"), re.M)
        assert section in headings, f"{name} has no section {section}"


#: what the printed pages and the CLI cite, by name: the report's own sections, and the
#: sections of the paper's transcription
REPORT_CITE = re.compile(r"HR-342 §(\d+(?:\.\d+)?)")
READING_CITE = re.compile(r"transcription(?:'s| of Crossfield 1985,) §(\d+)")


def test_the_outputs_cite_the_sources_by_name_and_a_section_they_have():
    sources = [*ROOT.joinpath("src").rglob("*.py"), *DOCS]
    texts = [path.read_text(encoding="utf-8") for path in sources]
    report = (ROOT / "docs" / "spec" / "gps-photogrammetry.md").read_text(encoding="utf-8")
    # the report's sections, as the transcription's headings name them: "(§4, §4.6, §7)"
    sections = set(re.findall(r"§(\d+(?:\.\d+)?)", "\n".join(re.findall(r"^## .*$", report, re.M))))
    cited_report = {s for text in texts for s in REPORT_CITE.findall(text)}
    assert len(cited_report) >= 4 and cited_report <= sections, cited_report - sections
    paper = (ROOT / "docs" / "spec" / "crossfield-1985.md").read_text(encoding="utf-8")
    headings = set(re.findall(r"^##+ (\d+)\. ", paper, re.M))
    readings = {s for text in texts for s in READING_CITE.findall(text)}
    assert readings and readings <= headings, readings - headings


def commands() -> list[tuple[str, list[str]]]:
    """Every ``photocost ...`` line of a shell block in the README and docs/ (comments cut)."""
    found = []
    for path in DOCS:
        text = path.read_text(encoding="utf-8")
        for block in re.findall(r"```sh\n(.*?)```", text, re.S):
            for line in block.splitlines():
                for part in re.split(r"&&|\|", line.split("  #")[0]):
                    words = shlex.split(part.strip(), comments=True)
                    if words[:1] == ["photocost"]:
                        found.append((path.name, words[1:]))
    return found


def test_the_readme_shows_the_first_project_and_every_command():
    shown = {args[0] for _, args in commands() if args}
    assert set(cli.commands) <= shown | {"camera-workbook", "addin-lite"}, set(cli.commands) - shown
    readme = (ROOT / "README.md").read_text(encoding="utf-8")
    order = [readme.index(f"photocost {c} my_project") for c in ("new", "estimate", "build", "bid")]
    assert order == sorted(order), "the first project runs new → estimate → build → bid"


@pytest.mark.parametrize(
    ("doc", "args"), commands(), ids=lambda v: " ".join(v) if isinstance(v, list) else v
)
def test_every_documented_command_and_option_exists(doc, args):
    if not args:  # `photocost` alone: it lists the commands
        shown = run().output
        assert "Commands:" in shown and all(name in shown for name in cli.commands), shown
        return
    command = cli.commands.get(args[0])
    assert command is not None, f"{doc}: no command {args[0]!r}"
    options = {opt for p in command.params for opt in (*p.opts, *p.secondary_opts)}
    options |= {"--help", "-h"}
    for word in args[1:]:
        if word.startswith("-") and not re.fullmatch(r"-?\d[\d.]*", word):
            assert word.split("=")[0] in options, f"{doc}: photocost {args[0]} has no {word}"
