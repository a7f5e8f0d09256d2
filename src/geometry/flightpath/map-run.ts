/**
 * The hot loop of flightpath's toMapInto, on its own, and the evaluation table's layout it reads
 * (path.ts builds the table, map.ts calls the loop; what was measured: docs/performance.md).
 */

/** Numbers per slot in the evaluation table: slot start, slot end, x cubic, y cubic (mapRun writes it as 10). */
export const STRIDE = 10;
/** Points per call of the hot loop: many calls, so it is compiled as a function, not entered mid-loop. */
export const BATCH_CHUNK = 4096;

/**
 * The hot loop of toMapInto over points [i, n), until the first point the fast path does not
 * take (returned, for pathAt: squared speed not above 1e-300, so too small or not finite).
 * Module-level, its state in arguments: nothing captured, and no keyed loads before the loop (the
 * first calls run them before feedback exists, and an optimisation made then deopts there,
 * leaving the loop to slower on-stack replacement). co: the evaluation table; cell: per lookup
 * cell over [lo, hi), the table offset of the slot at its left edge where no knot falls in the
 * cell, its complement ~offset where one does (then S is compared with that slot's end), or the
 * NaN slot's where more do (pathAt). Eight points a step, written out (too big to inline): the
 * arrays' map and length checks and the number arguments' tag checks are made once a step; each
 * point's numbers are dead before the next one's are loaded. The cubic and its derivative share
 * u x3 and x2 + u x3; `o & 0x3fffffff` says the offset is small, so o + k has no overflow check.
 * STRIDE (10) and the speed floor (1e-300) are literals: a module constant is loaded from the
 * module context and checked at each use. Each of these choices was measured against the
 * alternatives that were not kept: docs/performance.md, "The forward loop".
 */
// eslint-disable-next-line max-lines-per-function -- a hot loop written out straight (docs/performance.md)
export function mapRun(
  co: readonly number[],
  cell: Int32Array,
  Sa: Float64Array,
  ta: Float64Array,
  Xa: Float64Array,
  Ya: Float64Array,
  i: number,
  n: number,
  lo: number,
  hi: number,
  perCell: number,
  above: number,
  a: number,
  b: number,
): number {
  let S: number, o: number, u: number, x1: number, x2: number, x3: number, y1: number, y2: number, y3: number;
  let rx: number, ry: number, qx: number, qy: number, vx: number, vy: number, v2: number, w: number;
  for (; i + 7 < n; i += 8) {
    S = Sa[i]!;
    if (S >= lo && S < hi) {
      o = cell[((S - lo) * perCell) | 0]!;
      if (o < 0) {
        o = ~o;
        if (S >= co[o + 1]!) o += 10;
      }
    } else o = S >= hi ? above : 0;
    o &= 0x3fffffff;
    u = S - co[o]!;
    x1 = co[o + 3]!;
    x2 = co[o + 4]!;
    x3 = co[o + 5]!;
    y1 = co[o + 7]!;
    y2 = co[o + 8]!;
    y3 = co[o + 9]!;
    rx = u * x3;
    ry = u * y3;
    qx = x2 + rx;
    qy = y2 + ry;
    vx = x1 + u * (qx + qx + rx);
    vy = y1 + u * (qy + qy + ry);
    v2 = vx * vx + vy * vy;
    if (!(v2 > 1e-300)) return i;
    w = ta[i]! / Math.sqrt(v2);
    Xa[i] = co[o + 2]! + u * (x1 + u * qx) + w * (b * vx - a * vy);
    Ya[i] = co[o + 6]! + u * (y1 + u * qy) + w * (a * vx + b * vy);
    S = Sa[i + 1]!;
    if (S >= lo && S < hi) {
      o = cell[((S - lo) * perCell) | 0]!;
      if (o < 0) {
        o = ~o;
        if (S >= co[o + 1]!) o += 10;
      }
    } else o = S >= hi ? above : 0;
    o &= 0x3fffffff;
    u = S - co[o]!;
    x1 = co[o + 3]!;
    x2 = co[o + 4]!;
    x3 = co[o + 5]!;
    y1 = co[o + 7]!;
    y2 = co[o + 8]!;
    y3 = co[o + 9]!;
    rx = u * x3;
    ry = u * y3;
    qx = x2 + rx;
    qy = y2 + ry;
    vx = x1 + u * (qx + qx + rx);
    vy = y1 + u * (qy + qy + ry);
    v2 = vx * vx + vy * vy;
    if (!(v2 > 1e-300)) return i + 1;
    w = ta[i + 1]! / Math.sqrt(v2);
    Xa[i + 1] = co[o + 2]! + u * (x1 + u * qx) + w * (b * vx - a * vy);
    Ya[i + 1] = co[o + 6]! + u * (y1 + u * qy) + w * (a * vx + b * vy);
    S = Sa[i + 2]!;
    if (S >= lo && S < hi) {
      o = cell[((S - lo) * perCell) | 0]!;
      if (o < 0) {
        o = ~o;
        if (S >= co[o + 1]!) o += 10;
      }
    } else o = S >= hi ? above : 0;
    o &= 0x3fffffff;
    u = S - co[o]!;
    x1 = co[o + 3]!;
    x2 = co[o + 4]!;
    x3 = co[o + 5]!;
    y1 = co[o + 7]!;
    y2 = co[o + 8]!;
    y3 = co[o + 9]!;
    rx = u * x3;
    ry = u * y3;
    qx = x2 + rx;
    qy = y2 + ry;
    vx = x1 + u * (qx + qx + rx);
    vy = y1 + u * (qy + qy + ry);
    v2 = vx * vx + vy * vy;
    if (!(v2 > 1e-300)) return i + 2;
    w = ta[i + 2]! / Math.sqrt(v2);
    Xa[i + 2] = co[o + 2]! + u * (x1 + u * qx) + w * (b * vx - a * vy);
    Ya[i + 2] = co[o + 6]! + u * (y1 + u * qy) + w * (a * vx + b * vy);
    S = Sa[i + 3]!;
    if (S >= lo && S < hi) {
      o = cell[((S - lo) * perCell) | 0]!;
      if (o < 0) {
        o = ~o;
        if (S >= co[o + 1]!) o += 10;
      }
    } else o = S >= hi ? above : 0;
    o &= 0x3fffffff;
    u = S - co[o]!;
    x1 = co[o + 3]!;
    x2 = co[o + 4]!;
    x3 = co[o + 5]!;
    y1 = co[o + 7]!;
    y2 = co[o + 8]!;
    y3 = co[o + 9]!;
    rx = u * x3;
    ry = u * y3;
    qx = x2 + rx;
    qy = y2 + ry;
    vx = x1 + u * (qx + qx + rx);
    vy = y1 + u * (qy + qy + ry);
    v2 = vx * vx + vy * vy;
    if (!(v2 > 1e-300)) return i + 3;
    w = ta[i + 3]! / Math.sqrt(v2);
    Xa[i + 3] = co[o + 2]! + u * (x1 + u * qx) + w * (b * vx - a * vy);
    Ya[i + 3] = co[o + 6]! + u * (y1 + u * qy) + w * (a * vx + b * vy);
    S = Sa[i + 4]!;
    if (S >= lo && S < hi) {
      o = cell[((S - lo) * perCell) | 0]!;
      if (o < 0) {
        o = ~o;
        if (S >= co[o + 1]!) o += 10;
      }
    } else o = S >= hi ? above : 0;
    o &= 0x3fffffff;
    u = S - co[o]!;
    x1 = co[o + 3]!;
    x2 = co[o + 4]!;
    x3 = co[o + 5]!;
    y1 = co[o + 7]!;
    y2 = co[o + 8]!;
    y3 = co[o + 9]!;
    rx = u * x3;
    ry = u * y3;
    qx = x2 + rx;
    qy = y2 + ry;
    vx = x1 + u * (qx + qx + rx);
    vy = y1 + u * (qy + qy + ry);
    v2 = vx * vx + vy * vy;
    if (!(v2 > 1e-300)) return i + 4;
    w = ta[i + 4]! / Math.sqrt(v2);
    Xa[i + 4] = co[o + 2]! + u * (x1 + u * qx) + w * (b * vx - a * vy);
    Ya[i + 4] = co[o + 6]! + u * (y1 + u * qy) + w * (a * vx + b * vy);
    S = Sa[i + 5]!;
    if (S >= lo && S < hi) {
      o = cell[((S - lo) * perCell) | 0]!;
      if (o < 0) {
        o = ~o;
        if (S >= co[o + 1]!) o += 10;
      }
    } else o = S >= hi ? above : 0;
    o &= 0x3fffffff;
    u = S - co[o]!;
    x1 = co[o + 3]!;
    x2 = co[o + 4]!;
    x3 = co[o + 5]!;
    y1 = co[o + 7]!;
    y2 = co[o + 8]!;
    y3 = co[o + 9]!;
    rx = u * x3;
    ry = u * y3;
    qx = x2 + rx;
    qy = y2 + ry;
    vx = x1 + u * (qx + qx + rx);
    vy = y1 + u * (qy + qy + ry);
    v2 = vx * vx + vy * vy;
    if (!(v2 > 1e-300)) return i + 5;
    w = ta[i + 5]! / Math.sqrt(v2);
    Xa[i + 5] = co[o + 2]! + u * (x1 + u * qx) + w * (b * vx - a * vy);
    Ya[i + 5] = co[o + 6]! + u * (y1 + u * qy) + w * (a * vx + b * vy);
    S = Sa[i + 6]!;
    if (S >= lo && S < hi) {
      o = cell[((S - lo) * perCell) | 0]!;
      if (o < 0) {
        o = ~o;
        if (S >= co[o + 1]!) o += 10;
      }
    } else o = S >= hi ? above : 0;
    o &= 0x3fffffff;
    u = S - co[o]!;
    x1 = co[o + 3]!;
    x2 = co[o + 4]!;
    x3 = co[o + 5]!;
    y1 = co[o + 7]!;
    y2 = co[o + 8]!;
    y3 = co[o + 9]!;
    rx = u * x3;
    ry = u * y3;
    qx = x2 + rx;
    qy = y2 + ry;
    vx = x1 + u * (qx + qx + rx);
    vy = y1 + u * (qy + qy + ry);
    v2 = vx * vx + vy * vy;
    if (!(v2 > 1e-300)) return i + 6;
    w = ta[i + 6]! / Math.sqrt(v2);
    Xa[i + 6] = co[o + 2]! + u * (x1 + u * qx) + w * (b * vx - a * vy);
    Ya[i + 6] = co[o + 6]! + u * (y1 + u * qy) + w * (a * vx + b * vy);
    S = Sa[i + 7]!;
    if (S >= lo && S < hi) {
      o = cell[((S - lo) * perCell) | 0]!;
      if (o < 0) {
        o = ~o;
        if (S >= co[o + 1]!) o += 10;
      }
    } else o = S >= hi ? above : 0;
    o &= 0x3fffffff;
    u = S - co[o]!;
    x1 = co[o + 3]!;
    x2 = co[o + 4]!;
    x3 = co[o + 5]!;
    y1 = co[o + 7]!;
    y2 = co[o + 8]!;
    y3 = co[o + 9]!;
    rx = u * x3;
    ry = u * y3;
    qx = x2 + rx;
    qy = y2 + ry;
    vx = x1 + u * (qx + qx + rx);
    vy = y1 + u * (qy + qy + ry);
    v2 = vx * vx + vy * vy;
    if (!(v2 > 1e-300)) return i + 7;
    w = ta[i + 7]! / Math.sqrt(v2);
    Xa[i + 7] = co[o + 2]! + u * (x1 + u * qx) + w * (b * vx - a * vy);
    Ya[i + 7] = co[o + 6]! + u * (y1 + u * qy) + w * (a * vx + b * vy);
  }
  for (; i < n; i++) {
    S = Sa[i]!;
    if (S >= lo && S < hi) {
      o = cell[((S - lo) * perCell) | 0]!;
      if (o < 0) {
        o = ~o;
        if (S >= co[o + 1]!) o += 10;
      }
    } else o = S >= hi ? above : 0;
    o &= 0x3fffffff;
    u = S - co[o]!;
    x1 = co[o + 3]!;
    x2 = co[o + 4]!;
    x3 = co[o + 5]!;
    y1 = co[o + 7]!;
    y2 = co[o + 8]!;
    y3 = co[o + 9]!;
    rx = u * x3;
    ry = u * y3;
    qx = x2 + rx;
    qy = y2 + ry;
    vx = x1 + u * (qx + qx + rx);
    vy = y1 + u * (qy + qy + ry);
    v2 = vx * vx + vy * vy;
    if (!(v2 > 1e-300)) return i;
    w = ta[i]! / Math.sqrt(v2);
    Xa[i] = co[o + 2]! + u * (x1 + u * qx) + w * (b * vx - a * vy);
    Ya[i] = co[o + 6]! + u * (y1 + u * qy) + w * (a * vx + b * vy);
  }
  return n;
}
