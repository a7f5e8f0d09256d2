/**
 * The inverse's table of nodes: the exact answer's S at every corner of the grid's cells, and
 * per cell whether a point there may take it as its start (inverse-node-run.ts): a bilinear guess
 * of S, then steps on the along-beam condition, a function of S alone. A cell vouches for that where its
 * answer is the root of its first run (a monotone cell whose corners' answers lie in that run,
 * within the cell's bound on |t|) and where the along-beam condition is strictly monotone in S
 * over every interval a step may reach, for every target of the cell: then that run has one root
 * there, so the root the steps converge to is the answer. Every other cell goes the way of the
 * grid (inverse-run.ts).
 */
import { CELL, FALLING, RISING } from "./inverse-cells";
import { GEOM, GRID_SLACK, regions, type GridInput } from "./inverse-grid";
import { nodeRun, nodeRunWind } from "./inverse-node-run";
import type { RootCells } from "./inverse-root";
import { pathAt, slotOffset, type PathState } from "./path";

/**
 * How far a point's answer may lie from its guess in S, at most, as a fraction of a cell: far
 * beyond the guess's error (under 0.2 km on 2 km cells: docs/performance.md). A cell's own margin
 * is smaller where its run or its bound on |t| leave less room.
 */
const NODE_MARGIN = 0.25;
/**
 * A cell vouches only where the beam's turn moves the condition's slope by at most this fraction
 * of a |v|, so the slope keeps its sign (the beams' caustic, where it vanishes, lies farther): 0.5
 * left 15% of the bench's 90 degree turn in wind to the grid's way, 0.9 none (docs/performance.md).
 */
const CAUSTIC_FRACTION = 0.9;
/**
 * A step whose Newton part is under this fraction of the S range ends the steps: its error (the
 * step with its curvature term is third order) is then under 1e-18 of the range times the
 * third-order constant in units of the range (under 1e4 on the bench's 90 degree turn in wind:
 * docs/performance.md).
 */
export const NODE_STEP_DONE = 1e-6;
/**
 * A cell lets a first step end the steps up to a larger limit where its third-order constant C,
 * measured at its centre and its neighbours' (the error a first step leaves there over the cube of
 * the guess's), times FIRST_STEP_SAFETY, keeps C step³ under FIRST_STEP_ERROR of the S range;
 * errors under ROUNDING of the range measure only rounding.
 */
const FIRST_STEP_ERROR = 1e-12,
  FIRST_STEP_SAFETY = 8,
  ROUNDING = 1e-15;

/** Numbers per node in NodeTable.nodes: S and its gradient (the loops' steps are on S alone). */
export const NODE = 3;
/** Numbers per cell in NodeTable.cells. */
export const CELL_NUMBERS = 5;
/**
 * The expansions are added where under this share of the vouching cells would settle in one step
 * from the bilinear guess alone (its error at the cell's centre under the cell's first-step
 * limit): elsewhere they only cost time (the spline path with a constant crab, docs/performance.md).
 */
const EXPAND_BELOW = 0.99;
/** The step in S of the beam's turn o' by central differences, as a fraction of the S range. */
const TURN_STEP = 1e-4;

/** What the node loops read: the grid's frame, the nodes, the cells that vouch. */
export interface NodeTable {
  readonly x0: number;
  readonly y0: number;
  readonly perUnit: number;
  readonly nx: number;
  readonly ny: number;
  /**
   * Per node, row by row ((nx + 1) (ny + 1) of them), NODE numbers: S and its gradient in cell
   * units (dS/dx, dS/dy times the cell's side). An array of numbers: docs/performance.md.
   */
  readonly nodes: number[];
  /**
   * Per cell, CELL_NUMBERS numbers: the room the cell's S interval leaves about its corners' S (at
   * most NODE_MARGIN of a cell), -1 where the cell does not vouch;
   * the bound under which |t| must lie (reach, and the other runs' roots: the cell's bound); the
   * limit under which a first step ends the steps (at least `done`); the S interval over which the
   * cell vouches (its corners' S widened by the room), in which the answer must end.
   */
  readonly cells: number[];
  /** A step under this ends the steps (NODE_STEP_DONE of the S range). */
  readonly done: number;
  /** Whether a point's start adds the corners' expansions to the bilinear guess (see EXPAND_BELOW). */
  expand: boolean;
}

/** Whether the condition is strictly monotone in S over intervals [ka, kb] for every target of the rectangle. */
function strictlyMonotone(
  geom: Float64Array,
  beamN: number,
  xa: number,
  ya: number,
  xb: number,
  yb: number,
  ka: number,
  kb: number,
): boolean {
  for (let k = ka; k <= kb; k++) {
    const g = GEOM * k,
      px = geom[g]!,
      py = geom[g + 1]!,
      qx = px + geom[g + 2]!,
      qy = py + geom[g + 3]!;
    // The farthest a target is from the path: no farther than from the chord's ends in x and in y, plus the bend.
    const dx = Math.max(Math.abs(xa - px), Math.abs(xb - px), Math.abs(xa - qx), Math.abs(xb - qx)),
      dy = Math.max(Math.abs(ya - py), Math.abs(yb - py), Math.abs(ya - qy), Math.abs(yb - qy));
    const far = Math.sqrt(dx * dx + dy * dy);
    // f' = -|v| (o's normal part) + (X - P) × o': the first must outweigh the second.
    if (!(CAUSTIC_FRACTION * beamN * geom[g + 9]! > (far + geom[g + 7]!) * geom[g + 10]!)) return false;
  }
  return true;
}

/** answer for the points q where wanted[q] (at x(q), y(q)), into S[q], t[q]. */
function answerWhere(
  wanted: Uint8Array,
  x: (q: number) => number,
  y: (q: number) => number,
  answer: (X: Float64Array, Y: Float64Array, S: Float64Array, t: Float64Array) => void,
  S: Float64Array,
  t: Float64Array,
): void {
  const at: number[] = [];
  wanted.forEach((w, q) => {
    if (w) at.push(q);
  });
  const X = Float64Array.from(at, x),
    Y = Float64Array.from(at, y),
    Sw = new Float64Array(at.length),
    tw = new Float64Array(at.length);
  answer(X, Y, Sw, tw);
  at.forEach((q, j) => {
    S[q] = Sw[j]!;
    t[q] = tw[j]!;
  });
}

/**
 * The node table of a grid: the exact answers at the nodes (answer: the inverse of a batch, the
 * grid's way), and per cell whether it vouches. Undefined where the path gives no bound.
 */
export function buildNodes(
  inv: GridInput,
  grid: RootCells,
  answer: (X: Float64Array, Y: Float64Array, S: Float64Array, t: Float64Array) => void,
): NodeTable | undefined {
  const reg = regions(inv);
  if (!reg) return undefined;
  const { x0, y0, perUnit, nx, ny, reach, cellInts, cellFloats } = grid;
  const d = 1 / perUnit,
    NX = nx + 1,
    count = NX * (ny + 1);
  // Only the corners of monotone cells are asked for (the others, off the swath, take the slow scan).
  const wanted = new Uint8Array(count);
  for (let cell = 0; cell < nx * ny; cell++) {
    const kind = cellInts[CELL * cell]!;
    if (kind !== RISING && kind !== FALLING) continue;
    const q = ((cell - (cell % nx)) / nx) * NX + (cell % nx);
    wanted[q] = wanted[q + 1] = wanted[q + NX] = wanted[q + NX + 1] = 1;
  }
  const S = new Float64Array(count).fill(NaN),
    t = new Float64Array(count).fill(NaN);
  answerWhere(
    wanted,
    (q) => x0 + (q % NX) * d,
    (q) => y0 + Math.floor(q / NX) * d,
    answer,
    S,
    t,
  );
  const { path, samples: s } = inv;
  const w = path.wind ? Math.hypot(path.wind.wx, path.wind.wy) : 0;
  // The beam's part along the normal: a, or a cos(crab) >= a sqrt(1 - w²) for a wind's.
  const beamN = Math.abs(path.a) * Math.sqrt(1 - w * w);
  const slack = GRID_SLACK * d;
  const cells = new Float64Array(CELL_NUMBERS * nx * ny).fill(-1);
  for (let cell = 0; cell < nx * ny; cell++) {
    const at = CELL * cell,
      kind = cellInts[at]!;
    if (kind !== RISING && kind !== FALLING) continue;
    const col = cell % nx,
      row = (cell - col) / nx,
      q = row * NX + col;
    const corners = [q, q + 1, q + NX, q + NX + 1];
    const cS = corners.map((c) => S[c]!),
      tMax = Math.min(reach, cellFloats[at + 3]!);
    const k0 = cellInts[at + 1]!,
      k1 = cellInts[at + 2]!;
    // The room within the first run (NaN: none); the corners' answers must be the run's roots.
    const margin = Math.min(NODE_MARGIN * d, Math.min(...cS) - s[5 * k0]!, s[5 * k1 + 5]! - Math.max(...cS));
    if (!(margin > 0) || !corners.every((c) => Math.abs(t[c]!) < tMax)) continue;
    const lo = Math.min(...cS) - margin,
      hi = Math.max(...cS) + margin;
    let ka = k0,
      kb = k1;
    while (s[5 * ka + 5]! < lo) ka++;
    while (s[5 * kb]! > hi) kb--;
    const xa = x0 + col * d - slack,
      ya = y0 + row * d - slack;
    if (strictlyMonotone(reg.geom, beamN, xa, ya, xa + d + 2 * slack, ya + d + 2 * slack, ka, kb)) {
      cells[CELL_NUMBERS * cell] = margin;
      cells[CELL_NUMBERS * cell + 1] = tMax;
      cells[CELL_NUMBERS * cell + 3] = lo;
      cells[CELL_NUMBERS * cell + 4] = hi;
    }
  }
  const nodes = new Array<number>(NODE * count).fill(0);
  for (let q = 0; q < count; q++) nodes[NODE * q] = S[q]!;
  const done = NODE_STEP_DONE * (path.S1 - path.S0);
  const table = { x0, y0, perUnit, nx, ny, nodes, cells: Array.from(cells), done, expand: false };
  // The limits are measured from the plain bilinear guess, where its error is large enough to show the constant.
  if (firstStepLimits(inv, table, answer) < EXPAND_BELOW) {
    nodeGradients(path, table, t);
    table.expand = true;
  }
  return table;
}

/**
 * Each node's gradient of S in cell units (tAt: the nodes' t): the first row of the inverse of the
 * forward Jacobian [P' + t o', o] at its answer, o' by central differences. With them a point's guess is the mean
 * of the bilinear interpolation and the corners' first-order expansions blended bilinearly, whose
 * second-order errors cancel (docs/performance.md). Zero where the answer or the Jacobian fails.
 */
function nodeGradients(path: PathState, tb: NodeTable, tAt: Float64Array): void {
  const { nodes, perUnit } = tb,
    d = 1 / perUnit,
    h = TURN_STEP * (path.S1 - path.S0),
    co = path.co,
    at = path.at;
  for (let q = 0; q < nodes.length; q += NODE) {
    const S = nodes[q]!,
      t = tAt[q / NODE]!;
    if (!(S === S && t === t)) continue;
    const o = slotOffset(path, S),
      u = S - co[o]!;
    const vx = co[o + 3]! + u * (2 * co[o + 4]! + 3 * u * co[o + 5]!),
      vy = co[o + 7]! + u * (2 * co[o + 8]! + 3 * u * co[o + 9]!);
    pathAt(path, S + h);
    const ax = at[1]!,
      ay = at[3]!;
    pathAt(path, S - h);
    const ox1 = (ax - at[1]!) / (2 * h),
      oy1 = (ay - at[3]!) / (2 * h);
    pathAt(path, S);
    // Columns: dF/dS = v + t o', dF/dt = o.
    const fSx = vx + t * ox1,
      fSy = vy + t * oy1,
      ftx = at[1]!,
      fty = at[3]!;
    const det = fSx * fty - ftx * fSy;
    if (!(Math.abs(det) > 0)) continue;
    const w = d / det;
    nodes[q + 1] = fty * w;
    nodes[q + 2] = -ftx * w;
  }
}

/**
 * Each vouching cell's limit for a first step (NodeTable.cells, third number): its third-order
 * constant measured at the centres of it and its neighbours, where the bilinear guess is the mean
 * of the corners and errs most, against the exact answers there. Returns the share of the vouching
 * cells whose bilinear guess errs under their limit there (1 where none vouches).
 */
function firstStepLimits(
  inv: GridInput,
  tb: NodeTable,
  answer: (X: Float64Array, Y: Float64Array, S: Float64Array, t: Float64Array) => void,
): number {
  const { x0, y0, perUnit, nx, ny, nodes, cells, done } = tb;
  const d = 1 / perUnit,
    NX = nx + 1,
    n = nx * ny,
    range = inv.path.S1 - inv.path.S0;
  const X = new Float64Array(n),
    Y = new Float64Array(n),
    S = new Float64Array(n).fill(NaN),
    t = new Float64Array(n).fill(NaN),
    S1 = new Float64Array(n).fill(NaN),
    t1 = new Float64Array(n).fill(NaN),
    wanted = new Uint8Array(n);
  for (let cell = 0; cell < n; cell++) {
    X[cell] = x0 + ((cell % nx) + 0.5) * d;
    Y[cell] = y0 + (Math.floor(cell / nx) + 0.5) * d;
    cells[CELL_NUMBERS * cell + 2] = Infinity;
    wanted[cell] = cells[CELL_NUMBERS * cell]! > 0 ? 1 : 0;
  }
  answerWhere(
    wanted,
    (q) => X[q]!,
    (q) => Y[q]!,
    answer,
    S,
    t,
  );
  // One step each (any first step ends them), from the same guess the loop takes.
  (inv.path.wind ? nodeRunWind : nodeRun)(tb, inv, inv.path, X, Y, S1, t1, 0, n, new Int32Array(n));
  const constant = new Float64Array(n).fill(Infinity),
    guessError = new Float64Array(n).fill(Infinity);
  for (let cell = 0; cell < n; cell++) {
    const q = NODE * (((cell - (cell % nx)) / nx) * NX + (cell % nx)),
      r = q + NODE * NX;
    // The loop guesses S alone; its step's error, in S or t, over the cube of the guess's.
    const Sg = 0.25 * (nodes[q]! + nodes[q + NODE]! + nodes[r]! + nodes[r + NODE]!);
    const e0 = Math.abs(Sg - S[cell]!),
      e1 = Math.max(Math.abs(S1[cell]! - S[cell]!), Math.abs(t1[cell]! - t[cell]!), ROUNDING * range);
    if (cells[CELL_NUMBERS * cell]! > 0 && e0 > 0 && e1 === e1) constant[cell] = e1 / (e0 * e0 * e0);
    if (e0 === e0) guessError[cell] = e0;
  }
  let vouching = 0,
    oneStep = 0;
  for (let cell = 0; cell < n; cell++) {
    const col = cell % nx,
      row = (cell - col) / nx;
    let C = 0;
    for (let j = Math.max(0, row - 1); j <= Math.min(ny - 1, row + 1); j++)
      for (let i = Math.max(0, col - 1); i <= Math.min(nx - 1, col + 1); i++) C = Math.max(C, constant[j * nx + i]!);
    const limit = Math.cbrt((FIRST_STEP_ERROR * range) / (FIRST_STEP_SAFETY * C));
    cells[CELL_NUMBERS * cell + 2] = Math.max(done, Math.min(limit, cells[CELL_NUMBERS * cell]!));
    if (cells[CELL_NUMBERS * cell]! > 0) {
      vouching++;
      if (guessError[cell]! <= cells[CELL_NUMBERS * cell + 2]!) oneStep++;
    }
  }
  return vouching > 0 ? oneStep / vouching : 1;
}
