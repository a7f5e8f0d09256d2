/**
 * The inverse's grid over the swath's footprint: which sample intervals each cell must look at.
 * Interval k's targets with |t| <= reach lie in a region bounded from the path alone (the chord's
 * parallelogram, widened by the path's bend and the beam's turn between the samples); a cell
 * lists every interval whose region meets it, as runs of consecutive intervals, and is marked
 * where an end's straight extension may hold a root. inverse-cells.ts then says, per cell, how
 * a point there finds its answer (inverse-run.ts), or that it must take the exact scan, and
 * builds the grid (buildGrid).
 */
import type { RootPath } from "./inverse-root";
import type { PathState } from "./path";

/** What the grid is built from: the inverse's samples and beam, and the path. */
export interface GridInput extends RootPath {
  readonly path: PathState;
  /** Sample intervals: samples.length / 5 - 1. */
  readonly intervals: number;
}

/**
 * Cells of the grid over the footprint's bounding box: 32 B each (inverse-cells.ts), 256 KB; twice
 * as many for a wind's crab, whose steps cost the most, so that more of its points settle in one
 * (79% -> 91% on the bench's turn in wind, 1.06 x; the other crabs gain nothing: docs/performance.md).
 */
const GRID_CELLS = 1 << 13,
  GRID_CELLS_WIND = 1 << 14;
/** The grid covers |t| up to this fraction of the S range, and as far beyond the ends: a strip's swath. */
const GRID_REACH = 0.5;
/** Slack on every cell edge, as a fraction of a cell: covers rounding in the build and in a point's cell index. */
export const GRID_SLACK = 0.01;
/** Slack on the sign of the end conditions, relative to their size: rounding in a point's evaluation. */
const END_SIGN_SLACK = 1e-9;
/** Numbers per interval in Regions.geom. */
export const GEOM = 11;

/**
 * Per interval (GEOM numbers): P(Sa), the chord to P(Sb), reach times the beam o(Sa), the margin
 * r by which the region may pass the parallelogram they span, the bend (how far P strays from
 * the chord), the largest |o| over the interval, the least speed |v| and the largest |o'| (the
 * beam's turn per unit S) over it.
 */
export interface Regions {
  readonly geom: Float64Array;
  readonly reach: number;
}

/**
 * The bound on how far the path and the beam stray from the chord's parallelogram over each
 * interval: the bend h² max|P''| / 8, and reach times the beam's turn (the track's turn bounded
 * by h max|P''| / min|v|, times the crab's own turn for a wind, plus a linear crab's growth).
 * Undefined where no bound exists (the path may stand still, the wind is not below the airspeed).
 */
export function regions(inv: GridInput): Regions | undefined {
  const { path, samples: s, intervals, slope, ref } = inv;
  const { co, a, b, wind } = path;
  const reach = GRID_REACH * (path.S1 - path.S0);
  const w = wind ? Math.hypot(wind.wx, wind.wy) : 0;
  if (!(w < 1)) return undefined;
  // A wind's crab turns the beam by up to w / sqrt(1 - w²) per radian of the track's turn.
  const turnFactor = wind ? 1 + w / Math.sqrt(1 - w * w) : 1;
  const geom = new Float64Array(GEOM * intervals);
  for (let k = 0; k < intervals; k++) {
    const o = inv.slotOf[k]!,
      Sa = s[5 * k]!,
      Sb = s[5 * k + 5]!,
      h = Sb - Sa;
    const ua = Sa - co[o]!,
      ub = Sb - co[o]!;
    // |P''| is linear in u, so largest at an end.
    const accMax = Math.max(
      Math.hypot(2 * co[o + 4]! + 6 * ua * co[o + 5]!, 2 * co[o + 8]! + 6 * ua * co[o + 9]!),
      Math.hypot(2 * co[o + 4]! + 6 * ub * co[o + 5]!, 2 * co[o + 8]! + 6 * ub * co[o + 9]!),
    );
    const vx = co[o + 3]! + ua * (2 * co[o + 4]! + 3 * ua * co[o + 5]!),
      vy = co[o + 7]! + ua * (2 * co[o + 8]! + 3 * ua * co[o + 9]!);
    const vMin = Math.hypot(vx, vy) - h * accMax;
    const turn = accMax === 0 ? 0 : (h * accMax) / vMin;
    if (!(vMin > 0) || !(turn >= 0)) return undefined;
    const Bmax = Math.max(Math.abs(b + slope * (Sa - ref)), Math.abs(b + slope * (Sb - ref)));
    const beamTurn = wind ? Math.abs(a) * turn * turnFactor : (Math.abs(a) + Bmax) * turn + Math.abs(slope) * h;
    const g = GEOM * k,
      bend = (h * h * accMax) / 8;
    geom[g] = s[5 * k + 1]!;
    geom[g + 1] = s[5 * k + 3]!;
    geom[g + 2] = s[5 * k + 6]! - s[5 * k + 1]!;
    geom[g + 3] = s[5 * k + 8]! - s[5 * k + 3]!;
    geom[g + 4] = reach * s[5 * k + 2]!;
    geom[g + 5] = reach * s[5 * k + 4]!;
    geom[g + 6] = bend + reach * beamTurn;
    geom[g + 7] = bend;
    geom[g + 8] = wind ? Math.abs(a) : Math.hypot(a, Bmax);
    geom[g + 9] = vMin;
    geom[g + 10] = h > 0 ? beamTurn / h : 0;
  }
  return geom.every(Number.isFinite) ? { geom, reach } : undefined;
}

/** The four corners of interval k's parallelogram into q (x, y each): P - T o, P + T o, P + chord + T o, P + chord - T o. */
function corners(geom: Float64Array, k: number, q: Float64Array): void {
  const g = GEOM * k,
    px = geom[g]!,
    py = geom[g + 1]!,
    cx = geom[g + 2]!,
    cy = geom[g + 3]!,
    ox = geom[g + 4]!,
    oy = geom[g + 5]!;
  q[0] = px - ox;
  q[1] = py - oy;
  q[2] = px + ox;
  q[3] = py + oy;
  q[4] = px + cx + ox;
  q[5] = py + cy + oy;
  q[6] = px + cx - ox;
  q[7] = py + cy - oy;
}

/** The grid's cells: size 1 / perUnit from (x0, y0), nx by ny, row by row. */
export interface Frame {
  readonly x0: number;
  readonly y0: number;
  readonly perUnit: number;
  readonly nx: number;
  readonly ny: number;
}

/** The grid's frame: the bounding box of the regions of the intervals within reach of [S0, S1]. */
export function frame(inv: GridInput, reg: Regions): Frame | undefined {
  const { samples: s, intervals, path } = inv;
  const q = new Float64Array(8);
  let xl = Infinity,
    xr = -Infinity,
    yl = Infinity,
    yr = -Infinity;
  for (let k = 0; k < intervals; k++) {
    if (s[5 * k]! < path.S0 - reg.reach || s[5 * k + 5]! > path.S1 + reg.reach) continue;
    corners(reg.geom, k, q);
    const r = reg.geom[GEOM * k + 6]!;
    for (let c = 0; c < 8; c += 2) {
      xl = Math.min(xl, q[c]! - r);
      xr = Math.max(xr, q[c]! + r);
      yl = Math.min(yl, q[c + 1]! - r);
      yr = Math.max(yr, q[c + 1]! + r);
    }
  }
  const d = Math.sqrt(((xr - xl) * (yr - yl)) / (path.wind ? GRID_CELLS_WIND : GRID_CELLS));
  // A cell must be far above the rounding of the coordinates, or the slack does not cover it.
  if (!(d > 1e-9 * (Math.abs(xl) + Math.abs(yl) + (xr - xl) + (yr - yl)))) return undefined;
  return { x0: xl, y0: yl, perUnit: 1 / d, nx: Math.ceil((xr - xl) / d), ny: Math.ceil((yr - yl) / d) };
}

/** The x range of the convex polygon q (4 corners) within y in [ya, yb], into out; empty if out[0] > out[1]. */
function slabRange(q: Float64Array, ya: number, yb: number, out: Float64Array): void {
  let lo = Infinity,
    hi = -Infinity;
  for (let e = 0; e < 8; e += 2) {
    const x1 = q[e]!,
      y1 = q[e + 1]!,
      x2 = q[(e + 2) & 7]!,
      y2 = q[(e + 3) & 7]!;
    let s0 = 0,
      s1 = 1;
    if (y1 === y2) {
      if (!(y1 >= ya && y1 <= yb)) continue;
    } else {
      const sa = (ya - y1) / (y2 - y1),
        sb = (yb - y1) / (y2 - y1);
      s0 = Math.max(0, Math.min(sa, sb));
      s1 = Math.min(1, Math.max(sa, sb));
      if (!(s0 <= s1)) continue;
    }
    const xa = x1 + s0 * (x2 - x1),
      xb = x1 + s1 * (x2 - x1);
    lo = Math.min(lo, xa, xb);
    hi = Math.max(hi, xa, xb);
  }
  out[0] = lo;
  out[1] = hi;
}

/** Every interval's cells as spans (row, first column, last column); interval k's are spans spanAt[k] to spanAt[k + 1]. */
export function rasterize(inv: GridInput, reg: Regions, fr: Frame): { spans: Int32Array; spanAt: Int32Array } {
  const { x0, y0, perUnit, nx, ny } = fr;
  const d = 1 / perUnit;
  const q = new Float64Array(8),
    range = new Float64Array(2);
  const spanAt = new Int32Array(inv.intervals + 1);
  let spans = new Int32Array(3 * 4096),
    n = 0;
  for (let k = 0; k < inv.intervals; k++) {
    spanAt[k] = n;
    corners(reg.geom, k, q);
    const r = reg.geom[GEOM * k + 6]! + GRID_SLACK * d;
    const ylo = Math.min(q[1]!, q[3]!, q[5]!, q[7]!) - r,
      yhi = Math.max(q[1]!, q[3]!, q[5]!, q[7]!) + r;
    const row0 = Math.max(0, Math.floor((ylo - y0) * perUnit)),
      row1 = Math.min(ny - 1, Math.floor((yhi - y0) * perUnit));
    for (let row = row0; row <= row1; row++) {
      slabRange(q, y0 + row * d - r, y0 + (row + 1) * d + r, range);
      const c0 = Math.max(0, Math.floor((range[0]! - r - x0) * perUnit)),
        c1 = Math.min(nx - 1, Math.floor((range[1]! + r - x0) * perUnit));
      if (!(c0 <= c1)) continue;
      if (3 * n + 3 > spans.length) {
        const grown = new Int32Array(2 * spans.length);
        grown.set(spans);
        spans = grown;
      }
      spans[3 * n] = row;
      spans[3 * n + 1] = c0;
      spans[3 * n + 2] = c1;
      n++;
    }
  }
  spanAt[inv.intervals] = n;
  return { spans, spanAt };
}

/**
 * One pass over the spans of cellRuns: counts each cell's runs (runs undefined) or writes them
 * from `next` on. An interval joins the run of the cell's last interval if it is the next one.
 */
function runsPass(
  nx: number,
  spans: Int32Array,
  spanAt: Int32Array,
  last: Int32Array,
  next: Int32Array,
  runs: Int32Array | undefined,
): void {
  last.fill(-2);
  for (let k = 0; k < spanAt.length - 1; k++) {
    for (let p = spanAt[k]!; p < spanAt[k + 1]!; p++) {
      const row = spans[3 * p]! * nx;
      for (let c = spans[3 * p + 1]!; c <= spans[3 * p + 2]!; c++) {
        const cell = row + c;
        if (last[cell] !== k - 1) {
          if (runs) runs[2 * next[cell]!] = k;
          next[cell]!++;
        }
        if (runs) runs[2 * next[cell]! - 1] = k;
        last[cell] = k;
      }
    }
  }
}

/** Per cell, the runs of consecutive intervals that list it, in order: start[c] to start[c + 1] in runs (first, last). */
export function cellRuns(fr: Frame, spans: Int32Array, spanAt: Int32Array): { start: Int32Array; runs: Int32Array } {
  const cells = fr.nx * fr.ny;
  const last = new Int32Array(cells),
    count = new Int32Array(cells);
  runsPass(fr.nx, spans, spanAt, last, count, undefined);
  const start = new Int32Array(cells + 1);
  for (let c = 0; c < cells; c++) start[c + 1] = start[c]! + count[c]!;
  const runs = new Int32Array(2 * start[cells]!);
  runsPass(fr.nx, spans, spanAt, last, start.slice(0, cells), runs);
  return { start, runs };
}

/**
 * Per cell, whether an end's root may lie there: endRoot takes it where the outer sample's
 * condition fa and fb - fa (fb the inner's) have one sign, both linear in the target. A cell is
 * cleared only where, over all of it, they have opposite signs beyond the slack.
 */
export function endCells(inv: GridInput, fr: Frame): Uint8Array {
  const { x0, y0, perUnit, nx, ny } = fr;
  const d = 1 / perUnit,
    half = d * (0.5 + GRID_SLACK);
  const ends = new Uint8Array(nx * ny);
  const s = inv.samples;
  // Linear form of sample k's condition: cx X + cy Y + c0.
  const form = (k: number) => {
    const o = 5 * k;
    return [s[o + 4]!, -s[o + 2]!, s[o + 3]! * s[o + 2]! - s[o + 1]! * s[o + 4]!] as const;
  };
  for (const [fa, fb] of [
    [form(0), form(1)],
    [form(inv.intervals), form(inv.intervals - 1)],
  ] as const) {
    const g = [fb[0] - fa[0], fb[1] - fa[1], fb[2] - fa[2]] as const;
    const ra = (Math.abs(fa[0]) + Math.abs(fa[1])) * half,
      rb = (Math.abs(fb[0]) + Math.abs(fb[1])) * half,
      rg = (Math.abs(g[0]) + Math.abs(g[1])) * half;
    for (let row = 0; row < ny; row++) {
      const yc = y0 + (row + 0.5) * d;
      for (let c = 0; c < nx; c++) {
        const xc = x0 + (c + 0.5) * d;
        const va = fa[0] * xc + fa[1] * yc + fa[2],
          vb = fb[0] * xc + fb[1] * yc + fb[2],
          vg = g[0] * xc + g[1] * yc + g[2];
        const slack = END_SIGN_SLACK * (Math.abs(va) + ra + Math.abs(vb) + rb);
        const apart = (va - ra > slack && vg + rg < -slack) || (va + ra < -slack && vg - rg > slack);
        if (!apart) ends[row * nx + c] = 1;
      }
    }
  }
  return ends;
}
