"""One geometry through the chain: a block priced as the rectangle it is (docs/model.md, "Blocks").

The expected counts come from :func:`laid_centres`, which places photo centres on the block one
by one (not the model's rounding), and from the paper's own equations on the square; the
workbook's are recomputed by LibreOffice and Gnumeric against the reference.
"""

from __future__ import annotations

import json
import math
from dataclasses import replace

import numpy as np
import openpyxl
import pytest

from photocost.boundary.recalc import read_values
from photocost.core.errors import InputError
from photocost.core.model import Shape, evaluate
from photocost.project.block import Block
from photocost.project.estimate import run_estimate
from photocost.project.estimate_text import block_words
from photocost.project.scenario import parse_scenario
from photocost.project.scenario_toml import scenario_toml
from photocost.verify.numbers.compare import reference_cells, risk_cells
from photocost.workbook import layout as L
from photocost.workbook.build import build_workbook
from photocost.workbook.flight_sheet import CROSSFIELD_ROWS
from photocost.workbook.read import scenario_from_workbook

from ..conftest import ROOT, random_inputs, run
from ..harness import mismatches, require_gnumeric, require_libreoffice

#: the outputs that are the block's (the paper's equations see only A)
BLOCK_OUTPUTS = ("NPS", "NST", "LF", "WF")


def laid_centres(extent: float, spacing: float) -> int:
    """Photo centres (or strips) laid from one edge of ``extent``, ``spacing`` apart, until one
    lies on or past the far edge: the paper's layout, with a centre on each edge."""
    centres, reached = 1, 0.0
    while reached < extent * (1 - 1e-12):
        reached += spacing
        centres += 1
    return centres


def with_block(scenario, length, width, strips="whole"):
    """The scenario with A = length × width laid out as that block."""
    inputs = dict(scenario.inputs)
    inputs["A"] = replace(inputs["A"], value=length * width)
    return replace(scenario, inputs=inputs, block=Block(length, width, strips))


def test_the_square_is_the_papers_equations_bit_for_bit(ada, brown):
    # without a block, [4] and [6] are evaluated as the paper prints them
    for scenario in (ada, brown):
        x = scenario.values()
        out = evaluate(x)
        G = 1.5 * 75000 * x["SD"] * x["AE"]
        assert out["NPPC"] == (3 * x["A"] ** 0.5 / G + 1) ** 2
        flight = 8.03 * x["A"] / G + 18.8 * x["A"] ** 0.5 + 478300 * x["AE"] * x["SD"]
        assert out["CFT"] == x["CAH"] / (x["RA"] * 1000) * (flight + 2 * x["DAC"])
    # the calibration figures of docs/spec/crossfield-1985.md §7 (an independent implementation)
    assert run_estimate(ada).total == pytest.approx(127_754, abs=0.5)
    assert run_estimate(brown).total == pytest.approx(403_633, abs=0.5)


@pytest.mark.parametrize("seed", range(4))
def test_a_square_block_at_the_papers_count_reduces_to_the_paper(ada, seed):
    rng = np.random.default_rng(seed)
    x = ada.values() if seed == 0 else random_inputs(rng, ada.values())
    paper = evaluate(x)
    square = evaluate(x, Shape(1.0, whole=False))
    for key, value in paper.items():
        if not math.isnan(value):
            assert square[key] == pytest.approx(value, rel=1e-12, abs=1e-12), key


@pytest.mark.parametrize("aspect", [1, 1.5, 2, 3.7, 10, 25, 50])
@pytest.mark.parametrize("seed", range(3))
def test_whole_counts_are_the_photo_centres_laid_on_the_block(ada, aspect, seed):
    rng = np.random.default_rng(100 + seed)
    x = random_inputs(rng, ada.values())
    out = evaluate(x, Shape(aspect))
    length, width = (x["A"] * aspect) ** 0.5, (x["A"] / aspect) ** 0.5
    spacing = out["G"] / 3  # 67 % endlap and sidelap: a third of a photo apart
    photos, strips = laid_centres(length, spacing), laid_centres(width, spacing)
    assert (out["NPS"], out["NST"], out["NPPC"]) == (photos, strips, photos * strips)
    # the block flown: whole spacings, never less than the block
    assert out["LF"] == pytest.approx((photos - 1) * spacing, rel=1e-12)
    assert out["WF"] == pytest.approx((strips - 1) * spacing, rel=1e-12)
    assert out["LF"] >= length * (1 - 1e-12) and out["WF"] >= width * (1 - 1e-12)


@pytest.mark.parametrize("aspect", [1.5, 4, 33])
def test_the_papers_count_on_a_rectangle(ada, aspect):
    x = ada.values()
    out = evaluate(x, Shape(aspect, whole=False))
    length, width = (x["A"] * aspect) ** 0.5, (x["A"] / aspect) ** 0.5
    G = out["G"]
    assert out["NPPC"] == pytest.approx((3 * length / G + 1) * (3 * width / G + 1), rel=1e-12)
    assert out["NST"] == pytest.approx(3 * width / G + 1, rel=1e-12)
    # [6] on the rectangle: the flight lines (shape-free) and the half perimeter for √A
    flight = 8.03 * x["A"] / G + 18.8 * (length + width) / 2 + 478300 * x["AE"] * x["SD"]
    want = x["CAH"] / (x["RA"] * 1000) * (flight + 2 * x["DAC"])
    assert out["CFT"] == pytest.approx(want, rel=1e-12)


def test_a_block_turned_through_90_degrees_costs_the_same(ada):
    along = with_block(ada, 151_000, 6_000)
    across = with_block(ada, 6_000, 151_000)
    a, b = run_estimate(along), run_estimate(across)
    # the design is the same along and across (a third of a photo both ways): only the
    # strips and the photos per strip change places
    assert (a.outputs["NST"], a.outputs["NPS"]) == (b.outputs["NPS"], b.outputs["NST"])
    assert a.total == pytest.approx(b.total, rel=1e-12)
    assert a.sigma == pytest.approx(b.sigma, rel=1e-9)


def test_the_issues_corridor_no_longer_costs_what_a_block_of_its_area_does(ada):
    corridor = run_estimate(with_block(ada, 20_000, 600))
    block = run_estimate(with_block(ada, 4_000, 3_000))
    assert corridor.outputs["NST"] < block.outputs["NST"]
    assert corridor.total > block.total  # more photos and more flying for the same area
    # and the paper's square of that area is neither
    square = run_estimate(replace(with_block(ada, 4_000, 3_000), block=Block()))
    assert square.total not in (corridor.total, block.total)


def test_the_strip_rule_is_read_and_refused(ada):
    text = scenario_toml(with_block(ada, 20_000, 600, "paper"))
    assert 'strips = "paper"' in text
    assert parse_scenario(text).block.strips == "paper"
    with pytest.raises(InputError) as refused:
        parse_scenario(text.replace('strips = "paper"', 'strips = "round"'))
    assert "block.strips = 'round': must be \"whole\"" in str(refused.value)
    typed = text.replace("length = 20000.0", 'length = "20 km"').replace(
        "width = 600.0", 'width = "600 m"'
    )
    # each side keeps the unit it was typed in (m is the model's own, so none)
    assert parse_scenario(typed).block == Block(20_000, 600, "paper", "km", None)


def test_one_count_in_every_place_of_python(tmp_path, ada):
    scenario = with_block(ada, 20_000, 600)
    est = run_estimate(scenario)
    y = est.outputs
    assert (y["NST"], y["NPS"]) == (2, 12)  # by hand: 600 m in 1 spacing, 20 km in 11
    words = block_words(est)
    assert "2 strips of 12 photos = 24 photos" in words
    path = tmp_path / "corridor.toml"
    path.write_text(scenario_toml(scenario), encoding="utf-8")
    data = json.loads(run("estimate", str(path), "--json").output)
    assert (data["outputs"]["NST"], data["outputs"]["NPPC"]) == (2, 24)
    plan = json.loads(run("flightplan", "--scenario", str(path), "--json").output)["flight_plan"]
    assert (plan["strips"], plan["photos_per_strip"], plan["photos"]) == (2, 12, 24)
    assert plan["line_length"] == pytest.approx(2 * y["LF"], rel=1e-15)
    book = tmp_path / "corridor.xlsx"
    build_workbook(scenario, 0).save(book)
    rows = {key: (L.FLIGHT, f"B{row}") for key, (row, _, _) in CROSSFIELD_ROWS.items()}
    saved = read_values(book, [*rows.values(), (L.BID, L.CLIENT_SCOPE_CELL)])
    assert (saved[rows["strips"]], saved[rows["photos_per_strip"]]) == (2, 12)
    scope = saved[(L.BID, L.CLIENT_SCOPE_CELL)]
    assert "about 24 photographs in about 2 strips" in scope
    assert "(20.0 km × 600 m)" in scope  # a side under a km in m


def _edited(tmp_path, ada):
    """The Ada County workbook with its block typed in: a corridor of A's area."""
    path = tmp_path / "edited.xlsx"
    build_workbook(ada, 200).save(path)
    wb = openpyxl.load_workbook(path)
    side = ada.values()["A"] / 6_000
    ws = wb[L.INPUTS_SHEET]
    ws[f"{L.VALUE_COL}{L.BLOCK_ROWS['length']}"] = side
    ws[f"{L.VALUE_COL}{L.BLOCK_ROWS['width']}"] = 6_000
    wb.save(path)
    return path, replace(ada, block=Block(side, 6_000))


def _cases(tmp_path, ada):
    """Workbooks of rectangles and corridors, and the scenarios they hold."""
    cases = {
        "rectangle": with_block(ada, 40_000, 22_662.5),
        "corridor": with_block(ada, 60_000, 500),
        "paper": with_block(ada, 60_000, 500, "paper"),
        "little control": with_control(with_block(ada, 60_000, 500), 3),
    }
    paths = {}
    for name, scenario in cases.items():
        paths[name] = tmp_path / f"{name}.xlsx"
        build_workbook(scenario, 200).save(paths[name])
    paths["edited"], cases["edited"] = _edited(tmp_path, ada)
    return paths, cases


def with_control(scenario, points):
    """The scenario with ``points`` existing control points (NSI)."""
    inputs = dict(scenario.inputs)
    inputs["NSI"] = replace(inputs["NSI"], value=points)
    return replace(scenario, inputs=inputs)


def _want(scenario):
    est = run_estimate(scenario, mc_samples=200, keep_trials=True)
    return {**reference_cells(est), **risk_cells(est, 95.0)}, est


@pytest.mark.libreoffice
def test_rectangles_and_corridors_recomputed_by_libreoffice(tmp_path, ada):
    require_libreoffice()
    from photocost.boundary.recalc import libreoffice_recalculate

    paths, cases = _cases(tmp_path, ada)
    names = list(paths)
    outs = libreoffice_recalculate([paths[n] for n in names], tmp_path / "lo")
    problems = []
    for name, out in zip(names, outs, strict=True):
        want, est = _want(cases[name])
        refs = [*want, *((L.FLIGHT, f"B{row}") for row, _, _ in CROSSFIELD_ROWS.values())]
        got = read_values(out, refs)
        problems += mismatches(got, want, name)
        strips = got[(L.FLIGHT, f"B{CROSSFIELD_ROWS['strips'][0]}")]
        assert strips == pytest.approx(est.outputs["NST"], rel=1e-12), name
    assert problems == []
    # the edited workbook is the corridor's now: its scope text says so
    scope = read_values(outs[names.index("edited")], [(L.BID, L.CLIENT_SCOPE_CELL)])
    edited = run_estimate(cases["edited"]).outputs
    assert f"in about {edited['NST']:.0f} strips" in next(iter(scope.values()))


@pytest.mark.gnumeric
def test_rectangles_and_corridors_recomputed_by_gnumeric(tmp_path, ada):
    require_gnumeric()
    from photocost.boundary.recalc import gnumeric_recalculate

    paths, cases = _cases(tmp_path, ada)
    problems = []
    for name in ("corridor", "edited"):
        out = gnumeric_recalculate(paths[name], tmp_path / "gnumeric")
        want, _ = _want(cases[name])
        problems += mismatches(read_values(out, list(want)), want, name)
    assert problems == []


def test_the_block_is_carried_by_the_workbook(tmp_path, ada):
    scenario = with_block(ada, 60_000, 500, "paper")
    path = tmp_path / "corridor.xlsx"
    build_workbook(scenario, 0).save(path)
    back = scenario_from_workbook(openpyxl.load_workbook(path), str(path))
    assert back.block == Block(60_000, 500, "paper")
    result = run("verify", str(path))
    assert result.exit_code == 0, result.output
    extracted = tmp_path / "back.toml"
    result = run("extract", str(path), "-o", str(extracted))
    assert result.exit_code == 0, result.output
    assert parse_scenario(extracted.read_text(encoding="utf-8")).block == back.block
    rebuilt = tmp_path / "rebuilt.xlsx"
    result = run("build", "--from", str(path), "-o", str(rebuilt))
    assert result.exit_code == 0, result.output
    again = scenario_from_workbook(openpyxl.load_workbook(rebuilt), str(rebuilt))
    assert again.block == back.block


def test_the_readmes_block_and_its_scope(tmp_path, ada):
    import re

    readme = (ROOT / "README.md").read_text(encoding="utf-8")
    section = readme[readme.index("## Blocks and corridors") :]
    snippet = re.search(r"```toml\n(.*?)```", section, re.S).group(1)
    text = scenario_toml(ada) + "\n" + snippet
    scenario = parse_scenario(text)
    assert scenario.block == Block(151_000, 6_000, "whole", "km", "km")
    # the scope the README quotes, for Ada County's area laid out as that corridor
    corridor = replace(ada, block=Block(ada.values()["A"] / 6_000, 6_000))
    path = tmp_path / "corridor.xlsx"
    build_workbook(corridor, 0).save(path)
    scope = read_values(path, [(L.BID, L.CLIENT_SCOPE_CELL)])[(L.BID, L.CLIENT_SCOPE_CELL)]
    quoted = re.search(r'scope \("(about \d+ photographs in about \d+ strips)"\)', section)
    assert quoted.group(1) in scope


def test_the_bid_warns_of_what_the_estimate_warns_of(tmp_path, ada):
    corridor = replace(ada, block=Block(ada.values()["A"] / 6_000, 6_000))
    path = tmp_path / "corridor.toml"
    path.write_text(scenario_toml(corridor), encoding="utf-8")
    warned = [w.message for w in run_estimate(corridor).warnings]
    assert any(w.startswith("too little existing control") for w in warned)  # the perimeter's
    result = run("bid", str(path), "-o", str(tmp_path / "bid.csv"))
    assert result.exit_code == 0, result.output
    assert [line[4:] for line in result.output.splitlines() if line.startswith("  ! ")] == warned


def test_the_control_plan_of_the_flight_against_the_existing_control(ada):
    # the report's rules (HR-342 §4.6): a block of two strips or more needs its 4 corners
    corridor = with_block(ada, 60_000, 500)  # 2 strips of 34 photos (worked by hand above)
    assert not [w for w in run_estimate(corridor).warnings if w.code == "ground_control"]
    short = run_estimate(with_control(corridor, 3))
    (warning,) = [w for w in short.warnings if w.code == "ground_control"]
    assert warning.message == (
        "too little ground control for the flight: the report's control plan (HR-342 §4.6) needs "
        "4 points for 2 strip(s) of 34 photos, but NSI = 3 existing control points"
    )
    # a single strip (the paper's count on a block narrower than a hair) needs the strip's own:
    # 2 + 2 at its ends and 2 in every 5th photo, and height control in every other photo
    from photocost.core.control import ground_control_needed

    assert ground_control_needed(1, 34) == 4 + 2 * 6 + 17
