import { describe, expect, it } from "vitest";
import { localBasis } from "../../src/geometry/spline-basis";
import { roughnessMatrix, splineAt, splineSecondDerivatives } from "../../src/geometry/spline";
import { segmentIndex } from "../../src/geometry/controls";
import { seededRng } from "../../src/sim";

const randomKnots = (seed: number, m: number, tiny = false) => {
  const rng = seededRng(seed, 0);
  const x = new Float64Array(m);
  x[0] = rng.uniform(-5, 5);
  for (let i = 1; i < m; i++) x[i] = x[i - 1]! + (tiny && i === 2 ? 1e-6 : rng.uniform(0.05, 3));
  return x;
};

describe("the local basis spans spline.ts's parabolic-runout space", () => {
  for (const m of [2, 3, 4, 5, 6, 11, 40]) {
    it(`m = ${m}: any coefficients give the spline.ts spline through their knot values, with its roughness`, () => {
      for (const tiny of m > 3 ? [false, true] : [false]) {
        const x = randomKnots(m, m, tiny);
        const B = localBasis(x),
          rng = seededRng(m, 1);
        const c = Float64Array.from({ length: m }, () => rng.uniform(-1, 1));
        const p = new Float64Array(m);
        B.knotValues(c, 0, p);
        const g = splineSecondDerivatives(x, p);
        const w = new Float64Array(B.width),
          out = new Float64Array(2);
        let worst = 0;
        // Inside, at the knots and beyond both ends (the run-outs and the lines past them).
        const at = [
          ...x,
          x[0]! - 2,
          x[m - 1]! + 3,
          ...Array.from({ length: 200 }, () => rng.uniform(x[0]! - 1, x[m - 1]! + 1)),
        ];
        for (const s of at) {
          const j = segmentIndex(x, s),
            j0 = B.weights(s, j, w, 0);
          let v = 0;
          for (let k = 0; k < B.width; k++) v += w[k]! * c[j0 + k]!;
          splineAt(x, p, g, j, s, out, 0);
          worst = Math.max(worst, Math.abs(v - out[0]!));
        }
        expect(worst).toBeLessThan(1e-12 * (tiny ? 1e6 : 1));
        // ∫P''² from spline.ts's second derivatives (P'' linear between them), and from its K
        // where the knots are not near-coincident (a 1e-6 interval costs K's entries 12 digits).
        const R = B.roughness(),
          K = roughnessMatrix(x);
        let banded = 0,
          dense = 0,
          exact = 0;
        for (let i = 0; i < m; i++) {
          for (let k = 0; k < B.width && k <= i; k++)
            banded += (k === 0 ? 1 : 2) * c[i]! * c[i - k]! * R[i * B.width + k]!;
          for (let j = 0; j < m; j++) dense += p[i]! * K[i * m + j]! * p[j]!;
          if (i + 1 < m) exact += ((x[i + 1]! - x[i]!) * (g[i]! ** 2 + g[i]! * g[i + 1]! + g[i + 1]! ** 2)) / 3;
        }
        expect(Math.abs(banded - exact)).toBeLessThanOrEqual(1e-9 * Math.max(exact, 1e-12));
        if (!tiny) expect(Math.abs(banded - dense)).toBeLessThanOrEqual(1e-9 * Math.max(exact, 1e-12));
        if (m > 2) expect(exact).toBeGreaterThan(0);
      }
    });
  }

  it("is a partition of unity that reproduces lines, with no roughness for them", () => {
    const x = randomKnots(7, 9),
      B = localBasis(x),
      w = new Float64Array(B.width);
    const rng = seededRng(7, 2);
    for (let r = 0; r < 50; r++) {
      const s = rng.uniform(x[0]!, x[8]!),
        j0 = B.weights(s, segmentIndex(x, s), w, 0);
      expect(w.reduce((a, b) => a + b, 0)).toBeCloseTo(1, 14);
      expect(j0).toBeGreaterThanOrEqual(0);
      expect(j0 + B.width).toBeLessThanOrEqual(9);
    }
    // The line's coefficients are its values at the Greville abscissae; its roughness is zero
    // whatever they are, so check R·1 = 0 (constants) directly.
    const R = B.roughness(),
      ones = new Float64Array(9);
    for (let i = 0; i < 9; i++) {
      for (let k = 0; k < B.width && k <= i; k++) {
        ones[i]! += R[i * B.width + k]!;
        if (k > 0) ones[i - k]! += R[i * B.width + k]!;
      }
    }
    for (const v of ones) expect(Math.abs(v)).toBeLessThan(1e-10);
  });
});
