"""A number format's code read as what it shows, so that two spellings of one format compare
equal and any other difference is one.

Excel, LibreOffice and Gnumeric spell the same format differently: LibreOffice writes
``"$"#,##0`` as ``\\$#,##0``, ``-"$"#,##0.00`` as ``"-$"#,##0.00``, ``"—"`` as ``\\—`` and
``yyyy-mm-dd`` as ``yyyy\\-mm\\-dd``. :func:`canonical` reads a code into its sections, each a
sequence of tokens: a run of literal text (quoted, escaped, or a character Excel shows as it
is), and each other token as written (digit placeholders, a date part, a colour or condition
in brackets, a padding or repetition). Every section counts: a zero section printing
"$12,500.00" on a $0 line, a text section replacing a sentence, a total in another currency.
"""

from __future__ import annotations

import functools
import re

__all__ = ["canonical", "plain_number"]

#: characters Excel shows as themselves without quotes (ECMA-376 §18.8.31)
_LITERAL = set("$-+/():!^&'~{}<>= ")
#: the most sections a code has: positive, negative, zero, text
_SECTIONS = 4


@functools.lru_cache(maxsize=4096)
def canonical(code: str | None) -> tuple[tuple[tuple[str, str], ...], ...]:
    """``code``'s sections, each a tuple of (kind, text) tokens: ``("text", "-$")`` for
    literal text, ``("code", "#,##0.00")`` for a run of anything else; ``General`` (any case)
    as one token. A missing fourth section and an empty one are one (LibreOffice adds it)."""
    sections: list[list[tuple[str, str]]] = [[]]
    text = code or "General"
    i = 0

    def add(kind: str, piece: str) -> None:
        if not piece:
            return  # an empty quoted text shows nothing, as none
        tokens = sections[-1]
        if tokens and tokens[-1][0] == kind:
            tokens[-1] = (kind, tokens[-1][1] + piece)
        else:
            tokens.append((kind, piece))

    while i < len(text):
        ch = text[i]
        if ch == '"':
            end = text.find('"', i + 1)
            end = len(text) if end < 0 else end
            add("text", text[i + 1 : end])
            i = end + 1
        elif ch == "\\" and i + 1 < len(text):
            add("text", text[i + 1])
            i += 2
        elif ch == "[":
            end = text.find("]", i)
            end = len(text) if end < 0 else end
            inside = text[i + 1 : end]
            if inside.startswith("$"):  # a locale's currency, [$€-407]: shows its symbol
                add("text", inside[1:].split("-", 1)[0])
            else:
                add("code", f"[{inside.lower()}]")
            i = end + 1
        elif ch in "_*" and i + 1 < len(text):  # a padding or a repetition of the next char
            add("code", text[i : i + 2])
            i += 2
        elif ch == ";":
            sections.append([])
            i += 1
        elif ch in _LITERAL:
            add("text", ch)
            i += 1
        else:
            add("code", ch)
            i += 1
    result = [
        tuple(("code", "General") if t == ("code", v) and v.upper() == "GENERAL" else t for t in s)
        for s in sections
        for v in [s[0][1] if s else ""]
    ]
    if len(result) == _SECTIONS and not result[-1]:
        result.pop()  # an empty text section: the text shown as it is, as without one
    return tuple(result)


#: what a plain number format holds: digits, a point, a thousands separator, an exponent
_PLAIN = set("0#?.,E+-e")


def plain_number(code: str | None) -> bool:
    """Whether a format shows a number as it is, to some decimals: General, or one section of
    digit placeholders with no text, percent, colour or scaling (``#,##0.0``, ``0.0000``,
    ``0.000E+00``). The generator picks among these by a value's size when it builds, so a
    file built at other inputs holds another of them for the same cell."""
    sections = canonical(code)
    if sections == canonical("General"):
        return True
    if len(sections) != 1 or any(k == "text" and t not in ("+", "-") for k, t in sections[0]):
        return False  # another section, or text shown beside the number
    digits = "".join(t for _, t in sections[0])
    scaled = re.search(r"[0#?],+(?![0#?])", digits) is not None  # a comma after the digits
    return bool(digits) and set(digits) <= _PLAIN and not scaled
