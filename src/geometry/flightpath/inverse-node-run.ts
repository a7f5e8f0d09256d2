/**
 * The inverse's fastest way, for points in a cell that vouches (inverse-nodes.ts): (S, t)
 * guessed bilinearly from the exact answers at the cell's corners (plus half their first-order
 * expansions where the table says so: a third-order start), then at most two Newton steps
 * on the forward system F(S, t) = P(S) + t o(S) - X = 0, each with its curvature term
 * (Chebyshev's method, third order), until a step is under the cell's limit for a first step or
 * the table's `done` for a second. The 2x2 system is
 * solved in the track's frame (τ, n) at S: there o = (B, A) and F_S = |v| τ + t o', with o' and
 * o'' from the track's turn κ = (n · P'') / |v| and its slope (for a wind's crab, in x and y:
 * nodeRunWind). A point whose steps do not settle,
 * that ends outside the cell's S interval, past its margin in t or off the cubic piece of its last
 * step, is left for the grid's way
 * (inverse-run.ts). One loop per crab model; no call, no allocation (docs/performance.md).
 */
import { CELL_NUMBERS, type NodeTable } from "./inverse-nodes";
import type { RootPath } from "./inverse-root";
import type { PathState } from "./path";

/**
 * Points [i, n) into Sa, ta, for a constant or linear crab (B = b + slope (S - ref) along τ, a
 * along n); the indices of the points the table does not settle into `left`, their count
 * returned. STRIDE (10) and the speed floor (1e-300) are literals, as in mapRun.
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
    // NODE (6) numbers a node: S, t, then their gradients in cell units.
    const q = 6 * (row * NX + col),
      r = q + 6 * NX,
      fx = gx - col,
      fy = gy - row;
    const w00 = (1 - fx) * (1 - fy),
      w10 = fx * (1 - fy),
      w01 = (1 - fx) * fy,
      w11 = fx * fy;
    // The bilinear guess bounds where t may end (the margin); the start adds half the corners' expansions.
    const Sg = w00 * nodes[q]! + w10 * nodes[q + 6]! + w01 * nodes[r]! + w11 * nodes[r + 6]!,
      tg = w00 * nodes[q + 1]! + w10 * nodes[q + 7]! + w01 * nodes[r + 1]! + w11 * nodes[r + 7]!;
    let S = Sg,
      t = tg,
      settled = false;
    if (expand) {
      // Half of Σ w (f - corner) · gradient over the corners: the two corners along x share w fx (1 - fx), those along y w fy (1 - fy).
      const hx = 0.5 * fx * (1 - fx),
        hy = 0.5 * fy * (1 - fy),
        lx = 1 - fx,
        ly = 1 - fy;
      S +=
        hx * (ly * (nodes[q + 2]! - nodes[q + 8]!) + fy * (nodes[r + 2]! - nodes[r + 8]!)) +
        hy * (lx * (nodes[q + 3]! - nodes[r + 3]!) + fx * (nodes[q + 9]! - nodes[r + 9]!));
      t +=
        hx * (ly * (nodes[q + 4]! - nodes[q + 10]!) + fy * (nodes[r + 4]! - nodes[r + 10]!)) +
        hy * (lx * (nodes[q + 5]! - nodes[r + 5]!) + fx * (nodes[q + 11]! - nodes[r + 11]!));
    }
    for (let pass = 0; pass < 2; pass++) {
      // The slot of S, as mapRun finds it.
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
        ay = 2 * cy2 + 6 * u * cy3;
      const v2 = vx * vx + vy * vy,
        sp = Math.sqrt(v2),
        qv = 1 / sp,
        tx = vx * qv,
        ty = vy * qv;
      const B = b + slope * (S - ref);
      // The residual F in the frame (τ, n).
      const rx = co[o + 2]! + u * (cx1 + u * (cx2 + u * cx3)) + t * (B * tx - a * ty) - X,
        ry = co[o + 6]! + u * (cy1 + u * (cy2 + u * cy3)) + t * (a * tx + B * ty) - Y;
      const rt = rx * tx + ry * ty,
        rn = ry * tx - rx * ty;
      // P'' in the frame, the turn κ and its slope κ' = (n · P''' - 2 κ τ · P'') / |v| (P''' is 6 c3).
      const at = ax * tx + ay * ty,
        an = ay * tx - ax * ty,
        k = an * qv,
        kp = (6 * (cy3 * tx - cx3 * ty) - 2 * k * at) * qv;
      // o' and o'' in the frame; the Jacobian [F_S, o] = [[al, B], [be, a]].
      const o1t = slope - a * k,
        o1n = B * k,
        o2t = -a * kp - B * k * k,
        o2n = 2 * slope * k - a * k * k + B * kp;
      const al = sp + t * o1t,
        be = t * o1n,
        inv = 1 / (al * a - B * be);
      const dS = (a * rt - B * rn) * inv,
        dt = (al * rn - be * rt) * inv;
      // The curvature term: half of J⁻¹ F''(d, d), F_SS = P'' + t o'', F_St = o'.
      const Ft = (at + t * o2t) * dS * dS + 2 * o1t * dS * dt,
        Fn = (an + t * o2n) * dS * dS + 2 * o1n * dS * dt;
      S -= dS + 0.5 * (a * Ft - B * Fn) * inv;
      t -= dt + 0.5 * (al * Fn - be * Ft) * inv;
      const limit = pass === 0 ? first : done;
      if (Math.abs(dS) <= limit && Math.abs(dt) <= limit) {
        settled = v2 > 1e-300 && S >= base && S < co[o + 1]!;
        break;
      }
    }
    if (!(settled && Math.abs(S - Sg) <= margin && Math.abs(t - tg) <= margin && Math.abs(t) < cells[c + 1]!)) {
      left[count++] = i;
      continue;
    }
    Sa[i] = S;
    ta[i] = t;
  }
  return count;
}

/**
 * nodeRun for a wind's crab: sin c = w · n, the beam o = a (sin c τ + cos c n). Its steps work in
 * the track's unnormalised frame (v, v⊥), where |v| sin c = w × v needs no root and the one square
 * root, |v| cos c, and the divisions by it and by |v|² can run side by side (1.13-1.16 x the
 * normalised frame's two roots in a row: docs/performance.md).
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
    // NODE (6) numbers a node: S, t, then their gradients in cell units.
    const q = 6 * (row * NX + col),
      r = q + 6 * NX,
      fx = gx - col,
      fy = gy - row;
    const w00 = (1 - fx) * (1 - fy),
      w10 = fx * (1 - fy),
      w01 = (1 - fx) * fy,
      w11 = fx * fy;
    // The bilinear guess bounds where t may end (the margin); the start adds half the corners' expansions.
    const Sg = w00 * nodes[q]! + w10 * nodes[q + 6]! + w01 * nodes[r]! + w11 * nodes[r + 6]!,
      tg = w00 * nodes[q + 1]! + w10 * nodes[q + 7]! + w01 * nodes[r + 1]! + w11 * nodes[r + 7]!;
    let S = Sg,
      t = tg,
      settled = false;
    if (expand) {
      // Half of Σ w (f - corner) · gradient over the corners: the two corners along x share w fx (1 - fx), those along y w fy (1 - fy).
      const hx = 0.5 * fx * (1 - fx),
        hy = 0.5 * fy * (1 - fy),
        lx = 1 - fx,
        ly = 1 - fy;
      S +=
        hx * (ly * (nodes[q + 2]! - nodes[q + 8]!) + fy * (nodes[r + 2]! - nodes[r + 8]!)) +
        hy * (lx * (nodes[q + 3]! - nodes[r + 3]!) + fx * (nodes[q + 9]! - nodes[r + 9]!));
      t +=
        hx * (ly * (nodes[q + 4]! - nodes[q + 10]!) + fy * (nodes[r + 4]! - nodes[r + 10]!)) +
        hy * (lx * (nodes[q + 5]! - nodes[r + 5]!) + fx * (nodes[q + 11]! - nodes[r + 11]!));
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
      // In the track's unnormalised frame (v, v⊥): s = |v| sin c = w × v, c = |v| cos c, and the beam
      // o = a (s v + c v⊥) / |v|²; the square root and the two divisions do not wait on each other.
      const v2 = vx * vx + vy * vy,
        s = wy * vx - wx * vy,
        c2 = v2 - s * s,
        c = Math.sqrt(c2),
        ic2 = 1 / c2,
        iv2 = 1 / v2;
      // Their slopes along S (P''' is j, P'''' is 0): of |v|², s and c, once and twice.
      const w1 = 2 * (vx * ax + vy * ay),
        w2 = 2 * (ax * ax + ay * ay + vx * jx + vy * jy),
        s1 = wy * ax - wx * ay,
        s2 = wy * jx - wx * jy,
        ic = c * ic2,
        c1 = (0.5 * w1 - s * s1) * ic,
        c11 = (0.5 * w2 - s1 * s1 - s * s2 - c1 * c1) * ic;
      // o = q m with q = a / |v|², m = s v + c v⊥; o' and o'' by the product rule.
      const q = a * iv2,
        r1 = w1 * iv2,
        q1 = -q * r1,
        q2 = q * (2 * r1 * r1 - w2 * iv2);
      const mx = s * vx - c * vy,
        my = s * vy + c * vx,
        m1x = s1 * vx + s * ax - c1 * vy - c * ay,
        m1y = s1 * vy + s * ay + c1 * vx + c * ax,
        m2x = s2 * vx + 2 * (s1 * ax - c1 * ay) + s * jx - c11 * vy - c * jy,
        m2y = s2 * vy + 2 * (s1 * ay + c1 * ax) + s * jy + c11 * vx + c * jx;
      const ox = q * mx,
        oy = q * my,
        o1x = q1 * mx + q * m1x,
        o1y = q1 * my + q * m1y,
        o2x = q2 * mx + 2 * q1 * m1x + q * m2x,
        o2y = q2 * my + 2 * q1 * m1y + q * m2y;
      const rx = co[o + 2]! + u * (cx1 + u * (cx2 + u * cx3)) + t * ox - X,
        ry = co[o + 6]! + u * (cy1 + u * (cy2 + u * cy3)) + t * oy - Y;
      // The Jacobian [F_S, o] with F_S = v + t o', inverted by Cramer's rule.
      const fx = vx + t * o1x,
        fy = vy + t * o1y,
        inv = 1 / (fx * oy - ox * fy);
      const dS = (oy * rx - ox * ry) * inv,
        dt = (fx * ry - fy * rx) * inv;
      // The curvature term: half of J⁻¹ F''(d, d), F_SS = P'' + t o'', F_St = o'.
      const hx = (ax + t * o2x) * dS * dS + 2 * o1x * dS * dt,
        hy = (ay + t * o2y) * dS * dS + 2 * o1y * dS * dt;
      S -= dS + 0.5 * (oy * hx - ox * hy) * inv;
      t -= dt + 0.5 * (fx * hy - fy * hx) * inv;
      const limit = pass === 0 ? first : done;
      if (Math.abs(dS) <= limit && Math.abs(dt) <= limit) {
        settled = v2 > 1e-300 && S >= base && S < co[o + 1]!;
        break;
      }
    }
    if (!(
      settled &&
      (Math.abs(S - Sg) <= margin || (S >= cells[c + 3]! && S <= cells[c + 4]!)) &&
      Math.abs(t - tg) <= margin &&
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
