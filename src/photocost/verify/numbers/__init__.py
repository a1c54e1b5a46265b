"""Stage 3, the numbers: the file recomputed (the reference for a clean file, else its own
formulas by ``formulas`` or LibreOffice) and compared with the reference, and every value it
saves (results, the Risk sheet, the trials, the charts' caches, an undated bid's dates) against
that recomputation. Reads the earlier stages."""
