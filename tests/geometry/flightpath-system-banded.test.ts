import { describe, expect, it } from "vitest";
import { deletions } from "../../src/geometry/flightpath/deletion";
import { type BandedSystem, solveBanded } from "../../src/geometry/flightpath/system-banded";
import { type DenseSystem, denseSystem, solveDense } from "../../src/geometry/flightpath/system-dense";
import { localBasis } from "../../src/geometry/spline-basis";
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
  // The cardinal basis, column by column (the spline through a unit knot value), as fits take it.
  const dense = denseSystem({ m, q, t, X, Y, dx, dy, fx, fy }, xs, S);
  const basis = localBasis(xs);
  const first = new Int32Array(n),
    weights = new Float64Array(n * basis.width);
  for (let i = 0; i < n; i++) first[i] = basis.weights(S[i]!, segmentIndex(xs, S[i]!), weights, i * basis.width);
  const banded: BandedSystem = {
    kind: "banded",
    m,
    basis,
    q,
    first,
    weights,
    t,
    X,
    Y,
    dx,
    dy,
    fx,
    fy,
    R: basis.roughness(),
  };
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
        const sd = solveDense(dense, mu)!,
          sb = solveBanded(banded, mu)!;
        const d = 2 * m + q;
        const scale = Math.max(...sd.u.map(Math.abs));
        for (let k = 0; k < d; k++) expect(Math.abs(sb.u[k]! - sd.u[k]!), `u[${k}]`).toBeLessThan(1e-9 * scale);
        expect(Math.abs(sb.rss - sd.rss)).toBeLessThan(1e-9 * Math.max(sd.rss, 1e-12));
        expect(Math.abs(sb.edf() - sd.edf())).toBeLessThan(1e-9 * d);
        const cd = sd.betaCovariance(),
          cb = sb.betaCovariance();
        for (let k = 0; k < q * q; k++)
          expect(Math.abs(cb[k]! - cd[k]!)).toBeLessThan(1e-9 * Math.max(...cd.map(Math.abs)));
        const hb = sb.hat(),
          hd = sd.hat();
        for (let i = 0; i < n; i++) {
          expect(Math.abs(hb.hxx[i]! - hd.hxx[i]!)).toBeLessThan(1e-9);
          expect(Math.abs(hb.hxy[i]! - hd.hxy[i]!)).toBeLessThan(1e-9);
          expect(Math.abs(hb.hyy[i]! - hd.hyy[i]!)).toBeLessThan(1e-9);
        }
        for (let k = 0; k < 2 * q * n; k++) expect(Math.abs(hb.beta[k]! - hd.beta[k]!)).toBeLessThan(1e-9 * scale);
      });
    }
  }

  it("deletes a control in closed form as a solve without its rows does (both solvers)", () => {
    const m = 9,
      n = 30,
      q = 2,
      mu = 1e-3;
    const { dense, banded } = randomSystems(77, m, n, q);
    for (const [sys, solve] of [
      [banded, (s: BandedSystem) => solveBanded(s, mu)],
      [dense, (s: DenseSystem) => solveDense(s, mu)],
    ] as const) {
      const full = (solve as (s: typeof sys) => ReturnType<typeof solveDense>)(sys)!;
      const del = deletions(full, q);
      // Every fifth control, and one at the end: solve again without its rows, predict it.
      for (const i of [0, 5, 10, 15, 20, 25, n - 1]) {
        const keep = (a: Float64Array, per = 1) =>
          Float64Array.from(
            { length: (n - 1) * per },
            (_, r) => a[Math.floor(r / (n - 1)) * n + (r % (n - 1)) + (r % (n - 1) >= i ? 1 : 0)]!,
          );
        const rows = {
          t: keep(sys.t),
          X: keep(sys.X),
          Y: keep(sys.Y),
          fx: keep(sys.fx),
          fy: keep(sys.fy),
          dx: keep(sys.dx, q),
          dy: keep(sys.dy, q),
        };
        let without: ReturnType<typeof solveDense>;
        let px: number, py: number;
        if (sys.kind === "banded") {
          const w = sys.basis.width,
            idx = Array.from({ length: n - 1 }, (_, r) => (r >= i ? r + 1 : r));
          const weights = new Float64Array((n - 1) * w);
          idx.forEach((j, r) => weights.set(sys.weights.subarray(j * w, (j + 1) * w), r * w));
          const sol = solveBanded({ ...sys, ...rows, first: Int32Array.from(idx, (j) => sys.first[j]!), weights }, mu)!;
          without = sol;
          px = py = 0;
          for (let a = 0; a < w; a++) {
            px += sys.weights[i * w + a]! * sol.coef[sys.first[i]! + a]!;
            py += sys.weights[i * w + a]! * sol.coef[m + sys.first[i]! + a]!;
          }
        } else {
          const W = Float64Array.from(
            { length: (n - 1) * m },
            (_, r) => sys.W[(Math.floor(r / m) + (Math.floor(r / m) >= i ? 1 : 0)) * m + (r % m)]!,
          );
          without = solveDense({ ...sys, ...rows, W }, mu)!;
          px = py = 0;
          for (let r = 0; r < m; r++) {
            px += sys.W[i * m + r]! * without.u[r]!;
            py += sys.W[i * m + r]! * without.u[m + r]!;
          }
        }
        for (let k = 0; k < q; k++) {
          px += without.u[2 * m + k]! * sys.t[i]! * sys.dx[k * n + i]!;
          py += without.u[2 * m + k]! * sys.t[i]! * sys.dy[k * n + i]!;
          expect(Math.abs(del.beta[q * i + k]! - without.u[2 * m + k]!)).toBeLessThan(1e-10);
        }
        px += sys.t[i]! * sys.fx[i]!;
        py += sys.t[i]! * sys.fy[i]!;
        expect(Math.abs(del.ex[i]! - (px - sys.X[i]!)), `${sys.kind} control ${i}`).toBeLessThan(1e-10);
        expect(Math.abs(del.ey[i]! - (py - sys.Y[i]!))).toBeLessThan(1e-10);
      }
    }
  });

  it("refuses a system whose offsets the controls do not determine", () => {
    // Every t zero: the β columns vanish, and both solvers say so.
    const { dense, banded } = randomSystems(5, 6, 15, 2);
    const zero = { t: new Float64Array(15) };
    expect(solveDense({ ...dense, ...zero }, 1e-3)).toBeUndefined();
    expect(solveBanded({ ...banded, ...zero }, 1e-3)).toBeUndefined();
  });
});
