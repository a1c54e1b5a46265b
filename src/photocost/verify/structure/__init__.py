"""Stage 2, the structure: the loaded workbook against the generator's at the file's own inputs,
cell by cell and by allow-list (formulas as expressions, labels, styles, number formats,
protection, editable cells and their validations, charts and where they stand), and the
file's refused inputs replaced so that the numbers can still be compared. Reads the package
stage; imports no later one."""
