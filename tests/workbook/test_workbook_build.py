"""``photocost build``: the default workbook, safe writes, and the committed copy's freshness."""

from __future__ import annotations

from photocost.project.scenario import template_path
from photocost.workbook.fingerprint import fingerprint

from ..conftest import ROOT, run

COMMITTED = ROOT / "workbook" / "photocost.xlsx"


def test_committed_workbook_is_what_the_generator_builds(tmp_path):
    fresh = tmp_path / "photocost.xlsx"
    assert run("build", "-o", str(fresh)).exit_code == 0
    assert COMMITTED.exists(), "run: photocost build"
    committed, now = fingerprint(COMMITTED), fingerprint(fresh)
    assert committed["sheets"] == now["sheets"]
    assert committed["names"] == now["names"], "stale workbook/: run photocost build --force"
    stale = sorted(
        k
        for k in set(committed["cells"]) | set(now["cells"])
        if committed["cells"].get(k) != now["cells"].get(k)
    )
    assert stale == [], f"stale workbook/ (run photocost build --force): {stale[:10]}"


def test_committed_camera_workbook_is_current(tmp_path):
    fresh = tmp_path / "camera.xlsx"
    assert run("camera-workbook", "-o", str(fresh)).exit_code == 0
    committed = fingerprint(ROOT / "workbook" / "camera.xlsx")
    assert committed == fingerprint(fresh), "stale: run photocost camera-workbook --force"


def test_default_output_path(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    result = run("build")
    assert result.exit_code == 0, result.output
    assert (tmp_path / "workbook" / "photocost.xlsx").is_file()
    assert "Ada County" in result.output


def test_never_overwrites_a_different_file_without_force(tmp_path):
    target = tmp_path / "mine.xlsx"
    target.write_bytes(b"the user's own work")
    result = run("build", "-o", str(target))
    assert result.exit_code == 2
    assert "--force" in result.output
    assert target.read_bytes() == b"the user's own work"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["mine.xlsx"]  # no temporary left
    assert run("build", "-o", str(target), "--force").exit_code == 0
    assert target.read_bytes()[:2] == b"PK"


def test_an_edited_workbook_is_kept(tmp_path):
    import openpyxl

    target = tmp_path / "job.xlsx"
    assert run("build", "-o", str(target)).exit_code == 0
    wb = openpyxl.load_workbook(target)
    wb["Inputs"]["E5"] = 1.0e9  # the user changes the area
    wb.save(target)
    edited = target.read_bytes()
    assert run("build", "-o", str(target)).exit_code == 2
    assert target.read_bytes() == edited


def test_rebuilding_the_same_content_is_allowed_and_leaves_the_file(tmp_path):
    target = tmp_path / "same.xlsx"
    first = run("build", "-o", str(target))
    assert first.exit_code == 0 and first.output.startswith(f"wrote {target} (")
    before = target.read_bytes()
    again = run("build", "-o", str(target))
    assert again.exit_code == 0 and again.output.startswith(f"unchanged: {target} already holds")
    assert target.read_bytes() == before  # not even rewritten
    assert sorted(p.name for p in tmp_path.iterdir()) == ["same.xlsx"]
    assert run("build", "-o", str(target), "--force").output.startswith(f"replaced {target}")


def test_a_scenario_is_built_beside_itself_not_over_the_default(tmp_path, monkeypatch):
    # photocost build my_project.toml writes my_project.xlsx next to it, whatever the
    # current folder: never the shipped workbook/photocost.xlsx
    scenario = tmp_path / "jobs" / "my_project.toml"
    scenario.parent.mkdir()
    scenario.write_text(template_path("brown_1976.toml").read_text(encoding="utf-8"))
    monkeypatch.chdir(tmp_path)
    result = run("build", str(scenario))
    assert result.exit_code == 0, result.output
    assert (tmp_path / "jobs" / "my_project.xlsx").is_file()
    assert not (tmp_path / "workbook").exists()


def test_scenario_argument_and_warnings(tmp_path):
    text = (
        template_path("ada_county_1978.toml")
        .read_text()
        .replace("NSI = { value = 17", "NSI = { value = 1")
    )
    scenario = tmp_path / "few.toml"
    scenario.write_text(text)
    result = run("build", str(scenario), "-o", str(tmp_path / "few.xlsx"))
    assert result.exit_code == 0
    assert "! too little existing control" in result.output


def test_refused_scenario_writes_nothing(tmp_path):
    scenario = tmp_path / "bad.toml"
    scenario.write_text(template_path("blank.toml").read_text())
    result = run("build", str(scenario), "-o", str(tmp_path / "bad.xlsx"))
    assert result.exit_code == 2
    assert not (tmp_path / "bad.xlsx").exists()


def test_output_must_be_xlsx(tmp_path):
    result = run("build", "-o", str(tmp_path / "x.xls"))
    assert result.exit_code == 2
    assert ".xlsx" in result.output
