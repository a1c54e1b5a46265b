"""The terms of a bid: who bids, in which currency, and the markups (a scenario's ``[bid]``)."""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass
from statistics import NormalDist
from typing import Any

from ..core.errors import Problem
from ..core.validation import control_character

__all__ = ["BASIS_LABELS", "BidTerms", "bid_terms"]

#: each contingency basis and its name on the Bid sheet (the list the user picks from)
BASIS_LABELS = {"montecarlo": "Monte Carlo", "normal": "normal", "sigmas": "sigmas"}


@dataclass(frozen=True)
class BidTerms:
    """Who bids, and the markups: overhead and profit as fractions, the contingency.

    The contingency is the Monte Carlo percentile of TPCOST less TPCOST (``montecarlo``, the
    default: ``"P80"``), the normal approximation's z·sigma at that percentile (``normal``:
    ``"P80 normal"``), or a number of sigmas (``sigmas``: ``"1.5 sigma"``).
    """

    estimator: str = ""
    date: str = ""
    currency: str = "$"
    overhead: float = 0.15
    profit: float = 0.10
    contingency_mode: str = "montecarlo"  # or "normal" or "sigmas"
    contingency_sigmas: float = 1.0
    contingency_percentile: float = 80.0

    @property
    def z(self) -> float:
        """The number of sigmas the contingency adds (on the normal and sigmas bases)."""
        if self.contingency_mode == "sigmas":
            return self.contingency_sigmas
        return NormalDist().inv_cdf(self.contingency_percentile / 100)

    @property
    def contingency_words(self) -> str:
        if self.contingency_mode == "sigmas":
            return f"{self.contingency_sigmas:g} sigma"
        if self.contingency_mode == "normal":
            return f"P{self.contingency_percentile:g} of the normal approximation"
        return f"Monte Carlo P{self.contingency_percentile:g}"

    @property
    def contingency_text(self) -> str:
        """The contingency as a scenario file writes it: ``P80``, ``P80 normal``, ``1 sigma``."""
        if self.contingency_mode == "sigmas":
            return f"{self.contingency_sigmas:g} sigma"
        suffix = " normal" if self.contingency_mode == "normal" else ""
        return f"P{self.contingency_percentile:g}{suffix}"


def bid_terms(raw: Mapping[str, Any] | None, problems: list[Problem]) -> BidTerms:
    """The ``[bid]`` table of a scenario (every key optional), problems appended."""
    if raw is None:
        return BidTerms()
    if not isinstance(raw, Mapping):
        problems.append(Problem("[bid]", raw, "must be a table of estimator, overhead, ..."))
        return BidTerms()
    known = {"estimator", "date", "currency", "overhead", "profit", "contingency"}
    for key in raw:
        if key not in known:
            problems.append(
                Problem(f"bid.{key}", raw[key], f"unknown key: use {', '.join(sorted(known))}")
            )
    texts = {}
    for key in ("estimator", "date", "currency"):
        value = raw.get(key, getattr(BidTerms, key))
        if not isinstance(value, str):
            problems.append(Problem(f"bid.{key}", value, "must be text"))
            value = getattr(BidTerms, key)
        elif (bad := control_character(value, one_line=True)) is not None:
            problems.append(Problem(f"bid.{key}", value, bad))
            value = getattr(BidTerms, key)
        texts[key] = value
    rates = {}
    for key in ("overhead", "profit"):
        value = raw.get(key, getattr(BidTerms, key))
        if isinstance(value, bool) or not isinstance(value, (int, float)) or not 0 <= value <= 1:
            problems.append(
                Problem(f"bid.{key}", value, "must be a fraction between 0 and 1 (15 % → 0.15)")
            )
            value = getattr(BidTerms, key)
        rates[key] = float(value)
    mode, sigmas, percentile = "montecarlo", BidTerms.contingency_sigmas, 80.0
    contingency = raw.get("contingency", "P80")
    text = str(contingency).strip().lower().replace(" ", "")
    try:
        if text.startswith("p"):
            if text.endswith("normal"):
                mode, text = "normal", text.removesuffix("normal")
            percentile = float(text[1:])
            if not 50 <= percentile <= 99.9:
                raise ValueError
        elif text.endswith(("sigma", "sigmas")):
            mode, sigmas = "sigmas", float(text.removesuffix("s").removesuffix("sigma"))
            if not 0 <= sigmas <= 10 or not math.isfinite(sigmas):
                raise ValueError
        else:
            raise ValueError
    except ValueError:
        problems.append(
            Problem(
                "bid.contingency",
                contingency,
                "must be a percentile such as "
                '"P80" (50 to 99.9) or a number of sigmas such as "1.5 sigma"',
            )
        )
    return BidTerms(
        texts["estimator"],
        texts["date"],
        texts["currency"],
        rates["overhead"],
        rates["profit"],
        mode,
        sigmas,
        percentile,
    )
