"""Write src/photocost/workbook/font_widths.py: the advance widths of DejaVu Sans and DejaVu
Sans Bold (the fonts LibreOffice prints the workbook's Calibri text in where Calibri and
Carlito are missing, and the widest of the common ones), read from the copies matplotlib ships.

The generator measures a text's lines with this table rather than loading a font at build
time (matplotlib's font module takes 0.7 s to import); tests/bid/test_bid_layout.py checks the table
against the fonts. Run it when matplotlib's DejaVu changes: python scripts/make_font_widths.py
"""

from __future__ import annotations

from pathlib import Path

import matplotlib
from matplotlib.ft2font import FT2Font, LoadFlags

ROOT = Path(__file__).resolve().parent.parent
OUT = ROOT / "src" / "photocost" / "workbook" / "font_widths.py"
#: the characters measured: printable ASCII, Latin-1 and Latin Extended-A, and the symbols the
#: generator and a firm's texts use; any other character counts one em (the widest)
CHARACTERS = dict.fromkeys(
    [chr(c) for c in range(32, 127)]
    + [chr(c) for c in range(160, 384)]
    + list("–—\u2018\u2019“”•…‰€™≤≥≈±×÷→←↑↓√∂σρ²³½¼¾·\u2032\u2033№")
)


def widths(name: str) -> dict[str, int]:
    font = FT2Font(str(Path(matplotlib.get_data_path()) / "fonts" / "ttf" / name))
    out = {}
    for ch in CHARACTERS:
        glyph = font.load_char(ord(ch), flags=LoadFlags.NO_SCALE)
        out[ch] = int(glyph.horiAdvance)
    return out


def module_text() -> str:
    """The module's text (the test compares it with the committed one)."""
    regular, bold = widths("DejaVuSans.ttf"), widths("DejaVuSans-Bold.ttf")
    lines = [
        '"""Advance widths of DejaVu Sans and DejaVu Sans Bold, in font units (2,048 an em).',
        "",
        "Made by scripts/make_font_widths.py from the fonts matplotlib ships; do not edit.",
        '"""',
        "",
        "UNITS_PER_EM = 2048",
        "",
        "#: character → (regular, bold) advance width",
        "WIDTHS: dict[str, tuple[int, int]] = {",
    ]
    lines += [f"    {ch!a}: ({regular[ch]}, {bold[ch]})," for ch in CHARACTERS]
    lines += ["}", ""]
    return "\n".join(lines)


if __name__ == "__main__":
    OUT.write_text(module_text(), encoding="utf-8")
    print(f"wrote {OUT.relative_to(ROOT)} ({len(CHARACTERS)} characters)")
