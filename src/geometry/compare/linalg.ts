import { JACOBI_MAX_SWEEPS, JACOBI_TOL, RANK_RCOND } from "./constants";

/** The result of a dense least-squares solve. */
export interface LeastSquares {
  /** One solution vector per right-hand side, minimum-norm where the matrix is rank-deficient. */
  readonly x: Float64Array[];
  /** 2-norm condition number of the matrix solved: sigma_max / sigma_min (Infinity if singular). */
  readonly condition: number;
  /** Singular values above RANK_RCOND * sigma_max. */
  readonly rank: number;
  /** Singular values, in descending order. */
  readonly sigma: Float64Array;
}

/**
 * Singular value decomposition A = U diag(sigma) V^T of a row-major m x n matrix, m >= n, by
 * one-sided (Hestenes) Jacobi: rotate column pairs of A until all are orthogonal. Accurate to
 * high relative precision even for small singular values. Returns U (m x n, column-major),
 * sigma and V (n x n, column-major), sigma not sorted.
 */
export function svdJacobi(
  a: Float64Array,
  m: number,
  n: number,
): { u: Float64Array; sigma: Float64Array; v: Float64Array } {
  if (a.length !== m * n) throw new RangeError(`matrix has ${a.length} entries, expected ${m} x ${n}`);
  if (m < n) throw new RangeError(`svdJacobi needs m >= n, got ${m} x ${n}`);
  const u = new Float64Array(m * n); // column-major working copy
  for (let i = 0; i < m; i++) for (let j = 0; j < n; j++) u[j * m + i] = a[i * n + j]!;
  const v = new Float64Array(n * n);
  for (let j = 0; j < n; j++) v[j * n + j] = 1;
  for (let sweep = 0; sweep < JACOBI_MAX_SWEEPS; sweep++) {
    let rotated = false;
    for (let p = 0; p < n - 1; p++) {
      for (let q = p + 1; q < n; q++) {
        let alpha = 0,
          beta = 0,
          gamma = 0;
        for (let i = 0; i < m; i++) {
          const up = u[p * m + i]!,
            uq = u[q * m + i]!;
          alpha += up * up;
          beta += uq * uq;
          gamma += up * uq;
        }
        // A zero column is orthogonal to everything; so is a pair already orthogonal to precision.
        if (gamma === 0 || Math.abs(gamma) <= JACOBI_TOL * Math.sqrt(alpha * beta)) continue;
        rotated = true;
        const zeta = (beta - alpha) / (2 * gamma);
        const tan = Math.sign(zeta || 1) / (Math.abs(zeta) + Math.sqrt(1 + zeta * zeta));
        const c = 1 / Math.sqrt(1 + tan * tan),
          s = c * tan;
        for (let i = 0; i < m; i++) {
          const up = u[p * m + i]!,
            uq = u[q * m + i]!;
          u[p * m + i] = c * up - s * uq;
          u[q * m + i] = s * up + c * uq;
        }
        for (let i = 0; i < n; i++) {
          const vp = v[p * n + i]!,
            vq = v[q * n + i]!;
          v[p * n + i] = c * vp - s * vq;
          v[q * n + i] = s * vp + c * vq;
        }
      }
    }
    if (!rotated) break;
  }
  const sigma = new Float64Array(n);
  for (let j = 0; j < n; j++) {
    let s2 = 0;
    for (let i = 0; i < m; i++) s2 += u[j * m + i]! ** 2;
    const s = Math.sqrt(s2);
    sigma[j] = s;
    if (s > 0) for (let i = 0; i < m; i++) u[j * m + i]! /= s;
  }
  return { u, sigma, v };
}

/**
 * Least squares min ||A x - b|| for each right-hand side b, A row-major m x n with m >= n,
 * through the SVD. Singular values below RANK_RCOND * sigma_max are dropped (minimum-norm
 * solution); the caller decides whether a rank-deficient system is acceptable.
 *
 * @example
 * // Fit y = c0 + c1 x through (0, 1), (1, 3), (2, 5):
 * lstsq(Float64Array.of(1, 0, 1, 1, 1, 2), 3, 2, [Float64Array.of(1, 3, 5)]).x[0]; // [1, 2]
 */
export function lstsq(a: Float64Array, m: number, n: number, rhs: readonly Float64Array[]): LeastSquares {
  const { u, sigma, v } = svdJacobi(a, m, n);
  let smax = 0,
    smin = Infinity;
  for (let j = 0; j < n; j++) {
    smax = Math.max(smax, sigma[j]!);
    smin = Math.min(smin, sigma[j]!);
  }
  const cut = RANK_RCOND * smax;
  let rank = 0;
  for (let j = 0; j < n; j++) if (smax > 0 && sigma[j]! > cut) rank++;
  const x = rhs.map((b) => {
    if (b.length !== m) throw new RangeError(`right-hand side has ${b.length} entries, expected ${m}`);
    const out = new Float64Array(n);
    for (let j = 0; j < n; j++) {
      if (!(smax > 0 && sigma[j]! > cut)) continue;
      let dot = 0;
      for (let i = 0; i < m; i++) dot += u[j * m + i]! * b[i]!;
      const coef = dot / sigma[j]!;
      for (let i = 0; i < n; i++) out[i]! += coef * v[j * n + i]!;
    }
    return out;
  });
  const sorted = Float64Array.from(sigma).sort().reverse();
  return { x, condition: smin > 0 ? smax / smin : Infinity, rank, sigma: sorted };
}
