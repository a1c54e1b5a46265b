// Compute a workbook with HyperFormula, as a program embedding it would: SheetJS reads the
// .xlsx (each cell's formula, or its constant), HyperFormula builds the sheets from them and
// computes; every cell's value (of the sheet asked for, or of each) is printed as JSON,
// sheet -> address -> value
// (an error as "#ERROR: <its type>"). The host settings HyperFormula needs, stated here:
// licenseKey "gpl-v3" (its free licence), useArrayArithmetic true (no array formula
// computes without it), smartRounding false (else it shows 10 significant digits); a
// classic (Ctrl+Shift+Enter) array formula goes in its range's first cell, whose result
// spills over the range.
//
//     node compute.js WORKBOOK.xlsx [SHEET] [Sheet!A1=VALUE ...]
//
// Each Sheet!A1=VALUE is typed in after the build (setCellContents, as a host's user types
// into its grid), a number where the value reads as one.
"use strict";
const XLSX = require("xlsx");
const { HyperFormula } = require("hyperformula");

const [path, ...rest] = process.argv.slice(2);
const edits = rest.filter((a) => a.includes("="));
const wanted = rest.find((a) => !a.includes("="));
// sheetStubs: a formula saved without a value is a cell too
const book = XLSX.readFile(path, { cellFormula: true, sheetStubs: true });
const sheets = {};
for (const name of book.SheetNames) {
  const ws = book.Sheets[name];
  const rows = [];
  if (ws["!ref"]) {
    const range = XLSX.utils.decode_range(ws["!ref"]);
    const covered = new Set(); // the cells of an array's range beyond its first
    for (let r = range.s.r; r <= range.e.r; r++) {
      for (let c = range.s.c; c <= range.e.c; c++) {
        const cell = ws[XLSX.utils.encode_cell({ r, c })];
        if (cell && cell.F) {
          const span = XLSX.utils.decode_range(cell.F);
          if (span.s.r !== r || span.s.c !== c) covered.add(`${r},${c}`);
        }
      }
    }
    for (let r = 0; r <= range.e.r; r++) {
      const row = [];
      for (let c = 0; c <= range.e.c; c++) {
        const cell = ws[XLSX.utils.encode_cell({ r, c })];
        if (!cell || covered.has(`${r},${c}`)) row.push(null);
        else if (cell.f !== undefined) row.push("=" + cell.f);
        else row.push(cell.t === "z" || cell.v === undefined ? null : cell.v);
      }
      rows.push(row);
    }
  }
  sheets[name] = rows;
}
// the workbook's defined names, as HyperFormula's named expressions
const names = ((book.Workbook || {}).Names || [])
  .filter((n) => n.Sheet === undefined)
  .map((n) => ({ name: n.Name, expression: "=" + n.Ref }));
const hf = HyperFormula.buildFromSheets(
  sheets,
  { licenseKey: "gpl-v3", useArrayArithmetic: true, smartRounding: false },
  names
);
for (const edit of edits) {
  const [ref, ...value] = edit.split("=");
  const [sheet, cell] = ref.split("!");
  const { r, c } = XLSX.utils.decode_cell(cell);
  const text = value.join("=");
  const number = Number(text);
  hf.setCellContents({ sheet: hf.getSheetId(sheet), row: r, col: c }, text !== "" && !Number.isNaN(number) ? number : text);
}
// every sheet's values, or the one asked for
const out = {};
for (const name of wanted ? [wanted] : book.SheetNames) {
  const values = hf.getSheetValues(hf.getSheetId(name));
  const cells = (out[name] = {});
  values.forEach((row, r) =>
    row.forEach((value, c) => {
      if (value === null || value === undefined) return;
      const at = XLSX.utils.encode_cell({ r, c });
      cells[at] = typeof value === "object" ? `#ERROR: ${value.type}` : value;
    })
  );
}
process.stdout.write(JSON.stringify(out));
