/**
 * Grey levels of more than 8 bits (16-bit scans, float rasters) brought to 8 bits for display:
 * stretched between two percentiles, so a few dead or saturated pixels (film edges, sprocket
 * holes) do not flatten the rest. Pure, no DOM.
 */

/** The default display range: from the 0.5th to the 99.5th percentile. */
export const LOW_PERCENTILE = 0.005;
export const HIGH_PERCENTILE = 0.995;
/** Percentiles are estimated from at most this many pixels, evenly strided: exact for small images, quick for large. */
export const PERCENTILE_SAMPLE = 1 << 20;

type Numbers = ArrayLike<number>;

/**
 * The values at two fractions (0..1) of the sorted finite values: [lo, hi]. NaN and infinities
 * (no-data in float rasters) are left out. Undefined when there is no finite value.
 */
export function displayRange(
  data: Numbers,
  low = LOW_PERCENTILE,
  high = HIGH_PERCENTILE,
  sample = PERCENTILE_SAMPLE,
): [number, number] | undefined {
  const stride = Math.max(1, Math.floor(data.length / sample));
  const picked: number[] = [];
  for (let i = 0; i < data.length; i += stride) {
    const v = data[i]!;
    if (Number.isFinite(v)) picked.push(v);
  }
  if (!picked.length) return undefined;
  const sorted = Float64Array.from(picked).sort();
  const at = (q: number) => sorted[Math.min(sorted.length - 1, Math.max(0, Math.round(q * (sorted.length - 1))))]!;
  return [at(low), at(high)];
}

/**
 * 8-bit grey levels for `data` scaled linearly so that lo -> 0 and hi -> 255 (clamped); with
 * lo = hi every finite pixel is mid grey. `invert` for "min is white" scans. Non-finite -> 0.
 */
export function toGrey8(data: Numbers, lo: number, hi: number, invert = false): Uint8ClampedArray {
  const out = new Uint8ClampedArray(data.length);
  const span = hi - lo,
    k = span > 0 ? 255 / span : 0;
  for (let i = 0; i < data.length; i++) {
    const v = data[i]!;
    let g = !Number.isFinite(v) ? 0 : span > 0 ? (v - lo) * k : 128;
    if (invert) g = 255 - g;
    out[i] = g; // Uint8ClampedArray rounds and clamps
  }
  return out;
}
