"""Every command the README shows, run in its order as a user would, on a fresh copy of the
repository (its tracked files), each as a process of its own.

What the README presumes the user has is made first: the interview's answers, the inputs it
leaves to fill in (the README says to fill them), a trajectory and exposure times, a folder of
returned workbooks, an old workbook. The setup's ``pip install`` and the test command are CI
itself. Each command must succeed; the first project's must also leave their files.
"""

from __future__ import annotations

import re
import shutil
import subprocess
from pathlib import Path

import pytest
import tomllib

from tests.harness import require_libreoffice

from ..conftest import ROOT

ADA = tomllib.loads((ROOT / "templates" / "ada_county_1978.toml").read_text())["inputs"]

#: the interview's answers: project, client, cost year, currency, then the ten figures
INTERVIEW = ["Boise bypass", "ITD", "2026", "$", "30 km2", "1:50,000", "60", "10", "", "30 mi"]
INTERVIEW += ["20 km", "1000", "450", "180"]


def readme_commands() -> list[str]:
    """The README's shell commands in order: comments and optional parts ([...]) dropped,
    a chain split, the installs and the test command left to CI."""
    text = (ROOT / "README.md").read_text(encoding="utf-8")
    commands = []
    for block in re.findall(r"```sh\n(.*?)```", text, re.S):
        for line in block.splitlines():
            command = re.sub(r"\s+#.*$", "", line).strip()
            command = re.sub(r"\s*\[[^\]]*\]", "", command)
            for part in command.split("&&"):
                part = part.strip()
                if part.startswith("photocost "):
                    commands.append(part)
    return commands


def fresh_copy(target: Path) -> Path:
    """The repository's tracked files, copied (a clone's work tree, without git)."""
    listed = subprocess.run(
        ["git", "ls-files", "-z"], cwd=ROOT, capture_output=True, check=True
    ).stdout.split(b"\0")
    for name in filter(None, listed):
        source = ROOT / name.decode()
        if source.is_file():
            (target / name.decode()).parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(source, target / name.decode())
    return target


def filled(path: Path) -> None:
    """What the interview left as nan, filled in (the README's step 1 says to), with Ada's."""
    text = path.read_text(encoding="utf-8")
    for symbol, entry in ADA.items():
        text = text.replace(
            f"{symbol} = {{ value = nan, sigma = 0 }}",
            f"{symbol} = {{ value = {entry['value']!r}, sigma = {entry['sigma']!r} }}",
        )
    path.write_text(text, encoding="utf-8")


def test_the_readme_commands_are_found():
    commands = readme_commands()
    assert commands[:3] == ["photocost build", "photocost estimate", commands[2]]
    assert "photocost new my_project.toml --interview" in commands
    assert "photocost gps-savings" in commands  # its optional SCENARIO dropped
    assert len(commands) >= 25


@pytest.mark.libreoffice
def test_every_readme_command_runs_on_a_fresh_copy(tmp_path):
    require_libreoffice()  # the bid's PDF and verify --engine both
    repo = fresh_copy(tmp_path / "repo")
    (repo / "trajectory.csv").write_text(
        "time,x,y,z\n" + "".join(f"{t / 2},{10 * t},{5 * t},1000\n" for t in range(20))
    )
    (repo / "exposures.csv").write_text("time\n3.2\n5.7\n")
    done = []
    for command in readme_commands():
        args = command.split()
        if args[:2] == ["photocost", "estimate"] and "my_project.toml" in args:
            filled(repo / "my_project.toml")  # after the interview, as the README says
        if args[:2] == ["photocost", "verify"] and "returned/" in args:
            (repo / "returned").mkdir(exist_ok=True)
            shutil.copy(repo / "job.xlsx", repo / "returned" / "job.xlsx")
        if "old.xlsx" in args:
            shutil.copy(repo / "job.xlsx", repo / "old.xlsx")
        answers = "\n".join(INTERVIEW) + "\n" if "--interview" in args else None
        result = subprocess.run(
            args, cwd=repo, input=answers, capture_output=True, text=True, timeout=300
        )
        assert result.returncode == 0, f"{command}\n{result.stdout}\n{result.stderr}"
        done.append(command)
    for made in ("my_project.toml", "my_project.xlsx", "bid.pdf", "job.xlsx", "job.toml"):
        assert (repo / made).is_file(), made
    assert len(done) == len(readme_commands())
