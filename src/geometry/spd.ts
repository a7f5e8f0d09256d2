/**
 * Dense symmetric positive-definite solves by Cholesky, with Jacobi (diagonal) scaling so that
 * columns in different units (map positions, k) condition alike.
 */

/** A factored matrix: solve against it, invert it, and its scaled condition estimate. */
export interface SpdFactor {
  readonly n: number;
  solve(b: Float64Array): Float64Array;
  inverse(): Float64Array;
  /** (max/min pivot)^2 of the scaled factor: a cheap estimate of the 2-norm condition number. */
  readonly condition: number;
  /** log det A, from the pivots (for marginal-likelihood criteria). */
  readonly logDet: number;
}

/** Factor the n x n row-major SPD matrix A; undefined when it is not positive definite. */
export function cholesky(A: Float64Array, n: number): SpdFactor | undefined {
  const scale = new Float64Array(n);
  for (let i = 0; i < n; i++) {
    const d = A[i * n + i]!;
    if (!(d > 0)) return undefined;
    scale[i] = 1 / Math.sqrt(d);
  }
  const L = new Float64Array(n * n);
  let maxPivot = 0,
    minPivot = Infinity,
    logDet = 0;
  for (let i = 0; i < n; i++) logDet -= 2 * Math.log(scale[i]!);
  for (let j = 0; j < n; j++) {
    let sum = A[j * n + j]! * scale[j]! * scale[j]!;
    for (let k = 0; k < j; k++) sum -= L[j * n + k]! ** 2;
    // A pivot lost to rounding below this means the matrix is singular for practical purposes.
    if (!(sum > 1e-14)) return undefined;
    const d = Math.sqrt(sum);
    L[j * n + j] = d;
    maxPivot = Math.max(maxPivot, d);
    minPivot = Math.min(minPivot, d);
    logDet += 2 * Math.log(d);
    for (let i = j + 1; i < n; i++) {
      let v = A[i * n + j]! * scale[i]! * scale[j]!;
      for (let k = 0; k < j; k++) v -= L[i * n + k]! * L[j * n + k]!;
      L[i * n + j] = v / d;
    }
  }
  const solve = (b: Float64Array): Float64Array => {
    const y = new Float64Array(n);
    for (let i = 0; i < n; i++) {
      let v = b[i]! * scale[i]!;
      for (let k = 0; k < i; k++) v -= L[i * n + k]! * y[k]!;
      y[i] = v / L[i * n + i]!;
    }
    for (let i = n - 1; i >= 0; i--) {
      let v = y[i]!;
      for (let k = i + 1; k < n; k++) v -= L[k * n + i]! * y[k]!;
      y[i] = v / L[i * n + i]!;
    }
    for (let i = 0; i < n; i++) y[i]! *= scale[i]!;
    return y;
  };
  return {
    n,
    solve,
    inverse() {
      const inv = new Float64Array(n * n);
      const e = new Float64Array(n);
      for (let j = 0; j < n; j++) {
        e.fill(0);
        e[j] = 1;
        const col = solve(e);
        for (let i = 0; i < n; i++) inv[i * n + j] = col[i]!;
      }
      return inv;
    },
    condition: (maxPivot / minPivot) ** 2,
    logDet,
  };
}
