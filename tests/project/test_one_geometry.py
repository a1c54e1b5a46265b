"""One geometry, one truth (issue 41): with a block the area is length × width, the block's
size carries its uncertainty, and every command and the workbook price one job.

Expected numbers: the corridor's area by hand (20 mi × 3,900 ft), the partials of the smooth
counts by automatic differentiation (``uncertainties``) beside the routine's forward
differences, the linear sigma against the whole-count trials, and LibreOffice's recalculation
of a typed length against ``estimate`` of the file's ``extract``.
"""

from __future__ import annotations

import re
from dataclasses import replace

import numpy as np
import openpyxl
import pytest
from uncertainties import ufloat

from photocost.core.errors import InputError
from photocost.core.model import Shape, continuous, evaluate
from photocost.core.uncertainty import error_budget, model_error_budget
from photocost.project.block import Block
from photocost.project.estimate import run_estimate
from photocost.project.scenario import load_scenario, parse_scenario
from photocost.project.units import FOOT, MILE
from photocost.verify.structure.cell_audit import editable_cells
from photocost.workbook import layout as L
from photocost.workbook.build import build_workbook

from ..conftest import ROOT, run
from ..harness import require_libreoffice

US_JOB = ROOT / "tests" / "scenarios" / "us_corridor.toml"
#: the corridor's A line as the file types it
A_LINE = 'A = { value = 9490, sigma = 949, unit = "acres" }'


def _corridor(length: str = "20 mi", width: str = "3900 ft", area: str = A_LINE) -> str:
    text = US_JOB.read_text(encoding="utf-8")
    assert A_LINE in text and 'length = "20 mi"' in text and 'width = "3900 ft"' in text
    text = text.replace('length = "20 mi"', f'length = "{length}"')
    return text.replace('width = "3900 ft"', f'width = "{width}"').replace(A_LINE, area)


def test_with_a_block_the_area_is_its_length_times_width():
    by_hand = 20 * 5280 * 3900 * 0.3048**2  # 20 mi × 3,900 ft in m²
    typed = parse_scenario(_corridor())  # A typed 9,490 acres: within 5 % of the product
    assert typed.inputs["A"].value == pytest.approx(by_hand, rel=1e-15)
    assert typed.inputs["A"].sigma == pytest.approx(949 * 4046.8564224, rel=1e-15)
    left_out = parse_scenario(_corridor(area='A = { sigma = 949, unit = "acres" }'))
    assert left_out.inputs == typed.inputs  # A's value may be left out: the block gives it
    # the CLI's refusal of three numbers for two facts, in the words verify uses too
    with pytest.raises(InputError) as refused:
        parse_scenario(_corridor(length="22 mi"))
    assert "with a block the area is length × width" in str(refused.value)
    assert "makes 42,087,307 m², but A = 38,404,667 m²" in str(refused.value)


def test_a_longer_corridor_never_flies_fewer_photos_or_strips():
    area = 'A = { sigma = 949, unit = "acres" }'  # the block's size from its sides alone
    previous = None
    for tenths in range(100, 401, 5):  # 10 mi to 40 mi
        est = run_estimate(parse_scenario(_corridor(f"{tenths / 10} mi", area=area)))
        counts = (est.outputs["NPS"], est.outputs["NST"], est.outputs["NPPC"])
        assert est.outputs["LF"] >= tenths / 10 * MILE * (1 - 1e-12)  # never less than the block
        if previous is not None:
            assert all(now >= before for now, before in zip(counts, previous, strict=True))
        previous = counts
    wider = [
        run_estimate(parse_scenario(_corridor(width=f"{w} ft", area=area))).outputs["NST"]
        for w in range(1000, 20001, 500)
    ]
    assert wider == sorted(wider) and wider[-1] > wider[0]


def test_the_workbooks_area_is_the_blocks_formula_and_not_editable(tmp_path):
    scenario = load_scenario(US_JOB)
    path = tmp_path / "corridor.xlsx"
    build_workbook(scenario, 0).save(path)
    ws = openpyxl.load_workbook(path)[L.INPUTS_SHEET]
    row = L.input_row(0)
    assert ws[f"A{row}"].value == "A"
    assert ws[f"{L.VALUE_COL}{row}"].value == "=BLOCK_L*BLOCK_W"
    editable = {ws.cell(row=r, column=c).coordinate for r, c in editable_cells(ws)}
    assert f"{L.VALUE_COL}{row}" not in editable  # length and width are the block's inputs
    assert {f"{L.SIGMA_COL}{row}", f"{L.VALUE_COL}{L.BLOCK_ROWS['length']}"} <= editable
    cached = openpyxl.load_workbook(path, data_only=True)[L.INPUTS_SHEET]
    assert cached[f"{L.VALUE_COL}{row}"].value == pytest.approx(20 * MILE * 3900 * FOOT)
    # without a block A is the number typed, and editable
    square = tmp_path / "square.xlsx"
    build_workbook(load_scenario(ROOT / "templates" / "ada_county_1978.toml"), 0).save(square)
    ws = openpyxl.load_workbook(square)[L.INPUTS_SHEET]
    assert ws[f"{L.VALUE_COL}{row}"].value == 906_500_000
    assert f"{L.VALUE_COL}{row}" in {
        ws.cell(row=r, column=c).coordinate for r, c in editable_cells(ws)
    }


def _ada_corridor(length: float, width: float) -> object:
    """Ada County's inputs (every one normal) on a block, its area 10 % uncertain."""
    ada = load_scenario(ROOT / "templates" / "ada_county_1978.toml")
    inputs = dict(ada.inputs)
    inputs["A"] = replace(inputs["A"], value=length * width, sigma=0.1 * length * width)
    return replace(ada, inputs=inputs, block=Block(length, width))


CORRIDORS = ((20_000, 600), (60_000, 500), (12_000, 4_000))


@pytest.mark.parametrize(("length", "width"), CORRIDORS)
def test_the_smooth_counts_pass_through_the_whole_ones(length, width):
    scenario = _ada_corridor(length, width)
    x, shape = scenario.values(), scenario.block.shape
    whole, smooth = evaluate(x, shape), evaluate(x, continuous(shape, x))
    for key, value in whole.items():
        assert smooth[key] == pytest.approx(value, rel=1e-12, nan_ok=True), key
    assert float(whole["NST"]).is_integer() and float(whole["NPS"]).is_integer()


@pytest.mark.parametrize(("length", "width"), CORRIDORS)
def test_each_partial_is_the_smooth_counts_derivative_two_ways(length, width):
    # automatic differentiation of the smooth form beside the routine's forward difference
    scenario = _ada_corridor(length, width)
    x, sigmas = scenario.values(), scenario.sigmas()
    smooth = continuous(scenario.block.shape, x)
    budget = model_error_budget(x, sigmas, shape=scenario.block.shape)
    # a zero stays a plain 0 (TSM = 0 switches monumentation off; a ufloat is never == 0)
    numbers = {k: ufloat(v, 1.0, k) if v else v for k, v in x.items()}
    total = evaluate(numbers, smooth)["TPCOST"]
    derivatives = {k: total.derivatives.get(numbers[k], 0.0) if x[k] else 0.0 for k in x}
    assert budget.value == float(evaluate(x, scenario.block.shape)["TPCOST"])  # whole counts
    for symbol in ("A", "AE", "SD"):  # the geometry: no partial at all on whole counts
        assert budget.partials[symbol] != 0
    for symbol, partial in budget.partials.items():
        if x[symbol] == 0:
            continue  # stepped by delta itself: a jump at TSM = 0, not a derivative
        # as terms of sigma: an input without effect (TLM) is cancellation noise either way
        term, by_hand = partial * sigmas[symbol], derivatives[symbol] * sigmas[symbol]
        assert term == pytest.approx(by_hand, rel=2e-3, abs=1e-6 * budget.sigma), symbol


@pytest.mark.parametrize(("length", "width"), CORRIDORS)
def test_the_linear_sigma_of_a_block_agrees_with_its_whole_count_trials(length, width):
    scenario = _ada_corridor(length, width)
    est = run_estimate(scenario, mc_samples=20_000)
    assert est.budget.sigma == pytest.approx(est.monte_carlo.sd, rel=0.15)
    # the paper's counts unshifted would take the partials at another job's counts (a narrow
    # corridor's fraction of a strip): the reason they are shifted (core.uncertainty)
    x, shape = scenario.values(), scenario.block.shape
    unshifted = error_budget(
        lambda v: evaluate(v, shape)["TPCOST"],
        x,
        scenario.sigmas(),
        slope=lambda v: evaluate(v, Shape(shape.aspect, whole=False))["TPCOST"],
    )
    if width < 1000:
        assert unshifted.sigma > 2 * est.monte_carlo.sd


def test_without_a_block_the_routine_is_the_papers_bit_for_bit():
    for name in ("ada_county_1978", "brown_1976"):
        scenario = load_scenario(ROOT / "templates" / f"{name}.toml")
        x, sigmas = scenario.values(), scenario.sigmas()
        paper = error_budget(lambda v: evaluate(v)["TPCOST"], x, sigmas)
        assert model_error_budget(x, sigmas) == paper
        assert run_estimate(scenario).budget == paper


def test_the_trials_keep_the_whole_counts():
    scenario = _ada_corridor(20_000, 600)
    est = run_estimate(scenario, mc_samples=2_000, keep_trials=True)
    table = est.trials()
    for count in ("NPS", "NST"):
        drawn = np.asarray(table.outputs[count])
        assert np.all(drawn == np.round(drawn)), count
    assert len(set(np.asarray(table.outputs["NPS"]).tolist())) > 1  # the area and scale move it


def test_flightplan_names_the_block_apart_from_the_extent_flown():
    result = run("flightplan", "--scenario", str(US_JOB))
    assert result.exit_code == 0, result.output
    lines = result.output.splitlines()
    assert lines[2].startswith("  block 20 mi × 3,900 ft (whole strips): flown ")
    assert re.search(
        r"L = [\d.,]+ mi \([\d.,]+ m\): length flown along the flight lines", result.output
    )
    assert re.search(r"W = [\d.,]+ ft \([\d.,]+ m\): width flown across them", result.output)
    # one camera for the job: the photo scale the bid states
    est = run_estimate(load_scenario(US_JOB))
    assert f"photo scale f/H               1 : {1 / est.outputs['S']:,.0f}" in result.output


def test_one_job_has_one_photo_scale(tmp_path):
    # the Flight plan sheet's plan (the job's camera) and the bid's scope state one scale
    from photocost.workbook.flight_sheet import FLIGHT_ROWS

    for source in (US_JOB, ROOT / "templates" / "ada_county_1978.toml"):
        path = tmp_path / f"{source.stem}.xlsx"
        build_workbook(load_scenario(source), 0).save(path)
        wb = openpyxl.load_workbook(path, data_only=True)
        row = FLIGHT_ROWS["scale_words"][0]
        sheet = wb[L.FLIGHT][f"{L.FLIGHT_VALUE_COL}{row}"].value
        scope = wb[L.BID][L.CLIENT_SCOPE_CELL].value
        assert sheet.startswith("1:") and f"at a scale of {sheet} from" in scope, (sheet, scope)


@pytest.mark.libreoffice
def test_a_length_typed_in_libreoffice_prices_the_job_the_command_line_prices(tmp_path):
    require_libreoffice()
    from tests.lo_edit import libreoffice_type

    built = tmp_path / "corridor.xlsx"
    build_workbook(load_scenario(US_JOB), 1000).save(built)
    length = f"{L.VALUE_COL}{L.BLOCK_ROWS['length']}"
    sigma = f"{L.SIGMA_COL}{L.input_row(0)}"
    jobs = [
        (built, tmp_path / "longer.xlsx", [(L.INPUTS_SHEET, length, str(22 * MILE))]),
        (built, tmp_path / "sigma.xlsx", [(L.INPUTS_SHEET, sigma, "8000000")]),
    ]
    saved = libreoffice_type(jobs)
    before = run_estimate(load_scenario(US_JOB))
    for path in saved:
        out = tmp_path / f"{path.stem}.toml"
        result = run("extract", str(path), "-o", str(out))
        assert result.exit_code == 0, result.output
        est = run_estimate(load_scenario(out))
        wb = openpyxl.load_workbook(path, data_only=True)

        def saved_value(ref: tuple[str, str], wb: openpyxl.Workbook = wb) -> float:
            return float(wb[ref[0]][ref[1]].value)

        for symbol in ("TPCOST", "NPPC", "NST", "NPS"):
            assert saved_value(L.OUTPUT_REFS[symbol]) == pytest.approx(
                est.outputs[symbol], rel=1e-9
            ), (path.name, symbol)
        assert saved_value(L.SIGMA_CELL) == pytest.approx(est.budget.sigma, rel=1e-9)
        for symbol in ("NPS", "NST", "NPPC"):  # a longer corridor never flies fewer
            assert est.outputs[symbol] >= before.outputs[symbol]
        verified = run("verify", str(path))
        assert verified.exit_code == 0, verified.output  # an honest edit
    longer = run_estimate(load_scenario(tmp_path / "longer.toml"))
    assert longer.scenario.block.length == pytest.approx(22 * MILE)
    assert longer.outputs["NPS"] > before.outputs["NPS"]
    assert longer.scenario.inputs["A"].value == pytest.approx(22 * MILE * 3900 * FOOT)


@pytest.mark.libreoffice
def test_verify_names_the_broken_block_rule_first(tmp_path):
    require_libreoffice()
    from tests.lo_edit import libreoffice_type

    rows = L.BLOCK_ROWS
    edits = [
        (L.INPUTS_SHEET, f"{L.VALUE_COL}{rows['length']}", "40000"),
        (L.INPUTS_SHEET, f"{L.VALUE_COL}{rows['width']}", "30000"),
    ]  # a block typed into a square's workbook: 1,200 km² against A's 906.5 km²
    (saved,) = libreoffice_type(
        [(ROOT / "workbook" / "photocost.xlsx", tmp_path / "b.xlsx", edits)]
    )
    result = run("verify", str(saved))
    assert result.exit_code == 1
    findings = [line for line in result.output.splitlines() if line.startswith("  - ")]
    assert findings[0].startswith(
        f"  - Inputs!{L.VALUE_COL}{rows['length']}: the inputs break a rule"
    )
    assert "makes 1,200,000,000 m², but A = 906,500,000 m²" in findings[0]
    assert len(findings) == 2 and " differ, in " in findings[1]  # the consequences in one line
    extracted = run("extract", str(saved), "-o", str(tmp_path / "b.toml"))
    assert extracted.exit_code == 2  # refused by the same rule, in the same words
    assert "makes 1,200,000,000 m², but A = 906,500,000 m²" in extracted.output


# --- the block's sides uncertain, inputs of their own (issue 41, item 2) ---------------------

#: the corridor's width typed with a sigma, and A without one (the size's uncertainty is the
#: sides')
SIDE_LINE = 'width = { value = 3900, sigma = 300, unit = "ft" }'


def _uncertain_width(sigma_a: str = "0") -> str:
    text = US_JOB.read_text(encoding="utf-8")
    assert 'width = "3900 ft"' in text and A_LINE in text
    return text.replace('width = "3900 ft"', SIDE_LINE).replace(
        A_LINE, f'A = {{ sigma = {sigma_a}, unit = "acres" }}'
    )


def test_an_uncertain_side_is_an_input_of_its_own():
    scenario = parse_scenario(_uncertain_width())
    width = scenario.extensions["BLOCK_W"]
    assert (width.value, width.sigma) == pytest.approx((3900 * FOOT, 300 * FOOT))  # by hand
    assert scenario.extensions["BLOCK_L"].sigma == 0  # the other side exact, beside it
    job = scenario.job
    assert list(job.values)[-2:] == ["BLOCK_L", "BLOCK_W"]
    assert job.sigmas["BLOCK_W"] == pytest.approx(91.44)
    # a block without a sigma on either side is the block as before: no input added
    assert parse_scenario(US_JOB.read_text(encoding="utf-8")).extensions == {}
    # a side's sigma of 0 keeps it an input (a sigma to edit): the job prices as without
    exact = parse_scenario(_uncertain_width().replace("sigma = 300", "sigma = 0"))
    assert exact.extensions["BLOCK_W"].sigma == 0
    plain = parse_scenario(US_JOB.read_text(encoding="utf-8").replace("sigma = 949", "sigma = 0"))
    assert run_estimate(exact).budget.sigma == pytest.approx(run_estimate(plain).budget.sigma)


def test_the_size_is_uncertain_once():
    with pytest.raises(InputError) as caught:
        parse_scenario(_uncertain_width(sigma_a="949"))
    assert "A.sigma = 949: with the block's sides inputs of their own" in str(caught.value)
    assert "give A sigma = 0 (it would count twice)" in str(caught.value)


@pytest.mark.parametrize(
    ("side", "words"),
    [
        ('{ value = 3900, sigmma = 300, unit = "ft" }', "block.width.sigmma = 300: unknown key"),
        ('{ value = 3900, sigam = 300, unit = "ft" }', "(did you mean sigma?)"),
        ('{ value = 3900, sigma = -30, unit = "ft" }', "block.width.sigma = "),
        ('{ value = 3900, sigma = 300, unit = "ft", distribution = "uniform" }',
         "block.width.distribution"),
    ],
)  # fmt: skip
def test_a_mistyped_side_is_refused_by_its_key(side, words):
    with pytest.raises(InputError) as caught:
        parse_scenario(_uncertain_width().replace(SIDE_LINE, f"width = {side}"))
    assert words in str(caught.value)


def test_the_estimate_carries_the_side_s_uncertainty(tmp_path):
    path = tmp_path / "sides.toml"
    path.write_text(_uncertain_width(), encoding="utf-8")
    report = run("estimate", str(path))
    assert report.exit_code == 0, report.output
    row = next(line for line in report.output.splitlines() if "(BLOCK_W)" in line)
    assert "3,900 ± 300" in row and " ft " in row  # in the unit typed, its partial per ft
    est = run_estimate(load_scenario(path), mc_samples=4000)
    share = est.budget.shares["BLOCK_W"]
    assert share > 0 and est.budget.shares["A"] == 0
    readme = (ROOT / "README.md").read_text(encoding="utf-8")
    assert f"a width ± 300 ft carries\n{share:.2f} % of the variance" in readme  # its claim
    model = " ".join((ROOT / "docs" / "model.md").read_text(encoding="utf-8").split())
    area = run_estimate(load_scenario(US_JOB)).budget.shares["A"]
    assert f"the width carries {share:.2f} % of the variance, against A's {area:.2f} %" in model
    # the partial per ft against a central difference over half a foot either side, on the
    # counts the routine takes its partials on (smooth through the whole ones)
    x = est.scenario.job.values
    smooth = continuous(est.scenario.block.shape, x)

    def total(feet: float) -> float:
        return float(evaluate({**x, "BLOCK_W": feet * FOOT}, smooth)["TPCOST"])

    per_ft = float(re.split(r"\s{2,}", row.split("ft", 1)[1].strip())[0].replace(",", ""))
    assert per_ft == pytest.approx(total(3900.5) - total(3899.5), rel=5e-3)
    data = est.to_json()
    assert data["contributions"]["BLOCK_W"] == pytest.approx(share)
    assert est.budget.sigma == pytest.approx(est.monte_carlo.sd, rel=0.25)


def test_an_uncertain_side_survives_extract_and_the_scenario_text(tmp_path):
    source = tmp_path / "sides.toml"
    source.write_text(_uncertain_width(), encoding="utf-8")
    built = tmp_path / "sides.xlsx"
    assert run("build", str(source), "-o", str(built)).exit_code == 0
    back = tmp_path / "back.toml"
    result = run("extract", str(built), "-o", str(back))
    assert result.exit_code == 0, result.output
    assert SIDE_LINE in back.read_text(encoding="utf-8")
    assert load_scenario(back).extensions == load_scenario(source).extensions


def _typed_in_libreoffice(tmp_path, trials: int, cell: str, typed: str):
    """The uncertain-width corridor built with ``trials`` trials, ``typed`` into the Inputs
    sheet's ``cell`` by LibreOffice and saved: the scenario file and the saved workbook."""
    require_libreoffice()
    from tests.lo_edit import libreoffice_type

    source = tmp_path / "sides.toml"
    source.write_text(_uncertain_width(), encoding="utf-8")
    built = tmp_path / "sides.xlsx"
    build_workbook(load_scenario(source), trials).save(built)
    edit = [(L.INPUTS_SHEET, cell, typed)]
    (saved,) = libreoffice_type([(built, tmp_path / "typed.xlsx", edit)])
    return source, saved


@pytest.mark.libreoffice
def test_a_side_s_sigma_typed_in_libreoffice_prices_the_job_the_command_line_prices(tmp_path):
    sigma = L.SIGMA_COL(L.BLOCK_ROWS["width"])
    source, saved = _typed_in_libreoffice(tmp_path, 1000, sigma, "400")
    out = tmp_path / "wider.toml"
    assert run("extract", str(saved), "-o", str(out)).exit_code == 0
    est = run_estimate(load_scenario(out), mc_samples=1000)
    assert est.scenario.extensions["BLOCK_W"].sigma == pytest.approx(400)  # in m, as typed
    wb = openpyxl.load_workbook(saved, data_only=True)
    sheet, cell = L.SIGMA_CELL
    assert float(wb[sheet][cell].value) == pytest.approx(est.budget.sigma, rel=1e-9)
    assert est.budget.sigma > run_estimate(load_scenario(source)).budget.sigma
    verified = run("verify", str(saved))
    assert verified.exit_code == 0, verified.output  # an honest edit


@pytest.mark.libreoffice
def test_a_side_s_sigma_typed_to_zero_keeps_the_workbook_the_model(tmp_path):
    # a user takes the width's uncertainty out: the same workbook, its sigma that of the job
    # with exact sides, verified clean and extracted
    width = L.SIGMA_COL(L.BLOCK_ROWS["width"])
    _, saved = _typed_in_libreoffice(tmp_path, 200, width, "0")
    verified = run("verify", str(saved))
    assert verified.exit_code == 0, verified.output
    out = tmp_path / "exact.toml"
    assert run("extract", str(saved), "-o", str(out)).exit_code == 0
    est = run_estimate(load_scenario(out))
    assert est.scenario.extensions["BLOCK_W"].sigma == 0 and est.budget.shares["BLOCK_W"] == 0
    wb = openpyxl.load_workbook(saved, data_only=True)
    sheet, cell = L.SIGMA_CELL
    assert float(wb[sheet][cell].value) == pytest.approx(est.budget.sigma, rel=1e-9)


def test_a_s_sigma_is_locked_beside_the_sides(tmp_path):
    # A's uncertainty is its sides': its sigma cell is no yellow cell to type into
    scenario = parse_scenario(_uncertain_width())
    ws = build_workbook(scenario, 0)[L.INPUTS_SHEET]
    a_sigma = ws[L.SIGMA_COL(L.input_row(0))]
    assert a_sigma.value == 0 and a_sigma.protection.locked
    width_sigma = ws[L.SIGMA_COL(L.BLOCK_ROWS["width"])]
    assert width_sigma.value == pytest.approx(300 * FOOT) and not width_sigma.protection.locked
    assert ws[L.INPUT_COLUMNS.range(L.BLOCK_ROWS["width"])].value == "must be > 0"
    plain = build_workbook(load_scenario(US_JOB), 0)[L.INPUTS_SHEET]
    assert not plain[L.SIGMA_COL(L.input_row(0))].protection.locked  # A's, without them


@pytest.mark.libreoffice
def test_verify_puts_a_broken_side_rule_at_its_cell(tmp_path):
    a_sigma = L.SIGMA_COL(L.input_row(0))
    _, saved = _typed_in_libreoffice(tmp_path, 200, a_sigma, "4000000")
    result = run("verify", str(saved))
    assert result.exit_code == 1
    first = next(line for line in result.output.splitlines() if line.startswith("  - "))
    assert first.startswith(f"  - Inputs!{a_sigma}: the inputs break a rule"), first
    assert "it would count twice" in first


def test_a_side_s_numbers_are_found_at_their_cells():
    # where verify puts a problem of an uncertain side's sigma or distribution number
    from photocost.workbook.read import typed_at

    width = L.BLOCK_ROWS["width"]
    assert typed_at("block.width.sigma") == (L.INPUTS_SHEET, L.SIGMA_COL(width))
    assert typed_at("block.width.min") == (L.INPUTS_SHEET, L.SPREAD_COLUMNS["min"](width))
    assert typed_at("block.width") == (L.INPUTS_SHEET, L.VALUE_COL(width))
    assert typed_at("block.length.value") == (L.INPUTS_SHEET, L.VALUE_COL(L.BLOCK_ROWS["length"]))
