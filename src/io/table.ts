import type { Control } from "../geometry";
import type { CsvTable } from "./csv";
import { checkFieldCount, type CsvRow } from "./csv-rows";
import { InputError } from "./errors";

/** A plain decimal number: no hex, no Infinity, no empty string. */
const NUMBER = /^[+-]?(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?$/;

/** Whether text is a plain decimal number as the readers take them (no hex, no padding, no Infinity). */
export const isDecimal = (s: string): boolean => NUMBER.test(s);

/** Parse a number field strictly, naming the column and line when it is not one. */
export function parseNumber(raw: string, column: string, file: string, line: number): number {
  const s = raw.trim();
  if (!NUMBER.test(s)) {
    const shown = s.length > 40 ? `${s.slice(0, 40)}…` : s;
    throw new InputError(
      file,
      line,
      s === "" ? `column ${column} is empty` : `column ${column}: '${shown}' is not a number`,
    );
  }
  return Number(s);
}

/** Map required column names (case-insensitive) to their index; fail naming what is missing. */
export function columnIndex(table: CsvTable, names: readonly string[]): number[] {
  const lower = table.header.map((h) => h.toLowerCase());
  return names.map((name) => {
    const want = name.toLowerCase();
    const first = lower.indexOf(want);
    if (first === -1) {
      throw new InputError(
        table.file,
        table.headerLine,
        `missing column '${name}' (the header has: ${table.header.join(", ")})`,
      );
    }
    if (lower.indexOf(want, first + 1) !== -1) {
      throw new InputError(table.file, table.headerLine, `column '${name}' appears twice in the header`);
    }
    return first;
  });
}

/**
 * A row's id, once the row has the header's field count: not empty and not on a line before it
 * (`seen`: the ids so far and their lines). Rows are read one at a time, in file order, so the
 * first bad line is the one named, whatever is wrong with it.
 */
function rowId(table: CsvTable, r: CsvRow, ci: number, seen: Map<string, number>): string {
  checkFieldCount(r, table.header.length, table.file);
  const id = r.fields[ci]!.trim();
  if (id === "") throw new InputError(table.file, r.line, "empty id");
  const before = seen.get(id);
  if (before !== undefined) throw new InputError(table.file, r.line, `id '${id}' already used on line ${before}`);
  seen.set(id, r.line);
  return id;
}

const TRUE = new Set(["1", "true", "yes"]),
  FALSE = new Set(["0", "false", "no"]);

/** Controls from a table with columns id, S, t, X, Y (any order, any case) and optional enabled. */
export function readControls(table: CsvTable): { controls: Control[]; lines: number[] } {
  const [ci, cs, ct, cx, cy] = columnIndex(table, ["id", "S", "t", "X", "Y"]) as [
    number,
    number,
    number,
    number,
    number,
  ];
  const ce = table.header.findIndex((h) => h.toLowerCase() === "enabled");
  const seen = new Map<string, number>();
  const controls = table.rows.map((r): Control => {
    const id = rowId(table, r, ci, seen);
    const num = (c: number) => parseNumber(r.fields[c]!, table.header[c]!, table.file, r.line);
    let enabled = true;
    if (ce !== -1) {
      const v = r.fields[ce]!.trim().toLowerCase();
      if (TRUE.has(v)) enabled = true;
      else if (FALSE.has(v)) enabled = false;
      else throw new InputError(table.file, r.line, `column enabled: '${v}' is not one of 1, 0, true, false`);
    }
    return { id, S: num(cs), t: num(ct), X: num(cx), Y: num(cy), enabled };
  });
  return { controls, lines: table.rows.map((r) => r.line) };
}

/** Two numeric columns per row (S, t or X, Y) as flat arrays, with ids checked. */
export function readPairs(table: CsvTable, a: string, b: string): { ids: string[]; a: Float64Array; b: Float64Array } {
  const [ci, ca, cb] = columnIndex(table, ["id", a, b]) as [number, number, number];
  const seen = new Map<string, number>(),
    ids: string[] = [];
  const A = new Float64Array(table.rows.length),
    B = new Float64Array(table.rows.length);
  table.rows.forEach((r, i) => {
    ids.push(rowId(table, r, ci, seen));
    A[i] = parseNumber(r.fields[ca]!, table.header[ca]!, table.file, r.line);
    B[i] = parseNumber(r.fields[cb]!, table.header[cb]!, table.file, r.line);
  });
  return { ids, a: A, b: B };
}
