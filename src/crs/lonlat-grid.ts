import type { MapFrame } from "./frame";

/**
 * Planar X, Y -> lon/lat for many points at once, for drawing. proj4 costs 1-7 µs a point
 * (measured: 10,000 points take 8-70 ms), too slow for 10,000 targets within a 16 ms frame while
 * a control is dragged. Above EXACT_LIMIT points the inverse is taken exactly at the nodes of a
 * grid over the points' box and interpolated bilinearly inside its cells, the grid sized so that
 * the interpolation error is within a tolerance in ground metres (GDAL's approximate
 * transformer does the same). Tables and exports use the exact inverse, never this.
 */

/** Up to this many points the inverse is exact, point by point. */
export const EXACT_LIMIT = 500;
/** Default largest interpolation error, in ground metres (finer than a screen pixel up to zoom 17). */
export const GRID_TOLERANCE_M = 0.5;
/** Cells a side of the trial grid that measures the interpolation error. */
const TRIAL_CELLS = 8;
/** Grid nodes may be at most this share of the points; past it the exact inverse is cheaper. */
const NODE_SHARE = 0.5;
/** Metres per degree of latitude (mean), to turn an error in degrees into ground metres. */
const M_PER_DEG = 111_320;

/** lon put within 180 degrees of ref, so that a path across the antimeridian stays continuous. */
export const wrapNear = (lon: number, ref: number): number => lon - 360 * Math.round((lon - ref) / 360);

/**
 * Interleaved planar X, Y -> interleaved lon, lat into `out` (same length), longitudes within
 * 180 degrees of `lonRef`, within `toleranceM` ground metres of the exact inverse. Returns `out`.
 * Non-finite inputs give NaN. The interpolation error of a bilinear grid falls as the square of
 * its cell size: a trial grid measures it, and the final grid is sized from that.
 */
export function lonLatInto(
  frame: MapFrame,
  xy: Float64Array,
  out: Float64Array,
  lonRef = 0,
  toleranceM = GRID_TOLERANCE_M,
): Float64Array {
  const n = xy.length >> 1;
  const exact = () => {
    for (let i = 0; i < n; i++) exactInto(frame, xy[2 * i]!, xy[2 * i + 1]!, out, 2 * i, lonRef);
    return out;
  };
  if (n <= EXACT_LIMIT) return exact();
  let x0 = Infinity,
    x1 = -Infinity,
    y0 = Infinity,
    y1 = -Infinity;
  for (let i = 0; i < n; i++) {
    const x = xy[2 * i]!,
      y = xy[2 * i + 1]!;
    if (!Number.isFinite(x) || !Number.isFinite(y)) continue;
    if (x < x0) x0 = x;
    if (x > x1) x1 = x;
    if (y < y0) y0 = y;
    if (y > y1) y1 = y;
  }
  if (!(x0 <= x1)) return out.fill(NaN);
  // A box with no width or height still needs cells: give it a small one.
  if (x1 === x0) x1 = x0 + 1;
  if (y1 === y0) y1 = y0 + 1;
  const trial = nodes(frame, x0, x1, y0, y1, TRIAL_CELLS + 1, lonRef);
  const err = trial.worstErrorM();
  const maxCells = Math.floor(Math.sqrt(n * NODE_SHARE)) - 1;
  // Error ~ cell size squared: cells needed = trial cells x sqrt(error / tolerance), with a margin.
  const cells = err <= toleranceM ? TRIAL_CELLS : Math.ceil(1.25 * TRIAL_CELLS * Math.sqrt(err / toleranceM));
  if (!Number.isFinite(cells) || cells > maxCells) return exact();
  const grid = cells === TRIAL_CELLS ? trial : nodes(frame, x0, x1, y0, y1, cells + 1, lonRef);
  for (let i = 0; i < n; i++) grid.into(xy[2 * i]!, xy[2 * i + 1]!, out, 2 * i);
  return out;
}

function exactInto(frame: MapFrame, X: number, Y: number, out: Float64Array, j: number, lonRef: number): void {
  if (!Number.isFinite(X) || !Number.isFinite(Y)) {
    out[j] = out[j + 1] = NaN;
    return;
  }
  const [lon, lat] = frame.fromPlanar(X, Y);
  out[j] = wrapNear(lon, lonRef);
  out[j + 1] = lat;
}

/** The exact inverse at size x size nodes over the box, and bilinear interpolation between them. */
function nodes(frame: MapFrame, x0: number, x1: number, y0: number, y1: number, size: number, lonRef: number) {
  const cells = size - 1,
    dx = (x1 - x0) / cells,
    dy = (y1 - y0) / cells;
  const lon = new Float64Array(size * size),
    lat = new Float64Array(size * size),
    tmp = new Float64Array(2);
  for (let r = 0; r < size; r++) {
    for (let c = 0; c < size; c++) {
      exactInto(frame, x0 + c * dx, y0 + r * dy, tmp, 0, lonRef);
      lon[r * size + c] = tmp[0]!;
      lat[r * size + c] = tmp[1]!;
    }
  }
  const into = (X: number, Y: number, out: Float64Array, j: number) => {
    const u = (X - x0) / dx,
      v = (Y - y0) / dy;
    if (!(u >= 0 && v >= 0 && u <= cells && v <= cells)) {
      out[j] = out[j + 1] = NaN;
      return;
    }
    // The last row and column belong to the cell before them.
    const c = Math.min(cells - 1, Math.floor(u)),
      r = Math.min(cells - 1, Math.floor(v));
    const fu = u - c,
      fv = v - r,
      k = r * size + c;
    const w00 = (1 - fu) * (1 - fv),
      w10 = fu * (1 - fv),
      w01 = (1 - fu) * fv,
      w11 = fu * fv;
    out[j] = w00 * lon[k]! + w10 * lon[k + 1]! + w01 * lon[k + size]! + w11 * lon[k + size + 1]!;
    out[j + 1] = w00 * lat[k]! + w10 * lat[k + 1]! + w01 * lat[k + size]! + w11 * lat[k + size + 1]!;
  };
  /** The largest interpolation error at the cells' centres (where bilinear is worst), in ground metres. */
  const worstErrorM = () => {
    let worst = 0;
    const exact = new Float64Array(2),
      approx = new Float64Array(2);
    for (let r = 0; r < cells; r++) {
      for (let c = 0; c < cells; c++) {
        const X = x0 + (c + 0.5) * dx,
          Y = y0 + (r + 0.5) * dy;
        exactInto(frame, X, Y, exact, 0, lonRef);
        into(X, Y, approx, 0);
        const e =
          M_PER_DEG *
          Math.hypot((exact[0]! - approx[0]!) * Math.cos((exact[1]! * Math.PI) / 180), exact[1]! - approx[1]!);
        // NaN (outside the projection's domain) counts as the worst: the caller falls back to exact.
        worst = Number.isNaN(e) ? Infinity : Math.max(worst, e);
      }
    }
    return worst;
  };
  return { size, into, worstErrorM };
}

/** Vertices of a planar circle's outline, as a ring of [lon, lat]. */
export const CIRCLE_VERTICES = 72;

/**
 * The circle of radius r (planar units) about (X, Y) in the planar frame, as lon/lat vertices
 * (not closed). Drawn as a polygon rather than L.circle: the projection's scale is not 1 away
 * from its true-scale latitude or centre (EPSG:3413 at 60 N: 4 % larger), so a circle of
 * r × kmPerUnit ground metres would miss the fitted path it should touch.
 */
export function circleRing(
  frame: MapFrame,
  X: number,
  Y: number,
  r: number,
  lonRef = 0,
  vertices = CIRCLE_VERTICES,
): [number, number][] {
  const ring: [number, number][] = [];
  const tmp = new Float64Array(2);
  for (let i = 0; i < vertices; i++) {
    const a = (2 * Math.PI * i) / vertices;
    exactInto(frame, X + r * Math.cos(a), Y + r * Math.sin(a), tmp, 0, lonRef);
    ring.push([tmp[0]!, tmp[1]!]);
  }
  return ring;
}

/** A planar length as ground metres at the projection's nominal scale (radius × kmPerUnit × 1000). */
export const nominalMetres = (length: number, frame: MapFrame): number => length * frame.kmPerUnit * 1000;
