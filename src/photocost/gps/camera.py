"""Camera positions at exposure from an airborne-GPS trajectory (spec §3, HR-342 §5.3, App. 3).

The antenna is logged every 0.5 s (or 1 s); an exposure at time T falls between epochs. With
the epoch b at or before T, the one before (m) and the one after (c), per coordinate:

    V1 = (b - m)/h,  V2 = (c - b)/h,  a = (V2 - V1)/h,  dt = T - t_b
    exact parabola through the three epochs:  u = b + (V1 + V2)/2·dt + a/2·dt²   (default)
    the report's worked numbers:              u = b + V1·dt + a/2·dt²

The two differ by a·h·dt/2 (about a centimetre in the report's flight). The camera position is
the antenna position plus a constant antenna-to-camera offset.
"""

from __future__ import annotations

import bisect
import csv
import io
import itertools
import math
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

from ..boundary.untrusted import read_limited
from ..core.errors import LocatedError

__all__ = [
    "METHODS",
    "CameraPosition",
    "TrajectoryError",
    "camera_positions",
    "interpolate",
    "read_exposures",
    "read_trajectory",
]


class TrajectoryError(LocatedError, ValueError):
    """A trajectory or exposure list that cannot be interpolated, and where."""


METHODS = ("exact", "report")
#: a step this much longer than the trajectory's usual step is a gap
GAP_FACTOR = 1.5


def interpolate(m: float, b: float, c: float, h: float, dt: float, method: str = "exact") -> float:
    """One coordinate at ``dt`` after epoch ``b`` from three epochs ``h`` apart."""
    v1, v2 = (b - m) / h, (c - b) / h
    a = (v2 - v1) / h
    v = (v1 + v2) / 2 if method == "exact" else v1
    return b + v * dt + 0.5 * a * dt * dt


@dataclass(frozen=True)
class CameraPosition:
    time: float
    x: float
    y: float
    z: float
    method_difference: float  # distance between the exact and the report's position, m


def _check_times(times: Sequence[float], where: str) -> float:
    """The trajectory's step; refuses unsorted or duplicate times and gaps."""
    if len(times) < 3:
        raise TrajectoryError(where, f"{len(times)} epochs: at least 3 are needed")
    steps = [b - a for a, b in itertools.pairwise(times)]
    for i, step in enumerate(steps):
        if step == 0:
            raise TrajectoryError(where, f"time {times[i]:g} appears twice")
        if step < 0:
            raise TrajectoryError(
                where, f"times are not sorted: {times[i + 1]:g} after {times[i]:g}"
            )
    usual = sorted(steps)[len(steps) // 2]
    for i, step in enumerate(steps):
        if step > GAP_FACTOR * usual:
            raise TrajectoryError(
                where, f"a gap of {step:g} s after {times[i]:g} (the epochs are {usual:g} s apart)"
            )
    return usual


def camera_positions(
    trajectory: Sequence[tuple[float, float, float, float]],
    exposures: Sequence[float],
    offset: tuple[float, float, float] = (0.0, 0.0, 0.0),
    method: str = "exact",
    where: str = "trajectory",
) -> list[CameraPosition]:
    """The camera position at each exposure time (``trajectory`` rows are time, x, y, z)."""
    if method not in METHODS:
        raise TrajectoryError("method", f"{method!r}: use exact or report")
    times = [row[0] for row in trajectory]
    _check_times(times, where)
    out = []
    for T in exposures:
        k = bisect.bisect_right(times, T) - 1  # epoch b: at or before T
        if k < 1 or k + 1 >= len(times):
            raise TrajectoryError(
                f"exposure {T:g}",
                f"outside the trajectory's interpolable "
                f"span {times[1]:g} to {times[-2]:g} s (an epoch is needed "
                "before and after)",
            )
        h, dt = times[k] - times[k - 1], T - times[k]
        coords, other = [], []
        for axis in (1, 2, 3):
            m, b, c = (trajectory[k + d][axis] for d in (-1, 0, 1))
            coords.append(interpolate(m, b, c, h, dt, method))
            other.append(interpolate(m, b, c, h, dt, "report" if method == "exact" else "exact"))
        diff = math.dist(coords, other)
        out.append(CameraPosition(T, *(u + o for u, o in zip(coords, offset, strict=True)), diff))
    return out


#: a trajectory of 2,000 epochs is about 100 kB
MAX_CSV_BYTES = 20_000_000


def _read_rows(path: Path, columns: int, what: str) -> list[list[float]]:
    rows = []
    try:
        text = read_limited(path, MAX_CSV_BYTES).decode("utf-8")
    except UnicodeDecodeError as exc:
        raise TrajectoryError(str(path), f"not UTF-8 text ({exc.reason})") from exc
    except ValueError as exc:
        raise TrajectoryError(str(path), str(exc)) from exc
    except OSError as exc:
        raise TrajectoryError(str(path), exc.strerror or str(exc)) from exc
    try:
        with io.StringIO(text, newline="") as handle:
            for number, row in enumerate(csv.reader(handle), start=1):
                cells = [c.strip() for c in row if c.strip()]
                if not cells or cells[0].startswith("#"):
                    continue
                try:
                    values = [float(c) for c in cells[:columns]]
                    if not all(math.isfinite(v) for v in values):
                        raise ValueError
                except ValueError:
                    if not rows and number == 1:
                        continue  # a header line
                    raise TrajectoryError(
                        f"{path}:{number}", f"not a number in {cells!r}"
                    ) from None
                if len(values) < columns:
                    raise TrajectoryError(f"{path}:{number}", f"{what} rows need {columns} numbers")
                rows.append(values)
    except csv.Error as exc:
        raise TrajectoryError(str(path), f"not a CSV file ({exc})") from exc
    return rows


def read_trajectory(path: Path) -> list[tuple[float, float, float, float]]:
    """A trajectory CSV: time, x, y, z per line (a header line is allowed)."""
    return [tuple(r) for r in _read_rows(Path(path), 4, "trajectory")]  # type: ignore[misc]


def read_exposures(path: Path) -> list[float]:
    """An exposure-times CSV: one time per line (a header line is allowed)."""
    return [r[0] for r in _read_rows(Path(path), 1, "exposure")]
