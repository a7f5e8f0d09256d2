/**
 * The spline path's fit for fixed smoothing: the path's knot values and the beam's offset
 * coefficients in normalised units, with the track directions at the controls iterated to a
 * fixed point around the linear solve (system.ts). One plain state object, changed by the steps.
 */
import { type PreparedControls, segmentIndex } from "../controls";
import { splineAt, splineSecondDerivatives } from "../spline";
import { localBasis } from "../spline-basis";
import { type Solution, type System, type SystemRows, solveSystem } from "./system";
import type { BandedSystem } from "./system-banded";
import type { FlightpathOptions, Mode } from "./types";

/** Fixed-point iterations on the path directions; they converge in a handful. */
const MAX_DIRECTION_ITERATIONS = 30;
const DIRECTION_TOLERANCE = 1e-14;
/**
 * Below this change (radians) an iteration that no longer halves the change has met the solve's
 * rounding (1e-13 at 10,000 controls: docs/performance.md), and stops: 1e-11 rad is 2.5e-10 km at
 * 25 km range.
 */
const DIRECTION_ROUNDING = 1e-11;

/**
 * A leave-one-out refit's directions settle at this change (radians): its prediction then moves
 * by under 25 km x 1e-10 = 2.5e-9 km, far below any error it reports, in fewer iterations.
 */
export const REFIT_DIRECTION_TOLERANCE = 1e-10;

/** Whether the direction iteration has settled, given this change and the one before. */
const settled = (change: number, before: number, tolerance: number) =>
  change < tolerance || (change < DIRECTION_ROUNDING && change > 0.5 * before);

/**
 * A spline-path fit under way, in normalised units (map about its centroid over its extent L, axes
 * along the chord from the first control to the last: ux, uy on the map).
 */
export interface SplinePath {
  readonly c: PreparedControls;
  readonly knots: Float64Array;
  readonly mode: Mode;
  /** The knots in units of the mean knot spacing, from 0; the controls' S likewise. */
  readonly xs: Float64Array;
  readonly sNorm: Float64Array;
  /** The knot interval holding each control (segmentIndex). */
  readonly segment: Int32Array;
  readonly cx: number;
  readonly cy: number;
  readonly L: number;
  readonly ux: number;
  readonly uy: number;
  /** Given (or assumed) k and crab: the offsets that stay fixed where the mode does not estimate them. */
  readonly k0: number;
  readonly c0: number;
  /** The linear crab's along-track coordinate per control: -1 to 1 over the knots; and its centre and half span. */
  readonly sigma: Float64Array;
  readonly sMid: number;
  readonly sHalf: number;
  readonly sys: System;
  /** Track direction at each control (radians). */
  readonly theta: Float64Array;
  /** The beam's offset per unit t in normalised map units: a across track, b along it. */
  a: number;
  b: number;
  /** The linear crab's slope of b per unit sigma. */
  bSlope: number;
  /** A steady wind as a fraction of the airspeed, and the crab it gives at each control. */
  wx: number;
  wy: number;
  readonly crabAt: Float64Array;
}

/** Offset columns the linear solve estimates, by mode. */
const OFFSET_COLUMNS: Record<Mode, number> = { wind: 3, linear: 3, both: 2, k: 1, crab: 1, fixed: 0 };

/** The state of a spline-path fit on these knots and mode, its directions not yet set. */
/** (v - shift) / unit for each v. */
function scaled(v: Float64Array, shift: number, unit: number): Float64Array {
  const out = new Float64Array(v.length);
  for (let i = 0; i < v.length; i++) out[i] = (v[i]! - shift) / unit;
  return out;
}

/** The controls' map positions about (cx, cy) in units of L, on axes (ux, uy). */
function turned(c: PreparedControls, cx: number, cy: number, L: number, ux: number, uy: number) {
  const X = new Float64Array(c.length),
    Y = new Float64Array(c.length);
  for (let i = 0; i < c.length; i++) {
    const x = c.X[i]! - cx,
      y = c.Y[i]! - cy;
    X[i] = (ux * x + uy * y) / L;
    Y[i] = (ux * y - uy * x) / L;
  }
  return { X, Y };
}

/** The direction of the chord from the first control to the last (by S), as a unit vector. */
export function chordAxes(c: PreparedControls): { ux: number; uy: number } {
  const n = c.length,
    chord = Math.atan2(c.Y[n - 1]! - c.Y[0]!, c.X[n - 1]! - c.X[0]!);
  return { ux: Math.cos(chord), uy: Math.sin(chord) };
}

/** A banded system's basis on these knots and its weights at these controls, where a caller has them already. */
export type LocalRows = Pick<BandedSystem, "basis" | "first" | "weights" | "R">;

export function splinePath(
  c: PreparedControls,
  knots: Float64Array,
  mode: Mode,
  options: FlightpathOptions,
  local?: LocalRows,
  axes: { ux: number; uy: number } = chordAxes(c),
) {
  const n = c.length,
    m = knots.length;
  const k0 = options.k ?? 1,
    c0 = options.crab ?? 0;
  let cx = 0,
    cy = 0;
  for (let i = 0; i < n; i++) {
    cx += c.X[i]!;
    cy += c.Y[i]!;
  }
  cx /= n;
  cy /= n;
  let L = 0;
  for (let i = 0; i < n; i++) L = Math.max(L, Math.hypot(c.X[i]! - cx, c.Y[i]! - cy));
  // Axes along the chord (a refit keeps its full fit's): the system, and so its condition and a
  // wind's two columns (map components), are then the same at any heading (docs/equivariance.md).
  const { ux, uy } = axes;
  const spanS = knots[m - 1]! - knots[0]!,
    hS = spanS / (m - 1);
  const xs = scaled(knots, knots[0]!, hS),
    sNorm = scaled(c.S, knots[0]!, hS);
  const segment = new Int32Array(n);
  for (let i = 0; i < n; i++) segment[i] = segmentIndex(xs, sNorm[i]!);
  const q = OFFSET_COLUMNS[mode];
  const sMid = 0.5 * (knots[0]! + knots[m - 1]!),
    sHalf = 0.5 * spanS;
  const rows: SystemRows = {
    m,
    q,
    t: c.t,
    ...turned(c, cx, cy, L, ux, uy),
    dx: new Float64Array(q * n),
    dy: new Float64Array(q * n),
    fx: new Float64Array(n),
    fy: new Float64Array(n),
  };
  const sys =
    typeof options.solver === "function"
      ? options.solver(rows, xs, sNorm)
      : local
        ? ({ ...rows, kind: "banded", ...local } as const)
        : bandedSystem(rows, xs, sNorm, segment);
  const state: SplinePath = {
    c,
    knots,
    mode,
    xs,
    sNorm,
    segment,
    cx,
    cy,
    L,
    ux,
    uy,
    k0,
    c0,
    sigma: scaled(c.S, sMid, sHalf),
    sMid,
    sHalf,
    sys,
    theta: new Float64Array(n),
    a: (k0 * Math.cos(c0)) / L,
    b: (k0 * Math.sin(c0)) / L,
    bSlope: 0,
    wx: 0,
    wy: 0,
    crabAt: new Float64Array(n),
  };
  return state;
}

/** The track directions at the controls from the path through knot values px, py; returns the largest change. */
export function updateDirections(s: SplinePath, px: Float64Array, py: Float64Array): number {
  const { xs, sNorm, theta, segment } = s;
  const gx = splineSecondDerivatives(xs, px),
    gy = splineSecondDerivatives(xs, py);
  const scratch = new Float64Array(2);
  let change = 0;
  for (let i = 0; i < theta.length; i++) {
    const j = segment[i]!;
    splineAt(xs, px, gx, j, sNorm[i]!, scratch, 0);
    const vx = scratch[1]!;
    splineAt(xs, py, gy, j, sNorm[i]!, scratch, 0);
    const th = Math.atan2(scratch[1]!, vx);
    change = Math.max(change, Math.abs(Math.atan2(Math.sin(th - theta[i]!), Math.cos(th - theta[i]!))));
    theta[i] = th;
  }
  return change;
}

/**
 * Starting path values: the mean map position of the controls at each knot, else of those
 * nearest it. One merge of the sorted knots and controls (S sorted): the nearest are at most
 * the runs of equal S on either side of the knot.
 */
function knotMeans(s: SplinePath, v: Float64Array): Float64Array {
  const S = s.c.S,
    n = S.length;
  let i = 0;
  return s.knots.map((k) => {
    while (i < n && S[i]! < k) i++;
    // The nearest below (the run ending at i - 1) and at or above (the run from i).
    const below = i > 0 ? k - S[i - 1]! : Infinity,
      above = i < n ? S[i]! - k : Infinity;
    const best = Math.min(below, above);
    let sum = 0,
      count = 0;
    for (let j = i - 1; j >= 0 && k - S[j]! === best; j--) {
      sum += v[j]!;
      count++;
    }
    for (let j = i; j < n && S[j]! - k === best; j++) {
      sum += v[j]!;
      count++;
    }
    return sum / count;
  });
}

/**
 * The first directions: from the controls' positions at the knots, then iterated with k and the
 * crab held at their starting values (left free from the raw positions, controls far off the
 * line can pull the iteration to a spurious crab).
 */
export function primeDirections(s: SplinePath, mu: number): void {
  const { sys, theta } = s,
    n = theta.length,
    m = sys.m;
  updateDirections(s, knotMeans(s, sys.X), knotMeans(s, sys.Y));
  const empty = new Float64Array(0);
  const primed: System = { ...sys, q: 0, dx: empty, dy: empty, fx: new Float64Array(n), fy: new Float64Array(n) };
  for (let it = 0, before = Infinity; it < MAX_DIRECTION_ITERATIONS; it++) {
    for (let i = 0; i < n; i++) {
      const tx = Math.cos(theta[i]!),
        ty = Math.sin(theta[i]!);
      primed.fx[i] = -s.a * ty + s.b * tx;
      primed.fy[i] = s.a * tx + s.b * ty;
    }
    const s0 = solveSystem(primed, mu);
    if (!s0) break;
    const change = updateDirections(s, s0.u.subarray(0, m), s0.u.subarray(m, 2 * m));
    if (settled(change, before, DIRECTION_TOLERANCE)) break;
    before = change;
  }
}

/** The linear system's offset columns (or fixed offsets) at the current directions. */
export function setDirections(s: SplinePath): void {
  const { sys, theta, mode, c0, crabAt, sigma } = s,
    n = theta.length;
  const { dx, dy, fx, fy } = sys;
  for (let i = 0; i < n; i++) {
    const tx = Math.cos(theta[i]!),
      ty = Math.sin(theta[i]!);
    const nx = -ty,
      ny = tx;
    if (mode === "wind") {
      const cc = Math.cos(crabAt[i]!);
      dx[i] = cc * nx;
      dy[i] = cc * ny;
      dx[n + i] = -ty * tx;
      dy[n + i] = -ty * ty;
      dx[2 * n + i] = tx * tx;
      dy[2 * n + i] = tx * ty;
    } else if (mode === "both" || mode === "linear") {
      dx[i] = nx;
      dy[i] = ny;
      dx[n + i] = tx;
      dy[n + i] = ty;
      if (mode === "linear") {
        dx[2 * n + i] = sigma[i]! * tx;
        dy[2 * n + i] = sigma[i]! * ty;
      }
    } else if (mode === "k") {
      dx[i] = Math.cos(c0) * nx + Math.sin(c0) * tx;
      dy[i] = Math.cos(c0) * ny + Math.sin(c0) * ty;
    } else if (mode === "crab") {
      dx[i] = tx;
      dy[i] = ty;
      fx[i] = s.a * nx;
      fy[i] = s.a * ny;
    } else {
      fx[i] = s.a * nx + s.b * tx;
      fy[i] = s.a * ny + s.b * ty;
    }
  }
}

/** The offsets a solution gives, into the state (a wind's crab at each control with them). */
export function readOffsets(s: SplinePath, u: Float64Array): void {
  const m = s.sys.m;
  switch (s.mode) {
    case "wind": {
      s.a = u[2 * m]!;
      s.b = 0;
      s.wx = u[2 * m + 1]! / s.a;
      s.wy = u[2 * m + 2]! / s.a;
      for (let i = 0; i < s.theta.length; i++) {
        const sc = -s.wx * Math.sin(s.theta[i]!) + s.wy * Math.cos(s.theta[i]!);
        s.crabAt[i] = Math.asin(Math.min(1, Math.max(-1, sc)));
      }
      break;
    }
    case "both":
      s.a = u[2 * m]!;
      s.b = u[2 * m + 1]!;
      break;
    case "linear":
      s.a = u[2 * m]!;
      s.b = u[2 * m + 1]!;
      s.bSlope = u[2 * m + 2]!;
      break;
    case "k":
      s.a = u[2 * m]! * Math.cos(s.c0);
      s.b = u[2 * m]! * Math.sin(s.c0);
      break;
    case "crab": {
      s.b = u[2 * m]!;
      const kk = s.k0 / s.L;
      s.a = Math.sqrt(Math.max(kk * kk - s.b * s.b, 0));
      break;
    }
    case "fixed":
      break;
  }
}

/** Solve, read the offsets, and set the directions again until they settle; undefined when singular. */
export function iterateDirections(s: SplinePath, mu: number, tolerance = DIRECTION_TOLERANCE): Solution | undefined {
  const m = s.sys.m;
  let sol: Solution | undefined;
  for (let it = 0, before = Infinity; it < MAX_DIRECTION_ITERATIONS; it++) {
    setDirections(s);
    sol = solveSystem(s.sys, mu);
    if (!sol) return undefined;
    readOffsets(s, sol.u);
    const change = updateDirections(s, sol.u.subarray(0, m), sol.u.subarray(m, 2 * m));
    if (settled(change, before, tolerance)) break;
    before = change;
  }
  return sol;
}

/** The banded system: the local basis's weights at each control. */
function bandedSystem(rows: SystemRows, xs: Float64Array, sNorm: Float64Array, segment: Int32Array): BandedSystem {
  const basis = localBasis(xs),
    n = sNorm.length;
  const first = new Int32Array(n),
    weights = new Float64Array(n * basis.width);
  for (let i = 0; i < n; i++) first[i] = basis.weights(sNorm[i]!, segment[i]!, weights, i * basis.width);
  return { ...rows, kind: "banded", basis, first, weights, R: basis.roughness() };
}
