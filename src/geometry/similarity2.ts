import { prepareControls } from "./controls";
import type { Control, Diagnostics, FitOptions, MapPoint, StripPoint, Transform } from "./types";

/** The details of a similarity2 fit: eq. (7)'s A and B, and the two controls it passes through. */
export interface Similarity2Details {
  readonly A: number;
  readonly B: number;
  readonly from: string;
  readonly to: string;
}

/** What a similarity2 fit says of itself. */
export type Similarity2Diagnostics = Diagnostics<"similarity2", Similarity2Details>;

/**
 * The similarity (eqs. 7a-7b) through the first and last controls by S: the paper's Table 2
 * column (4), "linear transformation only". Exact at those two controls, blind to the rest.
 * `k` is ignored: a similarity has one scale for both axes.
 */
export function fitSimilarity2(
  controls: readonly Control[],
  _options: FitOptions = {},
): Transform<Similarity2Diagnostics> {
  const c = prepareControls(controls);
  const n = c.length;
  const w0s = c.S[0]!,
    w0t = c.t[0]!,
    z0x = c.X[0]!,
    z0y = c.Y[0]!;
  const dws = c.S[n - 1]! - w0s,
    dwt = c.t[n - 1]! - w0t;
  const dzx = c.X[n - 1]! - z0x,
    dzy = c.Y[n - 1]! - z0y;
  // Complex a = dz / dw, written as X = A x - B y + C1, Y = B x + A y + C2 (eq. 7).
  const q = dws * dws + dwt * dwt;
  const A = (dzx * dws + dzy * dwt) / q;
  const B = (dzy * dws - dzx * dwt) / q;
  const det = A * A + B * B;
  const S0 = c.S[0]!,
    S1 = c.S[n - 1]!;
  const toMap = (S: number, t: number): MapPoint => {
    const x = S - w0s,
      y = t - w0t;
    return { X: A * x - B * y + z0x, Y: B * x + A * y + z0y, extrapolated: S < S0 || S > S1 };
  };
  const toImage = (X: number, Y: number): StripPoint => {
    const x = X - z0x,
      y = Y - z0y;
    const S = (A * x + B * y) / det + w0s;
    return { S, t: (A * y - B * x) / det + w0t, extrapolated: S < S0 || S > S1 };
  };
  return Object.freeze({
    model: "similarity2",
    range: [S0, S1] as const,
    diagnostics: Object.freeze({
      model: "similarity2",
      k: Math.sqrt(det),
      condition: 1,
      warnings: Object.freeze(
        n > 2 ? [`similarity2 uses only the first and last controls; ${n - 2} others are ignored`] : [],
      ),
      // Exact at the first and last controls: with only those two, at every one.
      ...(n === 2 ? { interpolates: "fewest" as const } : {}),
      details: Object.freeze({ A, B, from: c.ids[0]!, to: c.ids[n - 1]! }),
    }),
    toMap,
    toImage,
    toMapInto(Sa: Float64Array, ta: Float64Array, Xa: Float64Array, Ya: Float64Array, flags?: Uint8Array) {
      for (let p = 0; p < Sa.length; p++) {
        const x = Sa[p]! - w0s,
          y = ta[p]! - w0t;
        Xa[p] = A * x - B * y + z0x;
        Ya[p] = B * x + A * y + z0y;
        if (flags) flags[p] = Sa[p]! < S0 || Sa[p]! > S1 ? 1 : 0;
      }
    },
    toImageInto(Xa: Float64Array, Ya: Float64Array, Sa: Float64Array, ta: Float64Array, flags?: Uint8Array) {
      for (let p = 0; p < Xa.length; p++) {
        const x = Xa[p]! - z0x,
          y = Ya[p]! - z0y;
        Sa[p] = (A * x + B * y) / det + w0s;
        ta[p] = (A * y - B * x) / det + w0t;
        if (flags) flags[p] = Sa[p]! < S0 || Sa[p]! > S1 ? 1 : 0;
      }
    },
  });
}
