import fc from "fast-check";
import { describe, expect, it } from "vitest";
import { lstsq, RANK_RCOND, svdJacobi } from "../../../src/geometry/compare";

describe("lstsq (one-sided Jacobi SVD)", () => {
  it("fits a line through three points exactly (the JSDoc example)", () => {
    const r = lstsq(Float64Array.of(1, 0, 1, 1, 1, 2), 3, 2, [Float64Array.of(1, 3, 5)]);
    expect(r.x[0]![0]).toBeCloseTo(1, 14);
    expect(r.x[0]![1]).toBeCloseTo(2, 14);
    expect(r.rank).toBe(2);
  });

  it("reports the 2-norm condition number: a diagonal matrix gives max / min", () => {
    const r = lstsq(Float64Array.of(1e3, 0, 0, 0, 2, 0, 0, 0, 0.5), 3, 3, []);
    expect(r.condition).toBeCloseTo(2e3, 9);
    expect(Array.from(r.sigma)).toEqual([1e3, 2, 0.5]);
  });

  it("finds the rank of a matrix with dependent columns, and gives the minimum-norm solution", () => {
    // Columns 1 and 2 equal: x1 + x2 is fixed, the minimum-norm split is equal halves.
    const r = lstsq(Float64Array.of(1, 1, 0, 2, 2, 1, 3, 3, 5), 3, 3, [Float64Array.of(2, 5, 11)]);
    expect(r.rank).toBe(2);
    expect(r.condition).toBeGreaterThan(1 / RANK_RCOND);
    expect(r.x[0]![0]).toBeCloseTo(r.x[0]![1]!, 12);
  });

  it("satisfies the normal equations A^T (A x - b) = 0 on random tall systems", () => {
    // Entries -10..10 in steps of 0.01: realistic magnitudes, no denormals.
    const entries = (k: number) =>
      fc
        .array(fc.integer({ min: -1000, max: 1000 }), { minLength: k, maxLength: k })
        .map((v) => Float64Array.from(v, (x) => x / 100));
    const system = fc
      .integer({ min: 1, max: 6 })
      .chain((n) =>
        fc
          .integer({ min: n, max: n + 8 })
          .chain((m) => fc.tuple(fc.constant(m), fc.constant(n), entries(m * n), entries(m))),
      );
    fc.assert(
      fc.property(system, ([m, n, a, b]) => {
        const r = lstsq(a, m, n, [b]);
        fc.pre(r.rank === n && r.condition < 1e6);
        const x = r.x[0]!;
        const res = Array.from(
          { length: m },
          (_, i) => a.slice(i * n, i * n + n).reduce((s, v, j) => s + v * x[j]!, 0) - b[i]!,
        );
        let scale = 0;
        for (const v of a) scale = Math.max(scale, Math.abs(v));
        // Backward-stable: the gradient is rounding-sized (passes at 1e-14; a decade of margin).
        for (let j = 0; j < n; j++) {
          let g = 0;
          for (let i = 0; i < m; i++) g += a[i * n + j]! * res[i]!;
          expect(Math.abs(g)).toBeLessThanOrEqual(1e-13 * scale * scale * (1 + Math.hypot(...b)) * r.condition);
        }
      }),
      { numRuns: 200 },
    );
  });

  it("reconstructs A = U diag(sigma) V^T", () => {
    const a = Float64Array.of(4, 1, -2, 3, 0, 5, 1, 1, 7, 2, -3, 0.5);
    const { u, sigma, v } = svdJacobi(a, 4, 3);
    for (let i = 0; i < 4; i++) {
      for (let j = 0; j < 3; j++) {
        let s = 0;
        for (let k = 0; k < 3; k++) s += u[k * 4 + i]! * sigma[k]! * v[k * 3 + j]!;
        expect(s).toBeCloseTo(a[i * 3 + j]!, 12);
      }
    }
  });

  it("refuses shapes it does not handle", () => {
    expect(() => svdJacobi(new Float64Array(6), 2, 3)).toThrow(/m >= n/);
    expect(() => lstsq(new Float64Array(5), 3, 2, [])).toThrow(/expected 3 x 2/);
    expect(() => lstsq(new Float64Array(6), 3, 2, [new Float64Array(2)])).toThrow(/expected 3/);
  });
});
