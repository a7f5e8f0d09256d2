import { describe, expect, it } from "vitest";
import { twoPass } from "../../src/sim/two-pass";
import { pairSpec } from "../../src/sim/two-pass-cases";
import { legErrors, observationsOf, pairCase, pairFigures, sightingsOf, trueLegsOf } from "../../scripts/drift";
import { DRIFT_SEEDS, FULL_LINE } from "../../scripts/drift-report";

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

  it("errs as the two strips' positions do: leg RMS 1.48 km, short of the 0.35 km target (docs/accuracy.md says why)", () => {
    const f = pairFigures(shared);
    // Measured: 927 legs, RMS 1.482 km (max 4.92), speed 0.967 km/day RMS (max 4.98); positions 0.456 km
    // RMS on the first strips, 1.514 on the second. The target (<= 0.35) is not met: see the report.
    expect(f.legs).toBeGreaterThan(800);
    expect(f.rms).toBeLessThan(1.7);
    expect(f.speedRms).toBeLessThan(1.1);
    // Nearly independent errors: the legs' mean square is about the sum of the two strips' (0.88 of it).
    const sum = f.positionRms[0] ** 2 + f.positionRms[1] ** 2;
    expect(f.rms ** 2 / sum).toBeGreaterThan(0.7);
    expect(f.rms ** 2 / sum).toBeLessThan(1.1);
  }, 180_000);

  it("loses most where the second strip has fewer controls on its line than the first", () => {
    const full = shared.filter((c) => c.lineControls[0] === FULL_LINE);
    expect(full).toHaveLength(shared.length);
    const few = pairFigures(shared.filter((c) => c.lineControls[1] <= 3)),
      four = pairFigures(shared.filter((c) => c.lineControls[1] === 4));
    // Measured: 4 on the line, legs 1.098 km RMS (second strips 1.078); 3 or fewer, 1.667 (1.712).
    expect(few.pairs + four.pairs).toBeGreaterThan(20);
    expect(few.positionRms[1]).toBeGreaterThan(1.3 * four.positionRms[1]);
    expect(four.positionRms[1]).toBeGreaterThan(1.5 * pairFigures(shared).positionRms[0]);
  });

  it("states sigmas that are too large where the fit is good, and about right over all (RMS z 0.88)", () => {
    const f = pairFigures(shared);
    expect(f.rmsZ).toBeGreaterThan(0.6);
    expect(f.rmsZ).toBeLessThan(1.2);
    expect(f.within95).toBeGreaterThan(0.9);
  });

  it("on the first strips (all five near-line landmarks on the line) errs 0.46 km, 0.30 held to a constant crab", () => {
    const f = pairFigures(shared),
      constant = pairFigures(HELD_OUT.map((s) => pairCase(s, {}, { crabModel: "constant" })));
    // Measured: 0.456 km RMS with "auto" (which takes the wind crab on the spline path), 0.302 with a constant crab.
    expect(f.positionRms[0]).toBeLessThan(0.52);
    expect(constant.positionRms[0]).toBeLessThan(0.35);
    expect(constant.positionRms[0]).toBeLessThan(0.8 * f.positionRms[0]);
  }, 180_000);
});
