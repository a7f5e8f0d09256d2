/**
 * Banded symmetric positive-definite solves by Cholesky, with the same Jacobi scaling, pivot
 * floor, condition estimate and log-determinant as the dense `cholesky` (spd.ts), and the band of
 * the inverse by the Takahashi recurrence (Hutchinson & de Hoog 1985), in O(n b²).
 *
 * Storage: the lower band row by row, `band[i * (b + 1) + k] = A(i, i - k)` for k = 0..b
 * (k = 0 the diagonal; entries before the first row are unused).
 */

/** A pivot lost to rounding below this means the matrix is singular for practical purposes (as spd.ts). */
export const PIVOT_FLOOR = 1e-14;

/** A factored banded matrix. */
export interface BandedFactor {
  readonly n: number;
  /** Half-bandwidth. */
  readonly b: number;
  /** Solve A x = rhs in place; `rhs` has stride 1 from `offset`. */
  solveInPlace(rhs: Float64Array, offset?: number): void;
  /** The band of A⁻¹, stored as A is. */
  inverseBand(): Float64Array;
  /** The factor's pivots (the diagonal of the scaled L), smallest and largest. */
  readonly minPivot: number;
  readonly maxPivot: number;
  /** log det A. */
  readonly logDet: number;
}

/** Factor the banded SPD matrix of order n and half-bandwidth b; undefined when it is not positive definite. */
export function bandedCholesky(band: Float64Array, n: number, b: number): BandedFactor | undefined {
  const w = b + 1;
  const scale = new Float64Array(n);
  let logDet = 0;
  for (let i = 0; i < n; i++) {
    const d = band[i * w]!;
    if (!(d > 0)) return undefined;
    scale[i] = 1 / Math.sqrt(d);
    logDet += Math.log(d);
  }
  const L = new Float64Array(n * w);
  let minPivot = Infinity,
    maxPivot = 0;
  for (let j = 0; j < n; j++) {
    const j0 = Math.max(0, j - b);
    let sum = band[j * w]! * scale[j]! * scale[j]!;
    for (let k = j0; k < j; k++) sum -= L[j * w + j - k]! ** 2;
    if (!(sum > PIVOT_FLOOR)) return undefined;
    const d = Math.sqrt(sum);
    L[j * w] = d;
    minPivot = Math.min(minPivot, d);
    maxPivot = Math.max(maxPivot, d);
    logDet += 2 * Math.log(d);
    const iEnd = Math.min(n - 1, j + b);
    for (let i = j + 1; i <= iEnd; i++) {
      let v = band[i * w + i - j]! * scale[i]! * scale[j]!;
      for (let k = Math.max(0, i - b); k < j; k++) v -= L[i * w + i - k]! * L[j * w + j - k]!;
      L[i * w + i - j] = v / d;
    }
  }
  return new BandedCholesky(n, b, scale, L, minPivot, maxPivot, logDet);
}

/** The factor: L of the Jacobi-scaled matrix, lower band row by row as the matrix is stored. */
class BandedCholesky implements BandedFactor {
  constructor(
    readonly n: number,
    readonly b: number,
    private readonly scale: Float64Array,
    private readonly L: Float64Array,
    readonly minPivot: number,
    readonly maxPivot: number,
    readonly logDet: number,
  ) {}

  solveInPlace(x: Float64Array, o = 0): void {
    const { n, b, scale, L } = this,
      w = b + 1;
    for (let i = 0; i < n; i++) {
      let v = x[o + i]! * scale[i]!;
      for (let k = Math.max(0, i - b); k < i; k++) v -= L[i * w + i - k]! * x[o + k]!;
      x[o + i] = v / L[i * w]!;
    }
    for (let i = n - 1; i >= 0; i--) {
      let v = x[o + i]!;
      const kEnd = Math.min(n - 1, i + b);
      for (let k = i + 1; k <= kEnd; k++) v -= L[k * w + k - i]! * x[o + k]!;
      x[o + i] = v / L[i * w]!;
    }
    for (let i = 0; i < n; i++) x[o + i]! *= scale[i]!;
  }

  inverseBand(): Float64Array {
    const { n, b, scale, L } = this,
      w = b + 1;
    // Σ = L⁻ᵀ L⁻¹ of the scaled matrix: Lᵀ Σ = L⁻¹ is lower triangular with diagonal 1 / l_ii, so
    // for j >= i, Σ_ij = (δ_ij / l_ii - Σ_{k = i+1}^{i+b} L_ki Σ_kj) / l_ii, from the last row up.
    const S = new Float64Array(n * w);
    for (let i = n - 1; i >= 0; i--) {
      const lii = L[i * w]!,
        kEnd = Math.min(n - 1, i + b);
      for (let j = kEnd; j >= i; j--) {
        let v = j === i ? 1 / lii : 0;
        for (let k = i + 1; k <= kEnd; k++) v -= L[k * w + k - i]! * (k >= j ? S[k * w + k - j]! : S[j * w + j - k]!);
        S[j * w + j - i] = v / lii;
      }
    }
    for (let i = 0; i < n; i++) {
      for (let k = Math.max(0, i - b); k <= i; k++) S[i * w + i - k]! *= scale[i]! * scale[k]!;
    }
    return S;
  }
}
