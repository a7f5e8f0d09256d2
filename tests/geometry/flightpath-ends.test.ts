import { describe, expect, it } from "vitest";
import { fitFlightpath, type FlightpathOptions, type Transform } from "../../src/geometry";
import { realistic130km, turnInWindOffLine, type Scenario } from "../../src/sim";
import { details } from "./flightpath-cases";

/** Finite-difference step (km) for d(map)/dS on one side of a point: second-order one-sided differences. */
const H = 1e-3;

/** d(map)/dS at S from the left (side -1) or the right (side 1), second order: (-3 f0 + 4 f1 - f2) / 2h. */
function sided(map: (S: number, t: number) => { X: number; Y: number }, S: number, t: number, side: -1 | 1) {
  const f = [0, 1, 2].map((k) => map(S + side * k * H, t));
  const d = (c: "X" | "Y") => (side * (-3 * f[0]![c] + 4 * f[1]![c] - f[2]![c])) / (2 * H);
  return [d("X"), d("Y")] as const;
}

/** The jump of d(map)/dS across S at range t: its two one-sided values' difference. */
function jump(map: (S: number, t: number) => { X: number; Y: number }, S: number, t: number): number {
  const [lx, ly] = sided(map, S, t, -1),
    [rx, ry] = sided(map, S, t, 1);
  return Math.hypot(lx - rx, ly - ry);
}

/** The largest such jump at the ends of the fit's range, at the swath's edges. */
function endJump(f: Transform): number {
  const [S0, S1] = f.range!;
  const map = (S: number, t: number) => f.toMap(S, t);
  return Math.max(...[S0, S1].flatMap((S) => [-25, 25].map((t) => jump(map, S, t))));
}

const cases: [string, () => Scenario, FlightpathOptions, string][] = [
  ["the arc path, 5 + 4 controls", () => realistic130km({ seed: 201, heading: 0.7, controlsOffLine: true }), {}, "arc"],
  [
    "the spline path, 5 + 4 controls",
    () => realistic130km({ seed: 201, heading: 0.7, controlsOffLine: true }),
    { path: "spline" },
    "spline",
  ],
  ["the spline path with a steady wind's crab", () => turnInWindOffLine({ seed: 3 }), { path: "spline" }, "spline"],
  ["the arc path with a steady wind's crab", () => turnInWindOffLine({ seed: 3 }), {}, "arc"],
  [
    "the arc path with a crab linear in S",
    () => realistic130km({ seed: 202, heading: 2, controlsOffLine: true, crabEndDeg: 6 }),
    { path: "arc", crabModel: "linear" },
    "arc",
  ],
];

describe("flightpath beyond its end controls: the curvature runs down to zero, and the map stays C1", () => {
  for (const [name, make, options, path] of cases) {
    it(`${name}: d(map)/dS is continuous across both ends of the controls' range at 25 km range`, () => {
      const sc = make();
      const f = fitFlightpath(sc.controls, options);
      expect(details(f).path).toBe(path);
      // The flight's own map is smooth: its jump is the finite differences' error alone.
      const truth = (S: number, t: number) => sc.flight.toMap(S, t);
      const [S0, S1] = f.range!;
      const truthJump = Math.max(...[S0, S1].map((S) => jump(truth, S, 25)));
      expect(truthJump).toBeLessThan(1e-6);
      // Straight beyond the ends, the jump was |k t| times the end curvature: 5e-4 to 0.056 on these cases.
      expect(endJump(f)).toBeLessThan(1e-6);
    });
  }

  it("flags a point extrapolated outside the controls' range, not the run-outs', forward and back", () => {
    const sc = realistic130km({ seed: 201, heading: 0.7, controlsOffLine: true });
    for (const options of [{}, { path: "spline" as const }]) {
      const f = fitFlightpath(sc.controls, options);
      const S = sc.controls.map((c) => c.S);
      expect(f.range).toEqual([Math.min(...S), Math.max(...S)]);
      const [S0, S1] = f.range!;
      const at = Float64Array.of(S0 - 0.5, S0, (S0 + S1) / 2, S1, S1 + 0.5);
      const t = new Float64Array(5).fill(10);
      const X = new Float64Array(5),
        Y = new Float64Array(5),
        flags = new Uint8Array(5);
      f.toMapInto(at, t, X, Y, flags);
      expect(Array.from(flags)).toEqual([1, 0, 0, 0, 1]);
      expect(Array.from(at, (s) => f.toMap(s, 10).extrapolated)).toEqual([true, false, false, false, true]);
      const back = new Uint8Array(5);
      f.toImageInto(X, Y, new Float64Array(5), new Float64Array(5), back);
      // At the ends themselves the round trip may land a rounding either side.
      expect([back[0], back[2], back[4]]).toEqual([1, 0, 1]);
      expect(f.toImage(X[0]!, Y[0]!).extrapolated).toBe(true);
    }
  });
});
