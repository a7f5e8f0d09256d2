import { describe, expect, it } from "vitest";
import {
  addStrip,
  deleteStrip,
  moveStrip,
  readProject,
  stripIdOf,
  stripsOf,
  writeProject,
  type Project,
} from "../../../src/state";
import { chukchi } from "../../fixtures/sample-projects";
import {
  hiddenAmong,
  STRIP_COLOURS,
  STRIP_EXTRA,
  STRIP_PALETTE,
  stripColours,
  stripsDrawn,
} from "../../../src/ui/overlay/strip-colours";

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
  it("the palette's eight colours, then 24 more each its own, then the first again", () => {
    expect(new Set(STRIP_PALETTE).size).toBe(8);
    // Strips S1, S2, ... as new strips are named: the colours in order, 32 of them, then the first again.
    const all = stripColours(Array.from({ length: 33 }, (_, i) => `S${i + 1}`));
    expect(all.slice(0, 32)).toEqual(STRIP_COLOURS);
    expect(all.slice(0, 8)).toEqual(STRIP_PALETTE);
    expect(new Set(all).size).toBe(32);
    expect(all[32]).toBe(STRIP_PALETTE[0]);
    // Every pair of the first sixteen apart in normal vision (CIE76 delta E; 2.3 is just noticeable).
    // Measured 26.4, the palette's own least pair: the later colours lie farther from every other.
    // Hues a golden angle apart gave 3.1.
    const labs = all.slice(0, 16).map((c) => seen(c));
    let least = Infinity;
    for (let i = 0; i < labs.length; i++)
      for (let j = i + 1; j < labs.length; j++)
        least = Math.min(least, Math.hypot(...labs[i]!.map((v, k) => v - labs[j]![k]!)));
    expect(least).toBeGreaterThan(20);
  });

  it("the 24 past the palette are the rule's: each the candidate farthest from every colour before it", () => {
    const hex = (h: number, s: number, l: number) => {
      const a = s * Math.min(l, 1 - l);
      const channel = (n: number) => {
        const k = (n + h * 12) % 12;
        return Math.round(255 * (l - a * Math.max(-1, Math.min(k - 3, 9 - k, 1))))
          .toString(16)
          .padStart(2, "0");
      };
      return `#${channel(0)}${channel(8)}${channel(4)}`;
    };
    const candidates = [0.35, 0.5, 0.65].flatMap((l) => Array.from({ length: 36 }, (_, k) => hex(k / 36, 0.7, l)));
    const taken = [...STRIP_PALETTE];
    while (taken.length < 32) {
      const labs = taken.map((c) => seen(c));
      let best = "",
        far = -1;
      for (const c of candidates) {
        const x = seen(c);
        const d = Math.min(...labs.map((t) => Math.hypot(x[0]! - t[0]!, x[1]! - t[1]!, x[2]! - t[2]!)));
        if (d > far) [best, far] = [c, d];
      }
      taken.push(best);
    }
    expect(STRIP_EXTRA).toEqual(taken.slice(8));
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
    // A colour is the strip's, hidden neighbours or not.
    expect(stripsDrawn(ids, 0, new Set(["B"])).map((s) => [s.id, s.colour])).toEqual([
      ["C", STRIP_PALETTE[2]],
      ["A", STRIP_PALETTE[0]],
    ]);
    expect(stripsDrawn(ids, 0, new Set(["A"])).map((s) => s.id)).toEqual(["B", "C"]);
    expect(stripsDrawn(["S1"], 0, new Set())).toEqual([
      { id: "S1", index: 0, colour: STRIP_PALETTE[0], current: true },
    ]);
  });

  it("a strip keeps its colour when strips are moved, deleted or added: the colour is its id's", () => {
    const colourOf = (ids: string[]) => new Map(stripsDrawn(ids, 0, new Set()).map((s) => [s.id, s.colour]));
    const made = colourOf(["S1", "S2", "S3", "S4"]);
    expect(new Set(made.values()).size).toBe(4);
    // Moved: S4 first, S1 last.
    expect(colourOf(["S4", "S2", "S3", "S1"])).toEqual(made);
    // Deleted: S2 gone, the others as they were.
    const left = colourOf(["S1", "S3", "S4"]);
    for (const [id, c] of left) expect(c, id).toBe(made.get(id));
    // Added after a deletion: S5 takes a colour none of the others has, and moves none of theirs.
    const added = colourOf(["S1", "S3", "S4", "S5"]);
    for (const [id, c] of left) expect(added.get(id), id).toBe(c);
    expect([...left.values()]).not.toContain(added.get("S5"));
    // The two-pass sample's A and B: blue and vermillion, in either order.
    expect(stripColours(["A", "B"])).toEqual([STRIP_PALETTE[0], STRIP_PALETTE[1]]);
    expect(stripColours(["B", "A"])).toEqual([STRIP_PALETTE[1], STRIP_PALETTE[0]]);
  });

  it("a project's strips have their colours again once saved and opened, moved and deleted as they were", () => {
    const colourOf = (p: Project) => {
      const ids = stripsOf(p).map(stripIdOf);
      return new Map(stripColours(ids).map((c, i) => [ids[i]!, c]));
    };
    const four = [addStrip(), addStrip(), addStrip()].reduce((p, c) => c(p), chukchi);
    const made = colourOf(four);
    expect([...made.keys()]).toEqual(["S1", "S2", "S3", "S4"]);
    const edited = deleteStrip("S2")(moveStrip("S4", 0)(four));
    const reopened = readProject(writeProject(edited));
    expect(stripsOf(reopened).map(stripIdOf)).toEqual(["S4", "S1", "S3"]);
    for (const [id, c] of colourOf(reopened)) expect(c, id).toBe(made.get(id));
  });

  it("ids asking for one colour each get their own, those who asked first keeping theirs, in any order", () => {
    // A strip added to the sample is S1, which asks for A's blue: A and B keep theirs, S1 takes the next free one.
    expect(stripColours(["A", "B", "S1"])).toEqual([STRIP_PALETTE[0], STRIP_PALETTE[1], STRIP_PALETTE[2]]);
    expect(stripColours(["S1", "B", "A"])).toEqual([STRIP_PALETTE[2], STRIP_PALETTE[1], STRIP_PALETTE[0]]);
    // Any 32 ids: 32 colours, the same whatever their order (seeded shuffles of ids a person might type).
    let seed = 7;
    const next = () => (seed = (Math.imul(seed, 1103515245) + 12345) >>> 0) / 2 ** 32;
    const ids = [
      ...["pass 1", "pass 2", "north", "south", "a", "B", "S7", "S39", "flight-12", "12"],
      ...Array.from({ length: 22 }, (_, i) => `run ${String.fromCharCode(97 + i)}`),
    ];
    const colours = stripColours(ids);
    expect(new Set(colours).size).toBe(32);
    for (let k = 0; k < 20; k++) {
      const shuffled = [...ids];
      for (let i = shuffled.length - 1; i > 0; i--) {
        const j = Math.floor(next() * (i + 1));
        [shuffled[i], shuffled[j]] = [shuffled[j]!, shuffled[i]!];
      }
      const again = stripColours(shuffled);
      shuffled.forEach((id, i) => expect(again[i], id).toBe(colours[ids.indexOf(id)]));
    }
  });

  it("the hidden strips kept are those the project still has", () => {
    expect(hiddenAmong(["A", "C"], new Set(["B", "C"]))).toEqual(["C"]);
    expect(hiddenAmong([], new Set(["B"]))).toEqual([]);
  });
});
