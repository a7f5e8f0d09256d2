// The tracks' CSV field encoder: OWASP's formula starts neutralised as in io's writers, RFC 4180 quoting.
import { describe, expect, it } from "vitest";
import * as io from "../../src/io";
import { csvNumber as ioNumber } from "../../src/io/csv";
import { csvField, csvNumber } from "../../src/tracks/csv-text";

// OWASP, "CSV Injection" (owasp.org/www-community/attacks/CSV_Injection): = + - @, tab, CR, LF and full-width forms.
const HOSTILE = [
  "=1+1",
  "+cmd|' /C calc'!A0",
  "-2+3+cmd|' /C calc'!A0",
  "@SUM(1+1)",
  "\t=1",
  "\r=1",
  "\n=1",
  "＝1",
  "＋1",
  "－1",
  "＠1",
];
const PLAIN = ["floe 1", "a=b", "'x", "F-12", "#3", "", "-1.5", "+2", "-0", "-1e-7", "-.5"];

describe("csvField", () => {
  it("puts a ' before a formula start, keeps plain text and decimal numbers", () => {
    for (const h of HOSTILE.slice(0, 4)) expect(csvField(h)).toBe(`'${h}`);
    for (const h of HOSTILE.slice(7)) expect(csvField(h)).toBe(`'${h}`);
    // A line break needs quotes as well.
    for (const h of HOSTILE.slice(4, 7)) expect(csvField(h)).toBe(h === "\t=1" ? "'\t=1" : `"'${h}"`);
    for (const p of PLAIN) expect(csvField(p)).toBe(p);
    expect(csvField("-1.5+A1")).toBe("'-1.5+A1");
    expect(csvField("-Infinity")).toBe("'-Infinity");
    // Text that starts as a guarded field does gets one more ', so a reader taking one off gets it back.
    expect(csvField("'=already")).toBe("''=already");
  });

  it("quotes separators, quotes, line breaks and edge spaces (RFC 4180)", () => {
    expect(csvField('a,"b"')).toBe('"a,""b"""');
    expect(csvField(" a")).toBe('" a"');
    expect(csvField("a\nb")).toBe('"a\nb"');
    expect(csvField('=HYPERLINK("x")')).toBe('"\'=HYPERLINK(""x"")"');
  });

  it("writes every case as io's formatCsv does (tracks may not import io, so the rule is kept twice)", () => {
    const more = [
      "'=already",
      "''+x",
      "-1.5+A1",
      "-Infinity",
      'a,"b"',
      " a",
      "a ",
      "a\nb",
      "\ufeffx",
      '=HYPERLINK("x")',
      "-1.5 ",
      "\t",
    ];
    for (const s of [...HOSTILE, ...PLAIN, ...more]) {
      // Two columns: a one-column row holding "" is a blank line, which Papa leaves out.
      expect(io.formatCsv(["h", "i"], [[s, "x"]]), JSON.stringify(s)).toBe(`h,i\n${csvField(s)},x\n`);
    }
  });
});

describe("csvNumber", () => {
  it("writes numbers as io's writers do: full precision, and an empty field for one missing or not finite", () => {
    const values = [1.5, 0.1 + 0.2, -0, 1e-7, -2e21, NaN, Infinity, -Infinity, undefined];
    expect(values.map(csvNumber)).toEqual(values.map(ioNumber));
    expect([NaN, Infinity, undefined].map(csvNumber)).toEqual(["", "", ""]);
    expect(csvNumber(0.1 + 0.2)).toBe("0.30000000000000004");
  });
});
