import { readFileSync } from "node:fs";
import { describe, expect, it } from "vitest";
import type { Project } from "../../../src/state";
import { tangencySentence } from "../../../src/ui/panels/diagnostics-panel";
import { solve, type Solution } from "../../../src/ui/fit/fitting";
import { readLing1978 } from "../../../src/ui/sample";
import { planarUnitName, withUnit } from "../../../src/ui/setup/units";

const ling = readLing1978(
  readFileSync(new URL("../../../public/samples/ling1978-table1.csv", import.meta.url), "utf8"),
).project;
const geo = (crs: string): Project["map"] => ({ kind: "geographic", crs, tiles: { url: "", attribution: "" } });
/** Ling's controls put in Alaska on a geographic map in `crs`. */
const inAlaska = (crs: string): Project => ({
  ...ling,
  map: geo(crs),
  targets: ling.targets.map(({ truth: _truth, ...t }) => t),
  controls: ling.controls.map((c) => ({ ...c, map: [-150 + 0.03 * c.map[0], 65 + 0.015 * c.map[1]] as const })),
});

function solved(p: Project): Solution {
  const o = solve(p);
  if (!o.ok) throw new Error(o.message);
  return o.solution;
}

/** The tangency figure and its unit, from the sentence. */
function tangency(p: Project): { value: number; unit: string } {
  const said = tangencySentence(solved(p));
  const m = /within ([0-9.e+-]+) (.+) \(worst: [A-E]\)\.$/.exec(said ?? "");
  if (!m) throw new Error(`unexpected sentence: ${said}`);
  return { value: Number(m[1]), unit: m[2]! };
}

describe("planarUnitName", () => {
  it("is the planar map's declared unit", () => {
    expect(planarUnitName({ kind: "planar", kmPerUnit: 1.587, units: "1/4 inch" }, 1.587)).toBe("1/4 inch");
    expect(planarUnitName({ kind: "planar", kmPerUnit: 1, units: "  " }, 1)).toBe("map units");
  });
  it("is the projected CRS's linear unit on a geographic map", () => {
    expect(planarUnitName(geo(""), 0.001)).toBe("m");
    expect(planarUnitName(geo("EPSG:3413"), 1)).toBe("km");
    expect(planarUnitName(geo(""), 0.3048 / 1000)).toBe("ft");
    expect(planarUnitName(geo(""), 1200 / 3937 / 1000)).toBe("US ft");
    expect(planarUnitName(geo(""), 0.5)).toBe("units of 0.5 km");
  });
});

describe("withUnit", () => {
  it("writes a word unit after the number, and a unit that is itself a number as 'units of'", () => {
    expect(withUnit("0.0021", "m")).toBe("0.0021 m");
    expect(withUnit("0.0021", "map units")).toBe("0.0021 map units");
    expect(withUnit("0.0021", "1/4 inch")).toBe("0.0021 units of 1/4 inch");
  });
});

describe("the envelope-of-circles sentence", () => {
  it("names the paper's map unit on its planar map", () => {
    const t = tangency(ling);
    expect(t.unit).toBe("units of 1/4 inch");
    expect(t.value).toBeGreaterThan(0);
  });
  it("is in metres on a geographic map (the default local projection, or a CRS in m), in feet when the CRS says so", () => {
    expect(tangency(inAlaska("")).unit).toBe("m");
    const m = tangency(inAlaska("+proj=aeqd +lat_0=65 +lon_0=-149 +datum=WGS84 +units=m"));
    const ft = tangency(inAlaska("+proj=aeqd +lat_0=65 +lon_0=-149 +datum=WGS84 +units=ft"));
    expect(m.unit).toBe("m");
    expect(ft.unit).toBe("ft");
    // The same error, in the other unit (both rounded to two figures).
    expect(Math.abs((ft.value * 0.3048) / m.value - 1)).toBeLessThan(0.05);
  });
});
