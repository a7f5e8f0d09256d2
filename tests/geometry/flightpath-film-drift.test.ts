import { describe, expect, it } from "vitest";
import { fitFlightpath } from "../../src/geometry";
import { arcSetup, type ArcData, type ArcStart } from "../../src/geometry/flightpath/arc-setup";
import { evaluate, newRefinement, type Refinement } from "../../src/geometry/flightpath/arc-residuals";
import { realistic130km, wandering7 } from "../../src/sim";
import { details, drifting } from "./flightpath-cases";

/** The largest error of a fit over the case's targets. */
function maxError(f: { toMap(S: number, t: number): { X: number; Y: number } }, sc: ReturnType<typeof drifting>) {
  return Math.max(
    ...sc.targets.map((p, i) => {
      const q = f.toMap(p.S, p.t);
      return Math.hypot(q.X - sc.truth[i]!.X, q.Y - sc.truth[i]!.Y);
    }),
  );
}

/** Parameter a of the refinement (its Jacobian's column order: θ, P0, λ, κ, c, e), read or set. */
function param(st: Refinement, a: number, v?: number): number {
  const m = st.m;
  const keys = ["P0x", "P0y", "lambda", "kappa", "crab", "drift"] as const;
  if (a < m) {
    if (v !== undefined) st.theta[a] = v;
    return st.theta[a]!;
  }
  const key = keys[a - m]!;
  if (v !== undefined) st[key] = v;
  return st[key];
}

describe("flightpath: a film whose scale drifts along the strip", () => {
  it("the arc refinement's Jacobian with the drift free is the residuals' derivative (central differences)", () => {
    const n = 6;
    const data: ArcData = {
      S: Float64Array.from({ length: n }, (_, i) => -0.1 + 0.24 * i),
      t: Float64Array.from({ length: n }, (_, i) => (i % 2 ? 0.15 : -0.1)),
      X: Float64Array.from({ length: n }, (_, i) => 0.25 * i - 0.6),
      Y: Float64Array.from({ length: n }, (_, i) => 0.03 * Math.sin(i)),
    };
    const knots = Float64Array.from([0, 0.25, 0.5, 0.75, 1]);
    const start: ArcStart = {
      knots,
      theta: Float64Array.from([0.02, -0.01, 0.03, 0.01, -0.02]),
      P0: [-0.55, 0.01],
      lambda: 1.02,
      kappa: 0.98,
      crab: 0.05,
      freeKappa: true,
      freeCrab: true,
      drift: 0.03,
      smoothing: 1e-4,
    };
    // Run-outs, so controls before the first knot and past the last (straight beyond) are in it too.
    const setup = arcSetup(data, knots, [0.05, 0.05]);
    const st = newRefinement(data, start, setup);
    expect(st.freeD).toBe(1);
    evaluate(st, true);
    const J = st.J.slice(),
      np = st.np,
      h = 1e-6;
    expect(np).toBe(knots.length + 3 + 3);
    for (let a = 0; a < np; a++) {
      const v = param(st, a);
      param(st, a, v + h);
      evaluate(st, false);
      const up = st.r.slice();
      param(st, a, v - h);
      evaluate(st, false);
      const down = st.r.slice();
      param(st, a, v);
      for (let row = 0; row < 2 * n; row++) {
        expect(Math.abs((up[row]! - down[row]!) / (2 * h) - J[row * np + a]!)).toBeLessThan(1e-7);
      }
    }
  });

  it("recovers the simulator's drift on a straight flight, where the arc path held to one scale cannot", () => {
    const sc = drifting(1, 0.05, false);
    const f = fitFlightpath(sc.controls, { path: "arc", arcDrift: true, skipLeaveOneOut: true });
    // The simulator's ground per unit S at the knots' ends, and the drift e that a line through them has.
    const g = (S: number) => {
      const d = (s: number) => sc.flight.distanceAt(sc.flight.timeAt(s));
      return (d(S + 0.01) - d(S - 0.01)) / 0.02;
    };
    const truth = (g(125) - g(5)) / (g(125) + g(5));
    expect(truth).toBeLessThan(-0.02);
    // Measured: -0.0216702 against the simulator's -0.0216708.
    expect(Math.abs(details(f).arcDrift! / truth - 1)).toBeLessThan(1e-3);
    const held = fitFlightpath(sc.controls, { path: "arc", skipLeaveOneOut: true });
    // Measured: 0.0037 km with the drift, 0.34 km without.
    expect(maxError(f, sc)).toBeLessThan(0.02);
    expect(maxError(held, sc)).toBeGreaterThan(10 * maxError(f, sc));
  });

  it('"auto" lets the film drift where the controls show it: 2 % over the flight, 7 exact controls', () => {
    // Measured (seeds 1-8): the drift taken on all 8; the largest error over the targets 0.19-0.91
    // of "auto"'s held to one scale (arcDrift: false), mean 0.48.
    const ratios: number[] = [];
    for (let seed = 1; seed <= 8; seed++) {
      const sc = drifting(seed, 0.02);
      const f = fitFlightpath(sc.controls);
      const held = fitFlightpath(sc.controls, { arcDrift: false });
      const choice = details(f).driftChoice!;
      expect(choice.chosen, `seed ${seed}`).toBe("drift");
      expect(choice.z).toBeGreaterThan(4);
      expect(details(f).arcDrift).toBe(choice.drift);
      expect(details(held).driftChoice).toBeUndefined();
      ratios.push(maxError(f, sc) / maxError(held, sc));
    }
    expect(Math.max(...ratios)).toBeLessThan(1);
    expect(ratios.reduce((a, b) => a + b, 0) / ratios.length).toBeLessThan(0.55);
  }, 120_000);

  it('"auto" holds one scale where the film keeps it: the wandering flight, and noisy strips 5 + 4', () => {
    // Measured without the z test (the leave-one-out RMS alone): the drift taken on 34 of 200
    // wandering flights (seeds 7001-7200) and on seeds 6104 and 6119 here, e 1e-5 or noise.
    const cases = [
      ...[7007, 7009, 7010, 7013, 7016, 7019, 7025].map((seed) => wandering7({ seed }).controls),
      ...[6104, 6119].map(
        (seed) => realistic130km({ seed, heading: seed, controlsOffLine: true, targets: 1 }).controls,
      ),
    ];
    for (const controls of cases) {
      const f = fitFlightpath(controls);
      const held = fitFlightpath(controls, { arcDrift: false });
      const choice = details(f).driftChoice!;
      expect(choice.chosen).toBe("held");
      expect(choice.looRms.drift).toBeLessThan(choice.looRms.held);
      expect(details(f).arcDrift).toBeUndefined();
      const p = f.toMap(60, 20),
        q = held.toMap(60, 20);
      expect(Math.hypot(p.X - q.X, p.Y - q.Y)).toBe(0);
    }
  }, 120_000);
});
