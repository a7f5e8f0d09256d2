/**
 * A scanned map placed in map units by a world file's six numbers. World files place pixel
 * centres: X = A*col + B*row + C, Y = D*col + E*row + F for the pixel with index (col, row). The
 * app's image positions are continuous with the origin at the first pixel's top-left corner
 * (DESIGN, "Frames"), so pixel (i, j)'s centre is (i + 0.5, j + 0.5): functions here take and
 * give those continuous positions.
 */

/** A, D, B, E, C, F: world-file order. */
export type World = readonly [number, number, number, number, number, number];

/** Two image positions closer than this (pixels) cannot fix a placement. */
const SAME_PIXEL = 1e-9;

/** The map position [X, Y] of an image position [u, v] (continuous, corner origin). */
export function imageToMap(w: World, u: number, v: number): [number, number] {
  const [A, D, B, E, C, F] = w;
  const x = u - 0.5,
    y = v - 0.5;
  return [A * x + B * y + C, D * x + E * y + F];
}

/**
 * The map positions of the four corners of a `width` x `height` image: top-left, top-right,
 * bottom-left, bottom-right (the image positions (0, 0), (width, 0), (0, height), (width, height)).
 */
export function imageCorners(w: World, width: number, height: number): [number, number][] {
  return [imageToMap(w, 0, 0), imageToMap(w, width, 0), imageToMap(w, 0, height), imageToMap(w, width, height)];
}

/** The image position [u, v] of a map position [X, Y]: the inverse of imageToMap. */
export function mapToImage(w: World, X: number, Y: number): [number, number] {
  const [A, D, B, E, C, F] = w;
  const det = A * E - B * D;
  const dx = X - C,
    dy = Y - F;
  return [(E * dx - B * dy) / det + 0.5, (A * dy - D * dx) / det + 0.5];
}

/** A known point: its image position [u, v] and its map position [X, Y]. */
export interface KnownPoint {
  readonly image: readonly [number, number];
  readonly map: readonly [number, number];
}

/**
 * The similarity (scale, rotation, shift; no shear) that takes two image positions to their map
 * positions, as a world file. The image's rows run down while Y runs up, so the image is read
 * as (u, -v): a scan shown the right way up keeps its handedness. Throws when the two points
 * coincide on the image or on the map.
 *
 * @example similarityWorld({ image: [0, 0], map: [10, 20] }, { image: [100, 0], map: [20, 20] }) // [0.1, 0, 0, -0.1, 10.05, 19.95]
 */
export function similarityWorld(p: KnownPoint, q: KnownPoint): World {
  // Complex numbers: z = u - i v on the image, Z = X + i Y on the map, Z = a z + b.
  const zr = q.image[0] - p.image[0],
    zi = -(q.image[1] - p.image[1]);
  const Zr = q.map[0] - p.map[0],
    Zi = q.map[1] - p.map[1];
  const n = zr * zr + zi * zi;
  if (!(Math.sqrt(n) > SAME_PIXEL)) throw new Error("the two image points are the same pixel: pick two points apart");
  if (Zr === 0 && Zi === 0) throw new Error("the two map points are the same: give each its own X, Y");
  const ar = (Zr * zr + Zi * zi) / n,
    ai = (Zi * zr - Zr * zi) / n;
  // X = ar u + ai v + br, Y = ai u - ar v + bi, fixed by the first point.
  const br = p.map[0] - (ar * p.image[0] + ai * p.image[1]);
  const bi = p.map[1] - (ai * p.image[0] - ar * p.image[1]);
  return [ar, ai, ai, -ar, ar * 0.5 + ai * 0.5 + br, ai * 0.5 - ar * 0.5 + bi];
}

/**
 * A placement that shows an image of `width` x `height` pixels inside the box [x0, x1] x [y0, y1]
 * (north up, square pixels, centred): where a newly opened map image goes until it is placed.
 */
export function fitWorld(width: number, height: number, x0: number, x1: number, y0: number, y1: number): World {
  const size = Math.min((x1 - x0) / width, (y1 - y0) / height);
  const cx = (x0 + x1) / 2,
    cy = (y0 + y1) / 2;
  // Pixel (0, 0)'s centre is half a pixel in from the top-left corner of the box it fills.
  return [size, 0, 0, -size, cx - (width / 2 - 0.5) * size, cy + (height / 2 - 0.5) * size];
}
