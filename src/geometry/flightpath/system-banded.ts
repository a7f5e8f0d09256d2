import { type BandedFactor, bandedCholesky, PIVOT_FLOOR } from "../banded";
import type { LocalBasis } from "../spline-basis";
import type { HatBlocks, Solution, SystemRows } from "./system";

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

/** A solved banded system, with its local basis coefficients. */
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
interface Factored {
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

/** v (q numbers from o) times the unscaled S⁻¹, in place. */
function schurSolve(f: Factored, v: Float64Array, o = 0): void {
  const { S, sb } = f,
    q = sb.length;
  const x = o === 0 && v.length === q ? v : v.subarray(o, o + q);
  for (let k = 0; k < q; k++) x[k]! *= sb[k]!;
  smallSolve(S, q, x);
  for (let k = 0; k < q; k++) x[k]! *= sb[k]!;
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

/**
 * The longest knot interval over the shortest. The local basis stays well-conditioned where knots
 * nearly coincide, but the path's heading between them does not (it rests on the difference of
 * two nearby values): the knot values' (cardinal) system, whose pivots the dense solver reports,
 * is ill-conditioned by this ratio squared, so the banded condition estimate is scaled by it
 * (docs/performance.md: the two estimates side by side).
 */
function spacingRatio(x: Float64Array): number {
  let lo = Infinity,
    hi = 0;
  for (let j = 1; j < x.length; j++) {
    lo = Math.min(lo, x[j]! - x[j - 1]!);
    hi = Math.max(hi, x[j]! - x[j - 1]!);
  }
  return hi / lo;
}

/** vᵀ B v for the symmetric band B (lower band row by row, width w) and v = c[o..o+m). */
function bandQuadratic(B: Float64Array, w: number, m: number, c: Float64Array, o: number): number {
  let s = 0;
  for (let r = 0; r < m; r++) {
    s += B[r * w]! * c[o + r]! ** 2;
    for (let k = 1; k < w && k <= r; k++) s += 2 * B[r * w + k]! * c[o + r]! * c[o + r - k]!;
  }
  return s;
}

/** A solved banded system: the path's knot values and residuals now, the hat blocks when asked. */
class BandedSolved implements BandedSolution {
  readonly u: Float64Array;
  readonly rx: Float64Array;
  readonly ry: Float64Array;
  readonly rss: number;
  readonly condition: number;
  readonly logDet: number;
  readonly roughness: number;
  private blocks: HatBlocks | undefined;

  constructor(
    private readonly sys: BandedSystem,
    private readonly f: Factored,
    readonly coef: Float64Array,
    beta: Float64Array,
  ) {
    const { basis, q, first, weights, t, X, Y, dx, dy, fx, fy } = sys;
    const n = t.length,
      m = basis.m,
      w = basis.width;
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
    this.u = u;
    this.rx = rx;
    this.ry = ry;
    this.rss = rss;
    this.condition = f.condition * spacingRatio(basis.x) ** 2;
    this.logDet = f.logDet;
    this.roughness = bandQuadratic(sys.R, w, m, coef, 0) + bandQuadratic(sys.R, w, m, coef, m);
  }

  betaCovariance(): Float64Array {
    const q = this.sys.q,
      out = new Float64Array(q * q),
      e = new Float64Array(q);
    for (let l = 0; l < q; l++) {
      e.fill(0);
      e[l] = 1;
      schurSolve(this.f, e);
      for (let k = 0; k < q; k++) out[k * q + l] = e[k]!;
    }
    return out;
  }

  /**
   * H_ii from the band of A⁻¹ (φᵀA⁻¹φ, the same for x and y) and the border's low-rank share:
   * with v = g - Zᵀφ, h_xx = φᵀA⁻¹φ + v_xᵀ S⁻¹ v_x, h_xy = v_xᵀ S⁻¹ v_y, and [N⁻¹ a]_β = S⁻¹ v.
   */
  hat(): HatBlocks {
    if (this.blocks) return this.blocks;
    const { basis, q, first, weights, t, dx, dy } = this.sys,
      { Zx, Zy } = this.f;
    const n = t.length,
      w = basis.width;
    const inv = this.f.fa.inverseBand();
    const hxx = new Float64Array(n),
      hxy = new Float64Array(n),
      hyy = new Float64Array(n),
      hb = new Float64Array(2 * q * n),
      vx = new Float64Array(q),
      vy = new Float64Array(q);
    for (let i = 0; i < n; i++) {
      const j0 = first[i]!,
        o = i * w,
        ti = t[i]!,
        ob = 2 * q * i;
      let h0 = 0;
      for (let a = 0; a < w; a++) {
        const wa = weights[o + a]!;
        h0 += wa * wa * inv[(j0 + a) * w]!;
        for (let b = 0; b < a; b++) h0 += 2 * wa * weights[o + b]! * inv[(j0 + a) * w + a - b]!;
      }
      for (let k = 0; k < q; k++) {
        let zx = 0,
          zy = 0;
        for (let a = 0; a < w; a++) {
          zx += weights[o + a]! * Zx[(j0 + a) * q + k]!;
          zy += weights[o + a]! * Zy[(j0 + a) * q + k]!;
        }
        hb[ob + k] = ti * dx[k * n + i]! - zx;
        hb[ob + q + k] = ti * dy[k * n + i]! - zy;
      }
      let xx = 0,
        xy = 0,
        yy = 0;
      // v_x, v_y kept, then S⁻¹ v in their place.
      const vx0 = ob,
        vy0 = ob + q;
      for (let k = 0; k < q; k++) {
        vx[k] = hb[vx0 + k]!;
        vy[k] = hb[vy0 + k]!;
      }
      schurSolve(this.f, hb, vx0);
      schurSolve(this.f, hb, vy0);
      for (let k = 0; k < q; k++) {
        xx += vx[k]! * hb[vx0 + k]!;
        xy += vx[k]! * hb[vy0 + k]!;
        yy += vy[k]! * hb[vy0 + k]!;
      }
      hxx[i] = h0 + xx;
      hxy[i] = xy;
      hyy[i] = h0 + yy;
    }
    return (this.blocks = { hxx, hxy, hyy, beta: hb });
  }

  hatColumns(i: number): Float64Array {
    const { basis, q, first, weights, t, dx, dy } = this.sys,
      { fa, Zx, Zy } = this.f;
    const n = t.length,
      m = basis.m,
      w = basis.width;
    const out = new Float64Array(4 * n);
    for (let side = 0; side < 2; side++) {
      // b = control i's design row (x, then y), solved: v = N⁻¹ b by block elimination.
      const b = new Float64Array(2 * m + q),
        o = side * m,
        d = side === 0 ? dx : dy;
      for (let a = 0; a < w; a++) b[o + first[i]! + a] = weights[i * w + a]!;
      for (let k = 0; k < q; k++) b[2 * m + k] = t[i]! * d[k * n + i]!;
      const beta = b.slice(2 * m);
      for (let k = 0; k < q; k++) {
        for (let r = 0; r < m; r++) beta[k]! -= Zx[r * q + k]! * b[r]! + Zy[r * q + k]! * b[m + r]!;
      }
      schurSolve(this.f, beta);
      fa.solveInPlace(b, 0);
      fa.solveInPlace(b, m);
      for (let r = 0; r < m; r++) {
        for (let k = 0; k < q; k++) {
          b[r]! -= Zx[r * q + k]! * beta[k]!;
          b[m + r]! -= Zy[r * q + k]! * beta[k]!;
        }
      }
      for (let j = 0; j < n; j++) {
        let vx = 0,
          vy = 0;
        for (let a = 0; a < w; a++) {
          vx += weights[j * w + a]! * b[first[j]! + a]!;
          vy += weights[j * w + a]! * b[m + first[j]! + a]!;
        }
        for (let k = 0; k < q; k++) {
          vx += beta[k]! * t[j]! * dx[k * n + j]!;
          vy += beta[k]! * t[j]! * dy[k * n + j]!;
        }
        out[4 * j + 2 * side] = vx;
        out[4 * j + 2 * side + 1] = vy;
      }
    }
    return out;
  }

  edf(): number {
    const h = this.hat();
    let tr = 0;
    for (let i = 0; i < h.hxx.length; i++) tr += h.hxx[i]! + h.hyy[i]!;
    return tr;
  }
}
