"""Editing a workbook with LibreOffice itself (headless), for tests of files it saved.

A Basic macro in a private LibreOffice profile opens the file hidden, sets one cell's content,
and stores the result as xlsx, so the file under test is written by LibreOffice, not openpyxl.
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
</script:module>
"""


def libreoffice_edit(src: Path, dst: Path, sheet: str, cell: str, content: str) -> Path:
    """Open ``src`` in LibreOffice, set ``sheet!cell`` to ``content``, save as xlsx at ``dst``."""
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
        args = '","'.join(
            str(a) for a in (Path(src).resolve(), Path(dst).resolve(), sheet, cell, content)
        )
        subprocess.run(
            [
                "soffice",
                user,
                "--headless",
                "--norestore",
                f'macro:///Standard.Module1.Edit("{args}")',
            ],
            capture_output=True,
            timeout=120,
            env=env,
            check=False,
        )
    if not Path(dst).exists():
        raise RuntimeError(f"LibreOffice did not save {dst}")
    return Path(dst)
