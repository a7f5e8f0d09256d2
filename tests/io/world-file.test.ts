import { describe, expect, it } from "vitest";
import { InputError, formatWorldFile, isWorldFileName, parseWorldFile, parseWorldNumbers } from "../../src/io";

const where = (f: () => unknown) => {
  try {
    f();
  } catch (e) {
    if (e instanceof InputError) return `${e.line}: ${e.what}`;
    throw e;
  }
  throw new Error("expected an InputError");
};

describe("parseWorldFile", () => {
  it("reads the Chukchi sample's placement, with CRLF and trailing blank lines", () => {
    expect(parseWorldFile("0.1\r\n0\r\n0\r\n-0.1\r\n-15.95\r\n114.95\r\n\r\n", "map.pgw")).toEqual([
      0.1, 0, 0, -0.1, -15.95, 114.95,
    ]);
  });
  it("reads exponents, signs and rotation terms", () => {
    expect(parseWorldFile(" 2.5E-1\n+0.01\n-.02\n-0.25\n1e3\n-4\n", "a.tfw")).toEqual([
      0.25, 0.01, -0.02, -0.25, 1000, -4,
    ]);
  });
  it("round-trips through formatWorldFile", () => {
    const w = [0.1, 1e-17, -3.3333333333333335, -0.1, 123456.789, -0.5] as const;
    expect(parseWorldFile(formatWorldFile(w), "x.wld")).toEqual(w);
  });
  it("names the line of a word that is not a number", () => {
    expect(where(() => parseWorldFile("0.1\n0\nzero\n-0.1\n0\n0\n", "m.tfw"))).toBe(
      "3: 'zero' is not a number; expected B (X per row)",
    );
  });
  it("refuses a decimal comma rather than reading 0,1 as something else", () => {
    expect(where(() => parseWorldFile("0,1\n0\n0\n-0.1\n0\n0\n", "m.tfw"))).toMatch(/^1: '0,1' is not a number/);
  });
  it("says where a short file ends", () => {
    expect(where(() => parseWorldFile("0.1\n0\n0\n-0.1\n", "m.tfw"))).toBe(
      "5: the file ends after 4 numbers; a world file has six (A, D, B, E, C, F)",
    );
    expect(where(() => parseWorldFile("", "m.tfw"))).toMatch(/^1: the file ends after 0 numbers/);
  });
  it("refuses a blank line in the middle and a seventh line", () => {
    expect(where(() => parseWorldFile("0.1\n\n0\n-0.1\n0\n0\n", "m.tfw"))).toBe(
      "2: is empty; expected D (Y per column)",
    );
    expect(where(() => parseWorldFile("0.1\n0\n0\n-0.1\n0\n0\n7\n", "m.tfw"))).toMatch(
      /^7: a world file has six lines/,
    );
  });
  it("refuses a placement on a line (determinant 0)", () => {
    expect(where(() => parseWorldFile("1\n2\n0.5\n1\n0\n0\n", "m.tfw"))).toBe(
      "1: places the image on a line: A*E - B*D is 0",
    );
  });
  it("checks typed numbers the same way, naming what they are", () => {
    expect(parseWorldNumbers(["1", "0", "0", "-1", "0.5", "-0.5"], "the typed world file")).toEqual([
      1, 0, 0, -1, 0.5, -0.5,
    ]);
    expect(() => parseWorldNumbers(["1", "0", "0", "x", "0", "0"], "the typed world file")).toThrow(
      "the typed world file:4: 'x' is not a number",
    );
  });
  it("knows world file names", () => {
    expect(["a.TFW", "b.jgw", "c.pgw", "d.wld", "e.tifw"].every(isWorldFileName)).toBe(true);
    expect(isWorldFileName("map.png")).toBe(false);
  });
});
