import { describe, expect, it } from "vitest";
import { planarFrame } from "../../src/crs";
import { fitModel } from "../../src/geometry";
import {
  formatCsv,
  guessMapping,
  neutraliseFormula,
  parseCsv,
  projectTargets,
  readMapped,
  restoreFormula,
  writeTargetsCsv,
} from "../../src/io";
import { IDENTITY_LINE, stripFrame } from "../../src/strip";
import { table1Controls } from "../fixtures/ling1978";

/**
 * CSV formula injection (OWASP, "CSV Injection", owasp.org/www-community/attacks/CSV_Injection):
 * no text cell may start with = + - @, tab, CR, LF or their full-width forms; the remedy is a
 * leading single quote, with RFC 4180 quoting for separators and quotes.
 */
const HOSTILE = [
  '=HYPERLINK("http://x.example/?"&A1,"click")',
  "+cmd|' /C calc'!A0",
  "-2+3+cmd|' /C calc'!A0",
  "@SUM(1+1)*cmd|' /C calc'!A0",
  "\t=1+1",
  "\r=1+1",
  "\n=1+1",
  "＝1+1",
];

describe("neutraliseFormula", () => {
  it("puts a ' before each of OWASP's formula starts, and leaves other text alone", () => {
    for (const h of HOSTILE) expect(neutraliseFormula(h), JSON.stringify(h)).toBe(`'${h}`);
    for (const ok of ["floe 1", "a=b", "'x", "'", " =1+1", "", "F-12", "#3"]) expect(neutraliseFormula(ok)).toBe(ok);
    // Text that starts as a neutralised field does gets one more ', so that it reads back as it was.
    expect(neutraliseFormula("'=already")).toBe("''=already");
  });

  it("restoreFormula takes off the ' it put before a formula start, and nothing else", () => {
    for (const h of [...HOSTILE, "'=already", "'-x"]) expect(restoreFormula(neutraliseFormula(h))).toBe(h);
    for (const keep of ["'x", "'", "it's", "-1.5", "=raw"]) expect(restoreFormula(keep)).toBe(keep);
  });

  it("leaves numbers as numbers: a leading - or + in a numeric column is a sign", () => {
    for (const n of ["-1.5", "+2", "-0", "-1e-7", "-.5", "-12345678.000001"]) expect(neutraliseFormula(n)).toBe(n);
    // Not numbers, though they start like one.
    expect(neutraliseFormula("-1.5+A1")).toBe("'-1.5+A1");
    expect(neutraliseFormula("-Infinity")).toBe("'-Infinity");
  });
});

describe("every CSV writer neutralises text, keeps numbers", () => {
  it("formatCsv (the command line's writer): header and cells", () => {
    const text = formatCsv(["id", "@note"], [[HOSTILE[0]!, "-3.25"]]);
    const t = parseCsv(text, "f");
    expect(t.header).toEqual(["id", "'@note"]);
    expect(t.rows[0]!.fields).toEqual([`'${HOSTILE[0]}`, "-3.25"]);
  });

  it("writeTargetsCsv: ids, labels, floe ids, the strip's name and times; negative coordinates stay numbers", () => {
    const fit = fitModel("ling1978", table1Controls);
    const targets = HOSTILE.slice(0, 4).map((h, i) => ({
      id: `${h}#${i}`,
      label: h,
      floe: HOSTILE[(i + 2) % 4]!,
      time: HOSTILE[(i + 1) % 4]!,
      strip: [10 + i, 5] as const,
    }));
    const records = projectTargets(targets, stripFrame(IDENTITY_LINE), fit, planarFrame(1), false);
    const t = parseCsv(writeTargetsCsv(records, { model: "ling1978", geographic: false, strip: "-strip.tif" }), "f");
    const col = (name: string) => t.header.indexOf(name);
    t.rows.forEach((r, i) => {
      expect(r.fields[col("id")]).toBe(`'${targets[i]!.id}`);
      expect(r.fields[col("label")]).toBe(`'${targets[i]!.label}`);
      expect(r.fields[col("time")]).toBe(`'${targets[i]!.time}`);
      expect(r.fields[col("floe")]).toBe(`'${targets[i]!.floe}`);
      expect(r.fields[col("strip")]).toBe("'-strip.tif");
      // row 5 is t = -5 on the identity line: a negative number, written as one.
      expect(r.fields[col("t")]).toBe("-5");
      expect(Number(r.fields[col("X")])).toBe(records[i]!.X);
    });
  });

  it("a targets CSV the app wrote reads back with its ids, labels, floe ids and times as they were", () => {
    const fit = fitModel("ling1978", table1Controls);
    const texts = ["=F1", "+F2", "-F3", "@F4", "'=F5", "F6", "-7.5"];
    const targets = texts.map((h, i) => ({ id: h, label: `${h} ice`, floe: h, time: h, strip: [10 + i, 5] as const }));
    const records = projectTargets(targets, stripFrame(IDENTITY_LINE), fit, planarFrame(1), false);
    const table = parseCsv(writeTargetsCsv(records, { model: "ling1978", geographic: false }), "targets.csv");
    const need = ["id", "col", "row"] as const;
    const rows = readMapped(table, guessMapping(table.header, [...need]).mapping, [...need]);
    expect(rows.map((r) => [r.id, r.label, r.floe, r.time])).toEqual(
      targets.map((q) => [q.id, q.label, q.floe, q.time]),
    );
  });
});
