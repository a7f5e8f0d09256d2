/** Which offset parameters a flightpath fit estimates: k, the crab, and the crab's form. */
import type { PreparedControls } from "../controls";
import { LOO_MAX_CONTROLS } from "./leave-one-out";
import { lineTurn } from "./roles";
import type { FlightpathOptions, Mode } from "./types";

/** Estimate k and crab only when the controls' t spans this fraction of their S range. */
export const ESTIMATE_T_SPREAD = 0.05;
/** Turn of the flight line (radians) from which a steady wind, not one crab angle, is estimated. */
export const WIND_MIN_TURN = (20 * Math.PI) / 180;
/** ... and the controls off the flight line it then needs. */
const WIND_MIN_OFF_LINE = 3;
/** A crab linear in S needs this many controls off the flight line ... */
export const LINEAR_CRAB_MIN_OFF_LINE = 3;
/** ... spread along track over this fraction of the knots' S span. */
export const LINEAR_CRAB_MIN_SPREAD = 0.5;

/**
 * The offset mode the controls support, or "choose" where a crab linear in S is constrained and
 * "auto" must weigh it against one angle by leave-one-out (chooseCrab). A turning flight in a
 * steady wind crabs by an angle that turns with it (sin c = (W/V) · n(θ)): estimated as a wind when
 * the line controls turn enough and enough controls lie off the line. A crab that changes along
 * track is seen only by controls off the line, and only if they spread along track.
 */
export function offsetMode(
  c: PreparedControls,
  onLine: Uint8Array,
  knots: Float64Array,
  options: FlightpathOptions,
): Mode | "choose" {
  const n = c.length,
    spanS = knots[knots.length - 1]! - knots[0]!;
  const spread = Math.max(...c.t) - Math.min(...c.t) >= ESTIMATE_T_SPREAD * spanS;
  if (!spread) return "fixed";
  if (options.k !== undefined) return options.crab === undefined ? "crab" : "fixed";
  if (options.crab !== undefined) return "k";
  const crabModel = options.crabModel ?? "auto";
  const offLine = n - onLine.reduce((s, v) => s + v, 0);
  if ((crabModel === "auto" || crabModel === "wind") && lineTurn(c, onLine) >= WIND_MIN_TURN) {
    if (offLine >= WIND_MIN_OFF_LINE) return "wind";
  }
  const offS = Array.from(c.S).filter((_, i) => onLine[i] === 0);
  const linearConstrained =
    offS.length >= LINEAR_CRAB_MIN_OFF_LINE && Math.max(...offS) - Math.min(...offS) >= LINEAR_CRAB_MIN_SPREAD * spanS;
  if (crabModel === "linear" && linearConstrained) return "linear";
  if (crabModel === "auto" && linearConstrained && !options.skipLeaveOneOut && n <= LOO_MAX_CONTROLS) return "choose";
  return "both";
}
