import { describe, expect, it } from "vitest";
import {
  CRAB_SD_BOUND_DEG,
  farLeaveOneOut,
  LOO_FAR,
  looseEstimates,
  mirroredFilm,
  scaleMismatch,
  sig,
  toSpan,
  withSd,
} from "../../src/geometry/cautions";
import {
  fitFlightpath,
  fitLing1978,
  type Control,
  type FlightpathDiagnostics,
  type Transform,
} from "../../src/geometry";
import type { Ling1978Diagnostics } from "../../src/geometry/ling1978";
import { nearLine130km, realistic130km, seededRng, turnInWindOffLine, wandering7 } from "../../src/sim";
import { table1Controls } from "../fixtures/ling1978";
import { crabbedStraight, details } from "./flightpath-cases";

type Fit = Transform<FlightpathDiagnostics | Ling1978Diagnostics>;
const cautions = (f: Fit) => f.diagnostics.details.cautions;
const kinds = (f: Fit) => cautions(f).map((c) => c.kind);

describe("numbers rounded to what they mean", () => {
  it("gives a value to its standard deviation's two figures", () => {
    expect(withSd(3.2412, 63.4, "°")).toBe("3° ± 63°");
    expect(withSd(0.99781, 0.02214)).toBe("0.998 ± 0.022");
    expect(withSd(3.5391, 0.7912, "°")).toBe("3.54° ± 0.79°");
    expect(withSd(-0.02, 5)).toBe("0.0 ± 5.0");
    expect(withSd(1.23456, NaN)).toBe("1.235");
  });

  it("writes two significant figures without an exponent", () => {
    expect(sig(28.3)).toBe("28");
    expect(sig(3512)).toBe("3500");
    expect(sig(0.000423)).toBe("0.00042");
    expect(sig(1.2e-8)).toBe("0.000000012");
    expect(sig(0.5)).toBe("0.5");
    expect(toSpan(-16.012345, 32)).toBe("-16");
    expect(toSpan(2.6349, 32)).toBe("2.6");
    expect(toSpan(0.01, 0.2)).toBe("0.01");
  });
});

describe("loose estimates", () => {
  const spread = { k: 1, kSd: 0.01, kEstimated: true, crabDegrees: 3.24, crabSdDegrees: 1, crabEstimated: true };

  it("warns of a crab whose standard deviation is beyond the bound, in the issue's words and numbers", () => {
    const [c] = looseEstimates({ ...spread, crabSdDegrees: 63 });
    expect(c?.kind).toBe("loose-crab");
    expect(c?.text).toContain("3° ± 63°");
    expect(c?.text).toContain(`above ${CRAB_SD_BOUND_DEG}°`);
    expect(looseEstimates({ ...spread, kSd: 0.2 }).map((x) => x.kind)).toEqual(["loose-k"]);
  });

  it("says nothing of estimates within their bounds, nor of ones assumed", () => {
    expect(looseEstimates(spread)).toEqual([]);
    expect(looseEstimates({ ...spread, crabSdDegrees: 63, crabEstimated: false, kSd: 1, kEstimated: false })).toEqual(
      [],
    );
  });

  it("fires on a fit whose controls lie barely off the line with picking noise, not on exact controls spread across the swath", () => {
    const { controls } = crabbedStraight(0.3, 3.4);
    // Exact controls at +-15 km: the crab is known to a small fraction of a degree.
    const good = fitFlightpath(controls);
    expect(details(good).crab.sdDegrees).toBeLessThan(0.1);
    expect(kinds(good)).not.toContain("loose-crab");
    // The same flight with the off-line controls at +-3.5 km (just over 5% of S) and 0.3 km of noise.
    const rng = seededRng(7);
    const noisy: Control[] = crabbedStraight(0.3, 3.4).controls.map((c) => {
      const t = c.t === 0 ? 0 : Math.sign(c.t) * 3.5;
      const exact = crabbedStraight(0.3, 3.4).flight.toMap(c.S, t);
      return { ...c, t, X: exact.X + rng.gaussian(0.3), Y: exact.Y + rng.gaussian(0.3) };
    });
    const loose = fitFlightpath(noisy, { path: "spline" });
    expect(details(loose).crab.source).toBe("estimated");
    expect(details(loose).crab.sdDegrees).toBeGreaterThan(CRAB_SD_BOUND_DEG);
    expect(kinds(loose)).toContain("loose-crab");
  });
});

describe("a leave-one-out far above the rest", () => {
  const line = (n: number): Control[] =>
    Array.from({ length: n }, (_, i) => ({ id: `C${i}`, S: 10 * i, t: 0, X: 10 * i, Y: 0 }));

  it("names an inner control whose leave-one-out is LOO_FAR times the other controls' RMS", () => {
    const loo = [1, 1, 1, 1, LOO_FAR * 1.2, 1, 1, 1];
    const c = farLeaveOneOut(line(8), loo);
    expect(c?.id).toBe("C4");
    expect(c?.text).toContain(
      `(${sig(LOO_FAR * 1.2)} map units) is ${sig(LOO_FAR * 1.2)} times the other controls' (RMS 1)`,
    );
    expect(farLeaveOneOut(line(8), [1, 1, 1, 1, LOO_FAR * 0.9, 1, 1, 1])).toBeUndefined();
  });

  it("does not judge the end controls, whose leave-one-out extrapolates", () => {
    expect(farLeaveOneOut(line(8), [40, 1, 1.1, 0.9, 1, 1, 1.05, 3])).toBeUndefined();
  });

  it("says nothing below the floor, with too few to compare, or of a disabled control", () => {
    expect(farLeaveOneOut(line(8), [0, 1e-6, 1e-6, 1e-6, 1e-2, 1e-6, 1e-6, 0])).toBeUndefined();
    expect(farLeaveOneOut(line(3), [1, 10, 1])).toBeUndefined();
    const off = line(8).map((c) => (c.id === "C4" ? { ...c, enabled: false } : c));
    expect(farLeaveOneOut(off, [1, 1, 1, 1, 20, 1, 1, 1])).toBeUndefined();
  });

  it("stays quiet on a clean strip and an exact wandering path; a control moved 5 km is named as disagreeing", () => {
    // Exact controls on a wandering path: inner leave-one-out errors from 0.001 to 0.62 km, none far above the rest.
    expect(kinds(fitFlightpath(wandering7({ seed: 11 }).controls))).not.toContain("far-leave-one-out");
    const { controls } = realistic130km({ seed: 1001, heading: 0, controlsOffLine: true });
    expect(kinds(fitFlightpath(controls))).not.toContain("far-leave-one-out");
    // The fifth control moved 5 km east is named, as a control that disagrees: its leave-one-out 5.2 km, the
    // others' RMS 1.8 km (each of their refits keeps it, with its knot), under LOO_FAR times; with a knot
    // at the line controls only the others' was 1.2 km and this caution named it (on seeds 1001-1020: 4 of
    // 20 now, 20 before; the disagreement, 20 of 20 either way).
    const moved = controls.map((c, i) => (i === 4 ? { ...c, X: c.X + 5 } : c));
    expect(fitFlightpath(moved).diagnostics.warnings.join(" ")).toContain(`control ${controls[4]!.id} disagrees`);
  });
});

describe("a scale that does not match the units", () => {
  // Table 1 in the strip's pixels: 1/4 inch at 200 px per inch (50 px per map unit).
  const inPixels = table1Controls.map((c) => ({ ...c, S: 50 * c.S, t: 50 * (c.t + 0.5 * Math.sign(c.S - 30)) }));

  it("ling1978 with k assumed on a pixel strip warns, and names the scale the controls show", () => {
    const f = fitLing1978(inPixels);
    expect(kinds(f)).toEqual(["scale-mismatch"]);
    expect(f.diagnostics.warnings.join(" ")).toMatch(
      /k = 1 is assumed, but between the controls the map runs 0\.027 map units per strip unit/,
    );
  });

  it("is quiet on the paper's own units, on a k given, and directly", () => {
    expect(kinds(fitLing1978(table1Controls))).toEqual([]);
    expect(kinds(fitLing1978(inPixels, { k: 0.02 }))).toEqual([]);
    expect(scaleMismatch(table1Controls, 1)).toBeUndefined();
    expect(scaleMismatch(inPixels, 1)?.kind).toBe("scale-mismatch");
  });

  it("flightpath with its k assumed (controls on the line) warns on the pixel strip only", () => {
    const onLine = inPixels.map((c) => ({ ...c, t: 0 }));
    expect(kinds(fitFlightpath(onLine))).toEqual(["not-constrained", "scale-mismatch"]);
    expect(kinds(fitFlightpath(table1Controls))).toEqual(["not-constrained"]);
  });
});

describe("a mirrored film", () => {
  // The simulator's strips are as flown: the same controls with t negated are the film read mirrored.
  const mirror = (cs: readonly Control[]) => cs.map((c) => ({ ...c, t: -c.t }));
  const strips = [1, 2, 3, 4, 5].flatMap((seed) =>
    [0, 1.3, 3.9].flatMap((heading) => [
      realistic130km({ seed, heading, controlsOffLine: true }).controls,
      turnInWindOffLine({ seed, heading, noiseKm: 0.1 }).controls,
    ]),
  );

  it("is named on every mirrored strip with controls off the line, and on none as flown", () => {
    expect(strips.filter((cs) => mirroredFilm(cs) !== undefined)).toHaveLength(0);
    expect(strips.filter((cs) => mirroredFilm(mirror(cs))?.kind === "mirrored")).toHaveLength(strips.length);
  });

  it("says nothing where every control lies near the line, which shows no side", () => {
    const near = nearLine130km({ seed: 3 }).controls;
    expect(mirroredFilm(near)).toBeUndefined();
    expect(mirroredFilm(mirror(near))).toBeUndefined();
    expect(mirroredFilm(near, Math.PI)?.kind).toBeUndefined();
  });

  it("is named from a single crab angle turned past a right angle, whatever the similarity shows", () => {
    const flown = strips[0]!;
    expect(mirroredFilm(flown, 0.06)).toBeUndefined();
    expect(mirroredFilm(flown, -3.08)?.text).toMatch(/crab angle is -176°, which turns the beam to the other side/);
  });

  it("leads flightpath's warnings on a mirrored strip, whose crab the arc path turned to 180 degrees", () => {
    const f = fitFlightpath(mirror(strips[0]!));
    const d = details(f);
    expect(Math.abs(d.crab.degrees)).toBeGreaterThan(170);
    expect(kinds(f)[0]).toBe("mirrored");
    expect(f.diagnostics.warnings[0]).toMatch(
      /^the film looks mirrored: the controls off the flight line fit the map \d+ times better/,
    );
    expect(kinds(fitFlightpath(strips[0]!))).not.toContain("mirrored");
  });
});
