import { describe, expect, it } from "vitest";
import { type System, solveSystem } from "../../src/geometry/flightpath/system";
import { type BandedSystem, solveBanded } from "../../src/geometry/flightpath/system-banded";
import { localBasis } from "../../src/geometry/spline-basis";
import { roughnessMatrix, splineAt, splineSecondDerivatives } from "../../src/geometry/spline";
import { segmentIndex } from "../../src/geometry/controls";
import { seededRng } from "../../src/sim";

/** One random problem as both systems: system.ts's cardinal (dense) one and the banded one. */
function randomSystems(seed: number, m: number, n: number, q: number) {
  const rng = seededRng(seed, 0);
  const xs = new Float64Array(m);
  for (let i = 1; i < m; i++) xs[i] = xs[i - 1]! + rng.uniform(0.3, 1.7);
  const S = Float64Array.from({ length: n }, (_, i) => (i < m ? xs[i]! : rng.uniform(-0.5, xs[m - 1]! + 0.5)));
  const t = Float64Array.from(S, () => rng.uniform(-1, 1));
  const X = Float64Array.from(S, (s) => s + rng.gaussian(0.1)),
    Y = Float64Array.from(S, (s) => 0.1 * s * s + rng.gaussian(0.1));
  const dx = Float64Array.from({ length: q * n }, () => rng.uniform(-1, 1)),
    dy = Float64Array.from({ length: q * n }, () => rng.uniform(-1, 1));
  const fx = Float64Array.from(S, () => rng.uniform(-0.2, 0.2)),
    fy = Float64Array.from(S, () => rng.uniform(-0.2, 0.2));
  // The cardinal basis, column by column: the spline through a unit knot value.
  const W = new Float64Array(n * m),
    e = new Float64Array(m),
    out = new Float64Array(2);
  for (let j = 0; j < m; j++) {
    e.fill(0);
    e[j] = 1;
    const g = splineSecondDerivatives(xs, e);
    for (let i = 0; i < n; i++) {
      splineAt(xs, e, g, segmentIndex(xs, S[i]!), S[i]!, out, 0);
      W[i * m + j] = out[0]!;
    }
  }
  const dense: System = { m, q, W, t, X, Y, dx, dy, fx, fy, K: roughnessMatrix(xs) };
  const basis = localBasis(xs);
  const first = new Int32Array(n),
    weights = new Float64Array(n * basis.width);
  for (let i = 0; i < n; i++) first[i] = basis.weights(S[i]!, segmentIndex(xs, S[i]!), weights, i * basis.width);
  const banded: BandedSystem = { basis, q, first, weights, t, X, Y, dx, dy, fx, fy, R: basis.roughness() };
  return { dense, banded };
}

describe("the banded solve against system.ts's dense one", () => {
  for (const [m, n, q] of [
    [2, 6, 1],
    [3, 9, 2],
    [4, 12, 0],
    [5, 14, 3],
    [12, 30, 2],
    [40, 100, 3],
  ] as const) {
    for (const mu of [1e-6, 1e-2, 10]) {
      it(`m = ${m}, n = ${n}, q = ${q}, μ = ${mu}: solution, residuals, edf, β covariance, hat blocks`, () => {
        const { dense, banded } = randomSystems(1000 * m + q, m, n, q);
        const sd = solveSystem(dense, mu, true)!,
          sb = solveBanded(banded, mu)!;
        const d = 2 * m + q;
        const scale = Math.max(...sd.u.map(Math.abs));
        for (let k = 0; k < d; k++) expect(Math.abs(sb.u[k]! - sd.u[k]!), `u[${k}]`).toBeLessThan(1e-9 * scale);
        expect(Math.abs(sb.rss - sd.rss)).toBeLessThan(1e-9 * Math.max(sd.rss, 1e-12));
        expect(Math.abs(sb.edf() - sd.edf!)).toBeLessThan(1e-9 * d);
        const inv = sd.factor.inverse();
        for (let k = 0; k < q; k++) {
          for (let l = 0; l < q; l++) {
            const ref = inv[(2 * m + k) * d + 2 * m + l]!;
            expect(Math.abs(sb.betaCovariance[k * q + l]! - ref)).toBeLessThan(
              1e-9 * Math.abs(inv[(2 * m + k) * (d + 1)]!),
            );
          }
        }
        // Each control's rows a_x, a_y of the design, and aᵀ N⁻¹ a from the dense inverse.
        const h = sb.hat(),
          { W, t, dx, dy } = dense;
        for (let i = 0; i < n; i++) {
          const ax = new Float64Array(d),
            ay = new Float64Array(d);
          for (let r = 0; r < m; r++) {
            ax[r] = W[i * m + r]!;
            ay[m + r] = W[i * m + r]!;
          }
          for (let k = 0; k < q; k++) {
            ax[2 * m + k] = t[i]! * dx[k * n + i]!;
            ay[2 * m + k] = t[i]! * dy[k * n + i]!;
          }
          const form = (a: Float64Array, b: Float64Array) => {
            let v = 0;
            for (let r = 0; r < d; r++) for (let c = 0; c < d; c++) v += a[r]! * inv[r * d + c]! * b[c]!;
            return v;
          };
          expect(Math.abs(h.hxx[i]! - form(ax, ax))).toBeLessThan(1e-9);
          expect(Math.abs(h.hxy[i]! - form(ax, ay))).toBeLessThan(1e-9);
          expect(Math.abs(h.hyy[i]! - form(ay, ay))).toBeLessThan(1e-9);
        }
      });
    }
  }

  it("refuses a system whose offsets the controls do not determine", () => {
    // Every t zero: the β columns vanish, and both solvers say so.
    const { dense, banded } = randomSystems(5, 6, 15, 2);
    const zero = { t: new Float64Array(15) };
    expect(solveSystem({ ...dense, ...zero }, 1e-3, false)).toBeUndefined();
    expect(solveBanded({ ...banded, ...zero }, 1e-3)).toBeUndefined();
  });
});
