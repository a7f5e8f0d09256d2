import { segmentIndex } from "./controls";
import { splineAt, splineSecondDerivatives } from "./spline";
import type { Diagnostics, MapPoint, StripPoint, Transform } from "./types";

/** Inverse search: samples per knot interval when bracketing the along-track root. */
const INVERSE_SAMPLES_PER_INTERVAL = 8;
/** Inverse search: samples over each extension beyond the end knots (one S range each side). */
const INVERSE_SAMPLES_BEYOND = 32;
/** Bisection steps: 2^-80 of a sample step is far below double precision of S. */
const INVERSE_BISECTIONS = 80;

/**
 * The fitted flight path as a Transform: P(S) a natural cubic spline in each map coordinate,
 * a target at P(S) + t (a n + b τ), τ the unit track direction, n its left normal.
 * a = k cos(crab), b = k sin(crab): the beam is square to the heading, not to the track.
 */
export function flightpathTransform(
  knots: Float64Array,
  px: Float64Array,
  py: Float64Array,
  a: number,
  b: number,
  diagnostics: Diagnostics,
): Transform {
  const m = knots.length;
  const gx = splineSecondDerivatives(knots, px), gy = splineSecondDerivatives(knots, py);
  const S0 = knots[0]!, S1 = knots[m - 1]!;
  const sx = new Float64Array(2), sy = new Float64Array(2);

  /** P(S) and the offset direction a n + b τ at S into sx/sy: [Px, ox] and [Py, oy]. */
  function pathAt(S: number): void {
    const j = segmentIndex(knots, S);
    splineAt(knots, px, gx, j, S, sx, 0);
    splineAt(knots, py, gy, j, S, sy, 0);
    let vx = sx[1]!, vy = sy[1]!;
    let v = Math.hypot(vx, vy);
    if (!(v > 0)) {
      // A standing path (zero speed) has no direction: take the interval's chord instead.
      vx = px[j + 1]! - px[j]!;
      vy = py[j + 1]! - py[j]!;
      v = Math.hypot(vx, vy);
    }
    const tx = vx / v, ty = vy / v;
    sx[1] = -a * ty + b * tx;
    sy[1] = a * tx + b * ty;
  }

  function toMap(S: number, t: number): MapPoint {
    pathAt(S);
    return { X: sx[0]! + t * sx[1]!, Y: sy[0]! + t * sy[1]!, extrapolated: S < S0 || S > S1 };
  }
  function toMapInto(Sa: Float64Array, ta: Float64Array, Xa: Float64Array, Ya: Float64Array, flags?: Uint8Array): void {
    for (let i = 0; i < Sa.length; i++) {
      const S = Sa[i]!;
      pathAt(S);
      Xa[i] = sx[0]! + ta[i]! * sx[1]!;
      Ya[i] = sy[0]! + ta[i]! * sy[1]!;
      if (flags) flags[i] = S < S0 || S > S1 ? 1 : 0;
    }
  }

  const k2 = a * a + b * b;
  /** Along-track condition: the target lies on the beam through P(S) when this is zero. */
  const beamCross = (X: number, Y: number, S: number) => {
    pathAt(S);
    return (X - sx[0]!) * sy[1]! - (Y - sy[0]!) * sx[1]!;
  };
  const beamT = (X: number, Y: number, S: number) => {
    pathAt(S);
    return ((X - sx[0]!) * sx[1]! + (Y - sy[0]!) * sy[1]!) / k2;
  };

  const out = new Float64Array(2);
  /** Every root of the along-track condition, bracketed on samples then bisected; the smallest |t| wins. */
  function invert(X: number, Y: number): void {
    const span = S1 - S0;
    let bestS = NaN, bestT = NaN;
    let prevS = S0 - span, prevF = beamCross(X, Y, prevS);
    const visit = (S: number) => {
      const f = beamCross(X, Y, S);
      if (prevF === 0 || (prevF < 0) !== (f < 0)) {
        let lo = prevS, hi = S, flo = prevF;
        for (let it = 0; it < INVERSE_BISECTIONS && flo !== 0; it++) {
          const mid = 0.5 * (lo + hi);
          if (mid === lo || mid === hi) break;
          const fm = beamCross(X, Y, mid);
          if ((fm < 0) === (flo < 0)) { lo = mid; flo = fm; } else hi = mid;
        }
        const root = flo === 0 ? lo : 0.5 * (lo + hi);
        const t = beamT(X, Y, root);
        if (Number.isNaN(bestT) || Math.abs(t) < Math.abs(bestT)) { bestS = root; bestT = t; }
      }
      prevS = S;
      prevF = f;
    };
    for (let i = 1; i <= INVERSE_SAMPLES_BEYOND; i++) visit(S0 - span + (span * i) / INVERSE_SAMPLES_BEYOND);
    for (let j = 0; j < m - 1; j++) {
      for (let i = 1; i <= INVERSE_SAMPLES_PER_INTERVAL; i++) {
        visit(knots[j]! + ((knots[j + 1]! - knots[j]!) * i) / INVERSE_SAMPLES_PER_INTERVAL);
      }
    }
    for (let i = 1; i <= INVERSE_SAMPLES_BEYOND; i++) visit(S1 + (span * i) / INVERSE_SAMPLES_BEYOND);
    out[0] = bestS;
    out[1] = bestT;
  }

  function toImage(X: number, Y: number): StripPoint {
    invert(X, Y);
    const S = out[0]!;
    return { S, t: out[1]!, extrapolated: !(S >= S0 && S <= S1) };
  }
  function toImageInto(Xa: Float64Array, Ya: Float64Array, Sa: Float64Array, ta: Float64Array, flags?: Uint8Array): void {
    for (let i = 0; i < Xa.length; i++) {
      invert(Xa[i]!, Ya[i]!);
      Sa[i] = out[0]!;
      ta[i] = out[1]!;
      if (flags) flags[i] = out[0]! >= S0 && out[0]! <= S1 ? 0 : 1;
    }
  }

  return Object.freeze({ model: "flightpath", range: [S0, S1] as const, diagnostics, toMap, toMapInto, toImage, toImageInto });
}
