/**
 * The inverse of the flight-path map, map (X, Y) -> strip (S, t): the target lies on the beam
 * through P(S) where the along-beam condition f(S) = (X - P(S)) × o(S) is zero. Its roots are
 * bracketed on fixed samples of S (the bracket test needs nothing but the samples' P and o) and
 * the root with the smallest |t| wins. The fastest way (inverse-node-run.ts) starts from the exact
 * answers at the grid's nodes where a cell vouches for that (inverse-nodes.ts); the fast way
 * (inverse-run.ts, inverse-root.ts) refines the brackets by Newton's method, over the intervals
 * the grid lists for a point (inverse-grid.ts) or over every one; the previous way, bisection over every interval (scanInvert), stays for a path
 * that stands still and as the tests' oracle. Beyond the outermost samples the path runs
 * straight and the root there is solved for directly (endRoot).
 */
import { BATCH_CHUNK } from "./map-run";
import { buildGrid, SCAN } from "./inverse-cells";
import { rootCells, type RootCells, type RootPath } from "./inverse-root";
import { nodeRun, nodeRunWind } from "./inverse-node-run";
import { buildNodes, type NodeTable } from "./inverse-nodes";
import { rootsRun, rootsRunWind } from "./inverse-run";
import { pathAt, slotOffset, type PathState } from "./path";

/** Samples per knot interval when bracketing the along-track root. */
const INVERSE_SAMPLES_PER_INTERVAL = 8;
/** Samples over each extension beyond the end knots (one S range each side; past that the path is
 * straight and the root is solved for directly). */
const INVERSE_SAMPLES_BEYOND = 32;
/** Secant steps on the root beyond the sampled extensions (a linear crab; they converge in a few). */
const END_SECANT_STEPS = 30;
/** Bisection steps where the path stands still: 2^-80 of a sample step is far below double precision of S. */
const INVERSE_BISECTIONS = 80;

/**
 * What the inverse of one path reads (RootPath: the samples and the beam, for rootsRun), and
 * what it builds as it goes: the grid, after GRID_AFTER_POINTS points. `best` is the answer of
 * one point: S, t.
 */
export interface InverseState extends RootPath {
  readonly path: PathState;
  /** Sample intervals: samples.length / 5 - 1. */
  readonly intervals: number;
  /** One cell listing every interval: rootsRun's exact scan. */
  readonly all: RootCells;
  /** Whether rootsRun may run at all: not for a wind at or above the airspeed (its crab saturates). */
  readonly fast: boolean;
  grid: RootCells | undefined;
  /** The exact answers at the grid's nodes, built with the grid. */
  nodes: NodeTable | undefined;
  /** The points of a chunk the nodes leave: indices, then X, Y, S, t (built with the nodes). */
  left: Int32Array;
  leftPoints: readonly [Float64Array, Float64Array, Float64Array, Float64Array];
  /** Points inverted so far, until the grid is built (then Infinity). */
  count: number;
  readonly best: Float64Array;
  /** toImage's point as a batch of one: X, Y, S, t. */
  readonly one: readonly [Float64Array, Float64Array, Float64Array, Float64Array];
}

/**
 * Points the inverse takes by the exact scan before it builds its grid (a few milliseconds, about
 * what the scan takes for this many points): a handful of points never pay for it.
 */
const GRID_AFTER_POINTS = 4096;

/**
 * The bracketing samples, which do not depend on the target: over one S range beyond each end
 * (the path is straight there), then INVERSE_SAMPLES_PER_INTERVAL per knot interval.
 */
export function inverseState(path: PathState): InverseState {
  const { knots, m, S0, S1, wind } = path;
  const span = S1 - S0,
    sampleS = [S0 - span];
  for (let i = 1; i <= INVERSE_SAMPLES_BEYOND; i++) sampleS.push(S0 - span + (span * i) / INVERSE_SAMPLES_BEYOND);
  for (let j = 0; j < m - 1; j++) {
    for (let i = 1; i <= INVERSE_SAMPLES_PER_INTERVAL; i++)
      sampleS.push(knots[j]! + ((knots[j + 1]! - knots[j]!) * i) / INVERSE_SAMPLES_PER_INTERVAL);
  }
  for (let i = 1; i <= INVERSE_SAMPLES_BEYOND; i++) sampleS.push(S1 + (span * i) / INVERSE_SAMPLES_BEYOND);
  const samples = new Float64Array(5 * sampleS.length);
  const slotOf = new Int32Array(sampleS.length - 1);
  sampleS.forEach((S, k) => {
    pathAt(path, S);
    samples.set([S, path.at[0]!, path.at[1]!, path.at[2]!, path.at[3]!], 5 * k);
    if (k > 0) slotOf[k - 1] = slotOffset(path, 0.5 * (sampleS[k - 1]! + S));
  });
  const intervals = sampleS.length - 1;
  return {
    path,
    samples,
    sampleList: Array.from(samples),
    slotOf,
    coList: path.coList,
    a: path.a,
    b: path.b,
    slope: path.linear?.slope ?? 0,
    ref: path.linear?.ref ?? 0,
    wx: wind ? wind.wx : NaN,
    wy: wind ? wind.wy : NaN,
    intervals,
    all: rootCells(
      { x0: 0, y0: 0, perUnit: 0, nx: 1, ny: 1 },
      Infinity,
      Int32Array.of(SCAN, 0, 0, 0, 0, 0, 0, 0),
      new Float32Array(8),
      Int32Array.of(0, 1),
      Int32Array.of(0, intervals - 1),
    ),
    fast: !wind || Math.hypot(wind.wx, wind.wy) < 1,
    grid: undefined,
    nodes: undefined,
    left: new Int32Array(0),
    leftPoints: [new Float64Array(0), new Float64Array(0), new Float64Array(0), new Float64Array(0)],
    count: 0,
    best: new Float64Array(2),
    one: [new Float64Array(1), new Float64Array(1), new Float64Array(1), new Float64Array(1)],
  };
}

/** The along-beam condition at sample k, from the samples alone. */
export function sampleCross(samples: Float64Array, k: number, X: number, Y: number): number {
  const o = 5 * k;
  return (X - samples[o + 1]!) * samples[o + 4]! - (Y - samples[o + 3]!) * samples[o + 2]!;
}

/** Along-beam condition at S through pathAt: zero where the target lies on the beam through P(S). */
function beamCross(path: PathState, X: number, Y: number, S: number): number {
  pathAt(path, S);
  const at = path.at;
  return (X - at[0]!) * at[3]! - (Y - at[2]!) * at[1]!;
}

/** The target's t on the beam through P(S), through pathAt. */
function beamT(path: PathState, X: number, Y: number, S: number): number {
  pathAt(path, S);
  const at = path.at;
  return ((X - at[0]!) * at[1]! + (Y - at[2]!) * at[3]!) / (at[1]! * at[1]! + at[3]! * at[3]!);
}

/** Keep (S, t) as the answer if it is the first root or has a smaller |t| (the first of equals stays). */
function consider(best: Float64Array, S: number, t: number): void {
  if (Number.isNaN(best[1]!) || Math.abs(t) < Math.abs(best[1]!)) {
    best[0] = S;
    best[1] = t;
  }
}

/** The bracket's root by bisection on the exact condition: where the path may stand still. */
function bisectRoot(path: PathState, X: number, Y: number, lo: number, hi: number, flo: number): number {
  for (let it = 0; it < INVERSE_BISECTIONS && flo !== 0; it++) {
    const mid = 0.5 * (lo + hi);
    if (mid === lo || mid === hi) break;
    const fm = beamCross(path, X, Y, mid);
    if (fm < 0 === flo < 0) {
      lo = mid;
      flo = fm;
    } else hi = mid;
  }
  return flo === 0 ? lo : 0.5 * (lo + hi);
}

/**
 * The root beyond the outermost samples of one side (outer, inner: their indices): the path runs
 * straight there, so the condition is linear in S but for a linear crab, which keeps turning the
 * beam (secant steps). Offered to inv.best where it lies past the outer sample.
 */
export function endRoot(inv: InverseState, X: number, Y: number, outer: number, inner: number): void {
  const s = inv.samples,
    path = inv.path;
  const Sa = s[5 * outer]!,
    Sb = s[5 * inner]!;
  const fa = sampleCross(s, outer, X, Y),
    fb = sampleCross(s, inner, X, Y);
  if (!(fa !== fb)) return;
  let root = Sa - (fa * (Sb - Sa)) / (fb - fa);
  if (!(outer === 0 ? root < Sa : root > Sa)) return;
  for (let it = 0, s1 = Sa, f1 = fa; path.linear && it < END_SECANT_STEPS; it++) {
    const f2 = beamCross(path, X, Y, root);
    if (f2 === 0 || f2 === f1) break;
    const next = root - (f2 * (root - s1)) / (f2 - f1);
    s1 = root;
    f1 = f2;
    root = next;
    if (Math.abs(root - s1) <= 1e-15 * Math.abs(root)) break;
  }
  consider(inv.best, root, beamT(path, X, Y, root));
}

/** Both ends' roots (endRoot), low end first. */
export function endRoots(inv: InverseState, X: number, Y: number): void {
  endRoot(inv, X, Y, 0, 1);
  endRoot(inv, X, Y, inv.intervals, inv.intervals - 1);
}

/**
 * The previous inverse, exact but slow: every sample interval's bracket bisected on the condition
 * through pathAt, then the ends' roots, into inv.best (NaN, NaN where none). The fallback where
 * the path may stand still (pathAt takes the chord there), and the tests' oracle.
 */
export function scanInvert(inv: InverseState, X: number, Y: number): void {
  const s = inv.samples,
    path = inv.path,
    best = inv.best;
  best[0] = NaN;
  best[1] = NaN;
  let prevF = sampleCross(s, 0, X, Y);
  for (let k = 0; k < inv.intervals; k++) {
    const f = sampleCross(s, k + 1, X, Y);
    if (prevF === 0 || prevF < 0 !== f < 0) {
      const root = bisectRoot(path, X, Y, s[5 * k]!, s[5 * k + 5]!, prevF);
      consider(best, root, beamT(path, X, Y, root));
    }
    prevF = f;
  }
  endRoots(inv, X, Y);
}

/**
 * Point i the exact way, into Sa, ta: rootsRun over every interval then the ends' roots, or the
 * previous inverse where rootsRun cannot (the path may stand still, a saturated wind).
 */
function exactPoint(
  inv: InverseState,
  Xa: Float64Array,
  Ya: Float64Array,
  Sa: Float64Array,
  ta: Float64Array,
  i: number,
) {
  const X = Xa[i]!,
    Y = Ya[i]!,
    best = inv.best;
  if (!(Number.isFinite(X) && Number.isFinite(Y))) {
    // No finite (S, t) maps to an infinite point.
    Sa[i] = NaN;
    ta[i] = NaN;
    return;
  }
  if (inv.fast && (inv.wx === inv.wx ? rootsRunWind : rootsRun)(inv.all, inv, Xa, Ya, Sa, ta, i, i + 1) === i + 1) {
    best[0] = Sa[i]!;
    best[1] = ta[i]!;
    endRoots(inv, X, Y);
  } else scanInvert(inv, X, Y);
  Sa[i] = best[0]!;
  ta[i] = best[1]!;
}

/** Points [i, end) into Sa, ta: rootsRun on the grid (if built), the exact way for each point it leaves. */
function gridInto(
  inv: InverseState,
  Xa: Float64Array,
  Ya: Float64Array,
  Sa: Float64Array,
  ta: Float64Array,
  i: number,
  end: number,
): void {
  const grid = inv.grid,
    run = inv.wx === inv.wx ? rootsRunWind : rootsRun;
  while (i < end) {
    i = grid ? run(grid, inv, Xa, Ya, Sa, ta, i, end) : i;
    if (i === end) break;
    exactPoint(inv, Xa, Ya, Sa, ta, i);
    i++;
  }
}

/**
 * The inverse of a batch into Sa, ta (and flags: 1 where S lies outside [S0, S1]): nodeRun from
 * the nodes, rootsRun on the grid for each point it leaves, the exact way for each point that
 * leaves. The grid and its nodes are built once GRID_AFTER_POINTS points have been asked for (the
 * nodes' answers the grid's way); until then every point goes the exact way.
 */
export function invertInto(
  inv: InverseState,
  Xa: Float64Array,
  Ya: Float64Array,
  Sa: Float64Array,
  ta: Float64Array,
  flags?: Uint8Array,
): void {
  const n = Xa.length;
  inv.count += n;
  if (inv.count >= GRID_AFTER_POINTS && inv.count !== Infinity) {
    inv.grid = inv.fast ? buildGrid(inv) : undefined;
    inv.count = Infinity;
    const grid = inv.grid;
    inv.nodes = grid && buildNodes(inv, grid, (X, Y, S, t) => invertInto(inv, X, Y, S, t));
    inv.left = new Int32Array(BATCH_CHUNK);
    inv.leftPoints = [
      new Float64Array(BATCH_CHUNK),
      new Float64Array(BATCH_CHUNK),
      new Float64Array(BATCH_CHUNK),
      new Float64Array(BATCH_CHUNK),
    ];
  }
  const nodes = inv.nodes,
    fromNodes = inv.wx === inv.wx ? nodeRunWind : nodeRun,
    left = inv.left,
    [Xl, Yl, Sl, tl] = inv.leftPoints;
  for (let i = 0; i < n; i += BATCH_CHUNK) {
    const end = Math.min(n, i + BATCH_CHUNK);
    if (!nodes) {
      gridInto(inv, Xa, Ya, Sa, ta, i, end);
      continue;
    }
    // The points the nodes leave, gathered, the grid's way, and put back.
    const m = fromNodes(nodes, inv, inv.path, Xa, Ya, Sa, ta, i, end, left);
    for (let j = 0; j < m; j++) {
      Xl[j] = Xa[left[j]!]!;
      Yl[j] = Ya[left[j]!]!;
    }
    gridInto(inv, Xl, Yl, Sl, tl, 0, m);
    for (let j = 0; j < m; j++) {
      Sa[left[j]!] = Sl[j]!;
      ta[left[j]!] = tl[j]!;
    }
  }
  if (flags) {
    const { lo, hi } = inv.path;
    for (let i = 0; i < n; i++) flags[i] = Sa[i]! >= lo && Sa[i]! <= hi ? 0 : 1;
  }
}

/** The inverse of one point into inv.best, as a batch of one (so it is toImageInto's answer to the bit). */
export function invertPoint(inv: InverseState, X: number, Y: number): void {
  const [Xa, Ya, Sa, ta] = inv.one;
  Xa[0] = X;
  Ya[0] = Y;
  invertInto(inv, Xa, Ya, Sa, ta);
  inv.best[0] = Sa[0]!;
  inv.best[1] = ta[0]!;
}
