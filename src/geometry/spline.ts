/**
 * Cubic splines on knots x[0] < ... < x[m-1] in the values-and-second-derivatives form of
 * Green & Silverman (1994), R γ = Qᵀ p, with parabolic runout (γ_0 = γ_1, γ_{m-1} = γ_{m-2})
 * rather than the natural ends: a natural spline straightens its end intervals, which turns the
 * heading there and throws far-range targets off on any curved flight. Beyond each end a run-out
 * (RUNOUT_INTERVALS mean knot intervals long) in which P'' falls linearly to zero, then a line: the
 * spline is C² across its end knots, and a path offset along its normal C¹ (docs/flightpath-choices.md).
 */

/**
 * The run-out beyond each end, in mean knot intervals: long enough that a geolocation array's
 * bilinear interpolation follows the bend, short enough that an end curvature poorly held by the
 * controls carries little past them (docs/flightpath-choices.md).
 */
export const RUNOUT_INTERVALS = 1;

/** The run-out's length on knots x: RUNOUT_INTERVALS mean knot intervals. */
export const runoutLength = (x: Float64Array) => (RUNOUT_INTERVALS * (x[x.length - 1]! - x[0]!)) / (x.length - 1);

/**
 * The run-out's shapes at u past an end (u >= 0), run-out length d: P'' (over its value at the end
 * knot) falls linearly from 1 to 0 over d, then stays 0. `runoutSlope` is its integral
 * (u - u² / 2d, then d / 2), `runoutValue` its double integral (u² / 2 - u³ / 6d, then a line).
 */
export function runoutValue(u: number, d: number): number {
  return u <= d ? u * u * (0.5 - u / (6 * d)) : d * (0.5 * u - d / 6);
}
export function runoutSlope(u: number, d: number): number {
  const v = Math.min(u, d);
  return v - (v * v) / (2 * d);
}

/** Solve the tridiagonal system R γ = rhs for the interior second derivatives (Thomas algorithm). */
function solveR(x: Float64Array, rhs: Float64Array, gamma: Float64Array): void {
  const m = x.length;
  gamma[0] = 0;
  gamma[m - 1] = 0;
  if (m < 3) return;
  const n = m - 2;
  const c = new Float64Array(n),
    d = new Float64Array(n);
  for (let i = 0; i < n; i++) {
    const h0 = x[i + 1]! - x[i]!,
      h1 = x[i + 2]! - x[i + 1]!;
    // Parabolic runout folds the end γ into its neighbour: the first and last rows gain h/6.
    const diag = (h0 + h1) / 3 + (i === 0 ? h0 / 6 : 0) + (i === n - 1 ? h1 / 6 : 0);
    const lower = i === 0 ? 0 : h0 / 6,
      upper = i === n - 1 ? 0 : h1 / 6;
    const denom = diag - (i > 0 ? lower * c[i - 1]! : 0);
    c[i] = upper / denom;
    d[i] = (rhs[i]! - (i > 0 ? lower * d[i - 1]! : 0)) / denom;
  }
  for (let i = n - 1; i >= 0; i--) gamma[i + 1] = d[i]! - (i < n - 1 ? c[i]! * gamma[i + 2]! : 0);
  gamma[0] = gamma[1]!;
  gamma[m - 1] = gamma[m - 2]!;
}

/** (Qᵀ p)_i for interior knot i + 1: the divided second difference. */
function qtp(x: Float64Array, p: Float64Array, out: Float64Array): void {
  for (let i = 0; i + 2 < x.length; i++) {
    const h0 = x[i + 1]! - x[i]!,
      h1 = x[i + 2]! - x[i + 1]!;
    out[i] = (p[i + 2]! - p[i + 1]!) / h1 - (p[i + 1]! - p[i]!) / h0;
  }
}

/** Second derivatives at the knots of the spline through values p. */
export function splineSecondDerivatives(x: Float64Array, p: Float64Array): Float64Array {
  const gamma = new Float64Array(x.length);
  const rhs = new Float64Array(Math.max(0, x.length - 2));
  qtp(x, p, rhs);
  solveR(x, rhs, gamma);
  return gamma;
}

/**
 * The m x m roughness matrix K (row-major), so that ∫ P''² = pᵀ K p: with Γ the map p -> γ and
 * W the Gram matrix of the piecewise-linear P'', K = Γᵀ W Γ.
 */
export function roughnessMatrix(x: Float64Array): Float64Array {
  const m = x.length;
  const cols: Float64Array[] = [];
  const e = new Float64Array(m);
  for (let j = 0; j < m; j++) {
    e.fill(0);
    e[j] = 1;
    cols.push(splineSecondDerivatives(x, e));
  }
  // W γ for each column: W_jj = (h_{j-1} + h_j) / 3, W_{j,j+1} = h_j / 6.
  const Wg = cols.map((g) => {
    const out = new Float64Array(m);
    for (let r = 0; r < m - 1; r++) {
      const h = x[r + 1]! - x[r]!;
      out[r]! += (h / 3) * g[r]! + (h / 6) * g[r + 1]!;
      out[r + 1]! += (h / 6) * g[r]! + (h / 3) * g[r + 1]!;
    }
    return out;
  });
  const K = new Float64Array(m * m);
  for (let i = 0; i < m; i++) {
    for (let j = 0; j < m; j++) {
      let v = 0;
      for (let r = 0; r < m; r++) v += cols[i]![r]! * Wg[j]![r]!;
      K[i * m + j] = v;
    }
  }
  return K;
}

/**
 * ∫ P''² of the natural spline through values p: pᵀ K p (roughnessMatrix) as a sum over the
 * intervals of h/3 (γ_j² + γ_j γ_{j+1} + γ_{j+1}²), never below zero. The quadratic form rounds
 * with |p| and can come out negative where P'' vanishes (a heading linear in S).
 */
export function roughness(x: Float64Array, p: Float64Array): number {
  const g = splineSecondDerivatives(x, p);
  let sum = 0;
  for (let r = 0; r < x.length - 1; r++) {
    const a = g[r]!,
      b = g[r + 1]!;
    sum += ((x[r + 1]! - x[r]!) / 3) * (a * a + a * b + b * b);
  }
  return sum;
}

/**
 * Value and first derivative at s of the natural spline (x, p, gamma), written to out[o], out[o+1].
 * `j` is the interval index (0..m-2) holding s; beyond the ends the run-out, then a line.
 */
export function splineAt(
  x: Float64Array,
  p: Float64Array,
  gamma: Float64Array,
  j: number,
  s: number,
  out: Float64Array,
  o: number,
): void {
  const x0 = x[j]!,
    x1 = x[j + 1]!,
    h = x1 - x0;
  const p0 = p[j]!,
    p1 = p[j + 1]!,
    g0 = gamma[j]!,
    g1 = gamma[j + 1]!;
  const slope = (p1 - p0) / h;
  if (s < x0 && j === 0) {
    const d = slope - (h * (2 * g0 + g1)) / 6,
      u = x0 - s,
      r = runoutLength(x);
    out[o] = p0 - d * u + g0 * runoutValue(u, r);
    out[o + 1] = d - g0 * runoutSlope(u, r);
    return;
  }
  if (s > x1 && j === x.length - 2) {
    const d = slope + (h * (g0 + 2 * g1)) / 6,
      u = s - x1,
      r = runoutLength(x);
    out[o] = p1 + d * u + g1 * runoutValue(u, r);
    out[o + 1] = d + g1 * runoutSlope(u, r);
    return;
  }
  const A = (x1 - s) / h,
    B = 1 - A;
  out[o] = A * p0 + B * p1 + ((A * A * A - A) * g0 + (B * B * B - B) * g1) * ((h * h) / 6);
  out[o + 1] = slope - ((3 * A * A - 1) / 6) * h * g0 + ((3 * B * B - 1) / 6) * h * g1;
}
