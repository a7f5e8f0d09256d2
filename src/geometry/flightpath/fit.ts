/** The default model's fit, as named steps: roles, knots, offsets, directions, smoothing, finish. */
import { type PreparedControls, prepareControls } from "../controls";
import { type Control, FitError, type Transform } from "../types";
import { WIND_MAX } from "./arc";
import { finish } from "./finish";
import { pathKnots } from "./knots";
import { offsetMode } from "./offsets";
import { pathTurn } from "./roles";
import { chooseSmoothing, SMOOTHING_GRID } from "./smoothing";
import { iterateDirections, primeDirections, type SplinePath, splinePath } from "./spline-path";
import type { Solution } from "./system";
import type { FlightpathDetails, FlightpathDiagnostics, FlightpathOptions, Mode, Fitted } from "./types";

/**
 * "auto" takes the crab linear in S only when its leave-one-out RMS is below this fraction of the
 * constant crab's: with 9 controls leave-one-out is a noisy judge (docs/flightpath-choices.md).
 */
export const LINEAR_CRAB_LOO_ADVANTAGE = 0.8;

/**
 * The default model: a smooth flight path P(S) (natural cubic splines, penalised least squares
 * with the weight chosen by generalised cross-validation), and the beam square to the heading,
 * so that a target lies at P(S) + k t (cos c n + sin c τ) with c the crab angle. k and c are
 * estimated when the controls spread across the swath, else taken as given (k = 1, c = 0).
 * Heading-invariant: any flight direction, U-turns included.
 */
export function fitFlightpath(
  controls: readonly Control[],
  options: FlightpathOptions = {},
): Transform<FlightpathDiagnostics> {
  if (options.k !== undefined && !(Number.isFinite(options.k) && options.k > 0)) {
    throw new FitError(`k must be a positive number, got ${options.k}`);
  }
  const c = prepareControls(controls, 2, false);
  const knots = pathKnots(c);
  const mode = offsetMode(c, knots, options, () => firstTurn(c, knots, options));
  if (mode === "choose") return chooseCrab(controls, options);
  const solved = solveSpline(c, knots, mode, options);
  // A wind the solve cannot find, or past the airspeed's WIND_MAX: one crab angle instead.
  if (mode === "wind" && (!solved || Math.hypot(solved.path.wx, solved.path.wy) > WIND_MAX))
    return fitFlightpath(controls, { ...options, crabModel: "constant" });
  if (!solved) throw new FitError(singularMessage(mode));
  const crabModel = mode === "wind" ? "wind" : mode === "linear" ? "linear" : "constant";
  return finish(controls, { ...options, crabModel }, fitted(solved.path, solved.sol, solved.mu), fitFlightpath);
}

/** The spline path in this mode: directions primed and iterated, the smoothing chosen; undefined where singular. */
function solveSpline(c: PreparedControls, knots: Float64Array, mode: Mode, options: FlightpathOptions) {
  const path = splinePath(c, knots, mode, options);
  let mu = options.smoothing ?? SMOOTHING_GRID[0];
  primeDirections(path, mu);
  let sol = iterateDirections(path, mu);
  if (!sol) return undefined;
  if (options.smoothing === undefined) ({ mu, sol } = chooseSmoothing(path, mu, sol));
  return { path, mu, sol };
}

/** The turn of a first fit with one crab angle (0 where it is singular): whether "auto" should estimate a wind. */
function firstTurn(c: PreparedControls, knots: Float64Array, options: FlightpathOptions): number {
  const solved = solveSpline(c, knots, "both", options);
  return solved ? pathTurn(solved.path.theta) : 0;
}

const singularMessage = (mode: Mode) =>
  mode === "fixed"
    ? "flightpath: the controls do not determine a path (singular system)"
    : "flightpath: the controls do not determine k and the crab angle; give k, or spread controls across the swath";

/** The solved spline path as finish takes it: offsets back in map units. */
function fitted(s: SplinePath, sol: Solution, mu: number): Fitted {
  const { c, knots, sys, L, mode } = s;
  return {
    c,
    knots,
    sys,
    sol,
    mu,
    a: s.a * L,
    b: s.b * L,
    L,
    cx: s.cx,
    cy: s.cy,
    ux: s.ux,
    uy: s.uy,
    mode,
    n: c.length,
    m: knots.length,
    // The wind turned from the normalised axes to the map's.
    wind:
      mode === "wind" ? { wx: s.ux * s.wx - s.uy * s.wy, wy: s.uy * s.wx + s.ux * s.wy, crabAt: s.crabAt } : undefined,
    theta: s.theta,
    linear: mode === "linear" ? { ref: s.sMid, slope: (s.bSlope * L) / s.sHalf } : undefined,
  };
}

/**
 * "auto" where a crab linear in S is constrained: both fits, each with its leave-one-out errors,
 * and the linear crab only where those are clearly smaller. The diagnostics say which, and why.
 */
function chooseCrab(controls: readonly Control[], options: FlightpathOptions): Transform<FlightpathDiagnostics> {
  const constant = fitFlightpath(controls, { ...options, crabModel: "constant" });
  let linear: Transform<FlightpathDiagnostics> | undefined;
  try {
    linear = fitFlightpath(controls, { ...options, crabModel: "linear" });
  } catch {
    linear = undefined;
  }
  const looOf = (f: Transform<FlightpathDiagnostics> | undefined) => {
    const d = f?.diagnostics.details;
    return d ? d.looRms[d.path] : NaN;
  };
  const looRms = { constant: looOf(constant), linear: looOf(linear) };
  const useLinear = linear !== undefined && looRms.linear < LINEAR_CRAB_LOO_ADVANTAGE * looRms.constant;
  const f = useLinear ? linear! : constant;
  const details = Object.freeze<FlightpathDetails>({
    ...f.diagnostics.details,
    crabChoice: Object.freeze({ chosen: useLinear ? "linear" : "constant", looRms }),
  });
  return Object.freeze({ ...f, diagnostics: Object.freeze({ ...f.diagnostics, details }) });
}
