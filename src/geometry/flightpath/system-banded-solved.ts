/**
 * What a banded solve (system-banded.ts) leaves: the solution (the path's knot values, the
 * residuals, the condition estimate, log-determinant and roughness), and on request the hat
 * matrix's diagonal blocks and a control's columns of it (leave-one-out's), its trace and β's
 * covariance, each from the factored normal equations through the Schur complement
 * (schurSolve, which the solve's elimination uses too).
 */
import type { HatBlocks } from "./system";
import type { BandedSolution, BandedSystem, Factored } from "./system-banded";

/** Solve with smallCholesky's factor (system-banded.ts), in place. */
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

/** v (q numbers from o) times the unscaled S⁻¹, in place. */
export function schurSolve(f: Factored, v: Float64Array, o = 0): void {
  const { S, sb } = f,
    q = sb.length;
  const x = o === 0 && v.length === q ? v : v.subarray(o, o + q);
  for (let k = 0; k < q; k++) x[k]! *= sb[k]!;
  smallSolve(S, q, x);
  for (let k = 0; k < q; k++) x[k]! *= sb[k]!;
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
export class BandedSolved implements BandedSolution {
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
