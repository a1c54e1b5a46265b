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


_COL = L.CAMERA_COLUMNS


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
    trajectory, camera = (_COL.x, _COL.y, _COL.z), (_COL.camera_x, _COL.camera_y, _COL.camera_z)
    header(ws, first - 1, _COL.labels)
    for row in range(first, last + 1):
        for column in (_COL.time, *trajectory):
            editable(ws[column(row)])
    t = _COL.time.absolute_span(first, last)
    for k in range(exposures):
        row = first + k
        at, epoch, dt = _COL.exposure(row), _COL.epoch(row), _COL.dt(row)
        editable(ws[at])
        # the epoch at or before the exposure (b), counted from the top
        # no exposure time yet: every result of the row is blank
        live(ws, epoch, f'=IF({at}="","",SUMPRODUCT(({t}<={at})*({t}<>"")))', "")
        live(ws, dt, f'=IF({epoch}="","",{at}-INDEX({t},{epoch}))', "")
        ok = f"AND(ISNUMBER({epoch}),{epoch}>=2,ISNUMBER(INDEX({t},{epoch}+1)))"
        offsets = (L.absolute(cell) for cell in L.CAMERA_OFFSET_CELLS)
        h = f"(INDEX({t},{epoch})-INDEX({t},{epoch}-1))"
        for coord, src, offset in zip(camera, trajectory, offsets, strict=True):
            col = src.absolute_span(first, last)
            m, b, c = (f"INDEX({col},{epoch}{d})" for d in ("-1", "", "+1"))
            v = f'IF({L.absolute(method)}="report",({b}-{m})/{h},({c}-{m})/(2*{h}))'
            a = f"(({c}-{b})/{h}-({b}-{m})/{h})/{h}"
            live(
                ws,
                coord(row),
                f'=IF({at}="","",IF({ok},{b}+{v}*{dt}+0.5*{a}*{dt}^2+{offset},'
                f'"outside the trajectory"))',
                "",
            )
        # exact − report is a·h·dt/2 per coordinate
        parts = []
        for src in trajectory:
            col = src.absolute_span(first, last)
            m, b, c = (f"INDEX({col},{epoch}{d})" for d in ("-1", "", "+1"))
            parts.append(f"(({c}-2*{b}+{m})/2*{dt}/{h})^2")
        x = _COL.camera_x(row)
        live(ws, _COL.difference(row), f'=IF(ISNUMBER({x}),SQRT({"+".join(parts)}),"")', "")
    widths(ws, _COL)
    ws.freeze_panes = _COL.time(first)
    protect(ws)
