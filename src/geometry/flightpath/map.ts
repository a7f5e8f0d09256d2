/**
 * The flightpath family's Transform over a path given as piecewise cubics: the forward map here
 * (its hot loop in map-run.ts), the path's evaluation in path.ts, the inverse in inverse.ts and
 * inverse-grid.ts.
 */
import { runoutLength, runoutSlope, runoutValue, splineAt, splineSecondDerivatives } from "../spline";
import type { Diagnostics, MapPoint, StripPoint, Transform } from "../types";
import type { InverseState } from "./inverse";
import { BATCH_CHUNK, STRIDE, mapRun } from "./map-run";
import { pathAt, pathState, type LinearCrab, type PathState, type Wind } from "./path";

export type { LinearCrab, Wind } from "./path";

/** The inverse's code (inverse.ts and its loops), fetched by loadInverse: the app's first load leaves it out. */
let inverseCode: typeof import("./inverse") | undefined;

/**
 * Fetch the inverse (toImage, toImageInto) before it is first asked for: the app's first load
 * leaves its code out (docs/performance.md, "First load"); the command line and the tests load
 * it at their start, as they do the other models.
 */
export async function loadInverse(): Promise<void> {
  inverseCode ??= await import("./inverse");
}

/** The loaded inverse, or an Error that says it is not (a caller's slip, never the controls' fault). */
function inverse(): typeof import("./inverse") {
  if (!inverseCode) throw new Error("flightpath's inverse is not loaded yet (loadInverse)");
  return inverseCode;
}

/**
 * Coefficients of the spline through values p on the knots, by slot: slot j + 1 holds interval j
 * as c0 + c1 u + c2 u^2 + c3 u^3 in u = S - knots[j]; slots 0 and m the straight lines beyond
 * the first and last knots (u from the end knot).
 */
export function splineCoefficients(knots: Float64Array, p: Float64Array): Float64Array {
  const m = knots.length;
  const g = splineSecondDerivatives(knots, p);
  const coef = new Float64Array(4 * (m + 1));
  const scratch = new Float64Array(2);
  for (let j = 0; j < m - 1; j++) {
    const h = knots[j + 1]! - knots[j]!;
    splineAt(knots, p, g, j, knots[j]!, scratch, 0);
    coef[4 * (j + 1)] = p[j]!;
    coef[4 * (j + 1) + 1] = scratch[1]!;
    coef[4 * (j + 1) + 2] = g[j]! / 2;
    coef[4 * (j + 1) + 3] = (g[j + 1]! - g[j]!) / (6 * h);
  }
  splineAt(knots, p, g, 0, knots[0]!, scratch, 0);
  coef[0] = p[0]!;
  coef[1] = scratch[1]!;
  splineAt(knots, p, g, m - 2, knots[m - 1]!, scratch, 0);
  coef[4 * m] = p[m - 1]!;
  coef[4 * m + 1] = scratch[1]!;
  return coef;
}

/**
 * The spline through values p on the knots as a table of cubics over knots extended by the run-out
 * at each end (spline.ts): slot 0 the line before the run-out, slot 1 the run-out before the first
 * knot, the intervals, the run-out after the last knot, the line beyond it.
 */
export function splineTable(knots: Float64Array, p: Float64Array): { knots: Float64Array; coef: Float64Array } {
  const m = knots.length,
    inner = splineCoefficients(knots, p),
    g = splineSecondDerivatives(knots, p),
    d = runoutLength(knots);
  const g0 = g[0]!,
    g1 = g[m - 1]!,
    s0 = inner[1]!,
    s1 = inner[4 * m + 1]!;
  const coef = new Float64Array(4 * (m + 3));
  // Before: from the run-out's start, where P'' is 0, rising linearly to P'' at the first knot.
  const a0 = p[0]! - s0 * d + g0 * runoutValue(d, d),
    b0 = s0 - g0 * runoutSlope(d, d);
  coef.set([a0, b0, 0, 0, a0, b0, 0, g0 / (6 * d)], 0);
  coef.set(inner.subarray(4, 4 * m), 8);
  // After: from the last knot, P'' falling linearly to 0, then the line.
  coef.set([p[m - 1]!, s1, g1 / 2, -g1 / (6 * d)], 4 * (m + 1));
  coef.set([p[m - 1]! + s1 * d + g1 * runoutValue(d, d), s1 + g1 * runoutSlope(d, d), 0, 0], 4 * (m + 2));
  const out = new Float64Array(m + 2);
  out[0] = knots[0]! - d;
  out.set(knots, 1);
  out[m + 1] = knots[m - 1]! + d;
  return { knots: out, coef };
}

/** The spline flight path through values px, py at the knots, with its run-outs: see piecewiseCubicTransform. */
export function flightpathTransform<D extends Diagnostics<"flightpath">>(
  knots: Float64Array,
  px: Float64Array,
  py: Float64Array,
  a: number,
  b: number,
  diagnostics: D,
  wind?: Wind,
  linear?: LinearCrab,
): Transform<D> {
  const x = splineTable(knots, px),
    y = splineTable(knots, py);
  const range = [knots[0]!, knots[knots.length - 1]!] as const;
  return piecewiseCubicTransform(x.knots, x.coef, y.coef, a, b, diagnostics, wind, linear, range);
}

/** The forward map of a batch: mapRun where the crab is fixed, pathAt point by point where it turns. */
function mapInto(
  st: PathState,
  Sa: Float64Array,
  ta: Float64Array,
  Xa: Float64Array,
  Ya: Float64Array,
  flags?: Uint8Array,
): void {
  const { S0, S1, lo, hi, at } = st;
  const n = Sa.length;
  for (let i = 0; i < n;) {
    const end = Math.min(n, i + BATCH_CHUNK);
    // The fast loop knows one fixed crab; a wind's crab turns with the track, a linear one
    // along it: point by point.
    i =
      st.wind || st.linear
        ? i
        : mapRun(st.coList, st.cell, Sa, ta, Xa, Ya, i, end, S0, S1, st.perCell, STRIDE * st.m, st.a, st.b);
    if (i === end) continue;
    pathAt(st, Sa[i]!);
    Xa[i] = at[0]! + ta[i]! * at[1]!;
    Ya[i] = at[2]! + ta[i]! * at[3]!;
    i++;
  }
  if (flags) for (let i = 0; i < n; i++) flags[i] = Sa[i]! < lo || Sa[i]! > hi ? 1 : 0;
}

/**
 * A flight path given as piecewise cubics (coefficients by slot, as splineCoefficients writes
 * them) as a Transform: a target at P(S) + t (a n + b τ), τ the unit track direction, n its left
 * normal. a = k cos(crab), b = k sin(crab): the beam is square to the heading, not to the track.
 * `range` is the controls' S range, outside which points are flagged (default: the knots').
 */
export function piecewiseCubicTransform<D extends Diagnostics<"flightpath">>(
  knots: Float64Array,
  cx: Float64Array,
  cy: Float64Array,
  a: number,
  b: number,
  diagnostics: D,
  wind?: Wind,
  linear?: LinearCrab,
  range?: readonly [number, number],
): Transform<D> {
  const st = pathState(knots, cx, cy, a, b, wind, linear, range);
  const { lo: S0, hi: S1, at } = st;
  // The inverse's state, built when first asked for (the leave-one-out refits never ask).
  let inv: InverseState | undefined;
  return Object.freeze({
    model: diagnostics.model,
    range: [S0, S1] as const,
    diagnostics,
    toMap(S: number, t: number): MapPoint {
      pathAt(st, S);
      return { X: at[0]! + t * at[1]!, Y: at[2]! + t * at[3]!, extrapolated: S < S0 || S > S1 };
    },
    toMapInto(Sa: Float64Array, ta: Float64Array, Xa: Float64Array, Ya: Float64Array, flags?: Uint8Array): void {
      mapInto(st, Sa, ta, Xa, Ya, flags);
    },
    toImage(X: number, Y: number): StripPoint {
      const code = inverse();
      code.invertPoint((inv ??= code.inverseState(st)), X, Y);
      const S = inv.best[0]!;
      return { S, t: inv.best[1]!, extrapolated: !(S >= S0 && S <= S1) };
    },
    toImageInto(Xa: Float64Array, Ya: Float64Array, Sa: Float64Array, ta: Float64Array, flags?: Uint8Array): void {
      const code = inverse();
      code.invertInto((inv ??= code.inverseState(st)), Xa, Ya, Sa, ta, flags);
    },
  });
}
