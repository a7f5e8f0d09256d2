import fc from "fast-check";
import { describe, expect, it } from "vitest";
import { type Control, FitError, type Transform } from "../../../src/geometry";
import { fitAffine, fitHelmert } from "../../../src/geometry/compare";

/**
 * 3-9 controls at distinct whole-unit strip points of a 100 x 50 strip, mapped by a smooth
 * curved map with a random wobble of up to 2 units. Draws the fit warns about (nearly
 * collinear) are skipped: the properties are about well-posed fits.
 */
const controlSet = fc
  .uniqueArray(
    fc.record({
      S: fc.integer({ min: 0, max: 100 }),
      t: fc.integer({ min: -25, max: 25 }),
      dx: fc.integer({ min: -200, max: 200 }),
      dy: fc.integer({ min: -200, max: 200 }),
    }),
    { minLength: 3, maxLength: 9, selector: (p) => `${p.S},${p.t}` },
  )
  .map((ps) =>
    ps.map((p, i): Control => ({
      id: `c${i}`, S: p.S, t: p.t,
      X: 300 + 0.9 * p.S - 0.3 * p.t + 0.002 * p.S * p.S + p.dx / 100,
      Y: -40 + 0.3 * p.S + 0.95 * p.t + p.dy / 100,
    })),
  );
const shift = fc.double({ min: -1e5, max: 1e5, noNaN: true });
const query = fc.tuple(fc.double({ min: -10, max: 110, noNaN: true }), fc.double({ min: -30, max: 30, noNaN: true }));

/** The fit, or a skipped case for a degenerate or ill-conditioned draw. */
function fitOrSkip(fit: (c: Control[]) => Transform, cs: Control[]): Transform {
  let f: Transform | undefined;
  try {
    f = fit(cs);
  } catch (e) {
    if (!(e instanceof FitError)) throw e;
  }
  fc.pre(f !== undefined && f.diagnostics.warnings.length === 0);
  return f!;
}

const fits = { helmert: fitHelmert, affine: fitAffine } as const;

describe.each(Object.entries(fits))("%s equivariance", (_name, fit) => {
  it("translating the map controls translates every output by the same amount", () => {
    fc.assert(
      fc.property(controlSet, shift, shift, query, (cs, dx, dy, [S, t]) => {
        const a = fitOrSkip(fit, cs);
        const b = fitOrSkip(fit, cs.map((c) => ({ ...c, X: c.X + dx, Y: c.Y + dy })));
        const tol = 1e-9 * (500 + Math.abs(dx) + Math.abs(dy));
        const qa = a.toMap(S, t), qb = b.toMap(S, t);
        expect(qb).toBeNearPoint({ X: qa.X + dx, Y: qa.Y + dy }, tol);
        const pb = b.toImage(qa.X + dx, qa.Y + dy);
        expect(Math.abs(pb.S - S) + Math.abs(pb.t - t)).toBeLessThanOrEqual(tol);
        expect(b.diagnostics.condition).toBeCloseTo(a.diagnostics.condition, 6);
      }),
      { numRuns: 200 },
    );
  });

  it("translating the strip controls and the query together changes nothing", () => {
    fc.assert(
      fc.property(controlSet, shift, shift, query, (cs, dS, dt, [S, t]) => {
        const a = fitOrSkip(fit, cs);
        const b = fitOrSkip(fit, cs.map((c) => ({ ...c, S: c.S + dS, t: c.t + dt })));
        const tol = 1e-9 * (500 + Math.abs(dS) + Math.abs(dt));
        expect(b.toMap(S + dS, t + dt)).toBeNearPoint(a.toMap(S, t), tol);
        expect(b.range[0]).toBeCloseTo(a.range[0] + dS, 6);
        expect(b.diagnostics.condition).toBeCloseTo(a.diagnostics.condition, 6);
      }),
      { numRuns: 200 },
    );
  });
});

describe("helmert rotation equivariance", () => {
  it("rotating the map controls about the origin rotates every output", () => {
    fc.assert(
      fc.property(controlSet, fc.double({ min: -Math.PI, max: Math.PI, noNaN: true }), query, (cs, th, [S, t]) => {
        const c = Math.cos(th), s = Math.sin(th);
        const a = fitOrSkip(fitHelmert, cs);
        const b = fitOrSkip(fitHelmert, cs.map((p) => ({ ...p, X: c * p.X - s * p.Y, Y: s * p.X + c * p.Y })));
        const q = a.toMap(S, t);
        expect(b.toMap(S, t)).toBeNearPoint({ X: c * q.X - s * q.Y, Y: s * q.X + c * q.Y }, 1e-9 * 500);
        expect(b.diagnostics.k).toBeCloseTo(a.diagnostics.k, 9);
      }),
      { numRuns: 200 },
    );
  });
});
