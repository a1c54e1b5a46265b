"""GPS-era planning (Iowa DOT HR-342): the report's worked numbers, and workbook vs reference."""

from __future__ import annotations

import json
import math

import numpy as np
import openpyxl
import pytest

from photocost.boundary.recalc import FormulasEngine, libreoffice_recalculate, read_values
from photocost.core.errors import InputError
from photocost.core.model import evaluate
from photocost.core.savings import SavingsRates, baseline_from_model, gps_savings
from photocost.gps.camera import TrajectoryError, camera_positions, interpolate
from photocost.gps.flightplan import (
    FLIGHT_INPUTS,
    antenna_separation,
    control_plan,
    crossfield_geometry,
    flight_plan,
    relative_accuracy,
)
from photocost.workbook import layout as L
from photocost.workbook.build import build_camera_workbook
from photocost.workbook.flight_sheet import CROSSFIELD_ROWS, FLIGHT_ROWS
from photocost.workbook.layout import CAMERA_FIRST_ROW, CONTROL_FIRST_ROW

from ..conftest import FORMULAS_GROUP, run
from ..harness import require_libreoffice

# spec §3: m, b, c at t-0.5, t, t+0.5; t; T; V1; V2; a; u as the report prints them
REPORT_ROWS = [
    (
        475556.39847,
        475513.42596,
        475470.42316,
        20.0,
        20.3048863,
        -85.945008,
        -86.005606,
        -0.121196,
        475487.21688,
    ),
    (
        474995.93525,
        474952.45703,
        474909.17262,
        26.5,
        26.7269878,
        -86.95645,
        -86.568806,
        0.775288,
        474932.73895,
    ),
    (
        474431.68682,
        474388.31321,
        474344.97360,
        33.0,
        33.1437181,
        -86.747228,
        -86.679212,
        0.136032,
        474375.84747,
    ),
    (
        473869.20833,
        473826.04582,
        473782.91455,
        39.5,
        39.5646616,
        -86.325028,
        -86.262542,
        0.124972,
        473820.46416,
    ),
]


@pytest.mark.parametrize("row", REPORT_ROWS)
def test_the_reports_worked_rows(row):
    m, b, c, t, T, V1, V2, a, u = row
    # velocities and acceleration from the printed positions, to the report's digits (the
    # positions are printed to 0.01 mm, so the last printed digit of V may differ by ~2e-5)
    assert (b - m) / 0.5 == pytest.approx(V1, abs=3e-5)
    assert (c - b) / 0.5 == pytest.approx(V2, abs=3e-5)
    assert ((c - b) / 0.5 - (b - m) / 0.5) / 0.5 == pytest.approx(a, abs=1e-4)
    # the report's variant reproduces its position to the printed 0.01 mm (± one last digit,
    # since the epochs themselves are printed rounded)
    assert interpolate(m, b, c, 0.5, T - t, "report") == pytest.approx(u, abs=1.5e-5)
    # the exact parabola differs from it by a·h·dt/2
    exact = interpolate(m, b, c, 0.5, T - t, "exact")
    a_exact = (c - 2 * b + m) / 0.25
    assert exact - interpolate(m, b, c, 0.5, T - t, "report") == pytest.approx(
        a_exact * 0.5 * (T - t) / 2,
        abs=1e-9,  # the difference of two 475 km numbers
    )


def test_camera_positions_from_a_trajectory_with_an_offset():
    m, b, c, t, T, *_, u = REPORT_ROWS[1]
    trajectory = [(t - 0.5, m, 10.0, 100.0), (t, b, 12.0, 101.0), (t + 0.5, c, 14.0, 102.0)]
    (pos,) = camera_positions(trajectory, [T], offset=(1.0, 2.0, -3.0), method="report")
    assert pos.x - 1.0 == pytest.approx(u, abs=1.5e-5)
    assert pos.y == pytest.approx(12.0 + 4 * (T - t) + 2.0, rel=1e-12)  # linear: exact
    assert pos.z == pytest.approx(101.0 + 2 * (T - t) - 3.0, rel=1e-12)
    assert pos.method_difference == pytest.approx(
        abs((c - 2 * b + m) / (2 * 0.5) * (T - t)), rel=1e-9
    )  # about 4.4 cm in the report's second row
    assert pos.method_difference == pytest.approx(0.044, abs=0.001)


@pytest.mark.parametrize(
    ("times", "exposure", "words"),
    [
        ([0.0, 0.5, 0.5, 1.0], 0.6, "appears twice"),
        ([0.0, 1.0, 0.5, 1.5], 0.6, "not sorted"),
        ([0.0, 0.5, 1.0, 3.0, 3.5], 0.6, "a gap of 2 s after 1"),
        ([0.0, 0.5, 1.0, 1.5], 1.7, "exposure 1.7: outside"),
        ([0.0, 0.5, 1.0, 1.5], 0.2, "exposure 0.2: outside"),
        ([0.0, 0.5], 0.2, "at least 3"),
    ],
)
def test_bad_trajectories_are_refused(times, exposure, words):
    trajectory = [(t, t, t, t) for t in times]
    with pytest.raises(TrajectoryError, match=words):
        camera_positions(trajectory, [exposure])


def test_camera_cli(tmp_path):
    m, b, c, t, T, *_, u = REPORT_ROWS[0]
    traj = tmp_path / "trajectory.csv"
    traj.write_text(f"time,x,y,z\n{t - 0.5},{m},0,0\n{t},{b},0,0\n{t + 0.5},{c},0,0\n")
    expo = tmp_path / "exposures.csv"
    expo.write_text(f"time\n{T}\n")
    out = tmp_path / "positions.csv"
    assert run("camera", traj, expo, "-o", out, "--method", "report").exit_code == 0
    row = out.read_text().splitlines()[1].split(",")
    assert float(row[1]) == pytest.approx(u, abs=1.5e-5)
    bad = tmp_path / "bad.csv"
    bad.write_text("time,x,y,z\n0,1,1,1\n0,1,1,1\n1,1,1,1\n")
    result = run("camera", bad, expo)
    assert result.exit_code == 2 and "appears twice" in result.output


def test_antenna_separation_worked_values():
    assert antenna_separation(0.005, 0.0001) == pytest.approx(50.0)
    assert antenna_separation(0.001, 0.0001) == pytest.approx(10.0)
    # L = 2 m and 3 arc-minutes: s_rel = 2 · 3/60 · π/180 ≈ 0.00175 m (spec §4)
    assert relative_accuracy(2.0, 3 / 60 * math.pi / 180) == pytest.approx(0.00175, abs=1e-5)
    assert "50 m apart" in run("antenna").output
    with pytest.raises(InputError):
        antenna_separation(0.0, 0.0001)


def test_flight_plan_by_hand():
    # H = 1500 ft = 457.2 m, f = 152 mm, 9-in photos: F = 457.2/0.152 · 0.2286 = 687.6 m at
    # about 1:3000; at 3000 ft about 1:6000 (spec §1)
    x = dict(L=5000.0, W=3000.0, H=457.2, f=0.152, D=0.2286, FO=0.6, LO=0.3)
    plan = flight_plan(x)
    by_hand = 457.2 / 0.152 * 0.2286
    assert plan.F == pytest.approx(by_hand, rel=1e-12)  # noqa: SIM300 - F is the paper's name
    assert 1 / plan.scale == pytest.approx(3000, rel=0.01)
    assert 1 / flight_plan({**x, "H": 914.4}).scale == pytest.approx(6000, rel=0.01)
    # NS = (3000 − 687.6)/(0.7 · 687.6) + 1 = 5.804 → 6; NP = 5000/(0.4 · 687.6) + 1 = 19.18 → 20
    assert plan.strips_exact == pytest.approx((3000 - plan.F) / (0.7 * plan.F) + 1, rel=1e-12)
    assert (plan.strips, plan.photos_per_strip, plan.photos) == (6, 20, 120)
    assert plan.line_length == 30_000


def test_flight_plan_refuses_bad_input():
    with pytest.raises(InputError) as caught:
        flight_plan(dict(L=5000, W=3000, H=0, f=0.152, D=0.2286, FO=1.0, LO=0.3))
    assert {p.input for p in caught.value.problems} == {"H", "FO"}
    result = run("flightplan", "--height", "0")  # refused by the option itself, with its range
    assert result.exit_code == 2 and "Invalid value for '--height': 0.0 is not in the range" in (
        result.output
    )


def test_control_plan_by_hand():
    plan = control_plan(strips=6, photos=20, forward=0.6, lateral=0.3)
    strip = {r.item: r for r in plan["strip"]}
    assert strip["pass points common to 2 adjacent photos"].conventional == 6 * 19
    assert strip["horizontal ground control"].conventional == 4 + 2 * 4
    assert strip["vertical (height) ground control"].conventional == 10
    assert strip["horizontal ground control"].gps == 0
    block = {r.item: r for r in plan["block"]}
    assert block["tie points between adjacent strips"].conventional == 3 * 19 * 5
    assert block["ground control (horizontal and vertical)"].gps == 6
    no_ground = control_plan(6, 20, 0.6, 0.6)["block"][-1]
    assert no_ground.gps == 0  # GPS camera positions only, at 60 %/60 %


def test_crossfield_geometry_is_the_models_one_count(ada):
    out = evaluate(ada.values())
    c = crossfield_geometry(out)
    side = ada.values()["A"] ** 0.5  # the paper's square
    assert (c["length"], c["width"]) == (side, side)
    # the paper's [4]: (3·√A/G + 1)² photos, its strips and photos per strip 3·√A/G + 1 each
    assert c["strips"] == c["photos_per_strip"] == 3 * side / out["G"] + 1
    assert c["strips"] * c["photos_per_strip"] == pytest.approx(c["NPPC"], rel=1e-15)
    assert c["line_length"] == pytest.approx(c["strips"] * side, rel=1e-15)


def test_gps_savings_by_hand(ada):
    base = baseline_from_model(evaluate(ada.values()))
    table = gps_savings(base, SavingsRates())
    control, tri = base["ground control"], base["aerial triangulation"]
    assert table["GPS ground control"]["ground control"] == pytest.approx(0.75 * control)
    assert table["airborne GPS"]["ground control"] == pytest.approx(0.75 * 0.75 * control)
    assert table["airborne GPS"]["aerial triangulation"] == pytest.approx(0.75 * tri)
    assert table["multi-antenna airborne GPS"]["aerial triangulation"] == pytest.approx(
        0.75 * 0.75 * tri
    )
    total = sum(base.values())
    assert total == pytest.approx(evaluate(ada.values())["TPCOST"], rel=1e-12)


# ---- the workbook against the reference --------------------------------------------------

FP_INPUTS = [(L.FLIGHT, f"B{L.FLIGHT_INPUT_FIRST_ROW + k}") for k in range(len(FLIGHT_INPUTS))]
FP_OUTPUTS = {key: (L.FLIGHT, f"B{row}") for key, (row, _, _) in FLIGHT_ROWS.items()}
CF_OUTPUTS = {key: (L.FLIGHT, f"B{row}") for key, (row, _, _) in CROSSFIELD_ROWS.items()}
CONTROL = [(L.FLIGHT, f"{col}{CONTROL_FIRST_ROW + k}") for k in range(7) for col in "BC"]
SAVINGS = {
    (s, c): (L.SAVINGS, f"{col}{18 + i}")
    for i, s in enumerate(
        ("conventional", "GPS ground control", "airborne GPS", "multi-antenna airborne GPS")
    )
    for c, col in zip(("photography", "ground control", "aerial triangulation"), "BCD", strict=True)
}
ALL = [*FP_OUTPUTS.values(), *CF_OUTPUTS.values(), *CONTROL, *SAVINGS.values()]


def random_flight(rng):
    return dict(
        L=rng.uniform(500, 20000),
        W=rng.uniform(500, 10000),
        H=rng.uniform(300, 6000),
        f=rng.choice([0.088, 0.152, 0.21]),
        D=0.2286,
        FO=rng.uniform(0.55, 0.8),
        LO=rng.uniform(0.2, 0.65),
    )


def expected_flight(x):
    plan = flight_plan(x)
    want = {FP_OUTPUTS[k]: getattr(plan, k) for k in FP_OUTPUTS if k != "scale_words"}
    rows = [
        r
        for part in control_plan(plan.strips, plan.photos_per_strip, x["FO"], x["LO"]).values()
        for r in part
    ]
    for k, r in enumerate(rows):
        want[(L.FLIGHT, f"B{CONTROL_FIRST_ROW + k}")] = r.conventional
        want[(L.FLIGHT, f"C{CONTROL_FIRST_ROW + k}")] = r.gps
    return want


def agree(actual, want, rtol=1e-9):
    return [
        (ref, actual.get(ref), w)
        for ref, w in want.items()
        if not abs(actual.get(ref) - w) <= rtol * max(abs(w), 1)
    ]


@FORMULAS_GROUP
def test_flight_and_savings_sheets_with_formulas(engines, ada):
    engine = engines("ada")
    saved = engine.evaluate_as_saved(ALL)
    out = evaluate(ada.values())
    # the report's control plan of Ada County's flight (18 whole strips): a block's 4 corners
    c = {**crossfield_geometry(out), "control_needed": 4, "NSI": 17, "NSJ": 346}
    want = {CF_OUTPUTS[k]: c[k] for k in CF_OUTPUTS}
    table = gps_savings(baseline_from_model(out), SavingsRates())
    want.update({ref: table[s][comp] for (s, comp), ref in SAVINGS.items()})
    assert agree(saved, want) == []
    rng = np.random.default_rng(5)
    problems = []
    plan = engine.function(FP_INPUTS, ALL)
    for _ in range(30):
        x = random_flight(rng)
        got = plan(*(x[k] for k in FLIGHT_INPUTS))
        problems += agree(got, expected_flight(x))
    assert problems == []


@FORMULAS_GROUP
def test_savings_sheet_with_an_entered_baseline(engines):
    # the baseline switched to "entered", the report's Iowa DOT figures typed in, and
    # multi-antenna at the report's upper 50 %
    edits = {"B4": "entered", "C6": 100_000, "C7": 70_000, "C8": 20_000, "B15": 0.5}
    cells = [(L.SAVINGS, cell) for cell in edits]
    got = engines("ada").function(cells, list(SAVINGS.values()))(*edits.values())
    base = {"photography": 100_000, "ground control": 70_000, "aerial triangulation": 20_000}
    table = gps_savings(base, SavingsRates(multi_antenna=0.5))
    assert agree(got, {ref: table[s][c] for (s, c), ref in SAVINGS.items()}) == []
    # GPS ground control cuts $70,000 of control by 25 % to $52,500
    assert got[SAVINGS[("GPS ground control", "ground control")]] == pytest.approx(52_500)


def fill_camera(path, trajectory, exposures, method="exact", offset=(0.0, 0.0, 0.0)):
    wb = build_camera_workbook(epochs=len(trajectory) + 3, exposures=len(exposures) + 1)
    ws = wb.active
    ws["B3"] = method
    for col, v in zip("BCD", offset, strict=True):
        ws[f"{col}4"] = v
    for k, row in enumerate(trajectory):
        for col, v in zip("ABCD", row, strict=True):
            ws[f"{col}{CAMERA_FIRST_ROW + k}"] = v
    for k, t in enumerate(exposures):
        ws[f"F{CAMERA_FIRST_ROW + k}"] = t
    wb.save(path)
    return [
        (L.CAMERA, f"{col}{CAMERA_FIRST_ROW + k}") for k in range(len(exposures)) for col in "GHIJ"
    ]


def smooth_trajectory(n=30):
    t = np.arange(n) * 0.5 + 100.0
    return [
        (
            float(ti),
            475000 - 86 * (ti - 100) + 0.06 * (ti - 100) ** 2,
            4630000 + 3 * np.sin(ti / 7),
            900 + 0.4 * np.cos(ti / 5),
        )
        for ti in t
    ]


def expected_camera(trajectory, exposures, method, offset):
    want = []
    for p in camera_positions(trajectory, exposures, offset, method):
        want += [p.x, p.y, p.z, p.method_difference]
    return want


@pytest.mark.parametrize("method", ["exact", "report"])
def test_camera_workbook_with_formulas(tmp_path, method):
    trajectory = smooth_trajectory()
    exposures = [100.7, 103.25, 108.9, 112.1]
    refs = fill_camera(tmp_path / "cam.xlsx", trajectory, exposures, method, (0.5, -0.2, 1.1))
    got = FormulasEngine(tmp_path / "cam.xlsx", [], refs).evaluate_as_saved()
    want = expected_camera(trajectory, exposures, method, (0.5, -0.2, 1.1))
    for ref, w in zip(refs, want, strict=True):
        assert got[ref] == pytest.approx(w, rel=1e-9, abs=1e-9), ref


def test_camera_workbook_outside_the_trajectory(tmp_path):
    refs = fill_camera(tmp_path / "cam.xlsx", smooth_trajectory(10), [99.0, 200.0])
    got = FormulasEngine(tmp_path / "cam.xlsx", [], refs).evaluate_as_saved()
    assert got[refs[0]] == "outside the trajectory" and got[refs[4]] == "outside the trajectory"


@pytest.mark.libreoffice
def test_gps_sheets_with_libreoffice(tmp_path, built_small, ada):
    # the flight plan and the savings do not depend on the trials: a 25-trial build
    require_libreoffice()
    rng = np.random.default_rng(9)
    files, cases = [], []
    for k in range(4):
        x = random_flight(rng)
        path = tmp_path / f"fp{k}.xlsx"
        wb = openpyxl.load_workbook(built_small)
        for (_, cell), key in zip(FP_INPUTS, FLIGHT_INPUTS, strict=True):
            wb[L.FLIGHT][cell] = x[key]
        wb.save(path)
        files.append(path)
        cases.append(x)
    trajectory = smooth_trajectory()
    exposures = [100.7, 103.25, 108.9]
    cam_refs = fill_camera(tmp_path / "cam.xlsx", trajectory, exposures, "report")
    files.append(tmp_path / "cam.xlsx")
    out = libreoffice_recalculate(files, tmp_path / "out")
    table = gps_savings(baseline_from_model(evaluate(ada.values())), SavingsRates())
    savings = {ref: table[s][comp] for (s, comp), ref in SAVINGS.items()}
    for path, x in zip(out[:-1], cases, strict=True):
        want = {**expected_flight(x), **savings}
        assert agree(read_values(path, list(want)), want) == []
    got = read_values(out[-1], cam_refs)
    for ref, w in zip(
        cam_refs, expected_camera(trajectory, exposures, "report", (0, 0, 0)), strict=True
    ):
        assert got[ref] == pytest.approx(w, rel=1e-9, abs=1e-9), ref


def test_flightplan_cli_json():
    data = json.loads(run("flightplan", "--height", "457.2", "--json", "--crossfield").output)
    assert data["flight_plan"]["photos"] == 120
    assert data["control_plan"]["block"][-1]["gps"] == 6
    assert data["crossfield"]["NPPC"] == pytest.approx(291.95, abs=0.01)


@pytest.mark.parametrize(
    ("content", "words"),
    [
        (bytes(range(128, 256)) * 8, "not UTF-8 text"),
        (b"0,1,2,3\n1,nan,2,3\n2,1,2,3\n", ":2: not a number in ['1', 'nan', '2', '3']"),
        (b"0,1,2,3\n1,inf,2,3\n2,1,2,3\n", ":2: not a number in ['1', 'inf', '2', '3']"),
    ],
    ids=["binary", "NaN", "infinity"],
)
def test_camera_refuses_odd_trajectories_in_one_line(tmp_path, content, words):
    trajectory, exposures = tmp_path / "trajectory.csv", tmp_path / "exposures.csv"
    trajectory.write_bytes(content)
    exposures.write_text("1.5\n", encoding="utf-8")
    result = run("camera", trajectory, exposures)
    assert result.exit_code == 2
    assert str(trajectory) in result.output and words in result.output
    assert "Traceback" not in result.output and len(result.output.strip().splitlines()) == 1


def test_a_photo_wider_than_the_block_gives_one_strip_never_a_negative_count():
    # 60 km by 500 m at H = 914.4 m: one photo (F = 1,375 m) covers the width
    x = dict(L=60000.0, W=500.0, H=914.4, f=0.152, D=0.2286, FO=0.6, LO=0.3)
    plan = flight_plan(x)
    assert plan.strips_exact == 1.0 and plan.strips == 1
    result = run("flightplan", "--length", 60000, "--width", 500)
    assert result.exit_code == 0 and "-0." not in result.output
