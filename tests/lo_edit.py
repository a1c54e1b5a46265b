"""Editing a workbook with LibreOffice itself (headless), for tests of files it saved.

A Basic macro in a private LibreOffice profile opens the file hidden, sets cells' content
through LibreOffice's UNO API (``setFormula``: the text as a user types it, parsed by
LibreOffice, which recalculates what depends on it), and stores the result as xlsx, so the
file under test is typed into and written by LibreOffice, not openpyxl.
"""

from __future__ import annotations

import os
import subprocess
import tempfile
from pathlib import Path

MODULE = """<?xml version="1.0" encoding="UTF-8"?>
<!DOCTYPE script:module PUBLIC "-//OpenOffice.org//DTD OfficeDocument 1.0//EN" "module.dtd">
<script:module xmlns:script="http://openoffice.org/2000/script" script:name="Module1"
 script:language="StarBasic">
Sub Edit(src As String, dst As String, sheetName As String, cellName As String, formula As String)
  Dim args(0) As New com.sun.star.beans.PropertyValue
  args(0).Name = &quot;Hidden&quot;
  args(0).Value = True
  doc = StarDesktop.loadComponentFromURL(ConvertToURL(src), &quot;_blank&quot;, 0, args())
  doc.Sheets.getByName(sheetName).getCellRangeByName(cellName).setFormula(formula)
  Dim props(0) As New com.sun.star.beans.PropertyValue
  props(0).Name = &quot;FilterName&quot;
  props(0).Value = &quot;Calc MS Excel 2007 XML&quot;
  doc.storeToURL(ConvertToURL(dst), props())
  doc.close(True)
End Sub

Sub EditMany(manifest As String)
  &apos; each line: source, destination, then sheet, cell, content triples; tab-separated
  Dim args(0) As New com.sun.star.beans.PropertyValue
  args(0).Name = &quot;Hidden&quot;
  args(0).Value = True
  Dim props(0) As New com.sun.star.beans.PropertyValue
  props(0).Name = &quot;FilterName&quot;
  props(0).Value = &quot;Calc MS Excel 2007 XML&quot;
  n = FreeFile()
  Open manifest For Input As #n
  Do While Not EOF(n)
    Line Input #n, text
    parts = Split(text, Chr(9))
    doc = StarDesktop.loadComponentFromURL(ConvertToURL(parts(0)), &quot;_blank&quot;, 0, args())
    For k = 2 To UBound(parts) - 2 Step 3
      doc.Sheets.getByName(parts(k)).getCellRangeByName(parts(k + 1)).setFormula(parts(k + 2))
    Next k
    doc.calculateAll()
    doc.storeToURL(ConvertToURL(parts(1)), props())
    doc.close(True)
  Loop
  Close #n
End Sub
</script:module>
"""


def libreoffice_edit(src: Path, dst: Path, sheet: str, cell: str, content: str) -> Path:
    """Open ``src`` in LibreOffice, set ``sheet!cell`` to ``content``, save as xlsx at ``dst``."""
    args = (Path(src).resolve(), Path(dst).resolve(), sheet, cell, content)
    _run_macro("Edit", args)
    if not Path(dst).exists():
        raise RuntimeError(f"LibreOffice did not save {dst}")
    return Path(dst)


def libreoffice_type(jobs: list[tuple[Path, Path, list[tuple[str, str, str]]]]) -> list[Path]:
    """For each (source, destination, edits): open the source in LibreOffice, type each edit
    (sheet, cell, content) into it through UNO, recalculate, save as xlsx at the destination;
    all in one LibreOffice run."""
    with tempfile.TemporaryDirectory(prefix="photocost-lo-type-") as tmp:
        manifest = Path(tmp) / "manifest.txt"
        lines = []
        for src, dst, edits in jobs:
            fields = [str(Path(src).resolve()), str(Path(dst).resolve())]
            fields += [field for edit in edits for field in edit]
            assert not any("\t" in f or "\n" in f for f in fields)
            lines.append("\t".join(fields))
        manifest.write_text("\n".join(lines) + "\n", encoding="utf-8")
        _run_macro("EditMany", (manifest,), timeout=60 * (1 + len(jobs)))
    missing = [dst for _, dst, _ in jobs if not Path(dst).exists()]
    if missing:
        raise RuntimeError(f"LibreOffice did not save {missing[0]}")
    return [Path(dst) for _, dst, _ in jobs]


def _run_macro(name: str, arguments: tuple, timeout: float = 120) -> None:
    """Run the Basic macro ``name`` with ``arguments`` in a private LibreOffice profile."""
    with tempfile.TemporaryDirectory(prefix="photocost-lo-edit-") as profile:
        env = dict(os.environ, HOME=profile)
        user = f"-env:UserInstallation={Path(profile).as_uri()}"
        # a first start lays out the profile, with its Standard Basic library
        subprocess.run(
            ["soffice", user, "--headless", "--terminate_after_init"],
            capture_output=True,
            timeout=120,
            env=env,
            check=False,
        )
        module = Path(profile) / "user" / "basic" / "Standard" / "Module1.xba"
        module.write_text(MODULE, encoding="utf-8")
        args = '","'.join(str(a) for a in arguments)
        subprocess.run(
            [
                "soffice",
                user,
                "--headless",
                "--norestore",
                f'macro:///Standard.Module1.{name}("{args}")',
            ],
            capture_output=True,
            timeout=timeout,
            env=env,
            check=False,
        )
