"""A printed page's words and their boxes, as ``pdftotext -bbox`` (poppler) reads a PDF, and the
words printed over each other: what the bid's layout test and the workbook's print test look
for on paper."""

from __future__ import annotations

import html
import re
import subprocess
from pathlib import Path

__all__ = ["WORD", "Word", "overprinted", "pdf_words", "words_of"]

#: a word's box in points (x0, y0, x1, y1) and its text
Word = tuple[float, float, float, float, str]
#: a word of ``pdftotext -bbox``: its box and text
WORD = re.compile(
    r'<word xMin="([\d.]+)" yMin="([\d.]+)" xMax="([\d.]+)" yMax="([\d.]+)">(.*?)</word>'
)


def words_of(bbox_html: str) -> list[list[Word]]:
    """Each page's words with their boxes, from ``pdftotext -bbox``'s output."""
    pages = re.findall(r"<page[^>]*>(.*?)</page>", bbox_html, re.S)
    return [
        [(*map(float, w[:4]), html.unescape(w[4])) for w in WORD.findall(page)] for page in pages
    ]


def pdf_words(pdf: Path | str) -> list[list[Word]]:
    """Each page's words of the PDF at ``pdf``."""
    out = subprocess.run(
        ["pdftotext", "-bbox", str(pdf), "-"], capture_output=True, text=True, check=True
    )
    return words_of(out.stdout)


def overprinted(words: list[Word], share: float = 0.5) -> list[tuple[str, str]]:
    """Pairs of words that print over each other: boxes that overlap across and, down, by more
    than ``share`` of a line's height (the lines of a wrapped text touch, and a line's box
    reaches a little into the next one's; text run into the next cell's overlaps)."""
    found = []
    for i, (x0, y0, x1, y1, word) in enumerate(words):
        for a0, b0, a1, b1, other in words[i + 1 :]:
            height = min(y1 - y0, b1 - b0)
            if min(x1, a1) - max(x0, a0) > 0.5 and min(y1, b1) - max(y0, b0) > share * height:
                found.append((word, other))
    return found
