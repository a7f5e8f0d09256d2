/**
 * Leaflet's web Mercator (L.CRS.EPSG3857) in world pixels, pure (no Leaflet): at zoom z the
 * world is 256 2^z pixels square, x east from lon -180, y south from lat 85.05. x is linear in
 * lon but y is not linear in lat, so an image whose rows are linear in lat (an equirectangular
 * raster) is drawn in horizontal bands, each band linear in lat between its own edges, with
 * enough bands that the curve is within a tolerance of its chords (mercatorBands).
 */

/** Leaflet's SphericalMercator.MAX_LATITUDE: the lat where y meets the square's edge (atan(sinh(pi))). */
export const MERCATOR_LAT_LIMIT = 85.0511287798;
const RAD = Math.PI / 180;

/** World pixel x of a longitude at `scale` (= 256 2^z) pixels per world. */
export const mercatorX = (lng: number, scale: number): number => scale * (lng / 360 + 0.5);
/** The longitude at world pixel x (mercatorX's inverse). */
export const mercatorLng = (x: number, scale: number): number => (x / scale - 0.5) * 360;

/** World pixel y of a latitude (clamped to the Mercator square, as Leaflet does). */
export function mercatorY(lat: number, scale: number): number {
  const phi = Math.max(-MERCATOR_LAT_LIMIT, Math.min(MERCATOR_LAT_LIMIT, lat)) * RAD;
  return scale * (0.5 - Math.log(Math.tan(Math.PI / 4 + phi / 2)) / (2 * Math.PI));
}

/** The latitude at world pixel y (mercatorY's inverse). */
export const mercatorLat = (y: number, scale: number): number =>
  (2 * Math.atan(Math.exp((0.5 - y / scale) * 2 * Math.PI)) - Math.PI / 2) / RAD;

/**
 * How far (in pixels) a lat-linear drawing between world rows ya and yb strays from Mercator:
 * the midpoint latitude drawn at the middle row against where it belongs. For a curve this
 * smooth over one band the midpoint is where the chord strays most (to within a few per cent).
 */
export function chordError(ya: number, yb: number, scale: number): number {
  const mid = (mercatorLat(ya, scale) + mercatorLat(yb, scale)) / 2;
  return Math.abs(mercatorY(mid, scale) - (ya + yb) / 2);
}

/** A tile's bands are never thinner than this many pixels (a cap on the drawing work per tile). */
export const MIN_BAND_PX = 4;

/**
 * Horizontal bands cutting the rows [y0, y0 + height) (world pixels, `height` a power of two)
 * into equal bands of whole pixels, a power of two of them, few enough to be cheap and enough
 * that each band's chord strays less than `tolerancePx` (unless the bands would be thinner than
 * MIN_BAND_PX: then that cap holds and the error is what it is). The error shrinks with the
 * square of the band height, so the first count comes from the whole tile's error.
 */
export function mercatorBands(
  y0: number,
  height: number,
  scale: number,
  tolerancePx: number,
): { ya: number; yb: number }[] {
  const most = Math.max(1, Math.floor(height / MIN_BAND_PX));
  let n = 1;
  // Halve until every band is within tolerance (the error of the worst band, checked, not assumed).
  for (;;) {
    const h = height / n;
    let worst = 0;
    for (let i = 0; i < n; i++) worst = Math.max(worst, chordError(y0 + i * h, y0 + (i + 1) * h, scale));
    if (worst <= tolerancePx || 2 * n > most) break;
    n *= 2;
  }
  const h = height / n;
  return Array.from({ length: n }, (_, i) => ({ ya: y0 + i * h, yb: y0 + (i + 1) * h }));
}

/**
 * The largest error, as a fraction of the drawn height, of drawing rows linear in lat from
 * `south` to `north` linearly between the two edges' Mercator positions (one affine for the
 * whole raster), found by sampling `samples` latitudes. Independent of zoom.
 */
export function wholeRasterError(south: number, north: number, samples = 1000): number {
  const ys = mercatorY(south, 1),
    yn = mercatorY(north, 1);
  let worst = 0;
  for (let i = 0; i <= samples; i++) {
    const lat = south + ((north - south) * i) / samples;
    const linear = ys + ((yn - ys) * i) / samples;
    worst = Math.max(worst, Math.abs(mercatorY(lat, 1) - linear));
  }
  return worst / Math.abs(ys - yn);
}
