import fc from "fast-check";
import { describe, expect, it } from "vitest";
import { fitFlightpath } from "../../src/geometry";
import { circle, realistic130km, wandering7 } from "../../src/sim";
import { crabbedStraight, DEG, details, errors } from "./flightpath-cases";

describe("flightpath: the arc-length path", () => {
  it("is exact on a straight crabbed flight and recovers k and the crab", () => {
    for (const heading of [0, 2.2, -1]) {
      const { flight, controls } = crabbedStraight(heading, 3.4);
      const f = fitFlightpath(controls, { path: "arc", skipLeaveOneOut: true });
      expect(details(f).k.value).toBeCloseTo(1, 9);
      expect(Math.abs(details(f).crab.degrees * DEG - flight.crabAt(0))).toBeLessThan(1e-9);
      for (const [S, t] of [
        [10, 25],
        [60, -25],
        [100, 12],
      ] as const) {
        const q = f.toMap(S, t),
          truth = flight.toMap(S, t);
        expect(Math.hypot(q.X - truth.X, q.Y - truth.Y) / 130).toBeLessThan(1e-9);
      }
    }
  });

  it("follows a constant-bank circle to a few metres (S is distance flown, and the heading is linear in it)", () => {
    // Measured: max 1.5e-6 km on seed 3; the spline path gives 0.088 km there.
    const sc = circle({ seed: 4 });
    const f = fitFlightpath(sc.controls, { path: "arc", skipLeaveOneOut: true });
    expect(errors(f, sc).max).toBeLessThan(1e-3);
  });

  it("auto picks by leave-one-out: the arc on exact cases, and never much worse than the spline on noisy ones", () => {
    let arcs = 0,
      autoMax = 0,
      splineMax = 0;
    for (const seed of [251, 252, 253, 254, 255, 256]) {
      const sc = wandering7({ seed });
      const auto = fitFlightpath(sc.controls);
      if (auto.diagnostics.details.path === "arc") arcs++;
      autoMax += errors(auto, sc).max;
      splineMax += errors(fitFlightpath(sc.controls, { path: "spline" }), sc).max;
    }
    expect(arcs).toBeGreaterThanOrEqual(1);
    expect(autoMax).toBeLessThan(splineMax);
    let autoSq = 0,
      splineSq = 0;
    for (const seed of [201, 202, 203, 204, 205, 206]) {
      const sc = realistic130km({ seed, heading: seed, controlsOffLine: true });
      autoSq += errors(fitFlightpath(sc.controls), sc).rms ** 2;
      splineSq += errors(fitFlightpath(sc.controls, { path: "spline" }), sc).rms ** 2;
    }
    expect(Math.sqrt(autoSq)).toBeLessThan(1.1 * Math.sqrt(splineSq));
  });

  it("is rotation and translation equivariant and inverts to 1e-9", () => {
    fc.assert(
      fc.property(
        fc.integer({ min: 1, max: 500 }),
        fc.double({ min: -3, max: 3, noNaN: true }),
        fc.double({ min: 0, max: 1, noNaN: true }),
        fc.double({ min: -25, max: 25, noNaN: true }),
        (seed, rot, u, t) => {
          const sc = wandering7({ seed, targets: 1 });
          const move = (X: number, Y: number) => ({
            X: X * Math.cos(rot) - Y * Math.sin(rot) + 40,
            Y: X * Math.sin(rot) + Y * Math.cos(rot) - 7,
          });
          const a = fitFlightpath(sc.controls, { path: "arc", skipLeaveOneOut: true });
          const b = fitFlightpath(
            sc.controls.map((c) => ({ ...c, ...move(c.X, c.Y) })),
            { path: "arc", skipLeaveOneOut: true },
          );
          const S = a.range[0] + u * (a.range[1] - a.range[0]);
          const pa = a.toMap(S, t),
            pb = b.toMap(S, t),
            want = move(pa.X, pa.Y);
          expect(Math.hypot(pb.X - want.X, pb.Y - want.Y) / 130).toBeLessThan(1e-9);
          const back = a.toImage(pa.X, pa.Y);
          expect(Math.abs(back.S - S) / 130).toBeLessThan(1e-9);
          expect(Math.abs(back.t - t) / 130).toBeLessThan(1e-9);
        },
      ),
      { numRuns: 30 },
    );
  });
});

describe("flightpath: the arc path on noisy strips", () => {
  it("auto takes the arc, its heading roughness chosen by restricted likelihood, and beats the spline", () => {
    // Measured on seeds 2001-2030 (development): exact-target RMS 0.217 km (arc) vs 0.27 (spline).
    let autoSq = 0,
      splineSq = 0,
      arcs = 0;
    for (const seed of [601, 602, 603, 604, 605, 606]) {
      const sc = realistic130km({ seed, heading: seed, controlsOffLine: true });
      const exact = { ...sc, targets: sc.exact.targets };
      const auto = fitFlightpath(sc.controls);
      const d = auto.diagnostics.details;
      if (d.path === "arc") {
        arcs++;
        expect(d.arcSmoothing).toBeGreaterThan(0);
      }
      autoSq += errors(auto, exact).rms ** 2;
      splineSq += errors(fitFlightpath(sc.controls, { path: "spline" }), exact).rms ** 2;
    }
    // Here: 0.249 vs 0.268 km, the arc on 5 of 6 (with a knot at the 5 controls on the line only,
    // before every control informed the path: 0.240 vs 0.302, the arc on all 6).
    expect(arcs).toBeGreaterThanOrEqual(5);
    expect(Math.sqrt(autoSq / 6)).toBeLessThan(0.95 * Math.sqrt(splineSq / 6));
  });
});
