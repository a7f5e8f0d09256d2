/** The spline path's smoothing weight, chosen by generalised cross-validation where the controls are redundant. */
import { type SplinePath, iterateDirections, setDirections } from "./spline-path";
import { type Solution, solveSystem } from "./system";

/** Smoothing weights tried by generalised cross-validation (dimensionless, per unit knot spacing). */
export const SMOOTHING_GRID = [1e-6, 1e-5, 1e-4, 1e-3, 1e-2, 1e-1, 1, 10] as const;
/** A weight must beat the best so far by this fraction: ties go to the lighter smoothing. */
const GCV_TIE = 1e-9;

/**
 * Exact interpolation unless the controls over-determine the path (several at one S, or more
 * than the offsets need): then GCV picks the smoothing, and the fit is iterated at it. With
 * fewer than that, GCV and leave-one-out choices were measured to be erratic (docs/accuracy.md).
 */
export function chooseSmoothing(s: SplinePath, mu: number, sol: Solution): { mu: number; sol: Solution } {
  const { sys } = s,
    n = sys.t.length;
  const redundancy = 2 * n - 2 * sys.m - sys.q;
  if (!(redundancy > 0)) return { mu, sol };
  setDirections(s);
  let best: { mu: number; score: number } | undefined;
  for (const w of SMOOTHING_GRID) {
    const trial = solveSystem(sys, w);
    const dof = 2 * n - (trial?.edf() ?? 2 * n);
    if (!trial || !(dof > 0)) continue;
    const score = (2 * n * trial.rss) / (dof * dof);
    if (best === undefined || score < best.score * (1 - GCV_TIE)) best = { mu: w, score };
  }
  if (!best || best.mu === mu) return { mu, sol };
  return { mu: best.mu, sol: iterateDirections(s, best.mu) ?? sol };
}
