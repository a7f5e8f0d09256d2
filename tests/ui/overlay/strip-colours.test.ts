import { describe, expect, it } from "vitest";
import { hiddenAmong, STRIP_PALETTE, stripColour, stripsDrawn } from "../../../src/ui/overlay/strip-colours";

/** sRGB hex to linear RGB. */
const linear = (hex: string) =>
  [1, 3, 5].map((i) => {
    const c = parseInt(hex.slice(i, i + 2), 16) / 255;
    return c <= 0.04045 ? c / 12.92 : ((c + 0.055) / 1.055) ** 2.4;
  }) as [number, number, number];

/**
 * Machado, Oliveira & Fernandes (2009), severity 1.0: linear RGB as a protanope, deuteranope or
 * tritanope sees it.
 */
const CVD = {
  protan: [
    [0.152286, 1.052583, -0.204868],
    [0.114503, 0.786281, 0.099216],
    [-0.003882, -0.048116, 1.051998],
  ],
  deutan: [
    [0.367322, 0.860646, -0.227968],
    [0.280085, 0.672501, 0.047413],
    [-0.01182, 0.04294, 0.968881],
  ],
  tritan: [
    [1.255528, -0.076749, -0.178779],
    [-0.078411, 0.930809, 0.147602],
    [0.004733, 0.691367, 0.3039],
  ],
} as const;

/** CIE L*a*b* of linear RGB (D65). */
function lab([r, g, b]: readonly number[]): [number, number, number] {
  const X = (0.4124 * r! + 0.3576 * g! + 0.1805 * b!) / 0.95047,
    Y = 0.2126 * r! + 0.7152 * g! + 0.0722 * b!,
    Z = (0.0193 * r! + 0.1192 * g! + 0.9505 * b!) / 1.08883;
  const f = (v: number) => (v > 216 / 24389 ? Math.cbrt(v) : (24389 / 27 / 116) * v + 16 / 116);
  return [116 * f(Y) - 16, 500 * (f(X) - f(Y)), 200 * (f(Y) - f(Z))];
}

const seen = (hex: string, m?: readonly (readonly number[])[]) => {
  const c = linear(hex).map((v) => Math.min(1, Math.max(0, v)));
  return lab(m ? m.map((row) => row[0]! * c[0]! + row[1]! * c[1]! + row[2]! * c[2]!) : c);
};

describe("the strips' colours and drawing order", () => {
  it("the palette's eight colours, then a colour of its own for each strip past the eighth", () => {
    expect(new Set(STRIP_PALETTE).size).toBe(8);
    expect(Array.from({ length: 8 }, (_, i) => stripColour(i))).toEqual(STRIP_PALETTE);
    const sixteen = Array.from({ length: 16 }, (_, i) => stripColour(i));
    for (const c of sixteen) expect(c).toMatch(/^#[0-9a-f]{6}$/);
    // Every pair of the first sixteen apart in normal vision (CIE76 delta E by this file's own
    // conversion; 2.3 is just noticeable).
    const labs = sixteen.map((c) => seen(c));
    let least = Infinity;
    for (let i = 0; i < labs.length; i++)
      for (let j = i + 1; j < labs.length; j++)
        least = Math.min(least, Math.hypot(...labs[i]!.map((v, k) => v - labs[j]![k]!)));
    // Measured 26.4, the palette's own least pair: the later colours lie farther from every other.
    // Hues a golden angle apart gave 3.1.
    expect(least).toBeGreaterThan(20);
    expect(new Set(Array.from({ length: 40 }, (_, i) => stripColour(i))).size).toBe(40);
  });

  it("the first strips' colours stay apart for protan, deutan and tritan vision (a simulation of each)", () => {
    // The first five: every pair at least 12 CIE76 delta E apart as each deficiency sees them (about
    // 2.3 is "just noticeable"; the least pair is 16 apart, in tritan vision).
    for (const m of [undefined, CVD.protan, CVD.deutan, CVD.tritan]) {
      const labs = STRIP_PALETTE.slice(0, 5).map((c) => seen(c, m));
      let least = Infinity;
      for (let i = 0; i < labs.length; i++)
        for (let j = i + 1; j < labs.length; j++)
          least = Math.min(least, Math.hypot(...labs[i]!.map((v, k) => v - labs[j]![k]!)));
      expect(least).toBeGreaterThan(12);
    }
    // The check can fail: a red and a green (d3's category10) are 7 apart to a deuteranope.
    const [red, green] = [seen("#d62728", CVD.deutan), seen("#2ca02c", CVD.deutan)];
    expect(Math.hypot(...red.map((v, k) => v - green[k]!))).toBeLessThan(12);
  });

  it("draws the other strips in order, then the current one on top; hidden strips are left out", () => {
    const ids = ["A", "B", "C"];
    expect(stripsDrawn(ids, 1, new Set()).map((s) => [s.id, s.index, s.current])).toEqual([
      ["A", 0, false],
      ["C", 2, false],
      ["B", 1, true],
    ]);
    expect(stripsDrawn(ids, 1, new Set()).map((s) => s.colour)).toEqual([
      STRIP_PALETTE[0],
      STRIP_PALETTE[2],
      STRIP_PALETTE[1],
    ]);
    // A colour is the strip's by its place, hidden neighbours or not.
    expect(stripsDrawn(ids, 0, new Set(["B"])).map((s) => [s.id, s.colour])).toEqual([
      ["C", STRIP_PALETTE[2]],
      ["A", STRIP_PALETTE[0]],
    ]);
    expect(stripsDrawn(ids, 0, new Set(["A"])).map((s) => s.id)).toEqual(["B", "C"]);
    expect(stripsDrawn(["S1"], 0, new Set())).toEqual([
      { id: "S1", index: 0, colour: STRIP_PALETTE[0], current: true },
    ]);
  });

  it("the hidden strips kept are those the project still has", () => {
    expect(hiddenAmong(["A", "C"], new Set(["B", "C"]))).toEqual(["C"]);
    expect(hiddenAmong([], new Set(["B"]))).toEqual([]);
  });
});
