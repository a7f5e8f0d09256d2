/**
 * The inverse's fastest way, for points in a cell that vouches (inverse-nodes.ts): S guessed
 * bilinearly from the exact answers at the cell's corners (plus half their first-order expansions
 * where the table says so: a third-order start), then at most two steps on S alone, until a step's
 * Newton part f / f' is under the cell's limit for a first step or the table's `done` for a second.
 *
 * A point X lies on the beam from P(S) where f(S) = (X - P(S)) × m(S) = 0, m any multiple of the
 * beam o that is cheap to take (no square root where one can be spared). Each step is Chebyshev's
 * on f (third order), f' and f'' by the product rule; t = (X - P) · o / |o|², taken where the step
 * starts, is carried to where it ends by its own slope and curvature (third order too). So no t is
 * guessed and no 2x2 system is solved: 1.2 x the speed of Chebyshev's steps on F(S, t) = P + t o - X
 * = 0 for a constant or linear crab, 1.07 x for a wind's (docs/performance.md).
 *
 * A point whose steps do not settle, that ends outside the cell's vouched S interval, past its
 * bound on |t| or off the cubic piece of its last step, is left for the grid's way
 * (inverse-run.ts). One loop per crab model; no call, no allocation (docs/performance.md).
 */
import { CELL_NUMBERS, type NodeTable } from "./inverse-nodes";
import type { RootPath } from "./inverse-root";
import type { PathState } from "./path";

/**
 * Points [i, n) into Sa, ta, for a constant or linear crab (B = b + slope (S - ref) along τ, a
 * along n): m = B v + a v⊥ = |v| o needs no root, so S's steps wait on none; t's one square root
 * runs beside them. The indices of the points the table does not settle go into `left`, their
 * count returned. STRIDE (10) and the speed floor (1e-300) are literals, as in mapRun.
 */
// eslint-disable-next-line max-lines-per-function -- a hot loop written out straight (docs/performance.md)
export function nodeRun(
  tb: NodeTable,
  p: RootPath,
  st: PathState,
  Xa: Float64Array,
  Ya: Float64Array,
  Sa: Float64Array,
  ta: Float64Array,
  i: number,
  n: number,
  left: Int32Array,
): number {
  const { x0, y0, perUnit, nx, ny, nodes, cells, done, expand } = tb;
  const { coList: co, a, b, slope, ref } = p;
  const { cell, perCell, S0: lo, S1: hi } = st;
  const NX = nx + 1,
    above = 10 * st.m;
  let count = 0;
  for (; i < n; i++) {
    const X = Xa[i]!,
      Y = Ya[i]!;
    const gx = (X - x0) * perUnit,
      gy = (Y - y0) * perUnit;
    const inside = gx >= 0 && gx < nx && gy >= 0 && gy < ny;
    const col = inside ? gx | 0 : 0,
      row = inside ? gy | 0 : 0;
    const c = CELL_NUMBERS * (row * nx + col),
      margin = inside ? cells[c]! : -1,
      first = inside ? cells[c + 2]! : 0;
    if (!(margin > 0)) {
      left[count++] = i;
      continue;
    }
    // NODE (3) numbers a node: S, then its gradient in cell units.
    const q = 3 * (row * NX + col),
      r = q + 3 * NX,
      fx = gx - col,
      fy = gy - row;
    const w00 = (1 - fx) * (1 - fy),
      w10 = fx * (1 - fy),
      w01 = (1 - fx) * fy,
      w11 = fx * fy;
    // The bilinear guess bounds where S may end (the margin); the start adds half the corners' expansions.
    const Sg = w00 * nodes[q]! + w10 * nodes[q + 3]! + w01 * nodes[r]! + w11 * nodes[r + 3]!;
    let S = Sg,
      t = 0,
      settled = false;
    if (expand) {
      // Half of Σ w (f - corner) · gradient over the corners: the two corners along x share w fx (1 - fx), those along y w fy (1 - fy).
      const hx = 0.5 * fx * (1 - fx),
        hy = 0.5 * fy * (1 - fy),
        lx = 1 - fx,
        ly = 1 - fy;
      S +=
        hx * (ly * (nodes[q + 1]! - nodes[q + 4]!) + fy * (nodes[r + 1]! - nodes[r + 4]!)) +
        hy * (lx * (nodes[q + 2]! - nodes[r + 2]!) + fx * (nodes[q + 5]! - nodes[r + 5]!));
    }
    for (let pass = 0; pass < 2; pass++) {
      let o: number;
      if (S >= lo && S < hi) {
        o = cell[((S - lo) * perCell) | 0]!;
        if (o < 0) {
          o = ~o;
          if (S >= co[o + 1]!) o += 10;
        }
      } else o = S >= hi ? above : 0;
      o &= 0x3fffffff;
      const base = co[o]!,
        u = S - base;
      const cx1 = co[o + 3]!,
        cx2 = co[o + 4]!,
        cx3 = co[o + 5]!,
        cy1 = co[o + 7]!,
        cy2 = co[o + 8]!,
        cy3 = co[o + 9]!;
      const vx = cx1 + u * (2 * cx2 + 3 * u * cx3),
        vy = cy1 + u * (2 * cy2 + 3 * u * cy3);
      const ax = 2 * cx2 + 6 * u * cx3,
        ay = 2 * cy2 + 6 * u * cy3,
        jx = 6 * cx3,
        jy = 6 * cy3;
      // m = B v + a v⊥ = |v| o, with B = b + slope (S - ref): f = D × m and g = D · m = |v| (B² + a²) t.
      const B = b + slope * (S - ref),
        cross = vx * ay - vy * ax,
        dot = vx * ax + vy * ay,
        v2 = vx * vx + vy * vy;
      const mx = B * vx - a * vy,
        my = B * vy + a * vx,
        m1x = slope * vx + B * ax - a * ay,
        m1y = slope * vy + B * ay + a * ax,
        m2x = 2 * slope * ax + B * jx - a * jy,
        m2y = 2 * slope * ay + B * jy + a * jx;
      const Dx = X - (co[o + 2]! + u * (cx1 + u * (cx2 + u * cx3))),
        Dy = Y - (co[o + 6]! + u * (cy1 + u * (cy2 + u * cy3)));
      // v × m = a |v|², v × m1 = B (v × P'') + a (v · P''), P'' × m = a (v · P'') - B (v × P'').
      const f0 = Dx * my - Dy * mx,
        f1 = Dx * m1y - Dy * m1x - a * v2,
        f2 = Dx * m2y - Dy * m2x - B * cross - 3 * a * dot;
      const g0 = Dx * mx + Dy * my,
        g1 = Dx * m1x + Dy * m1y - B * v2,
        g2 = Dx * m2x + Dy * m2y - 2 * slope * v2 - 3 * B * dot + a * cross;
      // h = |v| E, E = B² + a²: g = h t.
      const sp = Math.sqrt(v2),
        isp = 1 / sp,
        E = B * B + a * a,
        ih = isp / E,
        sp1 = dot * isp,
        sp2 = (ax * ax + ay * ay + vx * jx + vy * jy - sp1 * sp1) * isp,
        E1 = 2 * B * slope,
        h1 = sp1 * E + sp * E1,
        h2 = sp2 * E + 2 * sp1 * E1 + 2 * sp * slope * slope;
      const iF = 1 / f1,
        dS = f0 * iF,
        step = -(dS + 0.5 * f2 * iF * dS * dS);
      const t0 = g0 * ih,
        t1 = (g1 - h1 * t0) * ih,
        t2 = (g2 - h2 * t0 - 2 * h1 * t1) * ih;
      S += step;
      t = t0 + step * (t1 + 0.5 * step * t2);
      const limit = pass === 0 ? first : done;
      // The Newton part, not the whole step: that also vanishes away from the root, where its curvature term cancels it.
      if (Math.abs(dS) <= limit) {
        settled = v2 > 1e-300 && S >= base && S < co[o + 1]!;
        break;
      }
    }
    // A root in the cell's vouched S interval is the answer (strictlyMonotone): t needs only its bound.
    if (!(
      settled &&
      (Math.abs(S - Sg) <= margin || (S >= cells[c + 3]! && S <= cells[c + 4]!)) &&
      Math.abs(t) < cells[c + 1]!
    )) {
      left[count++] = i;
      continue;
    }
    Sa[i] = S;
    ta[i] = t;
  }
  return count;
}

/**
 * nodeRun for a wind's crab: sin c = w · n, the beam o = a (sin c τ + cos c n) = a m / |v|² with
 * m = s v + c v⊥ in the track's unnormalised frame (v, v⊥), where s = |v| sin c = w × v needs no
 * root and c = |v| cos c one; the square root and the divisions by c² and |v|² do not wait on one
 * another.
 */
// eslint-disable-next-line max-lines-per-function -- a hot loop written out straight (docs/performance.md)
export function nodeRunWind(
  tb: NodeTable,
  p: RootPath,
  st: PathState,
  Xa: Float64Array,
  Ya: Float64Array,
  Sa: Float64Array,
  ta: Float64Array,
  i: number,
  n: number,
  left: Int32Array,
): number {
  const { x0, y0, perUnit, nx, ny, nodes, cells, done, expand } = tb;
  const { coList: co, a, wx, wy } = p;
  const { cell, perCell, S0: lo, S1: hi } = st;
  const NX = nx + 1,
    above = 10 * st.m,
    ia = 1 / a;
  let count = 0;
  for (; i < n; i++) {
    const X = Xa[i]!,
      Y = Ya[i]!;
    const gx = (X - x0) * perUnit,
      gy = (Y - y0) * perUnit;
    const inside = gx >= 0 && gx < nx && gy >= 0 && gy < ny;
    const col = inside ? gx | 0 : 0,
      row = inside ? gy | 0 : 0;
    const c = CELL_NUMBERS * (row * nx + col),
      margin = inside ? cells[c]! : -1,
      first = inside ? cells[c + 2]! : 0;
    if (!(margin > 0)) {
      left[count++] = i;
      continue;
    }
    // NODE (3) numbers a node: S, then its gradient in cell units.
    const q = 3 * (row * NX + col),
      r = q + 3 * NX,
      fx = gx - col,
      fy = gy - row;
    const w00 = (1 - fx) * (1 - fy),
      w10 = fx * (1 - fy),
      w01 = (1 - fx) * fy,
      w11 = fx * fy;
    // The bilinear guess, and half the corners' expansions, as nodeRun's.
    const Sg = w00 * nodes[q]! + w10 * nodes[q + 3]! + w01 * nodes[r]! + w11 * nodes[r + 3]!;
    let S = Sg,
      t = 0,
      settled = false;
    if (expand) {
      const hx = 0.5 * fx * (1 - fx),
        hy = 0.5 * fy * (1 - fy),
        lx = 1 - fx,
        ly = 1 - fy;
      S +=
        hx * (ly * (nodes[q + 1]! - nodes[q + 4]!) + fy * (nodes[r + 1]! - nodes[r + 4]!)) +
        hy * (lx * (nodes[q + 2]! - nodes[r + 2]!) + fx * (nodes[q + 5]! - nodes[r + 5]!));
    }
    for (let pass = 0; pass < 2; pass++) {
      let o: number;
      if (S >= lo && S < hi) {
        o = cell[((S - lo) * perCell) | 0]!;
        if (o < 0) {
          o = ~o;
          if (S >= co[o + 1]!) o += 10;
        }
      } else o = S >= hi ? above : 0;
      o &= 0x3fffffff;
      const base = co[o]!,
        u = S - base;
      const cx1 = co[o + 3]!,
        cx2 = co[o + 4]!,
        cx3 = co[o + 5]!,
        cy1 = co[o + 7]!,
        cy2 = co[o + 8]!,
        cy3 = co[o + 9]!;
      const vx = cx1 + u * (2 * cx2 + 3 * u * cx3),
        vy = cy1 + u * (2 * cy2 + 3 * u * cy3);
      const ax = 2 * cx2 + 6 * u * cx3,
        ay = 2 * cy2 + 6 * u * cy3,
        jx = 6 * cx3,
        jy = 6 * cy3;
      // s = |v| sin c = w × v and c = |v| cos c: the square root and the two divisions do not wait on each other.
      const v2 = vx * vx + vy * vy,
        s = wy * vx - wx * vy,
        c2 = v2 - s * s,
        c = Math.sqrt(c2),
        ic2 = 1 / c2,
        iv2 = 1 / v2;
      // The slopes along S (P''' is j, P'''' is 0) of |v|², s and c, once and twice; then m's.
      const w1 = 2 * (vx * ax + vy * ay),
        w2 = 2 * (ax * ax + ay * ay + vx * jx + vy * jy),
        s1 = wy * ax - wx * ay,
        s2 = wy * jx - wx * jy,
        ic = c * ic2,
        c1 = (0.5 * w1 - s * s1) * ic,
        c11 = (0.5 * w2 - s1 * s1 - s * s2 - c1 * c1) * ic;
      const mx = s * vx - c * vy,
        my = s * vy + c * vx,
        m1x = s1 * vx + s * ax - c1 * vy - c * ay,
        m1y = s1 * vy + s * ay + c1 * vx + c * ax,
        m2x = s2 * vx + 2 * (s1 * ax - c1 * ay) + s * jx - c11 * vy - c * jy,
        m2y = s2 * vy + 2 * (s1 * ay + c1 * ax) + s * jy + c11 * vx + c * jx;
      // D = X - P (D' = -v, D'' = -P''); f = D × m and g = D · m = a |v|² t, with their slopes.
      const Dx = X - (co[o + 2]! + u * (cx1 + u * (cx2 + u * cx3))),
        Dy = Y - (co[o + 6]! + u * (cy1 + u * (cy2 + u * cy3)));
      const f0 = Dx * my - Dy * mx,
        f1 = Dx * m1y - Dy * m1x - c * v2,
        f2 = Dx * m2y - Dy * m2x - 2 * (vx * m1y - vy * m1x) - (ax * my - ay * mx);
      const g0 = Dx * mx + Dy * my,
        g1 = Dx * m1x + Dy * m1y - s * v2,
        g2 = Dx * m2x + Dy * m2y - 2 * (vx * m1x + vy * m1y) - (ax * mx + ay * my);
      // Chebyshev's step on f, and t = g / (a |v|²) carried along it to second order.
      const iF = 1 / f1,
        dS = f0 * iF,
        step = -(dS + 0.5 * f2 * iF * dS * dS);
      const t0 = g0 * ia * iv2,
        t1 = (g1 * ia - w1 * t0) * iv2,
        t2 = (g2 * ia - w2 * t0 - 2 * w1 * t1) * iv2;
      S += step;
      t = t0 + step * (t1 + 0.5 * step * t2);
      const limit = pass === 0 ? first : done;
      // The Newton part, not the whole step: that also vanishes away from the root, where its curvature term cancels it.
      if (Math.abs(dS) <= limit) {
        settled = v2 > 1e-300 && S >= base && S < co[o + 1]!;
        break;
      }
    }
    // A root in the cell's vouched S interval is the answer (strictlyMonotone): t needs only its bound.
    if (!(
      settled &&
      (Math.abs(S - Sg) <= margin || (S >= cells[c + 3]! && S <= cells[c + 4]!)) &&
      Math.abs(t) < cells[c + 1]!
    )) {
      left[count++] = i;
      continue;
    }
    Sa[i] = S;
    ta[i] = t;
  }
  return count;
}
