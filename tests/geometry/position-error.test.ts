import { readFileSync } from "node:fs";
import { describe, expect, it } from "vitest";
import {
  fitErrors,
  fitFlightpath,
  fitModel,
  interpolatedErrors,
  leaveOneOutNodes,
  rangeErrorPerUnit,
} from "../../src/geometry";
import { twoPass } from "../../src/sim/two-pass";
import { pairSpec } from "../../src/sim/two-pass-cases";
import { observationsOf } from "../../scripts/drift";
import { DRIFT_SEEDS } from "../../scripts/drift-report";
import { chooseStrip, floeSightings, stripIdOf, stripsOf } from "../../src/state";
import { solve } from "../../src/ui/fit/fitting";
import { errorEstimates } from "../../src/ui/panels/targets-table";
import { readTwoPassSample } from "../../src/ui/two-pass-sample";

describe("interpolatedErrors: the controls' leave-one-out errors, linear in S, the end ones beyond", () => {
  it("on hand-worked nodes (in any order, non-finite ones dropped)", () => {
    const nodes = [
      { S: 30, e: 4 },
      { S: 10, e: 2 },
      { S: 20, e: NaN },
      { S: 40, e: 1 },
    ];
    // 25 is (25 - 10) / 20 = 3/4 of the way from 10 to 30: 2 + 0.75 * (4 - 2) = 3.5; 35, halfway to 40: 2.5.
    expect(Array.from(interpolatedErrors(nodes, [0, 10, 25, 30, 35, 99]))).toEqual([2, 2, 3.5, 4, 2.5, 1]);
    expect(Array.from(interpolatedErrors(nodes, [0, 10, 25], 2))).toEqual([2, 2]);
    expect(Array.from(interpolatedErrors([{ S: 1, e: NaN }], [0, 1]))).toEqual([NaN, NaN]);
  });

  it("adds |t| times the range error in quadrature (3 and 4 make 5)", () => {
    const nodes = [
      { S: 0, e: 3 },
      { S: 10, e: 3 },
    ];
    const at = (t: number[], perUnit: number) =>
      Array.from(interpolatedErrors(nodes, [5, 5, 5], Infinity, { t, perUnit }));
    expect(at([0, 8, -8], 0.5)).toEqual([3, 5, 5]);
    expect(at([0, 8, -8], 0)).toEqual([3, 3, 3]);
  });

  it("takes flightpath's k and crab standard deviations as the range error, and none from another model", () => {
    const controls = [0, 20, 40, 60, 80, 100].map((S, i) => ({
      id: `C${i}`,
      S,
      t: [0, 15, 0, -15, 0, 15][i]!,
      X: S + 0.01 * i * i + 0.02 * Math.sin(i),
      Y: [0, 15, 0, -15, 0, 15][i]! + 0.03 * Math.cos(3 * i),
    }));
    const fp = fitFlightpath(controls);
    const { k, crab } = fp.diagnostics.details;
    expect(Number.isFinite(k.sd) && Number.isFinite(crab.sdDegrees)).toBe(true);
    expect(rangeErrorPerUnit(fp.diagnostics)).toBeCloseTo(
      Math.hypot(k.sd, (k.value * crab.sdDegrees * Math.PI) / 180),
      12,
    );
    expect(rangeErrorPerUnit(fp.diagnostics)).toBeGreaterThan(0);
    expect(rangeErrorPerUnit(fitModel("affine", controls).diagnostics)).toBe(0);
  });

  it("takes flightpath's leave-one-out errors by control id, and none from another model", () => {
    const controls = [0, 20, 40, 60, 80].map((S, i) => ({
      id: `C${i}`,
      S,
      t: i % 2 ? 10 : -10,
      X: S + 0.01 * i * i,
      Y: i % 2 ? 10 : -10,
    }));
    const fp = fitFlightpath(controls);
    const nodes = leaveOneOutNodes(fp.diagnostics, controls);
    expect(nodes.map((n) => n.S)).toEqual([0, 20, 40, 60, 80]);
    expect(nodes.map((n) => n.e)).toEqual(fp.diagnostics.details.controls.map((c) => c.leaveOneOut));
    expect(leaveOneOutNodes(fitModel("affine", controls).diagnostics, controls)).toEqual([]);
  });
});

describe("the rule's calibration against the simulator's truth", () => {
  it("on held-out pairs of passes, a floe position's error over its estimate has RMS near 1, 95 % within 2.45 sigma", () => {
    // The 40 held-out pair seeds, both passes (docs/accuracy.md, "Drift between two passes").
    // Measured: 2608 positions, RMS z 0.86, 94.7 % within 2.45 sigma. The leave-one-out errors
    // alone, interpolated in S, gave RMS z 1.63 and 84.4 % with a knot at every control (the
    // error at 20 km range 2.7 times its estimate, 0.9 times on the line); with the old line band
    // they gave 1.04 and 94.4 %. The strip-wide leave-one-out RMS before that gave 0.62 and 98.8 %.
    const z2: number[] = [],
      far: number[] = [];
    for (const seed of DRIFT_SEEDS) {
      for (const p of twoPass(pairSpec(seed)).passes) {
        const o = observationsOf(p);
        const fit = fitFlightpath(o.controls);
        const e = fitErrors(
          fit.diagnostics,
          o.controls,
          o.targets.map((q) => q.S),
          o.targets.map((q) => q.t),
        );
        o.targets.forEach((q, i) => {
          const m = fit.toMap(q.S, q.t);
          // z^2 = |error|^2 / (2 sigma^2), sigma = e / sqrt 2 per coordinate.
          const z = ((m.X - p.sightings[i]!.X) ** 2 + (m.Y - p.sightings[i]!.Y) ** 2) / e[i]! ** 2;
          z2.push(z);
          if (Math.abs(q.t) >= 15) far.push(z);
        });
      }
    }
    const rmsZ = Math.sqrt(z2.reduce((a, b) => a + b, 0) / z2.length);
    expect(z2.length).toBeGreaterThan(2000);
    expect(rmsZ).toBeGreaterThan(0.8);
    expect(rmsZ).toBeLessThan(1.25);
    // Beyond 15 km range: measured 1.02 (2.18 without the range term).
    expect(Math.sqrt(far.reduce((a, b) => a + b, 0) / far.length)).toBeLessThan(1.25);
    // The 2-D 95 % radius is 2.45 sigma: z^2 <= 2.45^2 / 2.
    const within = z2.filter((z) => z <= 2.4477 ** 2 / 2).length / z2.length;
    expect(within).toBeGreaterThan(0.92);
    expect(within).toBeLessThan(0.98);
  }, 120_000);
});

describe("one rule for the targets table and the floe sightings (the app's tracks table, `unbend tracks`)", () => {
  it("gives each sighting of the two-pass sample the table's estimate over sqrt 2", () => {
    const dir = "public/samples/chukchi-two-pass/";
    const { project } = readTwoPassSample(
      readFileSync(dir + "sample.json", "utf8"),
      readFileSync(dir + "truth.json", "utf8"),
    );
    const { sightings } = floeSightings(project);
    const sigmas = new Set<number>();
    stripsOf(project).forEach((s, index) => {
      const outcome = solve(chooseStrip(stripIdOf(s))(project));
      if (!outcome.ok) throw new Error("the sample's strip does not fit");
      const table = errorEstimates(outcome.solution);
      const own = sightings.filter((x) => x.stripIndex === index);
      expect(own.length).toBeGreaterThan(20);
      for (const x of own) {
        expect(x.sigma! * Math.SQRT2).toBeCloseTo(table[x.targetIndex]!, 9);
        sigmas.add(Number(x.sigma!.toFixed(4)));
      }
    });
    // Per position, not one figure per strip.
    expect(sigmas.size).toBeGreaterThan(10);
  });
});
