import { describe, expect, it } from "vitest";
import type { Affine } from "../../../src/geometry/compare/affine-map";
import { type Forward, newtonInverse } from "../../../src/geometry/compare/newton";

const POINTS = 66; // the 11 x 6 grid below

/** One ulp of x. */
const ulp = (x: number) => 2 ** (Math.floor(Math.log2(Math.abs(x))) - 52);

/**
 * An affine map at UTM-size coordinates whose output is rounded to multiples of 4 ulps, as an
 * evaluation that loses two bits to cancellation is (the uncentred polynomial fits lost more).
 * A target 1 ulp off that grid can never be hit exactly, and each Newton step from a residual
 * of ulps is ~1e-9, above the 1e-10 step tolerance of a 100-unit strip.
 */
function coarseForward(f: Affine): Forward {
  const grid = (v: number) => Math.round(v / (4 * ulp(v))) * 4 * ulp(v);
  return (S, t, w, jac) => {
    const s = S - f.S0,
      u = t - f.t0;
    w[0] = grid(f.X0 + f.a * s + f.b * u);
    w[1] = grid(f.Y0 + f.c * s + f.d * u);
    if (jac) w.set([f.a, f.b, f.c, f.d], 2);
  };
}

describe("newtonInverse", () => {
  const f: Affine = { S0: 50, t0: 0, X0: 5.5e6, Y0: 7.65e6, a: 0.9, b: -0.3, c: 0.3, d: 0.95 };
  const forward = coarseForward(f);

  it("stops within a few ulps of the map coordinates when the residual can get no smaller", () => {
    const out = new Float64Array(2),
      w = new Float64Array(6);
    let worst = 0,
      n = 0;
    for (let S = 0; S <= 100; S += 10) {
      for (let t = -25; t <= 25; t += 10) {
        forward(S, t, w, false);
        const X = w[0]! + ulp(w[0]!),
          Y = w[1]! - ulp(w[1]!);
        const ok = newtonInverse(forward, f, 100, X, Y, out, w);
        expect(ok).toBe(true);
        n++;
        worst = Math.max(worst, Math.abs(out[0]! - S), Math.abs(out[1]! - t));
      }
    }
    // A few ulps of 7.65e6 (9.3e-10 each), over k ~ 1.
    expect(worst).toBeLessThan(1e-8);
    expect(n).toBe(POINTS);
  });

  it("still converges to the step tolerance at small coordinates, where the residual can reach 0", () => {
    const g: Affine = { ...f, X0: 300, Y0: -40 };
    const fw: Forward = (S, t, w) => {
      const s = S - g.S0,
        u = t - g.t0;
      w.set([g.X0 + g.a * s + g.b * u + 1e-3 * s * s, g.Y0 + g.c * s + g.d * u, g.a + 2e-3 * s, g.b, g.c, g.d]);
    };
    const out = new Float64Array(2),
      w = new Float64Array(6);
    fw(80, 7, w, true);
    expect(newtonInverse(fw, g, 100, w[0]!, w[1]!, out, w)).toBe(true);
    expect(Math.abs(out[0]! - 80) + Math.abs(out[1]! - 7)).toBeLessThan(1e-12 * 100);
  });
});
