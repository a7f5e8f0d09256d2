import { describe, expect, it } from "vitest";
import { envelope, fitFlightpath, fitLing1978 } from "../../src/geometry";
import { crossTrackScale } from "../../src/geometry/scale";
import { parabola, simulateFlight } from "../../src/sim";
import { table1Controls } from "../fixtures/ling1978";

describe("envelope of circles (Fig. 1)", () => {
  it("on Table 1 the controls sit on the flight line: zero radius, on the path", () => {
    const env = envelope(fitLing1978(table1Controls), table1Controls);
    expect(env.circles.map((c) => c.radius)).toEqual([0, 0, 0, 0, 0]);
    for (const c of env.circles) expect(Math.abs(c.tangencyError)).toBeLessThan(1e-9);
    // The path runs from A to E.
    expect(env.path[0]).toBeCloseTo(0, 12);
    expect(env.path[env.path.length - 2]).toBeCloseTo(82.6, 12);
  });

  it("controls 0.3 left of the parabola: circles of radius 0.3 tangent to the recovered path", () => {
    // Exact truth: the controls are the paper's parabola offset by t = 0.3 along its normal.
    const p = parabola(0.1);
    const controls = [0, 0.5, 1].map((x, i) => ({ id: `C${i}`, S: p.arcLength(x), t: 0.3, ...p.point(x, 0.3) }));
    const env = envelope(fitLing1978(controls), controls);
    for (const c of env.circles) {
      expect(c.radius).toBeCloseTo(0.3, 12);
      expect(Math.abs(c.tangencyError)).toBeLessThan(2e-4);
    }
    // The recovered path is the parabola itself: check its midpoint against y = 0.1 x^2.
    const mid = (env.path.length / 2) & ~1;
    const x = env.path[mid]!,
      y = env.path[mid + 1]!;
    expect(Math.abs(y - 0.1 * x * x)).toBeLessThan(3e-4);
  });

  it("a control off the circle's tangent shows its error", () => {
    const controls = table1Controls.map((c) => (c.id === "C" ? { ...c, t: 1 } : c));
    const env = envelope(fitLing1978(controls), controls);
    // C is given 1 unit from the flight line but lies near the path: about -1 tangency error.
    expect(env.circles.find((c) => c.id === "C")!.tangencyError).toBeLessThan(-0.5);
  });
});

describe("crossTrackScale", () => {
  it("is exact for proportional lengths and weighs long segments more", () => {
    expect(
      crossTrackScale([
        { image: 2, map: 3 },
        { image: 4, map: 6 },
      ]),
    ).toEqual({ k: 1.5, sd: 0, n: 2 });
    const e = crossTrackScale([
      { image: 1, map: 1.2 },
      { image: 10, map: 10 },
    ]);
    expect(e.k).toBeCloseTo((1.2 + 100) / 101, 12);
    expect(e.sd).toBeGreaterThan(0);
    expect(crossTrackScale([{ image: 2, map: 5 }]).sd).toBeNaN();
  });
  it("refuses zero, negative and missing lengths", () => {
    expect(() => crossTrackScale([])).toThrow(/at least one/);
    expect(() => crossTrackScale([{ image: 0, map: 1 }])).toThrow(/segment 1: lengths must be positive/);
    expect(() => crossTrackScale([{ image: 1, map: NaN }])).toThrow(/segment 1/);
  });
});

describe("envelope of circles for flightpath, controls anywhere in the swath", () => {
  it("on a straight crabbed flight each circle misses tangency by exactly k |t| (1 - cos crab)", () => {
    // The beam is square to the heading: a control at range t lies k |t| cos(crab) from the track.
    const heading = 0.6,
      crab = (3 * Math.PI) / 180,
      V = 0.1;
    const wind = { X: -Math.sin(heading) * V * Math.tan(crab), Y: Math.cos(heading) * V * Math.tan(crab) };
    const flight = simulateFlight({ heading, airspeed: V, wind, manoeuvres: [{ kind: "straight", duration: 1300 }] });
    const at = [
      [5, 0],
      [30, 0],
      [55, 0],
      [80, 0],
      [110, 0],
      [20, 15],
      [45, -15],
      [70, 15],
      [95, -20],
    ] as const;
    const controls = at.map(([S, t], i) => ({ id: `C${i}`, S, t, ...flight.toMap(S, t) }));
    const env = envelope(fitFlightpath(controls, { skipLeaveOneOut: true }), controls);
    env.circles.forEach((c, i) => {
      const t = Math.abs(at[i]![1]);
      expect(c.radius).toBeCloseTo(t, 9);
      expect(Math.abs(c.tangencyError + t * (1 - Math.cos(flight.crabAt(0))))).toBeLessThan(1e-6);
    });
  });
});
