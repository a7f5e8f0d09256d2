/** CSV fields as the project's writers write them: RFC 4180 quoting, text that would start a formula neutralised. */

/**
 * What makes a spreadsheet read a cell as a formula, at its start (OWASP, "CSV Injection"):
 * = + - @, tab, CR, LF, and their full-width forms, which some locales take for them.
 */
const FORMULA_START = /^[=+\-@\t\r\n\uff1d\uff0b\uff0d\uff20]/;
/** Text that starts as a neutralised field does gets one more `'`, so that a reader taking one off gets it back. */
const GUARDED = /^'+[=+\-@\t\r\n\uff1d\uff0b\uff0d\uff20]/;
/** A plain decimal number (as the CSV readers take them): a leading sign on one is no formula. */
const DECIMAL = /^[+-]?(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?$/;
/** What needs RFC 4180 quotes: a separator, a quote, a line break, a byte-order mark, spaces at either end (as Papa's unparse). */
const NEEDS_QUOTES = /[",\r\n\ufeff]|^ | $/;

/**
 * A text field as written: a leading `'` before a formula start (OWASP's remedy; a plain decimal
 * number keeps its sign), then quoted where it needs it.
 *
 * @example csvField('=HYPERLINK("x")') // "\"'=HYPERLINK(\"\"x\"\")\""
 */
export function csvField(text: string): string {
  const guard = (FORMULA_START.test(text) && !DECIMAL.test(text.trimEnd())) || GUARDED.test(text);
  const safe = guard ? `'${text}` : text;
  return NEEDS_QUOTES.test(safe) ? `"${safe.replace(/"/g, '""')}"` : safe;
}

/**
 * A number in JavaScript's shortest round-trip form; "" for one that is not there or not finite, as
 * io's writers write it (a spreadsheet and GDAL's CSV driver read an empty cell as no value, "NaN" as text).
 */
export const csvNumber = (x: number | undefined): string => (x === undefined || !Number.isFinite(x) ? "" : String(x));

/** Rows as CSV text: fields already written, comma-separated, LF line ends, one after the last row. */
export const csvLines = (rows: readonly (readonly string[])[]): string =>
  rows.map((r) => r.join(",")).join("\n") + "\n";
