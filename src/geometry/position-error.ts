/**
 * A rough error for a projected position: the controls' leave-one-out errors, linear in S between
 * the neighbouring controls that have one (the end control's beyond the ends), and in quadrature
 * with it the error that grows with range, |t| times the stated standard deviations of k (across
 * track) and the crab (along track). One rule for the targets table, its CSV, the floe sightings'
 * 1-sigma (app and command line) and the accuracy report; its calibration against the simulator's
 * truth is in docs/accuracy.md.
 */
import type { ModelDiagnostics } from "./models";
import type { Diagnostics } from "./types";

/** A control's S and its leave-one-out error (a 2-D distance, map units). */
export interface ErrorNode {
  readonly S: number;
  readonly e: number;
}

/** The error that grows with range: per unit of |t|, map units per strip unit (0 where the fit states none). */
export interface RangeError {
  readonly t: ArrayLike<number>;
  readonly perUnit: number;
}

/**
 * The error estimate (2-D, map units) at each S (and t, with `range`); NaN everywhere when no node
 * has a finite error.
 */
export function interpolatedErrors(
  nodes: readonly ErrorNode[],
  S: ArrayLike<number>,
  limit = Infinity,
  range?: RangeError,
): Float64Array {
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
  if (range && range.perUnit > 0)
    for (let i = 0; i < out.length; i++) out[i] = Math.hypot(out[i]!, range.t[i]! * range.perUnit);
  return out;
}

/**
 * flightpath's error per unit of range: the root sum of squares of k's standard deviation (across
 * track) and k times the crab's in radians (along track); 0 for other models or where neither is known.
 * Without it, on held-out pairs of passes the errors at 20 km range were 2.7 times their estimate and
 * 0.9 times on the line (docs/accuracy.md).
 */
export function rangeErrorPerUnit(diagnostics: Diagnostics): number {
  // Every model's diagnostics are one of ModelDiagnostics; `model` tells them apart.
  const d = diagnostics as ModelDiagnostics;
  if (d.model !== "flightpath") return 0;
  const { k, crab } = d.details;
  const across = k.sd,
    along = (Math.abs(k.value) * crab.sdDegrees * Math.PI) / 180;
  return Math.hypot(Number.isFinite(across) ? across : 0, Number.isFinite(along) ? along : 0);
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

/**
 * A fit's error estimate (2-D, map units) at each target (S, t): its controls' leave-one-out errors
 * (by id) and its range error, interpolatedErrors' rule. `controls`: the ones the fit took.
 */
export const fitErrors = (
  diagnostics: Diagnostics,
  controls: readonly { readonly id: string; readonly S: number }[],
  S: ArrayLike<number>,
  t: ArrayLike<number>,
): Float64Array =>
  interpolatedErrors(leaveOneOutNodes(diagnostics, controls), S, Infinity, {
    t,
    perUnit: rangeErrorPerUnit(diagnostics),
  });
