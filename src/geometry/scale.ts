import { FitError } from "./types";

/** A cross-track length measured on both the strip (strip units) and the map (map units). */
export interface MatchedLength {
  readonly image: number;
  readonly map: number;
}

/** k with its standard error (NaN with a single segment). */
export interface ScaleEstimate {
  readonly k: number;
  readonly sd: number;
  readonly n: number;
}

/**
 * The cross-track scale k (eq. 4) from matched lengths: least squares through the origin,
 * k = Σ l L / Σ l², so long segments count for more.
 */
export function crossTrackScale(lengths: readonly MatchedLength[]): ScaleEstimate {
  let sll = 0,
    slL = 0;
  lengths.forEach((m, i) => {
    if (!(Number.isFinite(m.image) && Number.isFinite(m.map) && m.image > 0 && m.map > 0)) {
      throw new FitError(`segment ${i + 1}: lengths must be positive numbers, got image ${m.image}, map ${m.map}`, i);
    }
    sll += m.image * m.image;
    slL += m.image * m.map;
  });
  if (lengths.length === 0) throw new FitError("need at least one matched cross-track segment to measure k");
  const k = slL / sll;
  const n = lengths.length;
  let ss = 0;
  for (const m of lengths) ss += (m.map - k * m.image) ** 2;
  return { k, sd: n > 1 ? Math.sqrt(ss / (n - 1) / sll) : NaN, n };
}
