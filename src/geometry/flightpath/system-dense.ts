import { cholesky, type SpdFactor } from "../spd";

/**
 * The linear step of the flightpath fit, for fixed path directions: penalised least squares for
 * the path's knot values (x and y) and the offset coefficients β, given per control
 *   X_i = Σ_j W_ij p_j + t_i (fixed_i + Σ_q β_q d_q,i)
 * (W_ij: the spline's cardinal basis at the control's S)
 * and the roughness penalty μ (pxᵀ K px + pyᵀ K py). Everything in normalised units.
 */
export interface System {
  readonly m: number;
  readonly q: number;
  /** Basis weights, n x m row-major: the path at control i is Σ_j W[i m + j] p_j. */
  readonly W: Float64Array;
  readonly t: Float64Array;
  readonly X: Float64Array;
  readonly Y: Float64Array;
  /** Directions of the β columns, per control: dx[q * n + i], dy[q * n + i]. */
  readonly dx: Float64Array;
  readonly dy: Float64Array;
  /** The fixed offset per unit t, per control. */
  readonly fx: Float64Array;
  readonly fy: Float64Array;
  readonly K: Float64Array;
}

/** A solved system: unknowns [px(m), py(m), β(q)], its factor, and the fit statistics. */
export interface Solution {
  readonly u: Float64Array;
  readonly factor: SpdFactor;
  readonly rss: number;
  /** Trace of the hat matrix: the effective number of parameters. */
  readonly edf?: number;
}

/** Build and solve the normal equations; undefined when they are singular. */
export function solveSystem(sys: System, mu: number, withEdf: boolean): Solution | undefined {
  const { m, q, W, t, X, Y, dx, dy, fx, fy, K } = sys;
  const n = t.length,
    d = 2 * m + q;
  const N = new Float64Array(d * d),
    rhs = new Float64Array(d);
  for (let i = 0; i < n; i++) {
    const ti = t[i]!,
      row = i * m;
    const yx = X[i]! - ti * fx[i]!,
      yy = Y[i]! - ti * fy[i]!;
    for (let r = 0; r < m; r++) {
      const wr = W[row + r]!;
      if (wr === 0) continue;
      for (let c = 0; c < m; c++) {
        const v = wr * W[row + c]!;
        N[r * d + c]! += v;
        N[(m + r) * d + m + c]! += v;
      }
      rhs[r]! += wr * yx;
      rhs[m + r]! += wr * yy;
    }
    for (let a = 0; a < q; a++) {
      const ax = ti * dx[a * n + i]!,
        ay = ti * dy[a * n + i]!,
        ca = 2 * m + a;
      for (let r = 0; r < m; r++) {
        const wr = W[row + r]!;
        N[r * d + ca]! += wr * ax;
        N[ca * d + r]! += wr * ax;
        N[(m + r) * d + ca]! += wr * ay;
        N[ca * d + m + r]! += wr * ay;
      }
      rhs[ca]! += ax * yx + ay * yy;
      for (let b = 0; b < q; b++) N[ca * d + 2 * m + b]! += ax * ti * dx[b * n + i]! + ay * ti * dy[b * n + i]!;
    }
  }
  const G = withEdf ? N.slice() : undefined;
  for (let r = 0; r < m; r++) {
    for (let c = 0; c < m; c++) {
      const v = mu * K[r * m + c]!;
      N[r * d + c]! += v;
      N[(m + r) * d + m + c]! += v;
    }
  }
  const factor = cholesky(N, d);
  if (!factor) return undefined;
  const u = factor.solve(rhs);
  let rss = 0;
  for (let i = 0; i < n; i++) {
    let ox = t[i]! * fx[i]!,
      oy = t[i]! * fy[i]!;
    for (let a = 0; a < q; a++) {
      ox += u[2 * m + a]! * t[i]! * dx[a * n + i]!;
      oy += u[2 * m + a]! * t[i]! * dy[a * n + i]!;
    }
    let vx = 0,
      vy = 0;
    for (let r = 0; r < m; r++) {
      vx += W[i * m + r]! * u[r]!;
      vy += W[i * m + r]! * u[m + r]!;
    }
    rss += (vx + ox - X[i]!) ** 2 + (vy + oy - Y[i]!) ** 2;
  }
  if (!G) return { u, factor, rss };
  // edf = tr(N⁻¹ G), G = AᵀA the data part of N.
  const inv = factor.inverse();
  let edf = 0;
  for (let r = 0; r < d; r++) for (let c = 0; c < d; c++) edf += inv[r * d + c]! * G[c * d + r]!;
  return { u, factor, rss, edf };
}
