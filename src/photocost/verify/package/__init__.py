"""Stage 1, the package: the file as bytes, parts and XML elements, read before the workbook is
loaded (the untrusted check's census): its parts and relationships, its VBA project, its
elements, attributes and extensions, what could make a recomputation reach outside it, and each
cell's saved-number syntax. All that decides whether LibreOffice may open the file at all.
Imports no later stage."""
