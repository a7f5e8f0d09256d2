/**
 * A local basis for spline.ts's space: cubic splines on knots x[0] < ... < x[m-1] with parabolic
 * runout (a quadratic first and last piece), and spline.ts's run-out beyond the ends. Cubic
 * B-splines on the clamped knots, with the two end conditions (third derivative zero on the first and last
 * interval) used to eliminate the first and last B-spline: m functions, each nonzero on at most
 * four intervals, so that least squares and the roughness penalty give banded normal equations.
 * The space and ∫P''² are spline.ts's exactly; only the coordinates differ (knot values there).
 */

import { runoutLength, runoutValue } from "./spline";

/** Cubic. */
const DEGREE = 3;

/** The local basis on the knots x. */
export interface LocalBasis {
  /** The knots. */
  readonly x: Float64Array;
  readonly m: number;
  /** How many functions are nonzero on one interval: 4, or m when m < 4. */
  readonly width: number;
  /**
   * The `width` functions' values at s from the returned first index, written to out[o..]; j is
   * the interval holding s (segmentIndex), and beyond the ends spline.ts's run-out, then a line.
   */
  weights(s: number, j: number, out: Float64Array, o: number): number;
  /** ∫ φ_a'' φ_b'' over [x[0], x[m-1]], banded as banded.ts stores it (half-bandwidth width - 1). */
  roughness(): Float64Array;
  /** The spline's values at the knots, for coefficients c[o + stride * a]. */
  knotValues(c: Float64Array, o: number, out: Float64Array, stride?: number): void;
}

/** The local basis on strictly increasing knots x (m >= 2). */
export function localBasis(x: Float64Array): LocalBasis {
  return x.length === 2 ? linearBasis(x) : reducedBSplines(x);
}

/** Two knots: the space is the lines (spline.ts's second derivatives are all zero). */
function linearBasis(x: Float64Array): LocalBasis {
  const h = x[1]! - x[0]!;
  return {
    x,
    m: 2,
    width: 2,
    weights(s, _j, out, o) {
      const u = (s - x[0]!) / h;
      out[o] = 1 - u;
      out[o + 1] = u;
      return 0;
    },
    roughness: () => new Float64Array(4),
    knotValues(c, o, out, stride = 1) {
      out[0] = c[o]!;
      out[1] = c[o + stride]!;
    },
  };
}

/** bsplineDerivatives' work arrays (it is not reentrant). */
const SCRATCH = {
  ndu: new Float64Array((DEGREE + 1) ** 2),
  left: new Float64Array(DEGREE + 1),
  right: new Float64Array(DEGREE + 1),
  a: new Float64Array(2 * (DEGREE + 1)),
};

/** The clamped knot vector on x: x[0] four times, the interior knots, x[m-1] four times. */
function clampedKnots(x: Float64Array): Float64Array {
  const m = x.length;
  return Float64Array.from({ length: m + 2 * DEGREE }, (_, k) => x[Math.min(m - 1, Math.max(0, k - DEGREE))]!);
}

/**
 * The four cubic B-splines nonzero on interval j of the clamped knots tau, and their derivatives
 * up to `order`, at s: ders[4 * r + i] is the r-th derivative of B_{j+i} (Piegl & Tiller, The
 * NURBS Book, algorithm A2.3, with the knot vector's span index j + 3).
 */
function bsplineDerivatives(tau: Float64Array, j: number, s: number, ders: Float64Array, order: number): void {
  const span = j + DEGREE;
  const p = DEGREE,
    w = p + 1;
  const { ndu, left, right, a } = SCRATCH;
  ndu[0] = 1;
  for (let jj = 1; jj <= p; jj++) {
    left[jj] = s - tau[span + 1 - jj]!;
    right[jj] = tau[span + jj]! - s;
    let saved = 0;
    for (let r = 0; r < jj; r++) {
      ndu[jj * w + r] = right[r + 1]! + left[jj - r]!;
      const temp = ndu[r * w + jj - 1]! / ndu[jj * w + r]!;
      ndu[r * w + jj] = saved + right[r + 1]! * temp;
      saved = left[jj - r]! * temp;
    }
    ndu[jj * w + jj] = saved;
  }
  for (let i = 0; i <= p; i++) ders[i] = ndu[i * w + p]!;
  if (order === 0) return;
  for (let r = 0; r <= p; r++) {
    let s1 = 0,
      s2 = w;
    a[0] = 1;
    for (let k = 1; k <= order; k++) {
      let d = 0;
      const rk = r - k,
        pk = p - k;
      if (r >= k) {
        a[s2] = a[s1]! / ndu[(pk + 1) * w + rk]!;
        d = a[s2]! * ndu[rk * w + pk]!;
      }
      const j1 = rk >= -1 ? 1 : -rk,
        j2 = r - 1 <= pk ? k - 1 : p - r;
      for (let jj = j1; jj <= j2; jj++) {
        a[s2 + jj] = (a[s1 + jj]! - a[s1 + jj - 1]!) / ndu[(pk + 1) * w + rk + jj]!;
        d += a[s2 + jj]! * ndu[(rk + jj) * w + pk]!;
      }
      if (r <= pk) {
        a[s2 + k] = -a[s1 + k - 1]! / ndu[(pk + 1) * w + r]!;
        d += a[s2 + k]! * ndu[r * w + pk]!;
      }
      ders[4 * k + r] = d;
      const swap = s1;
      s1 = s2;
      s2 = swap;
    }
  }
  let f = p;
  for (let k = 1; k <= order; k++) {
    for (let i = 0; i <= p; i++) ders[4 * k + i]! *= f;
    f *= p - k;
  }
}

/**
 * m >= 3 knots: B-splines B_0..B_{m+1} on the clamped knots, less two by the end conditions
 * Σ c_i B_i''' = 0 on the first interval (B_0..B_3) and on the last (B_{m-2}..B_{m+1}), solved
 * for c_0 and c_{m+1}. Function a of the basis is B_{a+1} plus its share of B_0 and B_{m+1}.
 */
function reducedBSplines(x: Float64Array): LocalBasis {
  const m = x.length,
    width = Math.min(4, m);
  const ders = new Float64Array(16),
    tau = clampedKnots(x);
  // c_0 = Σ_{a<3} head[a] r_a and c_{m+1} = Σ_{a<3} tail[a] r_{m-3+a}.
  bsplineDerivatives(tau, 0, x[0]!, ders, 3);
  const head = [1, 2, 3].map((i) => -ders[12 + i]! / ders[12]!);
  bsplineDerivatives(tau, m - 2, x[m - 1]!, ders, 3);
  const tail = [0, 1, 2].map((i) => -ders[12 + i]! / ders[15]!);
  const first = (j: number) => Math.min(Math.max(j - 1, 0), m - width);
  /** Fold the unreduced B_j..B_{j+3} (derivative r) into the reduced window from first(j). */
  const fold = (j: number, r: number, out: Float64Array, o: number) => {
    const j0 = first(j);
    for (let k = 0; k < width; k++) out[o + k] = 0;
    for (let i = 0; i < 4; i++) {
      const u = j + i,
        v = ders[4 * r + i]!;
      if (u === 0) for (let a = 0; a < 3; a++) out[o + a - j0]! += head[a]! * v;
      else if (u === m + 1) for (let a = 0; a < 3; a++) out[o + m - 3 + a - j0]! += tail[a]! * v;
      else out[o + u - 1 - j0]! += v;
    }
    return j0;
  };
  const slope = new Float64Array(width),
    second = new Float64Array(width),
    runout = runoutLength(x);
  let atKnot: Float64Array | undefined;
  const firstAtKnot = new Int32Array(m);
  const weights = (s: number, j: number, out: Float64Array, o: number) => {
    const end = s < x[0]! && j === 0 ? x[0]! : s > x[m - 1]! && j === m - 2 ? x[m - 1]! : NaN;
    if (Number.isNaN(end)) {
      bsplineDerivatives(tau, j, s, ders, 0);
      return fold(j, 0, out, o);
    }
    // Beyond an end: the value there, the end slope times the distance, and the run-out of P''.
    bsplineDerivatives(tau, j, end, ders, 2);
    const j0 = fold(j, 0, out, o);
    fold(j, 1, slope, 0);
    fold(j, 2, second, 0);
    const u = Math.abs(s - end),
      r = runoutValue(u, runout);
    for (let k = 0; k < width; k++) out[o + k]! += slope[k]! * (s - end) + second[k]! * r;
    return j0;
  };
  return {
    x,
    m,
    width,
    weights,
    roughness() {
      // P'' is linear on each interval: ∫ f g = h (f0 g0 / 3 + (f0 g1 + f1 g0) / 6 + f1 g1 / 3).
      const band = new Float64Array(m * width),
        g0 = new Float64Array(width),
        g1 = new Float64Array(width);
      for (let j = 0; j + 1 < m; j++) {
        const h = x[j + 1]! - x[j]!;
        bsplineDerivatives(tau, j, x[j]!, ders, 2);
        const j0 = fold(j, 2, g0, 0);
        bsplineDerivatives(tau, j, x[j + 1]!, ders, 2);
        fold(j, 2, g1, 0);
        for (let a = 0; a < width; a++) {
          for (let b = 0; b <= a; b++) {
            const v = h * ((g0[a]! * g0[b]! + g1[a]! * g1[b]!) / 3 + (g0[a]! * g1[b]! + g1[a]! * g0[b]!) / 6);
            band[(j0 + a) * width + a - b]! += v;
          }
        }
      }
      return band;
    },
    knotValues(c, o, out, stride = 1) {
      // The basis at the knots, once: row j from atKnot[j], width weights.
      if (!atKnot) {
        atKnot = new Float64Array(m * width);
        for (let j = 0; j < m; j++) firstAtKnot[j] = weights(x[j]!, Math.min(j, m - 2), atKnot, j * width);
      }
      for (let j = 0; j < m; j++) {
        const j0 = firstAtKnot[j]!;
        let v = 0;
        for (let k = 0; k < width; k++) v += atKnot[j * width + k]! * c[o + stride * (j0 + k)]!;
        out[j] = v;
      }
    },
  };
}
