"""The Camera sheet (a workbook of its own, HR-342 §5.3): paste a trajectory and exposure times,
get camera positions by formulas.

The formulas are written here by hand; :mod:`photocost.gps.camera` is the Python encoding
they are tested against."""

from __future__ import annotations

from openpyxl.worksheet.datavalidation import DataValidation
from openpyxl.worksheet.worksheet import Worksheet

from . import layout as L
from .cached_values import live
from .layout import CAMERA_FIRST_ROW
from .style import editable, header, protect, title, widths

__all__ = ["CAMERA_EXPOSURES", "CAMERA_TRAJECTORY_ROWS", "camera_sheet"]


CAMERA_TRAJECTORY_ROWS = 2000


CAMERA_EXPOSURES = 100


def camera_sheet(
    ws: Worksheet, epochs: int = CAMERA_TRAJECTORY_ROWS, exposures: int = CAMERA_EXPOSURES
) -> None:
    """Room for ``epochs`` trajectory rows and ``exposures`` exposure times."""
    first = CAMERA_FIRST_ROW
    last = first + epochs - 1
    title(
        ws,
        "Camera positions at exposure from airborne GPS (Iowa DOT HR-342 §5.3)",
        f"Paste the antenna trajectory (time s, x, y, z; up to {CAMERA_TRAJECTORY_ROWS:,} "
        f"epochs, sorted, evenly spaced) in A-D and up to {CAMERA_EXPOSURES} exposure times "
        "in F; positions appear in G-I.",
    )
    method = L.CAMERA_METHOD_CELL
    ws[L.beside(method)] = "interpolation: exact (the parabola through 3 epochs) or report"
    ws[method] = "exact"
    editable(ws[method])
    dv = DataValidation(type="list", formula1='"exact,report"', showErrorMessage=True)
    dv.error, dv.errorTitle = "The interpolation is exact or report.", "interpolation"
    dv.add(method)
    ws.add_data_validation(dv)
    ws[L.beside(L.CAMERA_OFFSET_CELLS[0])] = "antenna-to-camera offset dx, dy, dz (m)"
    for cell in L.CAMERA_OFFSET_CELLS:
        ws[cell] = 0.0
        editable(ws[cell])
    ws[L.CAMERA_NOTE_CELL] = "the report's variant takes V1 = (b − m)/h; the exact one (V1 + V2)/2"
    header(
        ws,
        first - 1,
        (
            "time",
            "x",
            "y",
            "z",
            "",
            "exposure",
            "camera x",
            "camera y",
            "camera z",
            "exact − report, m",
            "epoch",
            "dt",
        ),
    )
    for row in range(first, last + 1):
        for col in "ABCD":
            editable(ws[f"{col}{row}"])
    t = f"$A${first}:$A${last}"
    for k in range(exposures):
        row = first + k
        editable(ws[f"F{row}"])
        # the epoch at or before the exposure (b), counted from the top
        # no exposure time yet: every result of the row is blank
        live(ws, f"K{row}", f'=IF(F{row}="","",SUMPRODUCT(({t}<=F{row})*({t}<>"")))', "")
        live(ws, f"L{row}", f'=IF(K{row}="","",F{row}-INDEX({t},K{row}))', "")
        ok = f"AND(ISNUMBER(K{row}),K{row}>=2,ISNUMBER(INDEX({t},K{row}+1)))"
        offsets = (L.absolute(cell) for cell in L.CAMERA_OFFSET_CELLS)
        for coord, src, offset in zip("GHI", "BCD", offsets, strict=True):
            col = f"${src}${first}:${src}${last}"
            m, b, c = (f"INDEX({col},K{row}{d})" for d in ("-1", "", "+1"))
            h = f"(INDEX({t},K{row})-INDEX({t},K{row}-1))"
            v = f'IF({L.absolute(method)}="report",({b}-{m})/{h},({c}-{m})/(2*{h}))'
            a = f"(({c}-{b})/{h}-({b}-{m})/{h})/{h}"
            live(
                ws,
                f"{coord}{row}",
                f'=IF(F{row}="","",IF({ok},{b}+{v}*L{row}+0.5*{a}*L{row}^2+{offset},'
                f'"outside the trajectory"))',
                "",
            )
        # exact − report is a·h·dt/2 per coordinate
        parts = []
        for src in "BCD":
            col = f"${src}${first}:${src}${last}"
            m, b, c = (f"INDEX({col},K{row}{d})" for d in ("-1", "", "+1"))
            parts.append(f"(({c}-2*{b}+{m})/2*L{row}/(INDEX({t},K{row})-INDEX({t},K{row}-1)))^2")
        live(ws, f"J{row}", f'=IF(ISNUMBER(G{row}),SQRT({"+".join(parts)}),"")', "")
    widths(ws, A=14, B=14, C=14, D=12, E=2, F=12, G=14, H=14, I=12, J=16, K=7, L=10)
    ws.freeze_panes = f"A{first}"
    protect(ws)
