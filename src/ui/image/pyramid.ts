/**
 * The plan of an image pyramid, pure (no DOM): level k holds the image downsampled 2^k times;
 * each level is cut into chunks of at most CHUNK_SIDE pixels a side so that no one bitmap is
 * larger than a GPU texture; a view draws from the coarsest level that still has a level pixel
 * per screen pixel.
 */

/** A level is made until its longer side fits in this many pixels (about one tile). */
export const LEVEL_MIN_SIDE = 512;
/** The largest side of one bitmap: well under the 8192-16384 texture limits of common GPUs. */
export const CHUNK_SIDE = 2048;

export interface Size {
  readonly width: number;
  readonly height: number;
}

export interface Rect {
  readonly x: number;
  readonly y: number;
  readonly w: number;
  readonly h: number;
}

/** The sizes of the pyramid's levels, full size first, each half the last (rounded up). */
export function levelSizes(width: number, height: number, minSide = LEVEL_MIN_SIDE): Size[] {
  const sizes: Size[] = [{ width, height }];
  while (Math.max(sizes.at(-1)!.width, sizes.at(-1)!.height) > minSide) {
    const last = sizes.at(-1)!;
    sizes.push({ width: Math.ceil(last.width / 2), height: Math.ceil(last.height / 2) });
  }
  return sizes;
}

/** The chunks of a level, row by row: a grid of rectangles of at most `side` pixels a side. */
export function chunkGrid(width: number, height: number, side = CHUNK_SIDE): Rect[] {
  const out: Rect[] = [];
  for (let y = 0; y < height; y += side) {
    for (let x = 0; x < width; x += side)
      out.push({ x, y, w: Math.min(side, width - x), h: Math.min(side, height - y) });
  }
  return out;
}

/**
 * Which level to draw when one image pixel covers `screenPerPixel` screen pixels: the coarsest
 * level k with 2^k <= 1 / screenPerPixel (so a level pixel is never smaller than half a screen
 * pixel and never larger than one), clamped to the levels there are.
 */
export function chooseLevel(screenPerPixel: number, levels: number): number {
  if (!(screenPerPixel > 0) || levels < 1) return 0;
  const k = Math.floor(Math.log2(1 / screenPerPixel) + 1e-9);
  return Math.max(0, Math.min(levels - 1, k));
}

/**
 * The level to draw instead of `wanted` while some are not built yet: the nearest coarser one
 * that is built, else the nearest finer one; undefined when none is.
 */
export function builtLevel(wanted: number, built: readonly boolean[]): number | undefined {
  for (let k = wanted; k < built.length; k++) if (built[k]) return k;
  for (let k = wanted - 1; k >= 0; k--) if (built[k]) return k;
  return undefined;
}

/**
 * An affine map from image positions (u, v) to pane coordinates (lng, lat):
 * lng = a u + b v + c, lat = d u + e v + f.
 */
export type Affine = readonly [a: number, b: number, c: number, d: number, e: number, f: number];

/** The rectangle of `rects` that a box [x0, x1] x [y0, y1] (in the same pixels) touches, by index. */
export function rectsTouching(rects: readonly Rect[], x0: number, x1: number, y0: number, y1: number): number[] {
  const out: number[] = [];
  rects.forEach((r, i) => {
    if (r.x < x1 && r.x + r.w > x0 && r.y < y1 && r.y + r.h > y0) out.push(i);
  });
  return out;
}

/** The bounding box, in image positions, of a pane-coordinate box under the inverse of an affine map. */
export function imageBoxOf(
  t: Affine,
  lng0: number,
  lng1: number,
  lat0: number,
  lat1: number,
): { u0: number; u1: number; v0: number; v1: number } {
  const [a, b, c, d, e, f] = t;
  const det = a * e - b * d;
  const us: number[] = [],
    vs: number[] = [];
  for (const [x, y] of [
    [lng0, lat0],
    [lng1, lat0],
    [lng0, lat1],
    [lng1, lat1],
  ] as const) {
    const dx = x - c,
      dy = y - f;
    us.push((e * dx - b * dy) / det + 0); // + 0: no -0 corners
    vs.push((a * dy - d * dx) / det + 0);
  }
  return { u0: Math.min(...us), u1: Math.max(...us), v0: Math.min(...vs), v1: Math.max(...vs) };
}
