import {
  NEWTON_MAX_DRIFT,
  NEWTON_MAX_HALVINGS,
  NEWTON_MAX_ITER,
  NEWTON_MAX_STEP,
  NEWTON_REL_TOL,
  NEWTON_RESIDUAL_ULPS,
  NEWTON_SEED_SPACING,
  NEWTON_SEEDS,
  NEWTON_TRUST,
} from "./constants";
import { type Affine, affineInverseInto } from "./affine-map";

/**
 * A smooth forward map strip -> map. Writes X, Y to w[0], w[1] and, when `jac` is true, the
 * Jacobian dX/dS, dX/dt, dY/dS, dY/dt to w[2..5].
 */
export type Forward = (S: number, t: number, w: Float64Array, jac: boolean) => void;

// Seeds of the fallback search: (S, t, residual) of the NEWTON_SEEDS best grid points. Module
// scratch, so the batch forms allocate nothing; forward maps never call back into Newton.
const seeds = new Float64Array(3 * NEWTON_SEEDS);

/**
 * Newton's method for forward(S, t) = (X, Y) from (S, t), halving a step while it makes the
 * residual grow and capping its length at maxStep. Stops on a step below NEWTON_REL_TOL of the
 * extent (or of |S| + |t| when larger), or on a residual below rTol. Writes the root to out;
 * false where the Jacobian vanishes or NEWTON_MAX_ITER is reached.
 */
function newtonFrom(
  forward: Forward,
  extent: number,
  X: number,
  Y: number,
  rTol: number,
  S: number,
  t: number,
  out: Float64Array,
  w: Float64Array,
  maxStep: number,
): boolean {
  forward(S, t, w, true);
  let r = Math.hypot(X - w[0]!, Y - w[1]!);
  for (let it = 0; it < NEWTON_MAX_ITER; it++) {
    if (r <= rTol) return finish(S, t, out);
    const rx = X - w[0]!,
      ry = Y - w[1]!;
    const j11 = w[2]!,
      j12 = w[3]!,
      j21 = w[4]!,
      j22 = w[5]!;
    const det = j11 * j22 - j12 * j21;
    if (!(Math.abs(det) > 0) || !Number.isFinite(det)) return false;
    let dS = (j22 * rx - j12 * ry) / det,
      dt = (j11 * ry - j21 * rx) / det;
    const len = Math.abs(dS) + Math.abs(dt) > maxStep ? Math.hypot(dS, dt) : 0;
    if (len > maxStep) {
      dS *= maxStep / len;
      dt *= maxStep / len;
    }
    // A tiny step is rounding: take it and stop.
    if (Math.abs(dS) + Math.abs(dt) <= NEWTON_REL_TOL * Math.max(extent, Math.abs(S) + Math.abs(t)))
      return finish(S + dS, t + dt, out);
    for (let h = 0; ; h++) {
      forward(S + dS, t + dt, w, true);
      const r1 = Math.hypot(X - w[0]!, Y - w[1]!);
      if (r1 <= r || h >= NEWTON_MAX_HALVINGS) {
        r = r1;
        break;
      }
      dS /= 2;
      dt /= 2;
    }
    S += dS;
    t += dt;
  }
  return false;
}

/**
 * Invert a smooth forward map at (X, Y): the preimage nearest the start affine's inverse (S0, t0).
 * Writes (S, t) to out[0], out[1]; `w` is caller-owned scratch of length 6, so nothing is
 * allocated. `extent` is the controls' strip extent, the scale of every distance here.
 *
 * Newton from (S0, t0) first; a root within NEWTON_TRUST extents is taken. Else (a fold sent it
 * far, or it stalled) a grid of seeds NEWTON_SEED_SPACING extents apart over the disc of
 * NEWTON_MAX_DRIFT extents about (S0, t0) is scanned, Newton runs from the NEWTON_SEEDS with the
 * smallest residual (steps capped at NEWTON_MAX_STEP extents, to stay in the seed's basin), and
 * the root nearest (S0, t0) wins. Newton also stops on a residual within NEWTON_RESIDUAL_ULPS ulps
 * of max(|X|, |Y|): at large map coordinates that is all the forward map resolves.
 * Returns false, with NaN in out, when no root lies within NEWTON_MAX_DRIFT extents of (S0, t0).
 */
export function newtonInverse(
  forward: Forward,
  start: Affine,
  extent: number,
  X: number,
  Y: number,
  out: Float64Array,
  w: Float64Array,
): boolean {
  affineInverseInto(start, X, Y, out);
  const S0 = out[0]!,
    t0 = out[1]!;
  const rTol = NEWTON_RESIDUAL_ULPS * Number.EPSILON * Math.max(Math.abs(X), Math.abs(Y));
  let bestS = NaN,
    bestT = NaN,
    bestD = NEWTON_MAX_DRIFT * extent;
  if (newtonFrom(forward, extent, X, Y, rTol, S0, t0, out, w, Infinity)) {
    const d = Math.hypot(out[0]! - S0, out[1]! - t0);
    if (d <= NEWTON_TRUST * extent) return true;
    if (d <= bestD) {
      bestS = out[0]!;
      bestT = out[1]!;
      bestD = d;
    }
  }
  if (!(Number.isFinite(S0) && Number.isFinite(t0))) return finish(NaN, NaN, out);
  // Fallback: the best seeds on the grid, by residual, kept sorted.
  seeds.fill(Infinity);
  const h = NEWTON_SEED_SPACING * extent,
    g = Math.round(NEWTON_MAX_DRIFT / NEWTON_SEED_SPACING),
    maxStep = NEWTON_MAX_STEP * extent;
  for (let i = -g; i <= g; i++) {
    for (let j = -g; j <= g; j++) {
      if (i * i + j * j > g * g) continue;
      forward(S0 + i * h, t0 + j * h, w, false);
      const r = Math.hypot(X - w[0]!, Y - w[1]!);
      let k = NEWTON_SEEDS - 1;
      if (!(r < seeds[3 * k + 2]!)) continue;
      for (; k > 0 && seeds[3 * (k - 1) + 2]! > r; k--) seeds.copyWithin(3 * k, 3 * (k - 1), 3 * k);
      seeds[3 * k] = S0 + i * h;
      seeds[3 * k + 1] = t0 + j * h;
      seeds[3 * k + 2] = r;
    }
  }
  for (let k = 0; k < NEWTON_SEEDS && Number.isFinite(seeds[3 * k + 2]!); k++) {
    if (!newtonFrom(forward, extent, X, Y, rTol, seeds[3 * k]!, seeds[3 * k + 1]!, out, w, maxStep)) continue;
    const d = Math.hypot(out[0]! - S0, out[1]! - t0);
    if (d <= bestD) {
      bestS = out[0]!;
      bestT = out[1]!;
      bestD = d;
    }
  }
  return finish(bestS, bestT, out);
}

/** Write (S, t) to out; true when both are finite. */
function finish(S: number, t: number, out: Float64Array): boolean {
  out[0] = S;
  out[1] = t;
  return Number.isFinite(S) && Number.isFinite(t);
}
