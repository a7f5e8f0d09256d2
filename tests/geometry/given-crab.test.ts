import { describe, expect, it } from "vitest";
import {
  CRAB_MAX_DEGREES,
  crabProblem,
  FitError,
  fitModel,
  givenOptions,
  givenOver,
  type FlightpathDetails,
  type Transform,
} from "../../src/geometry";
import { nearLine130km } from "../../src/sim";
import { errorSums, HEADINGS, ling1978Best } from "../../scripts/targets";

/**
 * A crab from the flight's log. Controls on the flight line cannot show the crab (docs/accuracy.md,
 * "Controls on the line with picking noise"): in the wind the default model and ling1978 both err
 * about 0.9 km at the targets. Given the crab, the simulator's exact truth is the reference.
 */
const mapOf = (f: Transform) => (S: number, t: number) => f.toMap(S, t);
const DEG = Math.PI / 180;

describe("a given crab: its bounds", () => {
  it("takes up to the crab of a wind at WIND_MAX of the airspeed (30 degrees), and refuses more, NaN and Infinity", () => {
    expect(CRAB_MAX_DEGREES).toBeCloseTo(30, 12);
    expect(crabProblem(30)).toBeUndefined();
    expect(crabProblem(-12.5)).toBeUndefined();
    expect(crabProblem(30.5)).toMatch(/beyond ±30°/);
    expect(crabProblem(-31)).toMatch(/beyond ±30°/);
    expect(crabProblem(Number.NaN)).toMatch(/finite/);
    expect(crabProblem(Number.POSITIVE_INFINITY)).toMatch(/finite/);
  });

  it("fitModel refuses a crab beyond the bound, for every model, before it fits", () => {
    const sc = nearLine130km({ seed: 11001, wind: true });
    for (const model of ["flightpath", "helmert"])
      expect(() => fitModel(model, sc.controls, { crab: 40 * DEG })).toThrow(FitError);
    expect(() => fitModel("flightpath", sc.controls, { crab: 40 * DEG })).toThrow(/the crab 40° is beyond ±30°/);
  });

  it("givenOptions turns degrees into the fit's radians and leaves out what is not given; givenOver prefers its second", () => {
    expect(givenOptions({})).toEqual({});
    expect(givenOptions({ k: 1.02 })).toEqual({ k: 1.02 });
    expect(givenOptions({ crabDegrees: 3 }).crab).toBeCloseTo(3 * DEG, 15);
    expect(Object.keys(givenOptions({ crabDegrees: 3 }))).toEqual(["crab"]);
    expect(givenOver({ k: 2, crabDegrees: 3 }, { crabDegrees: -1 })).toEqual({ k: 2, crabDegrees: -1 });
    expect(givenOver({ k: 2 }, {})).toEqual({ k: 2 });
    expect(givenOver({}, { k: undefined, crabDegrees: undefined })).toEqual({});
  });
});

describe("controls on the flight line in a steady wind, the crab from the log", () => {
  // Held-out seeds of the near-line case (docs/accuracy.md), at the three headings in turn.
  const seeds = Array.from({ length: 12 }, (_, i) => 11001 + i);
  const cases = seeds.map((seed, i) => {
    const sc = nearLine130km({ seed, heading: HEADINGS[i % HEADINGS.length]![1], wind: true });
    const f = sc.flight;
    // The flight's own crab at mid-strip: what a log's drift angle records.
    const own = f.crabAt(f.timeAt(0.5 * (sc.meta.sRange[0] + sc.meta.sRange[1])));
    return { sc, own };
  });
  const pooled = (options: (own: number) => { crab?: number }) => {
    let ss = 0,
      ling = 0;
    for (const { sc, own } of cases) {
      ss += errorSums(mapOf(fitModel("flightpath", sc.controls, options(own))), sc.targets, sc.truth).ss;
      ling += errorSums(mapOf(ling1978Best(sc.controls)), sc.targets, sc.truth).ss;
    }
    return Math.sqrt(ss / ling);
  };

  // Measured on these 12 seeds (npx tsx of the same loop): no crab 0.967 of ling1978's RMS, the
  // flight's own 0.222, the own crab 1 degree off 0.356. On seeds 11001-11100 (docs/accuracy.md): 0.983, 0.237, 0.391.
  it("the default model given the flight's crab errs at the targets a third of ling1978's or less; without it, as much", () => {
    expect(pooled(() => ({}))).toBeGreaterThan(0.85);
    expect(pooled((own) => ({ crab: own }))).toBeLessThan(0.33);
  });

  it("a log 1 degree off still halves ling1978's error", () => {
    expect(pooled((own) => ({ crab: own + DEG }))).toBeLessThan(0.5);
  });

  it("says the crab was given, and keeps it to the digit", () => {
    const { sc, own } = cases[0]!;
    const d = fitModel("flightpath", sc.controls, { crab: own }).diagnostics.details as FlightpathDetails;
    expect(d.crab.source).toBe("given");
    expect(d.crab.radians).toBe(own);
  });
});
