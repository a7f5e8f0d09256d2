/**
 * The spline path's smoothing weight: by generalised cross-validation where the controls are
 * redundant, by restricted likelihood where only the smoothing determines k and the crab.
 */
import { type SplinePath, iterateDirections, setDirections } from "./spline-path";
import { type Solution, solveSystem } from "./system";

/** Smoothing weights tried (dimensionless, per unit knot spacing). */
export const SMOOTHING_GRID = [1e-6, 1e-5, 1e-4, 1e-3, 1e-2, 1e-1, 1, 10] as const;
/** A weight must beat the best so far by this fraction: ties go to the lighter smoothing. */
const GCV_TIE = 1e-9;
/** The roughness ∫P_x''² + ∫P_y''² leaves the lines in x and y unpenalised: 4 of them. */
export const UNPENALISED_PATH = 4;
/**
 * Weights tried by restricted likelihood, per unit of the knots' S span (not knot spacing, so that
 * a strip of 300 controls is offered the same stiffness as one of 9): 1e-9 to 100, a decade apart.
 * On the 5 + 4 strip (9 knots) the optimum lies at 6e-4 to 6e-3 (docs/flightpath-choices.md).
 */
const LIKELIHOOD_GRID = Array.from({ length: 12 }, (_, i) => 10 ** (i - 9));
/**
 * A lighter weight must beat the stiffer ones' score by this (a hundredth of a log-likelihood unit):
 * where the likelihood is flat toward the light end (the path can pass through every control there),
 * the stiffest of the flat weights, whose k and crab the roughness holds less precariously.
 */
const LIKELIHOOD_TIE = 0.01;
/** Restricted likelihood's choice is made again at the directions it gives, at most this many times. */
const LIKELIHOOD_PASSES = 4;

/** Whether restricted likelihood chooses the weight: the offsets are estimated, and the controls do not over-determine the path. */
const byLikelihoodHere = (s: SplinePath) => !(redundancyOf(s) > 0) && s.sys.q > 0;
const redundancyOf = (s: SplinePath) => 2 * s.sys.t.length - 2 * s.sys.m - s.sys.q;

/** The grid's weights in the system's units (per unit knot spacing): the span's (m - 1)³ times. */
const likelihoodGrid = (m: number) => LIKELIHOOD_GRID.map((g) => g * (m - 1) ** 3);

/**
 * Exact interpolation where the controls just determine the path and its offsets (k and the crab
 * held); GCV where they over-determine it (several at one S); restricted likelihood where the
 * offsets are estimated with a knot at every control, so that the path could pass through them all
 * at any k and crab and only its roughness decides them (docs/flightpath-choices.md, "No line band").
 * The fit is then iterated at the weight chosen.
 */
export function chooseSmoothing(s: SplinePath, mu: number, sol: Solution): { mu: number; sol: Solution } {
  const redundancy = redundancyOf(s);
  if (!(redundancy > 0) && !byLikelihoodHere(s)) return { mu, sol };
  // The score is taken at the directions of the weight before: chosen again until it stays.
  for (let pass = 0; pass < LIKELIHOOD_PASSES; pass++) {
    setDirections(s);
    const best = redundancy > 0 ? byCrossValidation(s) : byLikelihood(s);
    if (!best || best === mu) break;
    const next = iterateDirections(s, best);
    if (!next) break;
    mu = best;
    sol = next;
    if (redundancy > 0) break;
  }
  return { mu, sol };
}

/** GCV's weight over the grid, at the current directions. */
function byCrossValidation(s: SplinePath): number | undefined {
  const { sys } = s,
    n = sys.t.length;
  let best: { mu: number; score: number } | undefined;
  for (const w of SMOOTHING_GRID) {
    const trial = solveSystem(sys, w);
    const dof = 2 * n - (trial?.edf() ?? 2 * n);
    if (!trial || !(dof > 0)) continue;
    const score = (2 * n * trial.rss) / (dof * dof);
    if (best === undefined || score < best.score * (1 - GCV_TIE)) best = { mu: w, score };
  }
  return best?.mu;
}

/**
 * Restricted likelihood's weight over the grid, at the current directions, with the noise variance
 * profiled out, as the arc path's heading roughness is chosen (arc.ts):
 * (N - p0) log(rss + μ R) + log det(AᵀA + μR) - rank(R) log μ.
 */
function byLikelihood(s: SplinePath): number | undefined {
  const { sys } = s,
    n = sys.t.length;
  const rank = 2 * (sys.m - 2),
    p0 = UNPENALISED_PATH + sys.q;
  let best: { mu: number; score: number } | undefined;
  // From the stiffest down: a lighter weight must beat the best so far by LIKELIHOOD_TIE.
  for (const w of likelihoodGrid(sys.m).reverse()) {
    const trial = solveSystem(sys, w);
    if (!trial) continue;
    // R >= 0, but round-off can take it below on a path in its null space (a line).
    const score =
      (2 * n - p0) * Math.log(trial.rss + w * Math.max(trial.roughness, 0)) + trial.logDet - rank * Math.log(w);
    if (Number.isFinite(score) && (best === undefined || score < best.score - LIKELIHOOD_TIE)) best = { mu: w, score };
  }
  return best?.mu;
}
