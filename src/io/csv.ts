import Papa from "papaparse";
import { CsvRows, csvHeader, type CsvRow } from "./csv-rows";
import { InputError } from "./errors";
import { isDecimal } from "./table";

export { MAX_CSV_LINE, type CsvRow } from "./csv-rows";

/** A parsed CSV file: the header row and the data rows, blank and `#` comment lines dropped. */
export interface CsvTable {
  readonly file: string;
  readonly header: readonly string[];
  readonly headerLine: number;
  /** As read: a row's field count is checked (checkFieldCount) by whoever reads its values. */
  readonly rows: readonly CsvRow[];
  /** Lines after the header skipped as `#` comments: a row whose id starts with `#` unquoted is one of them. */
  readonly commentLines: readonly number[];
}

const BOM = "\ufeff";

/**
 * Parse comma-separated text (RFC 4180 quoting, BOM, CRLF or LF, `#` comment lines) into a
 * header and rows that remember their line. Throws InputError naming the line for what breaks
 * the CSV itself (an unclosed quote, an overlong line, no header). The rows are as read: each
 * reader checks a row's field count (checkFieldCount) as it reads that row's values, so that of
 * two bad rows the first in the file is the one named.
 */
export function parseCsv(text: string, file: string): CsvTable {
  const comments: number[] = [];
  const rows = new CsvRows(file, (line) => comments.push(line)).push(
    text.startsWith(BOM) ? text.slice(BOM.length) : text,
    1,
    true,
  );
  const head = rows.shift();
  if (!head) throw new InputError(file, 1, "no header row (the file is empty)");
  const header = csvHeader(head, file);
  const after = head.line + (head.fields.join(",").split("\n").length - 1);
  return { file, header, headerLine: head.line, rows, commentLines: comments.filter((l) => l > after) };
}

/**
 * A number as the CSV writers write it: JavaScript's shortest round-trip form (full precision,
 * '.' decimals); "" for one that is missing or not finite. An empty cell is what a spreadsheet,
 * GDAL's and QGIS's CSV drivers and the import here (readMapped) read as no value; "NaN" and
 * "Infinity" would be text to a spreadsheet and a bad number to the readers here.
 *
 * @example csvNumber(0.1 + 0.2) // "0.30000000000000004"
 * @example csvNumber(NaN) // ""
 */
export const csvNumber = (x: number | undefined): string => (x === undefined || !Number.isFinite(x) ? "" : String(x));

/**
 * What makes a spreadsheet read a cell as a formula, at its start (OWASP, "CSV Injection"):
 * = + - @, tab, CR, LF, and their full-width forms, which some locales take for them.
 */
const FORMULA_START = /^[=+\-@\t\r\n\uff1d\uff0b\uff0d\uff20]/;

/**
 * A field as written: text that a spreadsheet would run as a formula gets a leading `'`, which
 * spreadsheets take as "this is text" and do not show (OWASP's remedy). A plain decimal number
 * is left as it is, so numeric columns stay numbers ("-1.5" is a number, not a formula). Text that
 * already starts as a neutralised field does (`'=`) gets one more, so restoreFormula undoes it.
 *
 * @example neutraliseFormula("=HYPERLINK(\"x\")") // "'=HYPERLINK(\"x\")"
 * @example neutraliseFormula("-1.5") // "-1.5"
 */
export function neutraliseFormula(field: string): string {
  return (FORMULA_START.test(field) && !isDecimal(field.trimEnd())) || GUARDED.test(field) ? `'${field}` : field;
}

/** A field that starts as a neutralised one does: `'` (one or more) before a formula start. */
const GUARDED = /^'+[=+\-@\t\r\n\uff1d\uff0b\uff0d\uff20]/;

/**
 * A text field as it was before neutraliseFormula: the `'` before a formula start taken off, so a
 * file the app wrote reads back as it was ("'=x" is "=x"; "''=x", written for "'=x", is "'=x").
 *
 * @example restoreFormula("'=SUM(A1)") // "=SUM(A1)"
 */
export function restoreFormula(field: string): string {
  return GUARDED.test(field) ? field.slice(1) : field;
}

/**
 * Write rows as CSV (LF line ends), quoting only fields that need it (RFC 4180), every text
 * field that would start a formula neutralised (neutraliseFormula); one line end after the last
 * row (or the header alone).
 */
export function formatCsv(header: readonly string[], rows: readonly (readonly string[])[]): string {
  const text = Papa.unparse(
    { fields: header.map(neutraliseFormula), data: rows.map((r) => r.map(neutraliseFormula)) },
    { newline: "\n", quotes: false },
  );
  // Papa ends a table with no rows with a line end of its own.
  return text.endsWith("\n") ? text : text + "\n";
}

/** Papa.unparse's rule (as formatCsv calls it): quote a field holding a comma, quote, CR, LF or BOM, or with a space at either end. */
const NEEDS_QUOTES = /[",\r\n\ufeff]|^ | $/;

/** One row as formatCsv writes it (formulas neutralised, quoted where needed), without the line end: for writers that go a row at a time. */
export function csvLine(fields: readonly string[]): string {
  let out = "";
  for (let i = 0; i < fields.length; i++) {
    const f = neutraliseFormula(fields[i]!);
    out += (i > 0 ? "," : "") + (NEEDS_QUOTES.test(f) ? `"${f.replace(/"/g, '""')}"` : f);
  }
  return out;
}
