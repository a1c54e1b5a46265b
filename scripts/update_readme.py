"""Regenerate the README's generated blocks (the calibration table) from the code.

    python scripts/update_readme.py          # rewrite README.md in place
    python scripts/update_readme.py --check  # exit 1 when README.md is stale

tests/test_readme.py fails when the committed README differs from what this produces.
"""

from __future__ import annotations

import re
import sys
from pathlib import Path

from photocost.project.calibration import calibration_table

ROOT = Path(__file__).resolve().parents[1]
README = ROOT / "README.md"


def blocks() -> dict[str, str]:
    """Generated block name → its Markdown."""
    sys.path.insert(0, str(ROOT))  # the tamper catalogue lives with the tests that prove it
    from tests.tamper_catalogue import table

    return {"calibration": calibration_table(), "tampers": table()}


def render(text: str) -> str:
    """``text`` with every ``<!-- NAME:start -->…<!-- NAME:end -->`` block regenerated."""
    for name, body in blocks().items():
        pattern = re.compile(rf"(<!-- {name}:start -->\n).*?(<!-- {name}:end -->)", re.S)
        if not pattern.search(text):
            raise SystemExit(f"README.md has no {name} block")
        text = pattern.sub(lambda m, body=body: m.group(1) + body + "\n" + m.group(2), text)
    return text


def main() -> int:
    current = README.read_text(encoding="utf-8")
    fresh = render(current)
    if "--check" in sys.argv:
        return 0 if fresh == current else 1
    README.write_text(fresh, encoding="utf-8")
    return 0


if __name__ == "__main__":
    sys.exit(main())
