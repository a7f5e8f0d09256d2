import { type BandedFactor, bandedCholesky, PIVOT_FLOOR } from "../banded";
import type { LocalBasis } from "../spline-basis";
import type { Solution, SystemRows } from "./system";
import { BandedSolved, schurSolve } from "./system-banded-solved";

/**
 * system.ts's linear step in the local basis (spline-basis.ts): the same penalised least squares,
 *   X_i = Σ_a φ_a(S_i) cx_a + t_i (fixed_i + Σ_q β_q d_q,i)   (and Y with cy)
 * plus μ (cxᵀ R cx + cyᵀ R cy), whose normal equations are two copies of one banded matrix
 * A = ΦᵀΦ + μR (x and y) bordered by the q columns of β that couple them:
 *   N = [A 0 Cx; 0 A Cy; Cxᵀ Cyᵀ E].
 * Solved by one banded Cholesky of A and the q x q Schur complement S = E - Cxᵀ A⁻¹ Cx - Cyᵀ A⁻¹ Cy,
 * in O(n + m). The pivots are those the dense Cholesky of the Jacobi-scaled N would meet in this
 * basis, so the condition estimate and log-determinant mean what spd.ts's do.
 */
export interface BandedSystem extends SystemRows {
  readonly kind: "banded";
  readonly basis: LocalBasis;
  /** Per control, the first basis function nonzero at its S, and the basis.width weights there. */
  readonly first: Int32Array;
  readonly weights: Float64Array;
  /** The roughness band (basis.roughness()). */
  readonly R: Float64Array;
}

/** A solved banded system, with its local basis coefficients (system-banded-solved.ts holds it). */
export interface BandedSolution extends Solution {
  /** [cx (m), cy (m)]. */
  readonly coef: Float64Array;
}

/** Factor the small SPD matrix (q x q, unscaled) in place; its pivots, or undefined when singular. */
function smallCholesky(S: Float64Array, q: number): Float64Array | undefined {
  const piv = new Float64Array(q);
  for (let j = 0; j < q; j++) {
    let sum = S[j * q + j]!;
    for (let k = 0; k < j; k++) sum -= S[j * q + k]! ** 2;
    if (!(sum > PIVOT_FLOOR)) return undefined;
    const d = Math.sqrt(sum);
    S[j * q + j] = d;
    piv[j] = d;
    for (let i = j + 1; i < q; i++) {
      let v = S[i * q + j]!;
      for (let k = 0; k < j; k++) v -= S[i * q + k]! * S[j * q + k]!;
      S[i * q + j] = v / d;
    }
  }
  return piv;
}

/** A = ΦᵀΦ + μR, banded: the path's block of the normal equations, the same for x and y. */
function pathBlock(sys: BandedSystem, mu: number): Float64Array {
  const { basis, first, weights, R } = sys;
  const n = first.length,
    m = basis.m,
    w = basis.width;
  const A = new Float64Array(m * w);
  for (let i = 0; i < n; i++) {
    const j0 = first[i]!,
      o = i * w;
    for (let a = 0; a < w; a++) {
      const wa = weights[o + a]!,
        r = j0 + a;
      for (let b = 0; b <= a; b++) A[r * w + a - b]! += wa * weights[o + b]!;
    }
  }
  for (let k = 0; k < m * w; k++) A[k]! += mu * R[k]!;
  return A;
}

/**
 * A's factor by smoothing weight, for each basis-weights array: A depends on the controls' S and
 * the weight only, not on the directions, so the direction iteration factors it once.
 */
const pathFactors = new WeakMap<Float64Array, Map<number, BandedFactor | undefined>>();

function pathFactor(sys: BandedSystem, mu: number): BandedFactor | undefined {
  let byMu = pathFactors.get(sys.weights);
  if (!byMu) pathFactors.set(sys.weights, (byMu = new Map()));
  if (!byMu.has(mu)) byMu.set(mu, bandedCholesky(pathBlock(sys, mu), sys.basis.m, sys.basis.width - 1));
  return byMu.get(mu);
}

/** The border of the normal equations, which the directions set: Cx, Cy (m x q), E (q x q), and the right sides. */
function assemble(sys: BandedSystem) {
  const { basis, q, first, weights, t, X, Y, dx, dy, fx, fy } = sys;
  const n = t.length,
    m = basis.m,
    w = basis.width;
  const Cx = new Float64Array(m * q),
    Cy = new Float64Array(m * q),
    E = new Float64Array(q * q),
    rhs = new Float64Array(2 * m + q);
  const gx = new Float64Array(q),
    gy = new Float64Array(q);
  for (let i = 0; i < n; i++) {
    const j0 = first[i]!,
      o = i * w,
      ti = t[i]!;
    const yx = X[i]! - ti * fx[i]!,
      yy = Y[i]! - ti * fy[i]!;
    for (let k = 0; k < q; k++) {
      gx[k] = ti * dx[k * n + i]!;
      gy[k] = ti * dy[k * n + i]!;
    }
    for (let a = 0; a < w; a++) {
      const wa = weights[o + a]!,
        r = j0 + a;
      rhs[r]! += wa * yx;
      rhs[m + r]! += wa * yy;
      for (let k = 0; k < q; k++) {
        Cx[r * q + k]! += wa * gx[k]!;
        Cy[r * q + k]! += wa * gy[k]!;
      }
    }
    for (let k = 0; k < q; k++) {
      rhs[2 * m + k]! += gx[k]! * yx + gy[k]! * yy;
      for (let l = 0; l < q; l++) E[k * q + l]! += gx[k]! * gx[l]! + gy[k]! * gy[l]!;
    }
  }
  return { Cx, Cy, E, rhs };
}

/** A = ΦᵀΦ + μR factored, Z = A⁻¹ C (m x q, x then y), the Schur complement factored (Jacobi-scaled by sb). */
export interface Factored {
  readonly fa: BandedFactor;
  readonly Zx: Float64Array;
  readonly Zy: Float64Array;
  readonly S: Float64Array;
  readonly sb: Float64Array;
  readonly condition: number;
  /** log det N: A's twice, and the Schur complement's (unscaled). */
  readonly logDet: number;
}

/** Factor the bordered matrix; undefined when it is singular. */
function factor(sys: BandedSystem, mu: number, blocks: ReturnType<typeof assemble>): Factored | undefined {
  const { basis, q } = sys;
  const m = basis.m;
  const { Cx, Cy, E } = blocks;
  const fa = pathFactor(sys, mu);
  if (!fa) return undefined;
  const col = new Float64Array(m);
  const Zx = new Float64Array(m * q),
    Zy = new Float64Array(m * q);
  for (let side = 0; side < 2; side++) {
    const C = side === 0 ? Cx : Cy,
      Z = side === 0 ? Zx : Zy;
    for (let k = 0; k < q; k++) {
      for (let r = 0; r < m; r++) col[r] = C[r * q + k]!;
      fa.solveInPlace(col);
      for (let r = 0; r < m; r++) Z[r * q + k] = col[r]!;
    }
  }
  // The Schur complement, Jacobi-scaled by E's diagonal (N's, for the β unknowns).
  const sb = new Float64Array(q);
  for (let k = 0; k < q; k++) {
    if (!(E[k * q + k]! > 0)) return undefined;
    sb[k] = 1 / Math.sqrt(E[k * q + k]!);
  }
  const S = new Float64Array(q * q);
  for (let k = 0; k < q; k++) {
    for (let l = 0; l < q; l++) {
      let v = E[k * q + l]!;
      for (let r = 0; r < m; r++) v -= Cx[r * q + k]! * Zx[r * q + l]! + Cy[r * q + k]! * Zy[r * q + l]!;
      S[k * q + l] = v * sb[k]! * sb[l]!;
    }
  }
  const piv = smallCholesky(S, q);
  if (!piv) return undefined;
  let minPivot = fa.minPivot,
    maxPivot = fa.maxPivot,
    logDet = 2 * fa.logDet;
  for (let k = 0; k < q; k++) {
    minPivot = Math.min(minPivot, piv[k]!);
    maxPivot = Math.max(maxPivot, piv[k]!);
    logDet += 2 * Math.log(piv[k]! / sb[k]!);
  }
  return { fa, Zx, Zy, S, sb, condition: (maxPivot / minPivot) ** 2, logDet };
}

/** Block elimination: the path for β = 0, then β from the Schur complement, then the path's share of β. */
function eliminate(sys: BandedSystem, f: Factored, blocks: ReturnType<typeof assemble>) {
  const { q } = sys,
    m = sys.basis.m;
  const { Cx, Cy, rhs } = blocks;
  const coef = rhs.slice(0, 2 * m);
  f.fa.solveInPlace(coef, 0);
  f.fa.solveInPlace(coef, m);
  const beta = rhs.slice(2 * m);
  for (let k = 0; k < q; k++) {
    for (let r = 0; r < m; r++) beta[k]! -= Cx[r * q + k]! * coef[r]! + Cy[r * q + k]! * coef[m + r]!;
  }
  schurSolve(f, beta);
  for (let r = 0; r < m; r++) {
    for (let k = 0; k < q; k++) {
      coef[r]! -= f.Zx[r * q + k]! * beta[k]!;
      coef[m + r]! -= f.Zy[r * q + k]! * beta[k]!;
    }
  }
  return { coef, beta };
}

/** Build and solve the banded normal equations; undefined when they are singular. */
export function solveBanded(sys: BandedSystem, mu: number): BandedSolution | undefined {
  const blocks = assemble(sys);
  const f = factor(sys, mu, blocks);
  if (!f) return undefined;
  const { coef, beta } = eliminate(sys, f, blocks);
  return new BandedSolved(sys, f, coef, beta);
}
