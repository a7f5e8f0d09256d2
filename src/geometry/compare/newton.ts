import { NEWTON_MAX_HALVINGS, NEWTON_MAX_ITER, NEWTON_REL_TOL, NEWTON_RESIDUAL_ULPS } from "./constants";
import { type Affine, affineInverseInto } from "./affine-map";

/**
 * A smooth forward map strip -> map. Writes X, Y to w[0], w[1] and, when `jac` is true, the
 * Jacobian dX/dS, dX/dt, dY/dS, dY/dt to w[2..5].
 */
export type Forward = (S: number, t: number, w: Float64Array, jac: boolean) => void;

/**
 * Invert a smooth forward map at (X, Y) by Newton's method from the start affine's inverse,
 * halving a step while it makes the residual grow. Writes (S, t) to out[0], out[1]; `w` is
 * caller-owned scratch of length 6, so nothing is allocated. `extent` is the controls' strip
 * extent: the step tolerance is NEWTON_REL_TOL relative to it (or to |S| + |t| when larger). It
 * also stops when the residual is within NEWTON_RESIDUAL_ULPS ulps of max(|X|, |Y|): at large map
 * coordinates that is all the forward map can resolve, and the step may never get below tolerance.
 * Returns false, with NaN in out, where the Jacobian vanishes or NEWTON_MAX_ITER is reached.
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
  let S = out[0]!, t = out[1]!;
  forward(S, t, w, true);
  let r = Math.hypot(X - w[0]!, Y - w[1]!);
  const rTol = NEWTON_RESIDUAL_ULPS * Number.EPSILON * Math.max(Math.abs(X), Math.abs(Y));
  for (let it = 0; it < NEWTON_MAX_ITER; it++) {
    if (r <= rTol) {
      out[0] = S;
      out[1] = t;
      return Number.isFinite(S) && Number.isFinite(t);
    }
    const rx = X - w[0]!, ry = Y - w[1]!;
    const j11 = w[2]!, j12 = w[3]!, j21 = w[4]!, j22 = w[5]!;
    const det = j11 * j22 - j12 * j21;
    if (!(Math.abs(det) > 0) || !Number.isFinite(det)) break;
    let dS = (j22 * rx - j12 * ry) / det, dt = (j11 * ry - j21 * rx) / det;
    const tol = NEWTON_REL_TOL * Math.max(extent, Math.abs(S) + Math.abs(t));
    const small = Math.abs(dS) + Math.abs(dt) <= tol;
    for (let h = 0; ; h++) {
      forward(S + dS, t + dt, w, true);
      const r1 = Math.hypot(X - w[0]!, Y - w[1]!);
      // Accept a step that does not make things worse; a tiny one is rounding, accept it too.
      if (r1 <= r || small || h >= NEWTON_MAX_HALVINGS) {
        r = r1;
        break;
      }
      dS /= 2;
      dt /= 2;
    }
    S += dS;
    t += dt;
    if (small) {
      out[0] = S;
      out[1] = t;
      return Number.isFinite(S) && Number.isFinite(t);
    }
  }
  out[0] = NaN;
  out[1] = NaN;
  return false;
}
