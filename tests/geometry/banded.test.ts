import { describe, expect, it } from "vitest";
import { bandedCholesky } from "../../src/geometry/banded";
import { cholesky } from "../../src/geometry/spd";
import { seededRng } from "../../src/sim";

/** A random SPD matrix of order n and half-bandwidth b, banded and dense, with diagonals of mixed scale. */
function randomBanded(seed: number, n: number, b: number) {
  const rng = seededRng(seed, 0);
  const w = b + 1,
    band = new Float64Array(n * w),
    dense = new Float64Array(n * n);
  // M Mᵀ with M lower banded (half-bandwidth b / 2 rounded up) is SPD with half-bandwidth <= b.
  const h = Math.ceil(b / 2),
    M = new Float64Array(n * n);
  for (let i = 0; i < n; i++) {
    const s = 10 ** rng.uniform(-3, 3);
    for (let k = Math.max(0, i - h); k <= i; k++) M[i * n + k] = s * (k === i ? 1 + rng.next() : rng.uniform(-1, 1));
  }
  for (let i = 0; i < n; i++) {
    for (let j = Math.max(0, i - b); j <= i; j++) {
      let v = 0;
      for (let k = 0; k < n; k++) v += M[i * n + k]! * M[j * n + k]!;
      band[i * w + i - j] = v;
      dense[i * n + j] = v;
      dense[j * n + i] = v;
    }
  }
  return { band, dense };
}

describe("banded Cholesky against the dense one", () => {
  for (const [n, b] of [
    [1, 0],
    [5, 1],
    [12, 3],
    [40, 3],
    [30, 5],
    [7, 6],
  ] as const) {
    it(`n = ${n}, half-bandwidth ${b}: solve, inverse band, pivots and log-determinant`, () => {
      const { band, dense } = randomBanded(100 * n + b, n, b);
      const fb = bandedCholesky(band, n, b)!,
        fd = cholesky(dense, n)!;
      const rng = seededRng(n + b, 1);
      const rhs = Float64Array.from({ length: n }, () => rng.uniform(-1, 1));
      const xd = fd.solve(rhs),
        xb = rhs.slice();
      fb.solveInPlace(xb);
      const big = Math.max(...xd.map(Math.abs));
      for (let i = 0; i < n; i++) expect(Math.abs(xb[i]! - xd[i]!)).toBeLessThanOrEqual(1e-10 * big);
      // The same pivots: the same condition estimate and log-determinant.
      expect(Math.abs((fb.maxPivot / fb.minPivot) ** 2 / fd.condition - 1)).toBeLessThan(1e-9);
      expect(Math.abs(fb.logDet - fd.logDet)).toBeLessThan(1e-9 * Math.max(1, Math.abs(fd.logDet)));
      const inv = fd.inverse(),
        ib = fb.inverseBand(),
        w = b + 1;
      for (let i = 0; i < n; i++) {
        for (let j = Math.max(0, i - b); j <= i; j++) {
          const ref = inv[i * n + j]!,
            tol = 1e-9 * Math.sqrt(Math.abs(inv[i * n + i]! * inv[j * n + j]!));
          expect(Math.abs(ib[i * w + i - j]! - ref)).toBeLessThanOrEqual(tol);
        }
      }
    });
  }

  it("refuses what the dense one refuses: a zero or negative diagonal, a singular matrix", () => {
    expect(bandedCholesky(Float64Array.from([1, 0, 0, 0]), 2, 1)).toBeUndefined();
    // [[1, 1], [1, 1]]: singular.
    expect(bandedCholesky(Float64Array.from([1, 0, 1, 1]), 2, 1)).toBeUndefined();
    expect(cholesky(Float64Array.from([1, 1, 1, 1]), 2)).toBeUndefined();
    // [[1, 2], [2, 1]]: indefinite.
    expect(bandedCholesky(Float64Array.from([1, 0, 1, 2]), 2, 1)).toBeUndefined();
  });
});
