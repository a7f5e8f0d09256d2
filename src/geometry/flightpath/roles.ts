/** The controls' roles in a flightpath fit: which lie on the flight line (and carry the path's knots). */
import type { PreparedControls } from "../controls";

/** Controls within this fraction of the farthest |t| count as on the flight line and carry knots. */
export const LINE_BAND = 0.2;

/** 1 for each control on the flight line, else 0 (in the prepared, sorted order). */
export function lineControls(c: PreparedControls): Uint8Array {
  let tFar = 0;
  for (let i = 0; i < c.length; i++) tFar = Math.max(tFar, Math.abs(c.t[i]!));
  const out = new Uint8Array(c.length);
  for (let i = 0; i < c.length; i++) out[i] = Math.abs(c.t[i]!) <= LINE_BAND * tFar ? 1 : 0;
  return out;
}

/** The turn of the flight line seen by the line controls: the range of their chords' directions. */
export function lineTurn(c: PreparedControls, onLine: Uint8Array): number {
  const idx = Array.from({ length: c.length }, (_, i) => i).filter((i) => onLine[i] === 1);
  let prev = NaN,
    lo = Infinity,
    hi = -Infinity;
  for (let j = 1; j < idx.length; j++) {
    const a = idx[j - 1]!,
      b = idx[j]!;
    if (c.S[b] === c.S[a]) continue;
    let th = Math.atan2(c.Y[b]! - c.Y[a]!, c.X[b]! - c.X[a]!);
    if (!Number.isNaN(prev)) th += 2 * Math.PI * Math.round((prev - th) / (2 * Math.PI));
    prev = th;
    lo = Math.min(lo, th);
    hi = Math.max(hi, th);
  }
  return hi > lo ? hi - lo : 0;
}
