"""The model as spreadsheet formulas: the workbook's own encoding of the paper.

Written by hand, in spreadsheet syntax, over the workbook's defined names, one row per equation
of ``docs/spec/crossfield-1985.md`` §3 with the reading of §4. It is deliberately *not*
derived from :mod:`photocost.core.model` (nor the model from it): the two are independent encodings
of the same paper, and the test harness recomputes the workbook and compares the two.

Names are the paper's acronyms, except where Excel forbids them: ``RV`` stands for R (vehicle
rate of travel; ``R`` is R1C1 notation for "this row") and ``N_MD`` for N (stations monumented
per day; ``N`` is a worksheet function). Only classic worksheet functions appear (``SQRT``,
``IF``), so every formula works in Excel 2010+, LibreOffice 7+ and the ``formulas`` package.
"""

from __future__ import annotations

from ..core.control import AIRBORNE, CONVENTIONAL

__all__ = ["CONTINUOUS", "FORMULAS", "SHIFTS", "gps_rows", "model_formulas"]

#: the block's cells on the Inputs sheet: a length means a rectangle (docs/model.md, "Blocks")
_RECT = "ISNUMBER(BLOCK_L)"
#: strip spacings (and photo bases) over an extent: whole ones unless the rule is the paper's
#: the area the photos cover in [28]: A on the paper's square, the area flown on a rectangle
_AREA = f"IF({_RECT},LF*WF,A)"
_SPACINGS = 'IF(STRIPS="paper",{x},ROUNDUP(ROUND({x},9),0))'
#: photo bases along the block and strip spacings across it, continuous
_ALONG, _ACROSS = "3*SQRT(A*(BLOCK_L/BLOCK_W))/G", "3*SQRT(A/(BLOCK_L/BLOCK_W))/G"

#: the distance [6] flies, in m: the flight lines of every coverage, the runs and ferries across
#: the block (on the paper's square or the rectangle), the climbs and the ferry from the airfield
_FLOWN = f"IF({_RECT},8.03*LF*WF/G+9.4*(LF+WF),8.03*A/G+18.8*SQRT(A))+478300*AE*SD+2*DAC"

#: output symbol (the paper's) → formula over defined names, without the leading ``=``
FORMULAS: dict[str, str] = {
    "H": "75000*SD*AE",
    "G": "1.5*H",
    "S": "0.15/H",
    "EE": "AE*SD",
    # the paper's square of side SQRT(A), or the block's rectangle of the same area
    "NPS": f"IF({_RECT},{_SPACINGS.format(x=_ALONG)}+1,3*SQRT(A)/G+1)",
    "NST": f"IF({_RECT},{_SPACINGS.format(x=_ACROSS)}+1,3*SQRT(A)/G+1)",
    "LF": f"IF({_RECT},(NPS-1)*G/3,SQRT(A))",
    "WF": f"IF({_RECT},(NST-1)*G/3,SQRT(A))",
    "NPPC": f"IF({_RECT},NPS*NST,(3*SQRT(A)/G+1)^2)",
    "TPHC": "1.24*NPPC*NPM*CCP+1.5*NPPC*CBWN",
    "CFT": f"CAH/(RA*1000)*({_FLOWN})",
    "TCHP": "0.621*FCPG/TMPG+CPKM",
    "NS": "NSI+NSJ",
    "PPS": "PPT*(PDT+1)",
    "PDS": "PDT*(1-PPT)-PPT+1",
    "TCD": "DGT/(4*RV)+(NS/8)*(TLM*S/(1000*SD)+TSPT*PPS+TSLT*PDS)",
    "TTD": "2*DGT*TCD+NS*SD/1000",
    "TD": "TCD*(1+0.25*DGT/RV)",
    "NCREW": "(NS/8)*(PPLD*TSLT*PDS+0.001*SD/RV)",
    "TTCD": "DUF*(0.001*NS*SD+2*NCREW*DGT)",
    "TPUD": "0.25*DGT/RV+0.125*NS*(0.001*(SD/RV+PUPT*PDS))",
    "TPTTC": "TRPD*(TD+NCREW*DUF+TPUD)+TCHP*(TTD+TTCD+2*DGT+0.001*NS*SD)",
    "TPTEC": "(1+DUF*PPLD)*(NS*CLT*PDS)+CPT*NS*PPS",
    "TPTLC": "DCTC*(TD+NCREW*DUF+TPUD)",
    "PPLC": "PR*(TD+NCREW*DUF+TPUD)",
    # TSM = 0: no monumentation, so no monumentation days (spec §4)
    "MD": "IF(TSM=0,0,NSJ*(TSM+SD/(1000*RV))/(8-2*DGT/RV+SD/(1000*RV)))",
    # undefined without monumentation: shown blank
    "N": 'IF(MD=0,"",NSJ/MD)',
    # Table 1's form MD*(2*DGT+(N-1)*SD/1000), multiplied out; zero without monumentation
    "TMDT": "IF(MD=0,0,2*MD*DGT+0.001*SD*(NSJ-MD))",
    "PMLC": "CCD*MD",
    "PMEC": "SMEC*MD+CMM*NSJ",
    "PMTC": "TRPD*MD+TMDT*TCHP",
    "PMRAC": (
        f"CPOP*(PFAF+1)*(30*NPPC/ROP+(1.5*NPPC+NS*(1+PDT))/(8*RPP)+52.5*NPPC*G^2*NS*(1+PDT)/({_AREA}*ROP))"
    ),
    "TPTC": "CFT+PMTC+TPTTC",
    "TPLC": "PMRAC+PPLC+PMLC+TPTLC",
    "TPEC": "TPHC+PMEC+TPTEC",
    "TPCOST": "TPTC+TPLC+TPEC",
}

#: what rounding up adds to the block's counts at the inputs (0 on the square and for the
#: paper's strip rule), by the name of the cell that holds it: core.model.continuous
SHIFTS: dict[str, str] = {
    "NPS_SHIFT": f'IF(AND({_RECT},STRIPS<>"paper"),NPS-1-{_ALONG},0)',
    "NST_SHIFT": f'IF(AND({_RECT},STRIPS<>"paper"),NST-1-{_ACROSS},0)',
}

#: the model with the block's counts smooth, through its whole counts at the inputs: where
#: the error routine takes its partials (core.uncertainty; a whole count does not move over a
#: step). On the paper's square, and with the paper's strip rule, it is the model itself.
CONTINUOUS: dict[str, str] = {
    **FORMULAS,
    "NPS": f"IF({_RECT},{_ALONG}+NPS_SHIFT+1,3*SQRT(A)/G+1)",
    "NST": f"IF({_RECT},{_ACROSS}+NST_SHIFT+1,3*SQRT(A)/G+1)",
}


#: [G1] the GPS survey days and [G2] the flight days with receivers (docs/model.md, "Control by
#: GPS"), as formulas
_GSD = "NGPS/GSPD"
_FD = f"({_FLOWN})/(RA*1000)/FHPD"


def gps_rows(airborne: bool) -> dict[str, str]:
    """What a control method by GPS adds to the Model sheet: the control points the block is
    tied to (NC), the survey days (GSD) and, airborne, the flight days with receivers (FD)."""
    return {"NC": "NGPS", "GSD": _GSD, "FD": _FD if airborne else "0"}


def _by_gps(airborne: bool) -> dict[str, str]:
    """The model's formulas with a control method by GPS: the block tied to NGPS points, and
    what GPS adds in the paper's own tasks ([G3]-[G7]); ``airborne``, its receivers on the
    flight days and the cut of aerial triangulation by ATC."""
    days = f"({_GSD}+{_FD})" if airborne else _GSD
    cut = "*(1-ATC)" if airborne else ""
    formulas = {
        **FORMULAS,
        "NS": "NGPS+NSJ",
        "TPTTC": f"{FORMULAS['TPTTC']}+{_GSD}*(TRPD+2*DGT*TCHP)",  # [G3]
        "TPTEC": f"{FORMULAS['TPTEC']}+2*CGR*{_GSD}",  # [G4]
        "TPTLC": f"{FORMULAS['TPTLC']}+{_GSD}*CGSD",  # [G5]
        "PMRAC": f"({FORMULAS['PMRAC']}){cut}+{days}*GPRO*CPOP",  # [G7]
    }
    if airborne:
        formulas["TPHC"] = f"{FORMULAS['TPHC']}+2*CGR*{_FD}"  # [G6]
    return formulas


def model_formulas(method: str, smooth: bool = False) -> dict[str, str]:
    """The model's formula table for a workbook whose control is ``method`` (the paper's for
    "conventional"); ``smooth``, its continuous form (:data:`CONTINUOUS`)."""
    if method == CONVENTIONAL:
        return CONTINUOUS if smooth else FORMULAS
    formulas = _by_gps(method == AIRBORNE)
    if not smooth:
        return formulas
    return {**formulas, "NPS": CONTINUOUS["NPS"], "NST": CONTINUOUS["NST"]}
