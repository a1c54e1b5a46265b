"""The standard normal distribution: its CDF, and its inverse for arrays.

The inverse is Wichura's algorithm AS241 (PPND16, Applied Statistics 37(3), 1988), accurate to
about 1e-16: the algorithm behind Python's ``statistics.NormalDist.inv_cdf`` (which the
``formulas`` package uses for NORMSINV), LibreOffice's and Gnumeric's, so the Python Monte
Carlo and the workbook's NORMSINV agree to the last digits. numpy has no erf and the core does
not depend on scipy (it runs in the browser, in xlwings Lite).
"""

from __future__ import annotations

from statistics import NormalDist

import numpy as np

__all__ = ["cdf", "inv_cdf"]

_STANDARD = NormalDist()

# AS241's coefficients, highest power first (Horner's rule)
_CENTRAL_NUM = (
    2509.0809287301226727, 33430.575583588128105, 67265.770927008700853,
    45921.953931549871457, 13731.693765509461125, 1971.5909503065514427,
    133.14166789178437745, 3.387132872796366608,
)  # fmt: skip
_CENTRAL_DEN = (
    5226.495278852854561, 28729.085735721942674, 39307.89580009271061,
    21213.794301586595867, 5394.1960214247511077, 687.1870074920579083,
    42.313330701600911252, 1.0,
)  # fmt: skip
_NEAR_NUM = (
    7.7454501427834140764e-4, 0.0227238449892691845833, 0.24178072517745061177,
    1.27045825245236838258, 3.64784832476320460504, 5.7694972214606914055,
    4.6303378461565452959, 1.42343711074968357734,
)  # fmt: skip
_NEAR_DEN = (
    1.05075007164441684324e-9, 5.475938084995344946e-4, 0.0151986665636164571966,
    0.14810397642748007459, 0.68976733498510000455, 1.6763848301838038494,
    2.05319162663775882187, 1.0,
)  # fmt: skip
_FAR_NUM = (
    2.01033439929228813265e-7, 2.71155556874348757815e-5, 0.0012426609473880784386,
    0.026532189526576123093, 0.29656057182850489123, 1.7848265399172913358,
    5.4637849111641143699, 6.6579046435011037772,
)  # fmt: skip
_FAR_DEN = (
    2.04426310338993978564e-15, 1.4215117583164458887e-7, 1.8463183175100546818e-5,
    7.868691311456132591e-4, 0.0148753612908506148525, 0.13692988092273580531,
    0.59983220655588793769, 1.0,
)  # fmt: skip


def _horner(coefficients: tuple[float, ...], r: np.ndarray, out: np.ndarray) -> np.ndarray:
    out.fill(coefficients[0])
    for c in coefficients[1:]:
        out *= r
        out += c
    return out


def cdf(x: float) -> float:
    """P(Z ≤ x) for the standard normal Z (NORMSDIST)."""
    return _STANDARD.cdf(x)


def inv_cdf(p: np.ndarray, out: np.ndarray | None = None) -> np.ndarray:
    """The z with P(Z ≤ z) = p, element-wise for 0 < p < 1 (NORMSINV); NaN outside.

    ``out`` (which may be ``p`` itself) receives the result. The central branch, which holds
    85 % of the draws, runs over the whole array; the tails over their own elements only.
    """
    p = np.asarray(p, dtype=float)
    q = p - 0.5
    r = np.abs(q)
    tail = np.flatnonzero(~(r <= 0.425))
    pt, qt = p[tail], q[tail]
    np.multiply(q, q, out=r)
    np.subtract(0.180625, r, out=r)
    z = _horner(_CENTRAL_NUM, r, np.empty_like(q) if out is None else out)
    z *= q
    z /= _horner(_CENTRAL_DEN, r, q)
    if tail.size:
        with np.errstate(divide="ignore", invalid="ignore"):  # p outside (0, 1): NaN
            r = np.sqrt(-np.log(np.where(qt <= 0.0, pt, 1.0 - pt)))
        x = np.full_like(r, np.nan)
        r[~np.isfinite(r)] = np.nan  # p = 0 or 1: neither branch, z stays NaN
        for part, shift, num, den in (
            (r <= 5.0, 1.6, _NEAR_NUM, _NEAR_DEN),
            (r > 5.0, 5.0, _FAR_NUM, _FAR_DEN),
        ):
            rs = r[part] - shift
            x[part] = _horner(num, rs, np.empty_like(rs)) / _horner(den, rs, np.empty_like(rs))
        z[tail] = np.where(qt < 0.0, -x, x)
    return z
