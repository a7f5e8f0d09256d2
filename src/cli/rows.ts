/**
 * The points file read a chunk at a time, with memory bounded by the chunk: the chunks cut at line
 * breaks, the first checked for its encoding and its BOM dropped, each checked as UTF-8, then read
 * line by line (row-scanner.ts: each line that is plain straight from the bytes, any other through
 * the CSV reader that parseCsv uses, so both read a file alike; tests/cli/rows.test.ts compares them).
 */
import { isUtf8 } from "node:buffer";
import { InputError, MAX_CSV_LINE, encodingProblem, invalidUtf8At, notUtf8Error, utf8BomLength } from "../io";
import type { RowBatch } from "./batch";
import type { ByteSource } from "./files";
import type { IdFingerprints, RepeatFinder } from "./ids";
import { Scanner, Stop } from "./row-scanner";

/** Bytes read at a time: about 35,000 rows of id,S,t. */
const CHUNK_BYTES = 1 << 20;
/** A window with no line break in it this long holds a line of more than MAX_CSV_LINE characters (UTF-8: at most 3 bytes each). */
const MAX_WINDOW = 4 << 20;

const LF = 0x0a,
  CR = 0x0d;

/** Which columns hold the id and the two numbers. */
export interface Columns {
  readonly id: number;
  readonly a: number;
  readonly b: number;
}

/** What the scanner hands its rows to. */
export interface RowConsumer {
  /** The header and its line: say which columns to read, or throw an InputError. */
  header(header: readonly string[], line: number): Columns;
  /** A batch of rows, in file order. */
  batch(rows: RowBatch): void;
  /** A line after the header skipped as a `#` comment (a row whose id starts with # unquoted is one). */
  comment?(line: number): void;
}

/** What a reading does with ids: keep fingerprints (the checking pass), find the first repeat (after it), or nothing. */
export type IdCheck =
  { kind: "fingerprints"; store: IdFingerprints } | { kind: "repeats"; finder: RepeatFinder } | { kind: "none" };

export interface ScanOptions {
  readonly ids: IdCheck;
  /** Stop before this line (the repeat search stops at the first pass's error). */
  readonly stopBefore?: number;
  /** Bytes read at a time (tests make it small, to put chunk ends everywhere). */
  readonly chunkBytes?: number;
  /** Rows taken at most (MAX_POINTS_ROWS; tests make it small). */
  readonly maxRows?: number;
}

/** Where the last chunk of `bytes[0, end)` may end: after its last LF, else after a CR that is not the final byte; 0 if neither. */
function lastBreak(bytes: Uint8Array, end: number): number {
  // (A negative start would count from the array's end, past `end`.)
  const lf = end >= 1 ? bytes.lastIndexOf(LF, end - 1) : -1;
  if (lf !== -1) return lf + 1;
  const cr = end >= 2 ? bytes.lastIndexOf(CR, end - 2) : -1;
  return cr === -1 ? 0 : cr + 1;
}

/** Refuse bytes that are not UTF-8, naming the line of the first bad byte. */
function checkUtf8(bytes: Uint8Array, file: string, line: number): void {
  if (!isUtf8(bytes)) throw notUtf8Error(bytes, Math.max(0, invalidUtf8At(bytes)), file, line);
}

/**
 * Read the points file through `consumer`, a batch at a time. Throws InputError at the first bad
 * row (its line, what is wrong); the file is refused whole as parseCsv would, but never held whole.
 */
export function scanRows(source: ByteSource, consumer: RowConsumer, options: ScanOptions): { rows: number } {
  const s = new Scanner(source, consumer, options);
  const CHUNK = options.chunkBytes ?? CHUNK_BYTES;
  let buf = new Uint8Array(2 * CHUNK),
    have = 0,
    position = 0,
    start = true;
  try {
    for (;;) {
      if (buf.length - have < CHUNK) {
        const grown = new Uint8Array(buf.length + CHUNK);
        grown.set(buf.subarray(0, have));
        buf = grown;
      }
      const n = source.read(buf.subarray(have, have + CHUNK), position);
      position += n;
      const end = have + n,
        last = n === 0;
      if (position === n) {
        // The first read: a file that is plainly not UTF-8 text is named before anything else.
        const problem = encodingProblem(buf.subarray(0, end), s.file);
        if (problem) throw problem;
      }
      const cut = last ? end : lastBreak(buf, end);
      if (cut === 0 && !last) {
        if (end >= MAX_WINDOW)
          throw new InputError(s.file, s.line, `line is longer than ${MAX_CSV_LINE} characters (is this a CSV file?)`);
        have = end;
        continue;
      }
      let from = 0;
      if (start) {
        from = utf8BomLength(buf.subarray(0, end));
        start = false;
      }
      const bytes = buf.subarray(from, cut);
      checkUtf8(bytes, s.file, s.line);
      s.chunk(bytes, last);
      if (last) break;
      buf.copyWithin(0, cut, end);
      have = end - cut;
    }
  } catch (e) {
    if (e instanceof Stop) return { rows: s.rows };
    // The rows before a bad one are mapped and checked first: one of them may be bad too, and earlier.
    if (e instanceof InputError) s.flush();
    throw e;
  }
  if (s.header === undefined) throw new InputError(s.file, 1, "no header row (the file is empty)");
  return { rows: s.rows };
}
