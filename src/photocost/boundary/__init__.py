"""Files at the boundary: untrusted workbook reads, atomic writes, recalculation engines."""
