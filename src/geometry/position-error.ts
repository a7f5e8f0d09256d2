/**
 * A rough error for a projected position from the controls' leave-one-out errors: linear in S
 * between the neighbouring controls that have one, the end control's beyond the ends. One rule for
 * the targets table, its CSV, the floe sightings' 1-sigma (app and command line) and the accuracy
 * report; its calibration against the simulator's truth is in docs/accuracy.md.
 */
import type { Diagnostics } from "./types";

/** A control's S and its leave-one-out error (a 2-D distance, map units). */
export interface ErrorNode {
  readonly S: number;
  readonly e: number;
}

/** The error estimate (2-D, map units) at each S; NaN everywhere when no node has a finite error. */
export function interpolatedErrors(nodes: readonly ErrorNode[], S: ArrayLike<number>, limit = Infinity): Float64Array {
  const sorted = nodes.filter((n) => Number.isFinite(n.e) && Number.isFinite(n.S)).sort((a, b) => a.S - b.S);
  const out = new Float64Array(Math.min(S.length, limit)).fill(NaN);
  if (sorted.length === 0) return out;
  const last = sorted.length - 1;
  for (let i = 0; i < out.length; i++) {
    const s = S[i]!;
    let j = 0;
    while (j <= last && sorted[j]!.S < s) j++;
    if (j === 0) out[i] = sorted[0]!.e;
    else if (j > last) out[i] = sorted[last]!.e;
    else {
      const a = sorted[j - 1]!,
        b = sorted[j]!;
      out[i] = a.e + ((s - a.S) / (b.S - a.S)) * (b.e - a.e);
    }
  }
  return out;
}

/** The nodes of a fit's controls (`controls` by id, with their S): flightpath's leave-one-out errors; none for other models. */
export function leaveOneOutNodes(
  diagnostics: Diagnostics,
  controls: readonly { readonly id: string; readonly S: number }[],
): ErrorNode[] {
  const d = diagnostics as { model: string; details?: { controls?: readonly { id: string; leaveOneOut: number }[] } };
  if (d.model !== "flightpath" || !d.details?.controls) return [];
  const S = new Map(controls.map((c) => [c.id, c.S]));
  return d.details.controls.flatMap((c) => {
    const s = S.get(c.id);
    return s === undefined ? [] : [{ S: s, e: c.leaveOneOut }];
  });
}
