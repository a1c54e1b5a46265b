"""The HDR generator: a uniform as a pure function of trial, variable and seed.

Hubbard Decision Research's counter-based pseudo-random generator (HDR 2.0, the generator of
the SIPmath 3.0 standard). A draw depends on its indices alone, not on a state carried from
draw to draw, so the workbook computes it in one formula per cell (no stored random numbers,
no RAND(), nothing that changes on recalculation), and this module gives the same uniforms,
bit for bit, to the Python Monte Carlo, the add-in and ``photocost verify``.

Every intermediate is an integer below 2**53, so doubles hold it exactly and
``a - floor(a / d) * d`` is the exact remainder (the quotient cannot round across an integer);
every quotient stays below 2**27, the limit of old Excel's ``MOD``. That is what bounds the
indices (:data:`MAX_TRIAL`, :data:`MAX_SEED`). photocost calls it with the trial number, the
input's number in the catalogue (1-37) and the seed as the "entity"; time and agent are 0.
"""

from __future__ import annotations

from typing import Any

import numpy as np

__all__ = ["MAX_SEED", "MAX_TRIAL", "TrialBlock", "hdr_uniform"]

#: the largest trial number and seed for which every intermediate stays exact (see above)
MAX_TRIAL = 1_000_000
MAX_SEED = 99_999_999

_BIG = 999_999_999_999_989.0
_TWO32 = 4_294_967_296.0


def _mod(a: Any, d: Any) -> Any:
    """``MOD(a, d)`` of the spreadsheets, exact for integers a < 2**53 held as doubles."""
    return a - np.floor(a / d) * d


def hdr_uniform(trial: Any, variable: Any, entity: Any = 0, time: Any = 0, agent: Any = 0) -> Any:
    """The HDR uniform in (0, 1) for these indices (numbers, or arrays of whole numbers)."""
    trial = np.asarray(trial, dtype=float)
    a = trial * 2499997 + (variable * 1800451 + entity * 2000371 + time * 1796777 + agent * 2299603)
    a = _mod(_mod(_BIG, _mod(a, 7450589) * 4658 + 7450581) * 383, 99991)
    b = trial * 2246527 + (variable * 2399993 + entity * 2100869 + time * 1918303 + agent * 1624729)
    b = _mod(_mod(_BIG, _mod(b, 7450987) * 7580 + 7560584) * 17669, 7440893)
    return (_mod((a * 7440893 + b) * 1343, _TWO32) + 0.5) / _TWO32


class TrialBlock:
    """A block of trials, for drawing many variables' uniforms fast (Monte Carlo's inner loop).

    The same arithmetic as :func:`hdr_uniform`, operation for operation (so the same doubles),
    with the trial terms computed once per block and the rest in place in scratch arrays.
    """

    def __init__(self, trials: np.ndarray) -> None:
        t = np.asarray(trials, dtype=float)
        self.size = t.size
        self._ta, self._tb = t * 2499997, t * 2246527
        self._q, self._b = np.empty_like(t), np.empty_like(t)

    def _mod(self, x: np.ndarray, d: float) -> None:
        q = self._q
        np.divide(x, d, out=q)
        np.floor(q, out=q)
        q *= d
        x -= q

    def _big_mod(self, m: np.ndarray) -> None:
        q = self._q
        np.divide(_BIG, m, out=q)
        np.floor(q, out=q)
        q *= m
        np.subtract(_BIG, q, out=m)

    def uniforms(self, variable: int, entity: int, out: np.ndarray) -> np.ndarray:
        """``hdr_uniform(trials, variable, entity)`` written into ``out``."""
        a, b = out, self._b
        np.add(self._ta, float(variable * 1800451 + entity * 2000371), out=a)
        self._mod(a, 7450589)
        a *= 4658
        a += 7450581
        self._big_mod(a)
        a *= 383
        self._mod(a, 99991)
        np.add(self._tb, float(variable * 2399993 + entity * 2100869), out=b)
        self._mod(b, 7450987)
        b *= 7580
        b += 7560584
        self._big_mod(b)
        b *= 17669
        self._mod(b, 7440893)
        a *= 7440893
        a += b
        a *= 1343
        self._mod(a, _TWO32)
        a += 0.5
        a /= _TWO32
        return a
