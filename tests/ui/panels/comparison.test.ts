import { readFileSync } from "node:fs";
import { describe, expect, it } from "vitest";
import { compareModels } from "../../../src/geometry";
import { choicesOf, fitOptions, solve, type Solution } from "../../../src/ui/fit/fitting";
import { readSampleProject } from "../../../src/ui/sample";

const chukchi = readSampleProject(
  readFileSync(new URL("../../../public/samples/chukchi/project.json", import.meta.url), "utf8"),
).project;

/** The solution's targets against their truth: RMS and max, in planar units. */
function truthErrors(s: Solution): { rms: number; max: number } {
  const e: number[] = [];
  for (let i = 0; 2 * i < s.targets.length; i++) {
    const d = Math.hypot(s.targets[2 * i]! - s.truth[2 * i]!, s.targets[2 * i + 1]! - s.truth[2 * i + 1]!);
    if (Number.isFinite(d)) e.push(d);
  }
  return { rms: Math.sqrt(e.reduce((a, x) => a + x * x, 0) / e.length), max: Math.max(...e) };
}

describe("the comparison's flightpath row", () => {
  it("is the fit the app shows: with the full fit's choices its error on the floes equals the targets table's", () => {
    const full = solve(chukchi);
    if (!full.ok) throw new Error(full.message);
    const s = full.solution,
      d = s.derived;
    const known = Array.from(d.targetS, (S, i) => ({
      S,
      t: d.targetT[i]!,
      X: s.truth[2 * i]!,
      Y: s.truth[2 * i + 1]!,
    })).filter((p) => Number.isFinite(p.X));
    expect(known.length).toBe(36);
    const shown = truthErrors(s);
    const [row] = compareModels(d.controls, known, ["flightpath"], fitOptions(chukchi, choicesOf(s.fit.diagnostics)));
    expect(row!.targets!.n).toBe(36);
    expect(row!.targets!.rms).toBeCloseTo(shown.rms, 9);
    expect(row!.targets!.max).toBeCloseTo(shown.max, 9);
    // The choices are what is used: roughness weights a thousand times the chosen ones (the spline path's,
    // and the arc path's heading, which the sample's fit takes) miss the floes by another amount.
    const choices = choicesOf(s.fit.diagnostics)!;
    expect(choices.smoothing).toBeGreaterThan(0);
    const [flipped] = compareModels(d.controls, known, ["flightpath"], {
      ...fitOptions(chukchi, choices),
      smoothing: 1000 * choices.smoothing!,
      ...(choices.arcSmoothing !== undefined ? { arcSmoothing: 1000 * choices.arcSmoothing } : {}),
    });
    expect(Math.abs(flipped!.targets!.rms - shown.rms)).toBeGreaterThan(1e-4);
  });

  it("takes the project's fixed k, as the main fit does", () => {
    const fixed = { ...chukchi, k: 0.9 };
    const full = solve(fixed);
    if (!full.ok) throw new Error(full.message);
    const s = full.solution,
      d = s.derived;
    const known = Array.from(d.targetS, (S, i) => ({
      S,
      t: d.targetT[i]!,
      X: s.truth[2 * i]!,
      Y: s.truth[2 * i + 1]!,
    }));
    const [withK] = compareModels(d.controls, known, ["flightpath"], fitOptions(fixed, choicesOf(s.fit.diagnostics)));
    expect(withK!.targets!.rms).toBeCloseTo(truthErrors(s).rms, 9);
    // Left to estimate k, the same controls give another fit.
    const [free] = compareModels(d.controls, known, ["flightpath"], fitOptions(chukchi, choicesOf(s.fit.diagnostics)));
    expect(Math.abs(free!.targets!.rms - withK!.targets!.rms)).toBeGreaterThan(1e-4);
  });
});
