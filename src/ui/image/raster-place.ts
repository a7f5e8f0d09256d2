/** Where a geographic map's equirectangular raster lies, from its lon/lat bounds. */
import type { Affine } from "./pyramid";

/**
 * The placement of an equirectangular raster with lon/lat bounds [west, south, east, north]:
 * image position (u, v) (pixel corners, row down) -> pane (lng, lat), col linear in lon and row
 * linear in lat, so pixel (0, 0)'s top-left corner is (west, north) and (width, height) is
 * (east, south). Web Mercator is not linear in lat: PyramidLayer draws it in bands (mercator.ts).
 *
 * @example boundsPlace(360, 180, [-180, -90, 180, 90]) // [1, 0, -180, 0, -1, 90]
 */
export function boundsPlace(width: number, height: number, bounds: readonly [number, number, number, number]): Affine {
  const [w, s, e, n] = bounds;
  return [(e - w) / width, 0, w, 0, -(n - s) / height, n];
}

/** The bounds [west, south, east, north] of a raster placed by `place` (boundsPlace's inverse; no rotation). */
export function placeBounds(width: number, height: number, place: Affine): [number, number, number, number] {
  const [a, , c, , e, f] = place;
  return [c, f + e * height, c + a * width, f];
}
