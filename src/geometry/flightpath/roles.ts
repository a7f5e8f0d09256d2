/**
 * What the controls can say about the beam's offsets, with no control sorted into "on the line" or
 * "off it": each control informs k and the crab in proportion to its across-track lever t², and every
 * control informs the path (docs/flightpath-choices.md, "No line band").
 */
import type { PreparedControls } from "../controls";

/** The controls' levers on the offsets: how many inform them, and how far along track they spread. */
export interface Levers {
  /**
   * The t²-weighted count (Σ t²)² / Σ t⁴: the number of controls off the line where some lie at one
   * distance from it and the rest on it, whatever that distance; 0 where every t is 0.
   */
  readonly count: number;
  /** The t²-weighted standard deviation of S (strip units): where along track the offsets are seen. */
  readonly sSpread: number;
}

export function levers(c: PreparedControls): Levers {
  let w = 0,
    w2 = 0,
    ws = 0;
  for (let i = 0; i < c.length; i++) {
    const q = c.t[i]! * c.t[i]!;
    w += q;
    w2 += q * q;
    ws += q * c.S[i]!;
  }
  if (!(w > 0)) return { count: 0, sSpread: 0 };
  const mean = ws / w;
  let v = 0;
  for (let i = 0; i < c.length; i++) v += c.t[i]! * c.t[i]! * (c.S[i]! - mean) ** 2;
  return { count: (w * w) / w2, sSpread: Math.sqrt(v / w) };
}

/** The turn of a path seen at the controls: the range of its track directions there (radians, unwrapped in S). */
export function pathTurn(theta: Float64Array): number {
  let prev = NaN,
    lo = Infinity,
    hi = -Infinity;
  for (let i = 0; i < theta.length; i++) {
    let th = theta[i]!;
    if (!Number.isNaN(prev)) th += 2 * Math.PI * Math.round((prev - th) / (2 * Math.PI));
    prev = th;
    lo = Math.min(lo, th);
    hi = Math.max(hi, th);
  }
  return hi > lo ? hi - lo : 0;
}
