"""Run the probe workbook (tests/engine_probes.py) in every engine and record their answers.

    python scripts/probe_engines.py

Writes tests/engine_probes.json (each engine's version and its verdict on each probe), from
which scripts/update_readme.py makes the README's compatibility table and docs/engines.md;
tests/workbook/test_engine_probes.py fails when an engine's answers differ from the file's. Every
engine must be installed: LibreOffice, Gnumeric and the test extras (IronCalc, formualizer).
"""

from __future__ import annotations

import json
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from tests.engine_probes import ENGINES, RESULTS, available, run, version  # noqa: E402


def main() -> int:
    missing = [engine for engine in ENGINES if not available(engine)]
    if missing:
        print(f"not installed: {', '.join(missing)}", file=sys.stderr)
        return 1
    with tempfile.TemporaryDirectory() as folder:
        verdicts = {engine: run(engine, Path(folder) / engine) for engine in ENGINES}
    results = {"versions": {e: version(e) for e in ENGINES}, "verdicts": verdicts}
    RESULTS.write_text(json.dumps(results, indent=1, ensure_ascii=False) + "\n", encoding="utf-8")
    print(f"wrote {RESULTS.relative_to(ROOT)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
