/**
 * One reading of the points file's lines, a chunk at a time (rows.ts cuts the chunks): each line
 * that is plain (no quotes, no stray CR, no space at a field's ends, an ASCII id) is read straight
 * from the bytes; any other goes, with the lines a quoted field runs over, through the CSV reader
 * that parseCsv uses; the rows are handed on in batches. The fast path's loop and all it calls
 * stay in this one file: a call to another module's function costs in this loop.
 */
import {
  CsvRows,
  InputError,
  MAX_CSV_LINE,
  checkFieldCount,
  csvHeader,
  csvLine,
  parseNumber,
  type CsvRow,
} from "../io";
import { RowBatch } from "./batch";
import type { ByteSource } from "./files";
import { HASHES, type IdFingerprints, fingerprintBytes, fingerprintOf, hashString } from "./ids";
import { MAX_POINTS_ROWS } from "./limits";
import type { Columns, RowConsumer, ScanOptions } from "./rows";

const LF = 0x0a,
  CR = 0x0d,
  COMMA = 0x2c,
  QUOTE = 0x22,
  HASH = 0x23,
  SPACE = 0x20;

/** 10^0 .. 10^22, each exact in a double (written out, so no power is computed). */
const POW10 = [
  1, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10, 1e11, 1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20,
  1e21, 1e22,
];
/** Digits a fast number may have: below 2^53, so the integer is exact and one division rounds it right. */
const FAST_DIGITS = 15;

/**
 * A plain decimal ([+-]digits[.digits], at most 15 digits) from bytes[s, e), exactly as Number()
 * reads it (Clinger's fast path: an exact integer over an exact power of ten, one rounding), or
 * NaN for anything else (which the caller reads the slow way).
 */
export function plainNumber(bytes: Uint8Array, s: number, e: number): number {
  let i = s,
    neg = false;
  if (i < e && (bytes[i] === 0x2d || bytes[i] === 0x2b)) neg = bytes[i++] === 0x2d;
  let m = 0,
    digits = 0,
    frac = 0;
  for (; i < e; i++) {
    const d = bytes[i]! - 0x30;
    if (d < 0 || d > 9) break;
    m = m * 10 + d;
    digits++;
  }
  if (i < e && bytes[i] === 0x2e) {
    for (i++; i < e; i++) {
      const d = bytes[i]! - 0x30;
      if (d < 0 || d > 9) break;
      m = m * 10 + d;
      digits++;
      frac++;
    }
  }
  if (i !== e || digits === 0 || digits > FAST_DIGITS) return NaN;
  const v = m / POW10[frac]!;
  return neg ? -v : v;
}

const PLUS = 0x2b,
  MINUS = 0x2d;
/** First bytes that make a field a formula whatever follows: = @ tab, and 0xEF (the full-width forms' lead byte). */
const FORMULA = new Uint8Array(256);
for (const c of [0x3d, 0x40, 0x09, 0xef]) FORMULA[c] = 1;

/** Whether bytes[s, e) is a decimal as the readers take them ([+-]digits[.digits][e[+-]digits]). */
function decimalBytes(bytes: Uint8Array, s: number, e: number): boolean {
  let i = s;
  if (bytes[i] === PLUS || bytes[i] === MINUS) i++;
  let digits = 0;
  for (; isDigit(bytes, i, e); i++) digits++;
  if (i < e && bytes[i] === 0x2e) for (i++; isDigit(bytes, i, e); i++) digits++;
  if (digits === 0) return false;
  if (i < e && (bytes[i] === 0x65 || bytes[i] === 0x45)) {
    i++;
    if (bytes[i] === PLUS || bytes[i] === MINUS) i++;
    const from = i;
    while (isDigit(bytes, i, e)) i++;
    if (i === from) return false;
  }
  return i === e;
}

/** bytes[j] is an ASCII digit, j below e. (A module function: a closure made per call costs in this loop.) */
const isDigit = (bytes: Uint8Array, j: number, e: number): boolean => j < e && bytes[j]! >= 0x30 && bytes[j]! <= 0x39;

/** Thrown to end a scan early; never escapes `scanRows`. */
export class Stop {}

const decoder = new TextDecoder("utf-8", { ignoreBOM: true });
const [, , [S3, M3], [S4, M4]] = HASHES;
/** The longest line read on the fast path (a module constant: an imported binding costs more in the loop). */
const LONGEST = MAX_CSV_LINE;

/** One reading of the file. */
export class Scanner {
  line = 1;
  rows = 0;
  header?: readonly string[];
  cols: Columns = { id: 0, a: 0, b: 0 };
  /** Field starts of the line being read (one more than the header's width, for the end). */
  starts = new Int32Array(1);
  readonly csv: CsvRows;
  readonly batch = new RowBatch();
  readonly file: string;
  /** The header's last line (a quoted name may run over several). */
  headerEnd = 0;
  /** Comment lines the CSV reader found, told on once the rows around them are read. */
  pendingComments: number[] = [];
  /** Where fingerprints go, in the checking pass. */
  readonly store: IdFingerprints | undefined;

  constructor(
    readonly source: ByteSource,
    readonly consumer: RowConsumer,
    readonly options: ScanOptions,
  ) {
    this.file = source.name;
    this.csv = new CsvRows(this.file, (line) => this.pendingComments.push(line));
    this.store = options.ids.kind === "fingerprints" ? options.ids.store : undefined;
  }

  /** Check the id against those before it (the repeat search). */
  repeat(fp: number, text: string, line: number): void {
    if (this.options.ids.kind !== "repeats") return;
    const before = this.options.ids.finder.earlier(fp, hashString(text, S3, M3), hashString(text, S4, M4), line);
    if (before > 0) throw new InputError(this.file, line, `id '${text}' already used on line ${before}`);
  }

  countRow(line: number): void {
    if (this.options.stopBefore !== undefined && line >= this.options.stopBefore) throw new Stop();
    const max = this.options.maxRows ?? MAX_POINTS_ROWS;
    if (++this.rows > max)
      throw new InputError(
        this.file,
        line,
        `more than ${max} rows: the command line reads at most ${max} points a file; split it`,
      );
  }

  /** A row from the CSV reader: the header, or a data row. */
  readRow(r: CsvRow): void {
    if (this.header === undefined) {
      this.headerEnd = r.line + (r.fields.join(",").split("\n").length - 1);
      this.header = csvHeader(r, this.file);
      this.cols = this.consumer.header(this.header, r.line);
      this.starts = new Int32Array(this.header.length + 1);
      return;
    }
    checkFieldCount(r, this.header.length, this.file);
    this.countRow(r.line);
    const id = r.fields[this.cols.id]!.trim();
    if (id === "") throw new InputError(this.file, r.line, "empty id");
    const num = (c: number) => parseNumber(r.fields[c]!, this.header![c]!, this.file, r.line);
    const a = num(this.cols.a),
      b = num(this.cols.b);
    if (this.store) this.store.add(fingerprintOf(id));
    else if (this.options.ids.kind === "repeats") this.repeat(fingerprintOf(id), id, r.line);
    this.batch.addRead(r.line, a, b, csvLine(r.fields), r.fields, id);
    if (this.batch.full) this.flush();
  }

  flush(): void {
    try {
      if (this.batch.n > 0) this.consumer.batch(this.batch);
    } finally {
      this.batch.clear();
    }
  }

  /** Lines [p, end) of the chunk through the CSV reader, starting on `line`. */
  general(bytes: Uint8Array, p: number, end: number, last: boolean): void {
    const rows = this.csv.push(decoder.decode(bytes.subarray(p, end)), this.line, last);
    for (const r of rows) this.readRow(r);
    this.tellComments();
  }

  tellComments(): void {
    for (const line of this.pendingComments) if (this.header !== undefined && line > this.headerEnd) this.comment(line);
    this.pendingComments = [];
  }

  comment(line: number): void {
    // Rows before it in the batch are handed on first, so the consumer hears of lines in order.
    this.consumer.comment?.(line);
  }

  /**
   * Read the line bytes[p, q) (q before its LF and any CR) straight from the bytes, if it is plain
   * and the header is known. False when it must go through the CSV reader.
   */
  plain(bytes: Uint8Array, p: number, q: number): boolean {
    const header = this.header;
    if (header === undefined || q - p > LONGEST) return false;
    if (p === q) return true; // a blank line
    if (bytes[p] === HASH) {
      this.comment(this.line);
      return true;
    }
    const width = header.length,
      starts = this.starts;
    let f = 0,
      high = false;
    starts[0] = p;
    for (let i = p; i < q; i++) {
      const c = bytes[i]!;
      if (c === COMMA) {
        if (++f === width) return false;
        starts[f] = i + 1;
      } else if (c === QUOTE || c === CR) return false;
      else if (c >= 0x80) high = true;
    }
    if (f !== width - 1) return false;
    starts[width] = q + 1;
    // Fields with a space at either end are quoted when written; a BOM inside one, too; and text
    // that would start a formula gets a ' (neutraliseFormula): those go the CSV reader's way.
    for (let j = 0; j < width; j++) {
      const s = starts[j]!,
        e = starts[j + 1]! - 1;
      if (e === s) continue;
      const c = bytes[s]!;
      if (c === SPACE || bytes[e - 1] === SPACE || FORMULA[c] === 1) return false;
      if ((c === PLUS || c === MINUS) && !decimalBytes(bytes, s, e)) return false;
    }
    if (high && hasBom(bytes, p, q)) return false;
    const { id, a, b } = this.cols;
    const is = starts[id]!,
      ie = starts[id + 1]! - 1;
    if (ie === is) return false;
    for (let i = is; i < ie; i++) if (bytes[i]! < SPACE || bytes[i]! > 0x7e) return false;
    const line = this.line;
    this.countRow(line);
    const va = this.number(bytes, starts[a]!, starts[a + 1]! - 1, a, line),
      vb = this.number(bytes, starts[b]!, starts[b + 1]! - 1, b, line);
    if (this.store) this.store.add(fingerprintBytes(bytes, is, ie));
    else if (this.options.ids.kind === "repeats")
      this.repeat(fingerprintBytes(bytes, is, ie), decoder.decode(bytes.subarray(is, ie)), line);
    this.batch.addPlain(line, va, vb, p, q, is, ie);
    if (this.batch.full) this.flush();
    return true;
  }

  number(bytes: Uint8Array, s: number, e: number, column: number, line: number): number {
    const v = plainNumber(bytes, s, e);
    return v === v ? v : parseNumber(decoder.decode(bytes.subarray(s, e)), this.header![column]!, this.file, line);
  }

  /** Every line of a chunk (which ends at a line break unless it is the last). */
  chunk(bytes: Uint8Array, last: boolean): void {
    this.batch.chunk = bytes;
    const n = bytes.length;
    for (let p = 0; p < n;) {
      let q = bytes.indexOf(LF, p);
      if (q === -1) q = n;
      const next = Math.min(q + 1, n);
      if (!this.csv.pending && this.plain(bytes, p, q < n && q > p && bytes[q - 1] === CR ? q - 1 : q)) {
        if (q < n) this.line++;
      } else {
        // Through the CSV reader, counting its line breaks (LF, CRLF, a lone CR) as it does.
        this.general(bytes, p, next, last && next === n);
        this.line += breaksIn(bytes, p, next);
      }
      p = next;
    }
    if (last && this.csv.pending) for (const r of this.csv.push("", this.line, true)) this.readRow(r);
    this.tellComments();
    this.flush();
  }
}

/** Line breaks in bytes[p, e) as the CSV reader counts them: LF, CRLF (once), a lone CR. */
function breaksIn(bytes: Uint8Array, p: number, e: number): number {
  let n = 0;
  for (let i = bytes.indexOf(LF, p); i !== -1 && i < e; i = bytes.indexOf(LF, i + 1)) n++;
  for (let i = bytes.indexOf(CR, p); i !== -1 && i < e; i = bytes.indexOf(CR, i + 1)) if (bytes[i + 1] !== LF) n++;
  return n;
}

function hasBom(bytes: Uint8Array, p: number, q: number): boolean {
  for (let i = bytes.indexOf(0xef, p); i !== -1 && i + 2 < q; i = bytes.indexOf(0xef, i + 1))
    if (bytes[i + 1] === 0xbb && bytes[i + 2] === 0xbf) return true;
  return false;
}
