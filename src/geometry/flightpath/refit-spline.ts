/**
 * The spline path fitted again without one control, for its leave-one-out error: the fit's own
 * steps (roles, knots, offsets, directions) on the other controls, but started from the full
 * fit's directions and offsets instead of primed from scratch, and with no report. The same fixed
 * point as a full refit (tests/geometry/flightpath-banded.test.ts checks it against full dense
 * refits) at a fraction of the cost: the controls are not checked and sorted again, the
 * iteration starts near its end.
 */
import { type PreparedControls, segmentIndex } from "../controls";
import { splineAt, splineSecondDerivatives } from "../spline";
import { pathKnots } from "./knots";
import { offsetMode } from "./offsets";
import {
  iterateDirections,
  type LocalRows,
  REFIT_DIRECTION_TOLERANCE,
  type SplinePath,
  splinePath,
} from "./spline-path";
import type { FlightpathOptions, Fitted } from "./types";

/** a without its element r, into out (or a new array). */
function dropAt(a: Float64Array, r: number, out: Float64Array = new Float64Array(a.length - 1)): Float64Array {
  out.set(a.subarray(0, r));
  out.set(a.subarray(r + 1), r);
  return out;
}

/** The prepared controls less the r-th (sorted order is kept). */
function without(c: PreparedControls, r: number): PreparedControls {
  return {
    S: dropAt(c.S, r),
    t: dropAt(c.t, r),
    X: dropAt(c.X, r),
    Y: dropAt(c.Y, r),
    ids: c.ids.filter((_, j) => j !== r),
    source: c.source.filter((_, j) => j !== r),
    length: c.length - 1,
  };
}

const sameKnots = (a: Float64Array, b: Float64Array) => a.length === b.length && a.every((v, j) => v === b[j]);

/** The full fit's local basis and its weights at the other controls, where the knots stay (banded solver only). */
function localWithout(f: Fitted, r: number): LocalRows | undefined {
  const sys = f.sys;
  if (sys.kind !== "banded") return undefined;
  const w = sys.basis.width,
    n = f.n;
  const first = new Int32Array(n - 1),
    weights = new Float64Array((n - 1) * w);
  first.set(sys.first.subarray(0, r));
  first.set(sys.first.subarray(r + 1), r);
  weights.set(sys.weights.subarray(0, r * w));
  weights.set(sys.weights.subarray((r + 1) * w), r * w);
  return { basis: sys.basis, first, weights, R: sys.R };
}

/**
 * The spline-path fit without the control at sorted index r, with the full fit's smoothing, as
 * refits take it, and its prediction at that control (`options` as finish has them, the crab model settled). Undefined where it
 * cannot follow the full fit's steps (too few controls, the knots fail, the offset mode changes,
 * a singular system): the caller refits in full there.
 */
export function refitSplineWithout(f: Fitted, r: number, options: FlightpathOptions): Prediction | undefined {
  if (f.n <= 2) return undefined;
  const c = without(f.c, r);
  let knots: Float64Array;
  try {
    knots = pathKnots(c);
  } catch {
    return undefined;
  }
  // options' crab model is settled (never "auto"), so no first fit's turn is asked for.
  const mode = offsetMode(c, knots, { ...options, skipLeaveOneOut: true });
  if (mode !== f.mode) return undefined;
  // On the full fit's axes, so that its directions and wind start the refit where they are.
  const axes = { ux: f.ux, uy: f.uy };
  const s = splinePath(c, knots, mode, options, sameKnots(knots, f.knots) ? localWithout(f, r) : undefined, axes);
  dropAt(f.theta, r, s.theta);
  if (mode !== "fixed") {
    s.a = f.a / s.L;
    s.b = f.b / s.L;
  }
  if (f.wind) {
    // The wind is given on the map's axes.
    s.wx = f.ux * f.wind.wx + f.uy * f.wind.wy;
    s.wy = f.ux * f.wind.wy - f.uy * f.wind.wx;
    dropAt(f.wind.crabAt, r, s.crabAt);
  }
  const sol = iterateDirections(s, f.mu, REFIT_DIRECTION_TOLERANCE);
  return sol && predict(s, sol.u, f.c.S[r]!, f.c.t[r]!);
}

/** A refit's prediction at one control and its k and crab (the jackknife's). */
export interface Prediction {
  readonly X: number;
  readonly Y: number;
  readonly k: number;
  readonly crab: number;
  /** The arc refit's film drift, where it had one. */
  readonly drift?: number | undefined;
}

/**
 * Where the solved path puts (S, t), as its transform's toMap does (map.ts: P(S) + t (A n + B τ),
 * the beam's A, B by the crab model), and the fit's k and crab as finish reports them.
 */
function predict(s: SplinePath, u: Float64Array, S: number, t: number): Prediction | undefined {
  const { xs, knots, L, mode } = s,
    m = knots.length;
  const px = u.subarray(0, m),
    py = u.subarray(m, 2 * m);
  const hS = (knots[m - 1]! - knots[0]!) / (m - 1),
    sn = (S - knots[0]!) / hS,
    j = segmentIndex(xs, sn);
  const at = new Float64Array(4);
  splineAt(xs, px, splineSecondDerivatives(xs, px), j, sn, at, 0);
  splineAt(xs, py, splineSecondDerivatives(xs, py), j, sn, at, 2);
  const v = Math.hypot(at[1]!, at[3]!);
  // A standing path has no direction (the transform takes a chord there): refit in full.
  if (!(v > 0)) return undefined;
  const tx = at[1]! / v,
    ty = at[3]! / v;
  const a = s.a * L,
    b = s.b * L;
  let A = a,
    B = b;
  if (mode === "wind") {
    const sc = Math.min(1, Math.max(-1, -s.wx * ty + s.wy * tx));
    A = a * Math.sqrt(1 - sc * sc);
    B = a * sc;
  } else if (mode === "linear") B = b + ((s.bSlope * L) / s.sHalf) * (S - s.sMid);
  const crab = mode === "wind" ? s.crabAt.reduce((x, y) => x + y, 0) / s.crabAt.length : Math.atan2(b, a);
  // On the normalised axes, then turned to the map's.
  const x = at[0]! * L + t * (-A * ty + B * tx),
    y = at[2]! * L + t * (A * tx + B * ty);
  return {
    X: s.cx + s.ux * x - s.uy * y,
    Y: s.cy + s.uy * x + s.ux * y,
    k: Math.hypot(a, b),
    crab,
  };
}
