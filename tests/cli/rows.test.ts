import fc from "fast-check";
import { describe, expect, it } from "vitest";
import { memorySource } from "../../src/cli/files";
import { plainNumber } from "../../src/cli/row-scanner";
import { scanRows, type RowConsumer } from "../../src/cli/rows";
import { InputError, checkFieldCount, columnIndex, csvLine, parseCsv, parseNumber, type CsvTable } from "../../src/io";

/**
 * The streamed reader against parseCsv, the whole-text reader the app uses (itself papaparse):
 * the same rows on the same lines, the same numbers, the same text written out (as formatCsv
 * would quote it), the same error on the same line, wherever the chunks end.
 */

interface Read {
  header: readonly string[];
  comments: number[];
  rows: { line: number; fields: readonly string[]; text: string; id: string; a: number; b: number }[];
}

function streamed(text: string, chunkBytes: number): Read {
  const out: Read = { header: [], comments: [], rows: [] };
  const consumer: RowConsumer = {
    header: (header, line) => {
      out.header = header;
      const [id, a, b] = columnIndex({ file: "p.csv", header, headerLine: line, rows: [], commentLines: [] }, [
        "id",
        "S",
        "t",
      ]);
      return { id: id!, a: a!, b: b! };
    },
    comment: (line) => out.comments.push(line),
    batch: (r) => {
      for (let i = 0; i < r.n; i++)
        out.rows.push({
          line: r.line[i]!,
          fields: r.fields(i),
          text: new TextDecoder().decode(r.text(i)),
          id: r.id(i),
          a: r.a[i]!,
          b: r.b[i]!,
        });
    },
  };
  scanRows(memorySource("p.csv", new TextEncoder().encode(text)), consumer, { ids: { kind: "none" }, chunkBytes });
  return out;
}

/**
 * parseCsv, then what the points reader asks of each row (its field count first), in line order.
 * (With two bad rows, parseCsv names a broken quote before a short row; the streamed reader names
 * the first bad line: the files here have at most one.)
 */
function whole(text: string): Read {
  const t: CsvTable = parseCsv(text, "p.csv");
  const [id, a, b] = columnIndex(t, ["id", "S", "t"]) as [number, number, number];
  return {
    header: t.header,
    comments: [...t.commentLines],
    rows: t.rows.map((r) => {
      checkFieldCount(r, t.header.length, "p.csv");
      const name = r.fields[id]!.trim();
      if (name === "") throw new InputError("p.csv", r.line, "empty id");
      return {
        line: r.line,
        fields: r.fields,
        text: csvLine(r.fields),
        id: name,
        a: parseNumber(r.fields[a]!, t.header[a]!, "p.csv", r.line),
        b: parseNumber(r.fields[b]!, t.header[b]!, "p.csv", r.line),
      };
    }),
  };
}

const outcome = (f: () => Read) => {
  try {
    return f();
  } catch (e) {
    if (e instanceof InputError) return { error: e.message };
    throw e;
  }
};

const number = fc.oneof(
  fc.double({ noNaN: true, noDefaultInfinity: true }).map(String),
  fc.integer({ min: -99999, max: 99999 }).map((n) => `${n / 100}`),
  fc.constantFrom("0", "-0", "+1.5", ".5", "5.", "007", "1e3", "123456789012345678", " 2 ", "\t3"),
);
const quoted = (s: string) => `"${s.replace(/"/g, '""')}"`;
/** Anything, quoted; unquoted, anything that leaves the row whole (a quote only inside, no line break or comma). */
const junk = fc.string({
  unit: fc.constantFrom(
    "a",
    " ",
    ",",
    '"',
    "\n",
    "\r",
    "#",
    "é",
    "\ufeff",
    "x",
    "\t",
    "=",
    "@",
    "+",
    "-",
    "1",
    "\uff1d",
  ),
});
const plainJunk = junk.map((s) => s.replace(/[\n\r,]/g, "").replace(/^"+/, ""));
const field = (f: fc.Arbitrary<string>) =>
  fc.oneof({ weight: 4, arbitrary: f }, { weight: 1, arbitrary: f.map(quoted) });
const row = fc
  .tuple(
    field(fc.stringMatching(/^[A-Za-z0-9_][A-Za-z0-9_ -]{0,7}$/)),
    field(number),
    field(number),
    fc.oneof(plainJunk, junk.map(quoted), fc.constant("")),
  )
  .map((f) => f.join(","));
const lineEnd = fc.constantFrom("\n", "\n", "\n", "\r\n", "\r");
const extra = fc.constantFrom("", "\n", '# a comment, with "quotes"\n', "   \n", "#12,1,2,x\n", '"#13",1,2,x\n');
const broken = fc.constantFrom("", "", "", 'Z,1,2,"unclosed\n', "Z,1,2\n", "Z,1,2,3,4\n", "Z,x,2,\n", ",1,2,\n");

const file = fc
  .tuple(
    fc.constantFrom("id,S,t,note", "\ufeffid,S,t,note", " id , s ,T,note", "id,S,t,note"),
    fc.array(fc.tuple(row, lineEnd, extra), { maxLength: 25 }),
    fc.nat(25),
    broken,
  )
  .map(([head, rows, at, bad]) => {
    const body = rows.map(([r, end, x]) => r + end + x);
    // An unclosed quote swallows what follows, which may hold a second error: it goes last.
    body.splice(bad.includes('"') ? body.length : Math.min(at, body.length), 0, bad);
    return `${head}\n${body.join("")}`;
  });

describe("the streamed points reader", () => {
  it("reads as parseCsv does, whatever the chunk size", () => {
    fc.assert(
      fc.property(file, fc.integer({ min: 1, max: 64 }), (text, chunk) => {
        expect(outcome(() => streamed(text, chunk))).toEqual(outcome(() => whole(text)));
      }),
      { numRuns: Number(process.env.RUNS ?? 400) },
    );
  });

  it("reads plain numbers exactly as Number() does", () => {
    fc.assert(
      fc.property(
        fc.oneof(
          fc.double({ noNaN: true, noDefaultInfinity: true }).map(String),
          fc.stringMatching(/^[+-]?\d{0,17}\.?\d{0,17}$/),
        ),
        (s) => {
          const v = plainNumber(new TextEncoder().encode(s), 0, s.length);
          if (v === v) expect(Object.is(v, Number(s))).toBe(true);
          else expect(s.replace(/\D/g, "").length === 0 || s.replace(/\D/g, "").length > 15 || /e/i.test(s)).toBe(true);
        },
      ),
      { numRuns: 5000 },
    );
  });
});
