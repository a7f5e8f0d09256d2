import { bandedCholesky, PIVOT_FLOOR } from "../banded";
import type { LocalBasis } from "../spline-basis";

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
export interface BandedSystem {
  readonly basis: LocalBasis;
  readonly q: number;
  /** Per control, the first basis function nonzero at its S, and the basis.width weights there. */
  readonly first: Int32Array;
  readonly weights: Float64Array;
  readonly t: Float64Array;
  readonly X: Float64Array;
  readonly Y: Float64Array;
  /** Directions of the β columns, per control: dx[q * n + i], dy[q * n + i]. */
  readonly dx: Float64Array;
  readonly dy: Float64Array;
  /** The fixed offset per unit t, per control. */
  readonly fx: Float64Array;
  readonly fy: Float64Array;
  /** The roughness band (basis.roughness()). */
  readonly R: Float64Array;
}

/** Per control, its 2 x 2 block of the hat matrix: [hxx hxy; hxy hyy]. */
export interface HatBlocks {
  readonly hxx: Float64Array;
  readonly hxy: Float64Array;
  readonly hyy: Float64Array;
  /** The β rows of N⁻¹ times the control's x and y rows: S⁻¹ (g - Zᵀφ), x then y (q each, 2q per control). */
  readonly beta: Float64Array;
}

/** A solved banded system. */
export interface BandedSolution {
  /** [px (knot values, m), py (m), β (q)], as system.ts's Solution. */
  readonly u: Float64Array;
  /** The local basis coefficients [cx (m), cy (m)]. */
  readonly coef: Float64Array;
  /** Fitted minus observed, per control: rx, ry. */
  readonly rx: Float64Array;
  readonly ry: Float64Array;
  readonly rss: number;
  /** (max / min pivot)² of the scaled factor, as spd.ts's condition. */
  readonly condition: number;
  readonly logDet: number;
  /** The β block of N⁻¹ (q x q, row-major): the covariance of β per unit noise variance. */
  readonly betaCovariance: Float64Array;
  /** The hat matrix's 2 x 2 diagonal blocks. */
  hat(): HatBlocks;
  /** Trace of the hat matrix: the effective number of parameters. */
  edf(): number;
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

/** Solve with smallCholesky's factor, in place. */
function smallSolve(L: Float64Array, q: number, v: Float64Array): void {
  for (let i = 0; i < q; i++) {
    let s = v[i]!;
    for (let k = 0; k < i; k++) s -= L[i * q + k]! * v[k]!;
    v[i] = s / L[i * q + i]!;
  }
  for (let i = q - 1; i >= 0; i--) {
    let s = v[i]!;
    for (let k = i + 1; k < q; k++) s -= L[k * q + i]! * v[k]!;
    v[i] = s / L[i * q + i]!;
  }
}

/** The normal equations' blocks: A's band (without the penalty), Cx, Cy (m x q), E (q x q), and the right sides. */
function assemble(sys: BandedSystem) {
  const { basis, q, first, weights, t, X, Y, dx, dy, fx, fy } = sys;
  const n = t.length,
    m = basis.m,
    w = basis.width;
  const A = new Float64Array(m * w),
    Cx = new Float64Array(m * q),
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
      for (let b = 0; b <= a; b++) A[r * w + a - b]! += wa * weights[o + b]!;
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
  return { A, Cx, Cy, E, rhs };
}

/** Build and solve the banded normal equations; undefined when they are singular. */
export function solveBanded(sys: BandedSystem, mu: number): BandedSolution | undefined {
  const { basis, q, first, weights, t, X, Y, dx, dy, fx, fy, R } = sys;
  const n = t.length,
    m = basis.m,
    w = basis.width;
  const { A, Cx, Cy, E, rhs } = assemble(sys);
  for (let k = 0; k < m * w; k++) A[k]! += mu * R[k]!;
  const fa = bandedCholesky(A, m, w - 1);
  if (!fa) return undefined;
  // Z = A⁻¹ C, column by column (x then y), stored m x q.
  const col = new Float64Array(m);
  const Zx = new Float64Array(m * q),
    Zy = new Float64Array(m * q);
  for (const [C, Z] of [
    [Cx, Zx],
    [Cy, Zy],
  ] as const) {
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
    logDet += 2 * Math.log(piv[k]!) - 2 * Math.log(sb[k]!);
  }
  /** Multiply v (q) by the unscaled S⁻¹ in place. */
  const sInv = (v: Float64Array) => {
    for (let k = 0; k < q; k++) v[k]! *= sb[k]!;
    smallSolve(S, q, v);
    for (let k = 0; k < q; k++) v[k]! *= sb[k]!;
  };
  // Block elimination: path for β = 0, then β from the Schur complement, then the path's share.
  const coef = rhs.slice(0, 2 * m);
  fa.solveInPlace(coef, 0);
  fa.solveInPlace(coef, m);
  const beta = rhs.slice(2 * m);
  for (let k = 0; k < q; k++) {
    for (let r = 0; r < m; r++) beta[k]! -= Cx[r * q + k]! * coef[r]! + Cy[r * q + k]! * coef[m + r]!;
  }
  sInv(beta);
  for (let r = 0; r < m; r++) {
    for (let k = 0; k < q; k++) {
      coef[r]! -= Zx[r * q + k]! * beta[k]!;
      coef[m + r]! -= Zy[r * q + k]! * beta[k]!;
    }
  }
  const u = new Float64Array(2 * m + q);
  basis.knotValues(coef, 0, u);
  basis.knotValues(coef, m, u.subarray(m));
  u.set(beta, 2 * m);
  const rx = new Float64Array(n),
    ry = new Float64Array(n);
  let rss = 0;
  for (let i = 0; i < n; i++) {
    const j0 = first[i]!,
      o = i * w,
      ti = t[i]!;
    let vx = ti * fx[i]!,
      vy = ti * fy[i]!;
    for (let a = 0; a < w; a++) {
      vx += weights[o + a]! * coef[j0 + a]!;
      vy += weights[o + a]! * coef[m + j0 + a]!;
    }
    for (let k = 0; k < q; k++) {
      vx += beta[k]! * ti * dx[k * n + i]!;
      vy += beta[k]! * ti * dy[k * n + i]!;
    }
    rx[i] = vx - X[i]!;
    ry[i] = vy - Y[i]!;
    rss += rx[i]! ** 2 + ry[i]! ** 2;
  }
  const betaCovariance = new Float64Array(q * q);
  const e = new Float64Array(q);
  for (let l = 0; l < q; l++) {
    e.fill(0);
    e[l] = 1;
    sInv(e);
    for (let k = 0; k < q; k++) betaCovariance[k * q + l] = e[k]!;
  }
  let hatBlocks: HatBlocks | undefined;
  const hat = (): HatBlocks => {
    if (hatBlocks) return hatBlocks;
    const inv = fa.inverseBand();
    const hxx = new Float64Array(n),
      hxy = new Float64Array(n),
      hyy = new Float64Array(n),
      hb = new Float64Array(2 * q * n);
    const vx = new Float64Array(q),
      vy = new Float64Array(q);
    for (let i = 0; i < n; i++) {
      const j0 = first[i]!,
        o = i * w,
        ti = t[i]!;
      let h0 = 0;
      for (let a = 0; a < w; a++) {
        const wa = weights[o + a]!;
        h0 += wa * wa * inv[(j0 + a) * w]!;
        for (let b = 0; b < a; b++) h0 += 2 * wa * weights[o + b]! * inv[(j0 + a) * w + a - b]!;
      }
      // v = g - Zᵀφ: the control's β row less what the path takes of it.
      for (let k = 0; k < q; k++) {
        let zx = 0,
          zy = 0;
        for (let a = 0; a < w; a++) {
          zx += weights[o + a]! * Zx[(j0 + a) * q + k]!;
          zy += weights[o + a]! * Zy[(j0 + a) * q + k]!;
        }
        vx[k] = ti * dx[k * n + i]! - zx;
        vy[k] = ti * dy[k * n + i]! - zy;
      }
      const sx = hb.subarray(2 * q * i, 2 * q * i + q),
        sy = hb.subarray(2 * q * i + q, 2 * q * (i + 1));
      sx.set(vx);
      sy.set(vy);
      sInv(sx);
      sInv(sy);
      let xx = 0,
        xy = 0,
        yy = 0;
      for (let k = 0; k < q; k++) {
        xx += vx[k]! * sx[k]!;
        xy += vx[k]! * sy[k]!;
        yy += vy[k]! * sy[k]!;
      }
      hxx[i] = h0 + xx;
      hxy[i] = xy;
      hyy[i] = h0 + yy;
    }
    hatBlocks = { hxx, hxy, hyy, beta: hb };
    return hatBlocks;
  };
  const edf = () => {
    const h = hat();
    let tr = 0;
    for (let i = 0; i < n; i++) tr += h.hxx[i]! + h.hyy[i]!;
    return tr;
  };
  return {
    u,
    coef,
    rx,
    ry,
    rss,
    condition: (maxPivot / minPivot) ** 2,
    logDet,
    betaCovariance,
    hat,
    edf,
  };
}
