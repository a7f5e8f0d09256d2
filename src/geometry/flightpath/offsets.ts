/** Which offset parameters a flightpath fit estimates: k, the crab, and the crab's form. */
import type { PreparedControls } from "../controls";
import { LOO_MAX_CONTROLS } from "./leave-one-out";
import { levers } from "./roles";
import type { FlightpathOptions, Mode } from "./types";

/** Estimate k and crab only when the controls' t spans this fraction of their S range. */
export const ESTIMATE_T_SPREAD = 0.05;
/** Turn of the flight line (radians) from which a steady wind, not one crab angle, is estimated. */
export const WIND_MIN_TURN = (20 * Math.PI) / 180;
/**
 * A wind or a crab linear in S adds an offset unknown, seen only through the controls' levers t:
 * either needs this t²-weighted count of them (roles.ts), three controls off the line less what the
 * picking noise of those on it takes from the count (docs/flightpath-choices.md, "No line band").
 */
export const MIN_LEVERS = 2.5;
/**
 * A crab linear in S needs the levers spread along track: their t²-weighted standard deviation of S
 * at least this fraction of the knots' S span (three levers evenly over half the span: 0.204).
 */
export const LINEAR_CRAB_MIN_SPREAD = 0.2;

/** Whether the controls' t spread is under ESTIMATE_T_SPREAD of the knots' S span: all near the line. */
export function nearLine(c: PreparedControls, knots: Float64Array): boolean {
  const spanS = knots[knots.length - 1]! - knots[0]!;
  return !(Math.max(...c.t) - Math.min(...c.t) >= ESTIMATE_T_SPREAD * spanS);
}

/**
 * The offset mode the controls support, or "choose" where a crab linear in S is constrained and
 * "auto" must weigh it against one angle by leave-one-out (chooseCrab). A turning flight in a
 * steady wind crabs by an angle that turns with it (sin c = (W/V) · n(θ)): "auto" estimates it as a
 * wind where the path turns by WIND_MIN_TURN (`turn`, asked for only then: the turn of a first fit)
 * and the levers allow. A crab that changes along track is seen only through the levers, and only
 * where they spread along track.
 */
export function offsetMode(
  c: PreparedControls,
  knots: Float64Array,
  options: FlightpathOptions,
  turn: () => number = () => 0,
): Mode | "choose" {
  const n = c.length,
    spanS = knots[knots.length - 1]! - knots[0]!;
  if (nearLine(c, knots)) return "fixed";
  if (options.k !== undefined) return options.crab === undefined ? "crab" : "fixed";
  if (options.crab !== undefined) return "k";
  const crabModel = options.crabModel ?? "auto";
  const lv = levers(c);
  const enough = lv.count >= MIN_LEVERS;
  if (enough && (crabModel === "wind" || (crabModel === "auto" && turn() >= WIND_MIN_TURN))) return "wind";
  const linearConstrained = enough && lv.sSpread >= LINEAR_CRAB_MIN_SPREAD * spanS;
  if (crabModel === "linear" && linearConstrained) return "linear";
  if (crabModel === "auto" && linearConstrained && !options.skipLeaveOneOut && n <= LOO_MAX_CONTROLS) return "choose";
  return "both";
}
