"""The Crossfield (1985) cost model: equations 1-28 and the totals.

This is the reference encoding of ``docs/spec/crossfield-1985.md`` §3 with the reading of §4.
Each line is one equation of the paper, named by the paper's acronym, so the code can be read
side by side with the spec. Units live in :mod:`photocost.core.catalogue`, not here.

The function works element-wise on plain floats and on numpy arrays alike (Monte Carlo evaluates
a million samples in one call), and on ``uncertainties`` numbers, which is how the test suite
cross-checks the numerical error routine. Square roots are written ``** 0.5`` for that reason.
The model does not validate its inputs: :mod:`photocost.project.scenario` does that before calling it.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

import numpy as np

from .catalogue import SIDES
from .control import AIRBORNE, CONVENTIONAL, method_of

__all__ = ["COUNT_DECIMALS", "Shape", "continuous", "evaluate", "whole_count"]

#: a count of photo bases or strip spacings is rounded to this many decimals, then up: 3.0000000001
#: spacings (floating-point noise in 3·L/G) are 3, not 4 (the flight plan's rule, HR-342)
COUNT_DECIMALS = 9


@dataclass(frozen=True)
class Shape:
    """A block laid out as a rectangle, not the paper's square (docs/model.md, "Blocks").

    ``aspect`` is the block's length along the flight lines over its width; the model lays the
    area A out with that aspect (length √(A·aspect), width √(A/aspect)). ``whole``: strips and
    photos per strip are whole numbers (the spacings rounded up), as a flight has them; else
    the paper's continuous counts on the rectangle, shifted by ``offsets`` (photo bases along,
    strip spacings across: :func:`continuous`).
    """

    aspect: float = 1.0
    whole: bool = True
    offsets: tuple[float, float] = (0.0, 0.0)


def continuous(shape: Shape | None, x: Mapping[str, Any]) -> Shape | None:
    """The block's counts as smooth functions of the inputs that pass through its whole counts
    at the inputs ``x``: each count's continuous form (the paper's) shifted by what rounding up
    adds there. The error routine takes its partials on it: a whole count does not move over a
    step of delta, while the cost at the point stays the whole counts' (docs/model.md,
    "Blocks"). The paper's square, and a block counted the paper's way, are returned as they
    are."""
    if shape is None or not shape.whole:
        return shape
    G = 1.5 * 75000 * x["SD"] * x["AE"]  # [3] and the photo's ground side, at the point
    along, across = _over_spacing(*_size(x, shape), G)
    offsets = (_spacings(along, True) - along, _spacings(across, True) - across)
    return Shape(shape.aspect, whole=False, offsets=offsets)


def _size(x: Mapping[str, Any], shape: Shape | None) -> tuple[Any, Any]:
    """The area the model prices and the aspect it lays the block out with: A and the
    block's shape; where the job states the block's sides (the catalogue's ``SIDES``), their
    product and their ratio (so a side moved in a step or a trial moves both)."""
    stated = [side in x for side in SIDES.values()]
    if not any(stated):
        return x["A"], None if shape is None else shape.aspect
    if shape is None or not all(stated):
        raise ValueError("the block's sides (BLOCK_L and BLOCK_W, both) need a block to lay out")
    length, width = x[SIDES["length"]], x[SIDES["width"]]
    return length * width, length / width


def _over_spacing(A: Any, aspect: Any, G: Any) -> tuple[Any, Any]:
    """The block's length over the photo base and its width over the strip spacing (G/3
    each): the continuous counts of bases and spacings."""
    return 3 * (A * aspect) ** 0.5 / G, 3 * (A / aspect) ** 0.5 / G


def whole_count(count: float) -> int:
    """A count rounded up to a whole number, floating-point noise aside (:data:`COUNT_DECIMALS`):
    the rule of the model's whole strips, the flight plan's counts and the bid's photos."""
    return math.ceil(round(count, COUNT_DECIMALS))


def _spacings(extent_over_spacing: Any, whole: bool) -> Any:
    """How many photo bases (or strip spacings) cover the extent: whole ones rounded up."""
    if not whole:
        return extent_over_spacing
    if isinstance(extent_over_spacing, np.ndarray):
        return np.ceil(np.round(extent_over_spacing, COUNT_DECIMALS))
    return float(whole_count(extent_over_spacing))


def _where(condition: Any, if_true: Any, if_false: Any) -> Any:
    """``if_true`` where ``condition`` holds, else ``if_false``; scalars and arrays alike."""
    if isinstance(condition, np.ndarray):
        return np.where(condition, if_true, if_false)
    return if_true if condition else if_false


def _monument_days(NSJ: Any, TSM: Any, SD: Any, R: Any, DGT: Any) -> Any:
    """Equation [23]; TSM = 0 means no monumentation, so MD = 0 (spec §4)."""
    travel = SD / (1000 * R)
    day = 8 - 2 * DGT / R + travel  # what is left of the 8-hour day; must be positive (spec §6)
    if isinstance(TSM, np.ndarray) or isinstance(day, np.ndarray):
        return np.where(TSM == 0, 0.0, NSJ * (TSM + travel) / day)
    if TSM == 0:
        return 0.0
    return NSJ * (TSM + travel) / day if day != 0 else float("inf")


def _stations_per_day(NSJ: Any, MD: Any) -> Any:
    """Equation [21]; undefined (NaN) without monumentation (MD = 0)."""
    if isinstance(MD, np.ndarray):
        return np.where(MD == 0, np.nan, NSJ / np.where(MD == 0, 1.0, MD))
    return float("nan") if MD == 0 else NSJ / MD


def _block(A: Any, aspect: Any, G: Any, shape: Shape | None) -> tuple[Any, ...]:
    """The block as flown: photos per strip, strips, length and width flown, NPPC [4], the
    distance flown over the block in [6] (flight lines, runs and ferries across it) and the
    area the photos cover in [28].

    ``None`` is the paper's square of side √A, written as the paper prints [4] and [6]; a
    :class:`Shape` is the rectangle of docs/model.md, the same on the square but in the order
    of its operations.
    """
    if shape is None:
        side = A**0.5
        count = 3 * side / G + 1
        over = 8.03 * A / G + 18.8 * A**0.5
        return count, count, side, side, (3 * A**0.5 / G + 1) ** 2, over, A
    along, across = _over_spacing(A, aspect, G)
    NPS = _spacings(along, shape.whole) + shape.offsets[0] + 1  # photos per strip
    NST = _spacings(across, shape.whole) + shape.offsets[1] + 1  # strips
    LF = (NPS - 1) * G / 3  # length flown: the photo bases' extent
    WF = (NST - 1) * G / 3  # width flown: the strip spacings' extent
    NPPC = NPS * NST  # [4] on the rectangle
    over = 8.03 * LF * WF / G + 9.4 * (LF + WF)  # [6]'s terms in A and √A on the rectangle
    return NPS, NST, LF, WF, NPPC, over, LF * WF  # the area flown stands for A in [28]


def evaluate(x: Mapping[str, Any], shape: Shape | None = None) -> dict[str, Any]:
    """Evaluate every equation for the 37 inputs in ``x`` (keyed by the paper's symbols).

    ``shape``: the block laid out as a rectangle (:class:`Shape`); ``None``, the paper's
    square, gives the paper's equations as printed. With the block's sides in ``x``
    (the catalogue's ``SIDES``) the area is their product and the aspect their ratio. Returns every
    intermediate and the total, keyed by acronym, in the paper's order.
    """
    (A, aspect), AE, SD, NSI, NSJ = _size(x, shape), x["AE"], x["SD"], x["NSI"], x["NSJ"]
    method = method_of(x)
    CCP, CBWN, NPM, CAH, RA, DAC = x["CCP"], x["CBWN"], x["NPM"], x["CAH"], x["RA"], x["DAC"]
    FCPG, TMPG, CPKM, TRPD, R, DGT = x["FCPG"], x["TMPG"], x["CPKM"], x["TRPD"], x["R"], x["DGT"]
    PPT, PDT, TLM, TSPT, TSLT = x["PPT"], x["PDT"], x["TLM"], x["TSPT"], x["TSLT"]
    PPLD, DUF, PUPT, CPT, CLT, DCTC = x["PPLD"], x["DUF"], x["PUPT"], x["CPT"], x["CLT"], x["DCTC"]
    PR, TSM, CCD, SMEC, CMM = x["PR"], x["TSM"], x["CCD"], x["SMEC"], x["CMM"]
    CPOP, ROP, RPP, PFAF = x["CPOP"], x["ROP"], x["RPP"], x["PFAF"]

    # fmt: off
    with np.errstate(divide="ignore", invalid="ignore"):
        H = 75000 * SD * AE  # [3]
        G = 1.5 * H
        S = 0.150 / H  # [1]
        EE = AE * SD  # [2]
        NPS, NST, LF, WF, NPPC, OVER, AF = _block(A, aspect, G, shape)  # [4]; [6]'s, [28]'s block
        TPHC = 1.24 * NPPC * NPM * CCP + 1.5 * NPPC * CBWN  # [5]
        FLOWN = OVER + 478300 * AE * SD + 2 * DAC  # [6]'s distance flown, m
        CFT = CAH / (RA * 1000) * FLOWN  # [6]
        TCHP = 0.621 * FCPG / TMPG + CPKM  # [7]
        NC = NSI if method == CONVENTIONAL else x["NGPS"]  # the control the block is tied to
        NS = NC + NSJ
        PPS = PPT * (PDT + 1)  # [8]
        PDS = PDT * (1 - PPT) - PPT + 1  # [9]
        TCD = DGT / (4 * R) + (NS / 8) * (TLM * S / (1000 * SD) + TSPT * PPS + TSLT * PDS)  # [10]
        TTD = 2 * DGT * TCD + NS * SD / 1000  # [11]
        TD = TCD * (1 + 0.25 * DGT / R)  # [12]
        NCREW = (NS / 8) * (PPLD * TSLT * PDS + 0.001 * SD / R)  # [13]
        TTCD = DUF * (0.001 * NS * SD + 2 * NCREW * DGT)  # [14]
        TPUD = 0.25 * DGT / R + 0.125 * NS * (0.001 * (SD / R + PUPT * PDS))  # [15]
        TPTTC = TRPD * (TD + NCREW * DUF + TPUD) + TCHP * (TTD + TTCD + 2 * DGT + 0.001 * NS * SD)  # [16]
        TPTEC = (1 + DUF * PPLD) * (NS * CLT * PDS) + CPT * NS * PPS  # [17]
        TPTLC = DCTC * (TD + NCREW * DUF + TPUD)  # [18]
        PPLC = PR * (TD + NCREW * DUF + TPUD)  # [19]
        MD = _monument_days(NSJ, TSM, SD, R, DGT)  # [23]
        N = _stations_per_day(NSJ, MD)  # [21]
        TMDT = _where(MD == 0, 0.0, 2 * MD * DGT + 0.001 * SD * (NSJ - MD))  # [24], Table 1 form
        PMLC = CCD * MD  # [25]
        PMEC = SMEC * MD + CMM * NSJ  # [26]
        PMTC = TRPD * MD + TMDT * TCHP  # [27]
        PMRAC = CPOP * (PFAF + 1) * (
            30 * NPPC / ROP
            + (1.5 * NPPC + NS * (1 + PDT)) / (8 * RPP)
            + 52.5 * NPPC * G**2 * NS * (1 + PDT) / (AF * ROP)
        )  # [28]
        if method != CONVENTIONAL:  # docs/model.md, "Control by GPS": into the paper's tasks
            GSD, FD = x["NGPS"] / x["GSPD"], _flight_days(x, method, FLOWN)  # [G1], [G2]
            TPTTC = TPTTC + GSD * (TRPD + 2 * DGT * TCHP)  # [G3] [16] and the survey's vehicle
            TPTEC = TPTEC + 2 * x["CGR"] * GSD  # [G4] [17] and two receivers a survey day
            TPTLC = TPTLC + GSD * x["CGSD"]  # [G5] [18] and the GPS crew
            TPHC = TPHC + 2 * x["CGR"] * FD  # [G6] [5] and the aircraft's and base's receivers
            cut = x["ATC"] if method == AIRBORNE else 0.0
            PMRAC = PMRAC * (1 - cut) + (GSD + FD) * x["GPRO"] * CPOP  # [G7]
        TPTC = CFT + PMTC + TPTTC  # transportation
        TPLC = PMRAC + PPLC + PMLC + TPTLC  # labour
        TPEC = TPHC + PMEC + TPTEC  # equipment
        TPCOST = TPTC + TPLC + TPEC
    # fmt: on

    return {
        "H": H, "G": G, "S": S, "EE": EE, "NPS": NPS, "NST": NST,
        "LF": LF, "WF": WF, "NPPC": NPPC, "TPHC": TPHC, "CFT": CFT,
        "TCHP": TCHP, "NS": NS, "PPS": PPS, "PDS": PDS, "TCD": TCD, "TTD": TTD, "TD": TD,
        "NCREW": NCREW, "TTCD": TTCD, "TPUD": TPUD, "TPTTC": TPTTC, "TPTEC": TPTEC,
        "TPTLC": TPTLC, "PPLC": PPLC, "MD": MD, "N": N, "TMDT": TMDT, "PMLC": PMLC,
        "PMEC": PMEC, "PMTC": PMTC, "PMRAC": PMRAC, "TPTC": TPTC, "TPLC": TPLC,
        "TPEC": TPEC, "TPCOST": TPCOST,
        **({"NC": NC, "GSD": GSD, "FD": FD} if method != CONVENTIONAL else {}),
    }  # fmt: skip


def _flight_days(x: Mapping[str, Any], method: str, FLOWN: Any) -> Any:
    """[G2]: with airborne GPS, the days flown with receivers: the hours [6] flies (its
    distance over the aircraft's speed), FHPD of them a day; none otherwise."""
    return FLOWN / (x["RA"] * 1000) / x["FHPD"] if method == AIRBORNE else 0.0
