/**
 * The flight path given as piecewise cubics, evaluated: the table of cubics by slot, the lookup
 * cells that find the slot of an S, and P(S) with the beam direction at S (pathAt). The forward
 * map (map.ts) and the inverse (inverse.ts) read one PathState.
 */
import { segmentIndex } from "../controls";
import { STRIDE } from "./map-run";

/**
 * Lookup cells per knot interval for finding the interval of S in constant time. Only a cell
 * holding a knot needs the comparison with it, whose branch mispredicts on random S: 32 cells an
 * interval, not 8 (docs/performance.md). At most LOOKUP_CELLS_MAX cells (a 256 KB table), at
 * least LOOKUP_CELLS_MIN an interval, for long paths.
 */
const LOOKUP_CELLS_PER_INTERVAL = 32;
const LOOKUP_CELLS_MIN = 8;
const LOOKUP_CELLS_MAX = 1 << 16;
/** Squares underflow below about 1e-154: under this speed pathAt takes hypot, which keeps the direction. */
const SPEED_UNDERFLOW = 1e-150;

/** A crab that changes along track: the beam's b is b + slope (S - ref) (a, k cos crab, held). */
export interface LinearCrab {
  readonly ref: number;
  readonly slope: number;
}

/**
 * A steady wind as a fraction of the airspeed: the crab then turns with the track τ,
 * sin c = (wx, wy) · n(τ), and the beam is k (cos c n + sin c τ) with k = a (b unused).
 */
export interface Wind {
  readonly wx: number;
  readonly wy: number;
}

/** Everything the evaluation of one path reads; `at` is pathAt's output. */
export interface PathState {
  readonly knots: Float64Array;
  readonly m: number;
  /** The table's first and last knot (the path's run-outs included). */
  readonly S0: number;
  readonly S1: number;
  /** The S range of the controls, outside which a point is flagged extrapolated. */
  readonly lo: number;
  readonly hi: number;
  /**
   * The evaluation table, STRIDE numbers a slot (0 below the first knot, j + 1 interval j, m above
   * the last), then a NaN slot: where the slot's u starts, where the slot ends (the next knot;
   * Infinity for the last interval and beyond), the x and the y cubic in u.
   */
  readonly co: Float64Array;
  /** The same table as an array of numbers, for mapRun (docs/performance.md). */
  readonly coList: number[];
  /** Per lookup cell: see lookupCells. */
  readonly cell: Int32Array;
  readonly perCell: number;
  /** Knot values, for the chord of an interval where the path stands still. */
  readonly px: Float64Array;
  readonly py: Float64Array;
  readonly a: number;
  readonly b: number;
  readonly wind: Wind | undefined;
  readonly linear: LinearCrab | undefined;
  /** pathAt's output: Px, ox, Py, oy (P(S) and the offset a n + b τ of one unit of t). */
  readonly at: Float64Array;
}

/** The evaluation table of PathState.co, from the slot coefficients (as splineCoefficients writes them). */
export function evaluationTable(knots: Float64Array, cx: Float64Array, cy: Float64Array): Float64Array {
  const m = knots.length;
  const co = new Float64Array(STRIDE * (m + 2)).fill(NaN);
  for (let s = 0; s <= m; s++) {
    const o = STRIDE * s;
    co[o] = s === 0 ? knots[0]! : s === m ? knots[m - 1]! : knots[s - 1]!;
    co[o + 1] = s === 0 || s >= m - 1 ? Infinity : knots[s]!;
    for (let k = 0; k < 4; k++) {
      co[o + 2 + k] = cx[4 * s + k]!;
      co[o + 6 + k] = cy[4 * s + k]!;
    }
  }
  return co;
}

/** Slot of S by binary search (1 + interval; the last interval for S at or past the last knot). */
const slotBySearch = (knots: Float64Array, S: number) => 1 + Math.min(segmentIndex(knots, S), knots.length - 2);

/**
 * A uniform grid over [S0, S1] whose cells know the slot at their left edge: the slot of any S is
 * then a lookup and one comparison, not a search. Per cell: the table offset of the slot where no
 * knot falls in the cell, its complement ~offset where one does (then S is compared with that
 * slot's end), or the NaN slot's where more do (then a search). Cells are taken a hundredth of a
 * cell wider each side, so rounding in the cell index never lands past the cell's knot.
 */
export function lookupCells(knots: Float64Array): { cell: Int32Array; perCell: number } {
  const m = knots.length;
  const S0 = knots[0]!;
  const cells =
    (m - 1) * Math.max(LOOKUP_CELLS_MIN, Math.min(LOOKUP_CELLS_PER_INTERVAL, Math.floor(LOOKUP_CELLS_MAX / (m - 1))));
  const perCell = cells / (knots[m - 1]! - S0);
  const cell = new Int32Array(cells + 1);
  for (let c = 0; c <= cells; c++) {
    const s = slotBySearch(knots, S0 + (c - 0.01) / perCell),
      knotsIn = slotBySearch(knots, S0 + (c + 1.01) / perCell) - s;
    cell[c] = knotsIn === 0 ? STRIDE * s : knotsIn === 1 ? ~(STRIDE * s) : STRIDE * (m + 1);
  }
  return { cell, perCell };
}

/** The path's state from its knots and slot coefficients, with the beam's a, b and crab model. */
export function pathState(
  knots: Float64Array,
  cx: Float64Array,
  cy: Float64Array,
  a: number,
  b: number,
  wind: Wind | undefined,
  linear: LinearCrab | undefined,
  range: readonly [number, number] = [knots[0]!, knots[knots.length - 1]!],
): PathState {
  const m = knots.length;
  // Slot j + 1 starts at knot j (slot m, the line beyond the last knot, at knot m - 1).
  const px = new Float64Array(m),
    py = new Float64Array(m);
  for (let j = 0; j < m; j++) {
    px[j] = cx[4 * (j + 1)]!;
    py[j] = cy[4 * (j + 1)]!;
  }
  const co = evaluationTable(knots, cx, cy);
  const { cell, perCell } = lookupCells(knots);
  return {
    knots,
    m,
    S0: knots[0]!,
    S1: knots[m - 1]!,
    lo: range[0],
    hi: range[1],
    co,
    coList: Array.from(co),
    cell,
    perCell,
    px,
    py,
    a,
    b,
    wind,
    linear,
    at: new Float64Array(4),
  };
}

/** Table offset of the slot of S. */
export function slotOffset(st: PathState, S: number): number {
  const { S0, S1, m, co } = st;
  if (!(S >= S0)) return 0;
  if (S >= S1) return STRIDE * m;
  const o = st.cell[((S - S0) * st.perCell) | 0]!;
  if (o === STRIDE * (m + 1)) return STRIDE * slotBySearch(st.knots, S);
  return o >= 0 ? o : S >= co[~o + 1]! ? ~o + STRIDE : ~o;
}

/** P(S) and the offset direction a n + b τ at S into st.at: Px, ox, Py, oy. */
export function pathAt(st: PathState, S: number): void {
  const { co, at, a, wind, linear } = st;
  const o = slotOffset(st, S);
  const u = S - co[o]!;
  const x1 = co[o + 3]!,
    x2 = co[o + 4]!,
    x3 = co[o + 5]!;
  const y1 = co[o + 7]!,
    y2 = co[o + 8]!,
    y3 = co[o + 9]!;
  at[0] = co[o + 2]! + u * (x1 + u * (x2 + u * x3));
  at[2] = co[o + 6]! + u * (y1 + u * (y2 + u * y3));
  let vx = x1 + u * (2 * x2 + 3 * u * x3),
    vy = y1 + u * (2 * y2 + 3 * u * y3);
  let v = Math.sqrt(vx * vx + vy * vy);
  if (!(v > SPEED_UNDERFLOW)) v = Math.hypot(vx, vy);
  if (!(v > 0)) {
    // A standing path (zero speed) has no direction: take the interval's chord instead.
    const j = Math.min(Math.max(o / STRIDE - 1, 0), st.m - 2);
    vx = st.px[j + 1]! - st.px[j]!;
    vy = st.py[j + 1]! - st.py[j]!;
    v = Math.hypot(vx, vy);
  }
  const tx = vx / v,
    ty = vy / v;
  if (wind) {
    // The crab of a steady wind at this track: sin c = w · n(τ), n = (-ty, tx).
    const sc = Math.min(1, Math.max(-1, -wind.wx * ty + wind.wy * tx));
    const A = a * Math.sqrt(1 - sc * sc),
      B = a * sc;
    at[1] = -A * ty + B * tx;
    at[3] = A * tx + B * ty;
    return;
  }
  const B = linear ? st.b + linear.slope * (S - linear.ref) : st.b;
  at[1] = -a * ty + B * tx;
  at[3] = a * tx + B * ty;
}
