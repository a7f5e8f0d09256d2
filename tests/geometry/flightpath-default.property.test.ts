import fc from "fast-check";
import { describe, expect, it } from "vitest";
import { fitFlightpath, type Control, type Transform } from "../../src/geometry";
import { realistic130km, turnInWindOffLine, uTurn, wandering7 } from "../../src/sim";

/**
 * flightpath as users get it (default options: leave-one-out, the path and the crab chosen by
 * "auto"), over the cases that reach each of its choices: the arc or spline path, one crab angle,
 * a wind, a crab linear in S; a U-turn, noise, controls off the line.
 */
const cases: Record<string, (seed: number, heading: number) => { controls: Control[] }> = {
  "130 km, 5 + 4, noisy": (seed, heading) => realistic130km({ seed, heading, controlsOffLine: true, targets: 1 }),
  "130 km, on the line only, noisy": (seed, heading) =>
    realistic130km({ seed, heading, controlsOffLine: false, targets: 1 }),
  "130 km, crab 1 -> 6 deg": (seed, heading) =>
    realistic130km({ seed, heading, controlsOffLine: true, crabDeg: 1, crabEndDeg: 6, targets: 1 }),
  "90 deg turn in wind, off the line": (seed, heading) => turnInWindOffLine({ seed, heading, targets: 1 }),
  "U-turn, exact": (seed, heading) => uTurn({ seed, heading, targets: 1 }),
  "wandering, exact": (seed, heading) => wandering7({ seed, heading, targets: 1 }),
};
const caseArb = fc.record({
  name: fc.constantFrom(...Object.keys(cases)),
  seed: fc.integer({ min: 1, max: 400 }),
  heading: fc.double({ min: -Math.PI, max: Math.PI, noNaN: true }),
});
const build = ({ name, seed, heading }: { name: string; seed: number; heading: number }) =>
  cases[name]!(seed, heading).controls;
/** The case's scale: its controls' extent on the map. */
const scaleOf = (cs: readonly Control[]) =>
  Math.hypot(
    Math.max(...cs.map((c) => c.X)) - Math.min(...cs.map((c) => c.X)),
    Math.max(...cs.map((c) => c.Y)) - Math.min(...cs.map((c) => c.Y)),
  );
const at = (f: Transform, u: number) => f.range[0] + u * (f.range[1] - f.range[0]);

/**
 * Thirty default fits, each with its leave-one-out sweeps (two arc paths and the spline, each crab
 * model "auto" weighs): 10-20 s on an idle machine, more than the default 30 s with both cores busy.
 */
const FITS_TIMEOUT = 180_000;

describe("flightpath with its default options: properties", () => {
  it(
    "rotating and translating a whole case moves every answer with it (1e-9 of the case's scale)",
    () => {
      fc.assert(
        fc.property(
          caseArb,
          fc.double({ min: -3, max: 3, noNaN: true }),
          fc.double({ min: -500, max: 500, noNaN: true }),
          fc.double({ min: -0.2, max: 1.2, noNaN: true }),
          fc.double({ min: -25, max: 25, noNaN: true }),
          (c, rot, shift, u, t) => {
            const cs = build(c),
              L = scaleOf(cs);
            const move = (X: number, Y: number) => ({
              X: X * Math.cos(rot) - Y * Math.sin(rot) + shift,
              Y: X * Math.sin(rot) + Y * Math.cos(rot) - shift,
            });
            const a = fitFlightpath(cs),
              b = fitFlightpath(cs.map((x) => ({ ...x, ...move(x.X, x.Y) })));
            expect(b.diagnostics.details).toMatchObject({ path: a.diagnostics.details.path });
            const pa = a.toMap(at(a, u), t),
              pb = b.toMap(at(a, u), t),
              want = move(pa.X, pa.Y);
            expect(Math.hypot(pb.X - want.X, pb.Y - want.Y) / L).toBeLessThan(1e-9);
          },
        ),
        { numRuns: 30 },
      );
    },
    FITS_TIMEOUT,
  );

  it(
    "inverts to 1e-9 of the case's scale over the swath and past the ends",
    () => {
      fc.assert(
        fc.property(
          caseArb,
          fc.double({ min: -0.2, max: 1.2, noNaN: true }),
          fc.double({ min: -25, max: 25, noNaN: true }),
          (c, u, t) => {
            const cs = build(c),
              L = scaleOf(cs),
              f = fitFlightpath(cs);
            const S = at(f, u),
              p = f.toMap(S, t),
              q = f.toImage(p.X, p.Y);
            expect(Math.hypot(q.S - S, q.t - t) / L).toBeLessThan(1e-9);
          },
        ),
        { numRuns: 30 },
      );
    },
    FITS_TIMEOUT,
  );

  it(
    "is continuous in S: no step at the controls, the heading knots or the ends",
    () => {
      fc.assert(
        fc.property(caseArb, fc.double({ min: -25, max: 25, noNaN: true }), (c, t) => {
          const cs = build(c),
            f = fitFlightpath(cs),
            span = f.range[1] - f.range[0];
          // Where a piece could end: every control, the thirds and halves between them, the range's ends.
          const Ss = [...new Set(cs.map((x) => x.S))].sort((p, q) => p - q);
          const joints = [
            ...f.range,
            ...Ss,
            ...Ss.slice(1).flatMap((s, i) => [1 / 3, 1 / 2, 2 / 3].map((w) => Ss[i]! + w * (s - Ss[i]!))),
          ];
          const gap = (S: number, h: number) => {
            const p = f.toMap(S - h, t),
              q = f.toMap(S + h, t);
            return Math.hypot(q.X - p.X, q.Y - p.Y) / (2 * h);
          };
          for (const S of joints) {
            // A step J shows as J / 2h, ten times as much at h as at 10 h; a smooth map's rate stays put. This finds a step of 2e-5 km.
            const near = gap(S, 1e-6 * span),
              wide = gap(S, 1e-5 * span);
            expect(near, `S = ${S}`).toBeLessThan(1.05 * wide + 1e-6);
          }
        }),
        { numRuns: 30 },
      );
    },
    FITS_TIMEOUT,
  );
});
