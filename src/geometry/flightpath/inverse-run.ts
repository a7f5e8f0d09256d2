/**
 * The hot loops of flightpath's toImageInto, on their own (as mapRun is the forward's): per
 * point, the grid cell's guess of the bracket, one Newton step (two for a wind) and t, written
 * out straight; the general way (inverse-root.ts) for the points they do not settle.
 * inverse.ts drives them and takes the points they leave.
 */
import {
  best,
  NEWTON_CUBIC,
  NEWTON_NEAR,
  NEWTON_NEAR_WIND,
  NEWTON_STOP,
  scanCell,
  STANDING_SPEED2,
  walkedRoot,
  type RootCells,
  type RootPath,
} from "./inverse-root";

/**
 * Points [i, n) into Sa, ta, until the first one the loop cannot vouch for (returned): off the
 * cells, in a cell left to the exact scan, or one walkedRoot or scanCell leaves; for a constant
 * or linear crab (rootsRunWind for a wind's). The common case is written out straight: a point
 * in a monotone cell whose bracket is the guess's interval or one either side, whose first
 * Newton step from the chord's root is taken with its curvature term (or is under NEWTON_STOP),
 * and whose root is within reach and the cell's bound. That is bracketRoot's first step and
 * beamT to the operation, so both give the same bits (a test holds them to it); a point it does
 * not settle goes the general way. With no call and no branch that mispredicts, one point's work
 * overlaps the next one's (docs/performance.md). Kinds are literals here (0 leave, 2 scan, 1
 * rising, -1 falling; CELL is 8): a module constant is loaded and checked at each use.
 */
// eslint-disable-next-line max-lines-per-function -- a hot loop written out straight (docs/performance.md)
export function rootsRun(
  g: RootCells,
  p: RootPath,
  Xa: Float64Array,
  Ya: Float64Array,
  Sa: Float64Array,
  ta: Float64Array,
  i: number,
  n: number,
): number {
  const { x0, y0, perUnit, nx, ny, reach, cellInts, cellFloats } = g;
  const { sampleList: s, slotOf, coList: co, a, b, slope, ref } = p;
  for (; i < n; i++) {
    const X = Xa[i]!,
      Y = Ya[i]!;
    const gx = (X - x0) * perUnit,
      gy = (Y - y0) * perUnit;
    if (!(gx >= 0 && gx < nx && gy >= 0 && gy < ny)) return i;
    const col = gx | 0,
      row = gy | 0,
      cell = row * nx + col,
      at = 8 * cell;
    const kind = cellInts[at]!;
    if (kind === 0) return i;
    if (kind !== 2) {
      const k0 = cellInts[at + 1]!,
        k1 = cellInts[at + 2]!,
        fx = gx - col,
        fy = gy - row,
        c00 = cellFloats[at + 4]!,
        c10 = cellFloats[at + 5]!,
        c01 = cellFloats[at + 6]!;
      const guess = c00 + fx * (c10 - c00) + fy * (c01 - c00 + fx * (cellFloats[at + 7]! - c01 - c10 + c00));
      let g0 = guess | 0;
      if (g0 < k0) g0 = k0;
      else if (g0 > k1) g0 = k1;
      // The bracket at the guess or one interval either side within the run (the walk's one
      // step; nine points in ten need none): the conditions at four samples.
      const km = g0 > k0 ? g0 - 1 : g0,
        kp = g0 < k1 ? g0 + 1 : g0;
      const qm = 5 * km,
        q = 5 * g0,
        qp = 5 * kp + 5;
      const fm = (X - s[qm + 1]!) * s[qm + 4]! - (Y - s[qm + 3]!) * s[qm + 2]!,
        fa = (X - s[q + 1]!) * s[q + 4]! - (Y - s[q + 3]!) * s[q + 2]!,
        fb = (X - s[q + 6]!) * s[q + 9]! - (Y - s[q + 8]!) * s[q + 7]!,
        fp = (X - s[qp + 1]!) * s[qp + 4]! - (Y - s[qp + 3]!) * s[qp + 2]!;
      const here = fa < 0 !== fb < 0,
        before = !here && fm < 0 !== fa < 0;
      const k = here ? g0 : before ? km : kp,
        f0 = here ? fa : before ? fm : fb,
        f1 = here ? fb : before ? fa : fp;
      const o = slotOf[k]!,
        lo0 = s[5 * k]!,
        hi0 = s[5 * k + 5]!;
      const base = co[o]!,
        cx0 = co[o + 2]!,
        cx1 = co[o + 3]!,
        cx2 = co[o + 4]!,
        cx3 = co[o + 5]!,
        cy0 = co[o + 6]!,
        cy1 = co[o + 7]!,
        cy2 = co[o + 8]!,
        cy3 = co[o + 9]!;
      const x = lo0 + (hi0 - lo0) * (f0 / (f0 - f1));
      const width = hi0 - lo0;
      const u = x - base;
      const vx = cx1 + u * (2 * cx2 + 3 * u * cx3),
        vy = cy1 + u * (2 * cy2 + 3 * u * cy3);
      const v2 = vx * vx + vy * vy;
      const dx = X - (cx0 + u * (cx1 + u * (cx2 + u * cx3))),
        dy = Y - (cy0 + u * (cy1 + u * (cy2 + u * cy3)));
      const ax = 2 * cx2 + 6 * u * cx3,
        ay = 2 * cy2 + 6 * u * cy3;
      const B = b + slope * (x - ref);
      const M = a * ax + B * ay + slope * vy,
        N = B * ax - a * ay + slope * vx;
      const h = dx * (a * vx + B * vy) - dy * (B * vx - a * vy);
      const dh = -a * v2 + dx * M - dy * N;
      const d2h = -2 * a * (vx * ax + vy * ay) - vx * M + vy * N + dx * (6 * a * cx3 + 6 * B * cy3 + 2 * slope * ay);
      const curve = (d2h - dy * (6 * B * cx3 - 6 * a * cy3 + 2 * slope * ax)) / (2 * dh);
      const d3h = 3 * slope * (vy * ax - vx * ay + 6 * (dx * cy3 - dy * cx3)) - 12 * B * (vx * cy3 - vy * cx3);
      const third = (d3h - a * (3 * (ax * ax + ay * ay) + 24 * (vx * cx3 + vy * cy3))) / (6 * dh);
      const step = h / dh;
      const tiny = Math.abs(step) <= NEWTON_STOP * width;
      const S = tiny ? x - step : x - (step + curve * step * step);
      // t at the root, as beamT.
      const uS = S - base;
      const vxS = cx1 + uS * (2 * cx2 + 3 * uS * cx3),
        vyS = cy1 + uS * (2 * cy2 + 3 * uS * cy3);
      const v2S = vxS * vxS + vyS * vyS;
      const dxS = X - (cx0 + uS * (cx1 + uS * (cx2 + uS * cx3))),
        dyS = Y - (cy0 + uS * (cy1 + uS * (cy2 + uS * cy3)));
      const BS = b + slope * (S - ref);
      const tS = (dxS * (BS * vxS - a * vyS) + dyS * (a * vxS + BS * vyS)) / (Math.sqrt(v2S) * (a * a + BS * BS));
      if (
        f0 < 0 !== f1 < 0 &&
        f0 !== 0 &&
        f1 !== 0 &&
        x >= lo0 &&
        x < hi0 &&
        v2 > STANDING_SPEED2 &&
        v2S > STANDING_SPEED2 &&
        h !== 0 &&
        (tiny ||
          (Math.abs(step) <= NEWTON_NEAR * width &&
            Math.abs((2 * curve * curve - third) * step * step * step) <= NEWTON_CUBIC * width)) &&
        Math.abs(tS) <= reach &&
        Math.abs(tS) < cellFloats[at + 3]!
      ) {
        Sa[i] = S;
        ta[i] = tS;
        continue;
      }
    }
    if (!(kind === 2 ? scanCell(g, p, X, Y, cell) : walkedRoot(g, p, X, Y, cell, gx - col, gy - row))) return i;
    Sa[i] = best[0]!;
    ta[i] = best[1]!;
  }
  return n;
}

/**
 * rootsRun for a wind's crab, whose common case takes two Newton steps: the first from the
 * chord's root, the second ending on its curvature term estimated from the two (bracketRoot's
 * first two steps and beamT, to the operation). The rest as rootsRun.
 */
// eslint-disable-next-line max-lines-per-function -- a hot loop written out straight (docs/performance.md)
export function rootsRunWind(
  g: RootCells,
  p: RootPath,
  Xa: Float64Array,
  Ya: Float64Array,
  Sa: Float64Array,
  ta: Float64Array,
  i: number,
  n: number,
): number {
  const { x0, y0, perUnit, nx, ny, reach, cellInts, cellFloats } = g;
  const { sampleList: s, slotOf, coList: co, a, wx, wy } = p;
  for (; i < n; i++) {
    const X = Xa[i]!,
      Y = Ya[i]!;
    const gx = (X - x0) * perUnit,
      gy = (Y - y0) * perUnit;
    if (!(gx >= 0 && gx < nx && gy >= 0 && gy < ny)) return i;
    const col = gx | 0,
      row = gy | 0,
      cell = row * nx + col,
      at = 8 * cell;
    const kind = cellInts[at]!;
    if (kind === 0) return i;
    if (kind !== 2) {
      const k0 = cellInts[at + 1]!,
        k1 = cellInts[at + 2]!,
        fx = gx - col,
        fy = gy - row,
        c00 = cellFloats[at + 4]!,
        c10 = cellFloats[at + 5]!,
        c01 = cellFloats[at + 6]!;
      const guess = c00 + fx * (c10 - c00) + fy * (c01 - c00 + fx * (cellFloats[at + 7]! - c01 - c10 + c00));
      let g0 = guess | 0;
      if (g0 < k0) g0 = k0;
      else if (g0 > k1) g0 = k1;
      // The bracket at the guess or one interval either side within the run (the walk's one
      // step; nine points in ten need none): the conditions at four samples.
      const km = g0 > k0 ? g0 - 1 : g0,
        kp = g0 < k1 ? g0 + 1 : g0;
      const qm = 5 * km,
        q = 5 * g0,
        qp = 5 * kp + 5;
      const fm = (X - s[qm + 1]!) * s[qm + 4]! - (Y - s[qm + 3]!) * s[qm + 2]!,
        fa = (X - s[q + 1]!) * s[q + 4]! - (Y - s[q + 3]!) * s[q + 2]!,
        fb = (X - s[q + 6]!) * s[q + 9]! - (Y - s[q + 8]!) * s[q + 7]!,
        fp = (X - s[qp + 1]!) * s[qp + 4]! - (Y - s[qp + 3]!) * s[qp + 2]!;
      const here = fa < 0 !== fb < 0,
        before = !here && fm < 0 !== fa < 0;
      const k = here ? g0 : before ? km : kp,
        f0 = here ? fa : before ? fm : fb,
        f1 = here ? fb : before ? fa : fp;
      const o = slotOf[k]!,
        lo0 = s[5 * k]!,
        hi0 = s[5 * k + 5]!;
      const base = co[o]!,
        cx0 = co[o + 2]!,
        cx1 = co[o + 3]!,
        cx2 = co[o + 4]!,
        cx3 = co[o + 5]!,
        cy0 = co[o + 6]!,
        cy1 = co[o + 7]!,
        cy2 = co[o + 8]!,
        cy3 = co[o + 9]!;
      const x = lo0 + (hi0 - lo0) * (f0 / (f0 - f1));
      const width = hi0 - lo0;
      // The first step, as bracketRoot's for a wind: never the last but where it is tiny.
      const u = x - base;
      const vx = cx1 + u * (2 * cx2 + 3 * u * cx3),
        vy = cy1 + u * (2 * cy2 + 3 * u * cy3);
      const v2 = vx * vx + vy * vy;
      const dx = X - (cx0 + u * (cx1 + u * (cx2 + u * cx3))),
        dy = Y - (cy0 + u * (cy1 + u * (cy2 + u * cy3)));
      const ax = 2 * cx2 + 6 * u * cx3,
        ay = 2 * cy2 + 6 * u * cy3;
      const w = wy * vx - wx * vy,
        dw = wy * ax - wx * ay;
      const R = Math.sqrt(Math.max(0, v2 - w * w)),
        dR = (vx * ax + vy * ay - w * dw) / R;
      const h = a * (dx * (R * vx + w * vy) - dy * (w * vx - R * vy));
      const dh =
        a * (-R * v2 + dx * (dR * vx + R * ax + dw * vy + w * ay) - dy * (dw * vx + w * ax - dR * vy - R * ay));
      const step = h / dh;
      const x1 = x - step,
        lo = h < 0 === f0 < 0 ? x : lo0,
        hi = h < 0 === f0 < 0 ? hi0 : x;
      // The second, which the chord's root leaves near enough to end on.
      const u1 = x1 - base;
      const vx1 = cx1 + u1 * (2 * cx2 + 3 * u1 * cx3),
        vy1 = cy1 + u1 * (2 * cy2 + 3 * u1 * cy3);
      const v21 = vx1 * vx1 + vy1 * vy1;
      const dx1 = X - (cx0 + u1 * (cx1 + u1 * (cx2 + u1 * cx3))),
        dy1 = Y - (cy0 + u1 * (cy1 + u1 * (cy2 + u1 * cy3)));
      const ax1 = 2 * cx2 + 6 * u1 * cx3,
        ay1 = 2 * cy2 + 6 * u1 * cy3;
      const w1 = wy * vx1 - wx * vy1,
        dw1 = wy * ax1 - wx * ay1;
      const R1 = Math.sqrt(Math.max(0, v21 - w1 * w1)),
        dR1 = (vx1 * ax1 + vy1 * ay1 - w1 * dw1) / R1;
      const h1 = a * (dx1 * (R1 * vx1 + w1 * vy1) - dy1 * (w1 * vx1 - R1 * vy1));
      const dh1 =
        a *
        (-R1 * v21 +
          dx1 * (dR1 * vx1 + R1 * ax1 + dw1 * vy1 + w1 * ay1) -
          dy1 * (dw1 * vx1 + w1 * ax1 - dR1 * vy1 - R1 * ay1));
      const step1 = h1 / dh1,
        curve = step1 / (step * step);
      const tiny = Math.abs(step1) <= NEWTON_STOP * width;
      const S = tiny ? x1 - step1 : x1 - (step1 + curve * step1 * step1);
      // t at the root, as beamT.
      const uS = S - base;
      const vxS = cx1 + uS * (2 * cx2 + 3 * uS * cx3),
        vyS = cy1 + uS * (2 * cy2 + 3 * uS * cy3);
      const v2S = vxS * vxS + vyS * vyS;
      const dxS = X - (cx0 + uS * (cx1 + uS * (cx2 + uS * cx3))),
        dyS = Y - (cy0 + uS * (cy1 + uS * (cy2 + uS * cy3)));
      const wS = wy * vxS - wx * vyS,
        RS = Math.sqrt(Math.max(0, v2S - wS * wS));
      const tS = (dxS * (wS * vxS - RS * vyS) + dyS * (RS * vxS + wS * vyS)) / (a * (RS * RS + wS * wS));
      if (
        f0 < 0 !== f1 < 0 &&
        f0 !== 0 &&
        f1 !== 0 &&
        x >= lo0 &&
        x < hi0 &&
        v2 > STANDING_SPEED2 &&
        h !== 0 &&
        !(Math.abs(step) <= NEWTON_STOP * width) &&
        x1 > lo &&
        x1 < hi &&
        v21 > STANDING_SPEED2 &&
        h1 !== 0 &&
        (tiny || (Math.abs(step1) <= NEWTON_NEAR_WIND * width && Math.abs(curve * step1) <= NEWTON_NEAR_WIND)) &&
        v2S > STANDING_SPEED2 &&
        Math.abs(tS) <= reach &&
        Math.abs(tS) < cellFloats[at + 3]!
      ) {
        Sa[i] = S;
        ta[i] = tS;
        continue;
      }
    }
    if (!(kind === 2 ? scanCell(g, p, X, Y, cell) : walkedRoot(g, p, X, Y, cell, gx - col, gy - row))) return i;
    Sa[i] = best[0]!;
    ta[i] = best[1]!;
  }
  return n;
}
