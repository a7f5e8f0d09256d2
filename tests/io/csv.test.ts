import fc from "fast-check";
import { describe, expect, it } from "vitest";
import { InputError, formatCsv, guessMapping, parseCsv, readControls, readMapped, readPairs } from "../../src/io";

describe("parseCsv", () => {
  it("reads BOM, CRLF, quotes with embedded newlines, comments and blank lines, with true line numbers", () => {
    const t = parseCsv('\ufeffid,S\r\n# a comment\r\n\r\n"a\nb",1\r\nc,2', "f.csv");
    expect(t.header).toEqual(["id", "S"]);
    expect(t.rows).toEqual([
      { line: 4, fields: ["a\nb", "1"] },
      { line: 6, fields: ["c", "2"] },
    ]);
  });
  it("counts the lines after the header read as # comments, not those before it or inside a quoted field", () => {
    const t = parseCsv('# top\nid,S\n#1,2\na,"x\n#not a comment"\n\n#3,4\n"#5",6\n', "f.csv");
    expect(t.rows.map((r) => r.fields[0])).toEqual(["a", "#5"]);
    expect(t.commentLines).toEqual([3, 7]);
    expect(parseCsv("id,S\na,1\n", "f.csv").commentLines).toEqual([]);
  });
  it("names the file and line of a short row, as the row is read", () => {
    const t = parseCsv("id,S,t,X,Y\na,1,2,3,4\nb\n", "f.csv");
    expect(t.rows.map((r) => r.line)).toEqual([2, 3]);
    const short = new InputError("f.csv", 3, "expected 5 fields as in the header, got 1");
    expect(() => readControls(t)).toThrow(short);
    expect(() => readPairs(t, "S", "t")).toThrow(short);
    expect(() => readMapped(t, guessMapping(t.header).mapping, ["id", "S", "t"])).toThrow(short);
  });
  it("of two bad rows names the first in the file: a bad number on line 3 before a short row on line 4", () => {
    const text = "id,S,t,X,Y\nA,0,0,0,0\nB,ten,0,1,1\nC,2,0,2\nD,3,0,3,3\n";
    const t = parseCsv(text, "f.csv");
    const number = new InputError("f.csv", 3, "column S: 'ten' is not a number");
    expect(() => readControls(t)).toThrow(number);
    expect(() => readPairs(t, "S", "t")).toThrow(number);
    // The app's import: the columns through a mapping.
    expect(() => readMapped(t, guessMapping(t.header).mapping, ["id", "S", "t", "X", "Y"])).toThrow(number);
    // The other way round: the short row first is the one named.
    const swapped = parseCsv("id,S,t,X,Y\nA,0,0,0,0\nB,1,0,1\nC,ten,0,2,2\n", "f.csv");
    const short = new InputError("f.csv", 3, "expected 5 fields as in the header, got 4");
    expect(() => readControls(swapped)).toThrow(short);
    expect(() => readMapped(swapped, guessMapping(swapped.header).mapping, ["id", "S", "t"])).toThrow(short);
    // An empty id after a bad number: the number's line, the first.
    expect(() => readControls(parseCsv("id,S,t,X,Y\nA,x,0,0,0\n,1,0,1,1\n", "f.csv"))).toThrow(
      new InputError("f.csv", 2, "column S: 'x' is not a number"),
    );
  });
  it("recognises tab- and semicolon-separated files and says so", () => {
    expect(() => parseCsv("id\tS\n", "f.csv")).toThrow(/tab-separated/);
    expect(() => parseCsv("id;S;t\n", "f.csv")).toThrow(/';'-separated/);
  });
  it("writes what it reads, quoting only where needed", () => {
    const rows = [
      ["a, b", 'say "hi"', "x\ny"],
      ["1", "2", "3"],
    ];
    const text = formatCsv(["p", "q", "r"], rows);
    expect(text.split("\n")[0]).toBe("p,q,r");
    expect(parseCsv(text, "f").rows.map((r) => r.fields)).toEqual(rows);
    // A header alone ends with one line end, as every other table does.
    expect(formatCsv(["id", "S", "t"], [])).toBe("id,S,t\n");
  });
  it("never throws anything but InputError on arbitrary text", () => {
    fc.assert(
      fc.property(
        fc.string({
          unit: fc.constantFrom("a", "1", ",", '"', "\n", "\r", "#", " ", ";", "\ufeff", "é", "-", ".", "e"),
          maxLength: 80,
        }),
        (text) => {
          try {
            const t = parseCsv(text, "f.csv");
            try {
              readControls(t);
            } catch (e) {
              expect(e).toBeInstanceOf(InputError);
            }
          } catch (e) {
            expect(e).toBeInstanceOf(InputError);
            expect((e as InputError).line).toBeGreaterThanOrEqual(1);
          }
        },
      ),
      { numRuns: 2000 },
    );
  });
});

describe("readControls / readPairs", () => {
  it("reads numbers strictly", () => {
    const good = parseCsv("id,S,t,X,Y\nA,1e3,-.5,+2.,0\n", "c.csv");
    expect(readControls(good).controls[0]).toEqual({ id: "A", S: 1000, t: -0.5, X: 2, Y: 0, enabled: true });
    for (const bad of ["0x10", "Infinity", "1,5", "", "1 2", "NaN"]) {
      const t = parseCsv(`id,S,t\nA,"${bad}",0\n`, "p.csv");
      expect(() => readPairs(t, "S", "t")).toThrow(/p\.csv:2: column S/);
    }
  });
  it("rejects an enabled value it does not know", () => {
    const t = parseCsv("id,S,t,X,Y,enabled\nA,0,0,0,0,maybe\n", "c.csv");
    expect(() => readControls(t)).toThrow("c.csv:2: column enabled: 'maybe' is not one of 1, 0, true, false");
  });
  it("rejects a column named twice and an empty id", () => {
    expect(() => readPairs(parseCsv("id,S,s,t\nA,1,2,3\n", "p.csv"), "S", "t")).toThrow(/column 'S' appears twice/);
    expect(() => readPairs(parseCsv("id,S,t\n ,1,2\n", "p.csv"), "S", "t")).toThrow("p.csv:2: empty id");
  });
});
