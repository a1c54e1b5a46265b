"""The live-formula workbook: generator, layout, and the hand-written formula table.

The package itself loads nothing (its modules are imported by name: ``workbook.build``,
``workbook.layout``), so the command line reads :mod:`.defaults` without the spreadsheet
library; the public entry points are also ``photocost.build_workbook`` and
``photocost.write_workbook``.
"""
