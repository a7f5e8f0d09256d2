/** The path's knots: at the S of every control. */
import type { PreparedControls } from "../controls";
import { FitError } from "../types";

/** Knots nearer than this fraction of the S span are merged. */
export const KNOT_GAP_REL = 1e-9;
/** The smallest S span between knots that the fit accepts. */
const MIN_SPAN = 1e-100;

/**
 * Knots at the S of every control: each informs the path, whatever its distance from the line (the
 * smoothing, not the knots, decides how closely the path follows it). Fails when the knots span no S.
 */
export function pathKnots(c: PreparedControls): Float64Array {
  // c.S is sorted: the distinct values are those unlike their predecessor.
  let list: number[] = [];
  for (let i = 0; i < c.length; i++) if (c.S[i] !== list[list.length - 1]) list.push(c.S[i]!);
  // Knots closer than this share one: a near-zero interval would make the spline's cubic blow up.
  const minGap = KNOT_GAP_REL * (list[list.length - 1]! - list[0]!);
  list = list.filter((x, i) => i === 0 || x - list[i - 1]! > minGap);
  // A span this small is no strip, and its cubic coefficients (1/h^2) would overflow.
  if (!(list[list.length - 1]! - list[0]! > MIN_SPAN)) list = list.slice(0, 1);
  if (list.length < 2) {
    throw new FitError(`flightpath needs controls at two or more different S; all ${c.length} are at S = ${c.S[0]}`);
  }
  return Float64Array.from(list);
}
