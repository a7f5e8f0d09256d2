import type { Diagnostics, Interpolation, MapPoint, StripPoint, Transform } from "../types";
import type { Affine } from "./affine-map";
import { checkBatch } from "./batch";
import { type Forward, newtonInverse } from "./newton";
import { newtonStart } from "./affine";
import type { Frame } from "./frame";
import type { PreparedControls } from "../controls";
import { sRange } from "./prepare";

/** What a smooth (non-affine) comparison method hands to `smoothTransform`. */
export interface SmoothSpec<D extends Diagnostics> {
  readonly model: D["model"];
  readonly forward: Forward;
  /** An affine approximation whose closed-form inverse starts Newton's iteration. */
  readonly start: Affine;
  /** The controls' strip extent, the scale of Newton's step tolerance. */
  readonly extent: number;
  readonly range: readonly [number, number];
  readonly diagnostics: D;
}

/**
 * A frozen `Transform` for a smooth forward map with its Jacobian. The inverse is Newton's
 * iteration (`newtonInverse`, the preimage nearest the start affine's); where there is none the
 * point comes back as NaN, flagged extrapolated. The batch forms refuse short arrays (RangeError).
 * Scratch arrays belong to the transform, so the batch forms allocate nothing per point.
 */
export function smoothTransform<D extends Diagnostics>(spec: SmoothSpec<D>): Transform<D> {
  const { model, forward, start, extent, range, diagnostics } = spec;
  const [lo, hi] = range;
  const w = new Float64Array(6),
    st = new Float64Array(2);
  const outside = (S: number) => !(S >= lo && S <= hi);
  return Object.freeze({
    model,
    range,
    diagnostics,
    toMap(S: number, t: number): MapPoint {
      forward(S, t, w, false);
      return { X: w[0]!, Y: w[1]!, extrapolated: outside(S) };
    },
    toImage(X: number, Y: number): StripPoint {
      newtonInverse(forward, start, extent, X, Y, st, w);
      return { S: st[0]!, t: st[1]!, extrapolated: outside(st[0]!) };
    },
    toMapInto(Sa: Float64Array, ta: Float64Array, Xa: Float64Array, Ya: Float64Array, flags?: Uint8Array) {
      checkBatch("toMapInto", ["S", "t", "X", "Y"], Sa, ta, Xa, Ya, flags);
      for (let p = 0; p < Sa.length; p++) {
        forward(Sa[p]!, ta[p]!, w, false);
        Xa[p] = w[0]!;
        Ya[p] = w[1]!;
        if (flags) flags[p] = outside(Sa[p]!) ? 1 : 0;
      }
    },
    toImageInto(Xa: Float64Array, Ya: Float64Array, Sa: Float64Array, ta: Float64Array, flags?: Uint8Array) {
      checkBatch("toImageInto", ["X", "Y", "S", "t"], Xa, Ya, Sa, ta, flags);
      for (let p = 0; p < Xa.length; p++) {
        newtonInverse(forward, start, extent, Xa[p]!, Ya[p]!, st, w);
        Sa[p] = st[0]!;
        ta[p] = st[1]!;
        if (flags) flags[p] = outside(st[0]!) ? 1 : 0;
      }
    },
  });
}

/**
 * The Transform of a fitted smooth method: Newton starts from the controls' affine, and k is the
 * cross-track scale of the forward map at the controls' centroid. The details are the method's,
 * with the frame its inputs were normalised in; `interpolates`, where the fit passes through every
 * control by construction.
 */
export function fittedSmooth<M extends string, D extends object>(
  method: M,
  forward: Forward,
  c: PreparedControls,
  frame: Frame,
  solved: { readonly condition: number; readonly warnings: readonly string[] },
  details: D,
  interpolates?: Interpolation,
): Transform<Diagnostics<M, D & { readonly frame: Frame }>> {
  const w = new Float64Array(6);
  forward(frame.cx, frame.cy, w, true);
  return smoothTransform({
    model: method,
    forward,
    start: newtonStart(method, c),
    extent: frame.scale,
    range: sRange(c),
    diagnostics: Object.freeze({
      model: method,
      k: Math.hypot(w[3]!, w[5]!),
      condition: solved.condition,
      warnings: Object.freeze([...solved.warnings]),
      ...(interpolates ? { interpolates } : {}),
      details: Object.freeze({ ...details, frame }),
    }),
  });
}
