import { describe, expect, it } from "vitest";
import { twoPass } from "../../src/sim/two-pass";
import { pairSpec } from "../../src/sim/two-pass-cases";
import { legErrors, observationsOf, pairCase, pairFigures, sightingsOf, trueLegsOf } from "../../scripts/drift";
import { DRIFT_SEEDS, FULL_LINE, LEG_TARGET_KM } from "../../scripts/drift-report";

/**
 * Drift legs measured from two strips against the simulator's exact truth, on the pair seeds the
 * report calls held out (the first 30 of 15001-15040: nothing was chosen on them), from the same
 * functions as docs/accuracy.md's "Drift between two passes" (scripts/drift.ts).
 */
const HELD_OUT = DRIFT_SEEDS.slice(0, 30);
const shared = HELD_OUT.map((s) => pairCase(s));

describe("drift legs from two strips against the simulator's truth, held-out pairs", () => {
  it("makes each leg's error exactly the difference of its two sightings' errors (the tracks' arithmetic adds none)", () => {
    for (const seed of HELD_OUT.slice(0, 3)) {
      const tp = twoPass(pairSpec(seed));
      const got = tp.passes.map((p) => sightingsOf(observationsOf(p)));
      const errors = legErrors(got.flat(), trueLegsOf(tp));
      for (const e of errors) {
        const [a, b] = tp.passes.map((p, i) => {
          const j = p.sightings.findIndex((s) => s.floe === e.floe);
          return { X: got[i]![j]!.X - p.sightings[j]!.X, Y: got[i]![j]!.Y - p.sightings[j]!.Y };
        });
        expect({ X: e.eX, Y: e.eY }).toBeNearPoint({ X: b!.X - a!.X, Y: b!.Y - a!.Y }, 1e-9);
      }
    }
  }, 60_000);

  it("meets the 0.35 km target: leg RMS 0.32 km, as the two strips' positions err", () => {
    const f = pairFigures(shared);
    // Measured: 927 legs, RMS 0.322 km (max 1.51), speed 0.259 km/day RMS (max 1.23); positions 0.265 km
    // RMS on the first strips, 0.277 on the second. With a line band (0.025 of the S span) deciding
    // which controls carried the path's knots, and the arc path never taken with a wind: 1.482 km.
    expect(f.legs).toBeGreaterThan(800);
    expect(f.rms).toBeLessThanOrEqual(LEG_TARGET_KM);
    expect(f.speedRms).toBeLessThan(0.3);
    // The legs' mean square is 0.70 of the sum of the two strips': their errors share the map picks.
    const sum = f.positionRms[0] ** 2 + f.positionRms[1] ** 2;
    expect(f.rms ** 2 / sum).toBeGreaterThan(0.6);
    expect(f.rms ** 2 / sum).toBeLessThan(1.1);
  }, 180_000);

  it("errs no more where the second strip has fewer controls near its line than the first", () => {
    const full = shared.filter((c) => c.lineControls[0] === FULL_LINE);
    expect(full).toHaveLength(shared.length);
    const few = pairFigures(shared.filter((c) => c.lineControls[1] <= 3)),
      four = pairFigures(shared.filter((c) => c.lineControls[1] === 4));
    // Measured (second strips' positions): 4 within the old band 0.285 km, 3 or fewer 0.252, the first
    // strips 0.265. With the band deciding the knots: 1.078 and 1.712 km.
    expect(few.pairs + four.pairs).toBeGreaterThan(20);
    for (const g of [few, four]) expect(g.positionRms[1]).toBeLessThan(1.2 * pairFigures(shared).positionRms[0]);
  });

  it("states sigmas on the safe side: the two positions' errors partly cancel in a leg", () => {
    // Measured on the 40 pair seeds: RMS z 0.62, 98.8 % within 2.45 sigma; each strip its own map
    // picks, 0.78 and 96.3 %. Each position's sigma is about right (tests/geometry/position-error:
    // RMS z 0.86), and a leg's takes the two as independent, but a landmark's one map pick moves
    // both strips' fits alike. Before the range term the positions' sigmas were too small (RMS z
    // 1.63) and the legs' looked right (0.97) only because the two errors offset each other.
    const f = pairFigures(shared);
    expect(f.rmsZ).toBeGreaterThan(0.5);
    expect(f.rmsZ).toBeLessThan(1);
    expect(f.within95).toBeGreaterThan(0.95);
  });

  it("on the first strips errs 0.27 km, less than held to a constant crab (0.32): the crab turns with the track", () => {
    const f = pairFigures(shared),
      constant = pairFigures(HELD_OUT.map((s) => pairCase(s, {}, { crabModel: "constant" })));
    // Measured: 0.265 km RMS with "auto" (the arc path with the wind's crab), 0.318 with a constant crab.
    // Before the arc path took a wind, "auto" gave 0.456 (the spline path) and the constant crab 0.302.
    expect(f.positionRms[0]).toBeLessThan(0.3);
    expect(f.positionRms[0]).toBeLessThan(constant.positionRms[0]);
  }, 180_000);
});
