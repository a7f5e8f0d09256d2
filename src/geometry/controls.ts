import { COINCIDENT_REL, TINY_DISTANCE } from "./constants";
import { type Control, FitError } from "./types";

/** Enabled controls sorted by S, each remembering its index in the caller's array. */
export interface PreparedControls {
  readonly S: Float64Array;
  readonly t: Float64Array;
  readonly X: Float64Array;
  readonly Y: Float64Array;
  readonly ids: readonly string[];
  /** Index of each sorted control in the input array. */
  readonly source: readonly number[];
  readonly length: number;
}

/** Name a control in a message: its id, or its position in the caller's array. */
export const controlName = (c: Control, i: number): string => (c.id === "" ? `control #${i + 1}` : `control ${c.id}`);

/**
 * Check and sort the enabled controls. Fails, naming the control, on non-finite numbers,
 * duplicate S (unless `distinctS` is false), coincident map points, or fewer than `min` enabled
 * controls.
 */
export function prepareControls(controls: readonly Control[], min = 2, distinctS = true): PreparedControls {
  const order: number[] = [];
  controls.forEach((c, i) => {
    for (const key of ["S", "t", "X", "Y"] as const) {
      if (!Number.isFinite(c[key])) throw new FitError(`${controlName(c, i)}: ${key} is not a finite number`, i);
    }
    if (c.enabled !== false) order.push(i);
  });
  if (order.length < min) {
    throw new FitError(`need at least ${min} enabled controls, got ${order.length}`);
  }
  order.sort((a, b) => controls[a]!.S - controls[b]!.S);
  const n = order.length;
  const S = new Float64Array(n),
    t = new Float64Array(n),
    X = new Float64Array(n),
    Y = new Float64Array(n);
  order.forEach((src, j) => {
    const c = controls[src]!;
    S[j] = c.S;
    t[j] = c.t;
    X[j] = c.X;
    Y[j] = c.Y;
  });
  let extent = 0;
  for (let j = 0; j < n; j++) extent = Math.max(extent, Math.abs(X[j]! - X[0]!), Math.abs(Y[j]! - Y[0]!));
  // Distances near the subnormal range carry no digits: such points coincide whatever the extent.
  const tol = Math.max(COINCIDENT_REL * extent, TINY_DISTANCE);
  for (let j = 1; j < n; j++) {
    const a = controls[order[j - 1]!]!,
      b = controls[order[j]!]!;
    if (distinctS && S[j] === S[j - 1]) {
      throw new FitError(
        `${controlName(b, order[j]!)}: S = ${b.S} duplicates ${controlName(a, order[j - 1]!)}`,
        order[j],
      );
    }
  }
  const [j, i] = firstCoincident(X, Y, tol);
  if (j >= 0) {
    const a = controls[order[i]!]!,
      b = controls[order[j]!]!;
    throw new FitError(`${controlName(b, order[j]!)}: map point coincides with ${controlName(a, order[i]!)}`, order[j]);
  }
  return { S, t, X, Y, ids: order.map((i) => controls[i]!.id), source: order, length: n };
}

/**
 * The first point j (in order) within tol of an earlier one, and the first such earlier i; [-1, -1]
 * where none is. Points go into a grid of cells 2 tol wide (from the first point, so the cell
 * indices stay exact integers), and each is compared only with the earlier points of its own and
 * the eight neighbouring cells: O(n) for distinct points, not the O(n²) of every pair.
 */
function firstCoincident(X: Float64Array, Y: Float64Array, tol: number): [number, number] {
  const n = X.length,
    cell = 2 * tol;
  const grid = new Map<number, number[]>();
  // Distinct cells may share a key (it is rounded where the indices are large): that only adds comparisons.
  const key = (gx: number, gy: number) => gx * 94906267 + gy;
  for (let j = 0; j < n; j++) {
    const gx = Math.floor((X[j]! - X[0]!) / cell),
      gy = Math.floor((Y[j]! - Y[0]!) / cell);
    let hit = -1;
    for (let dx = -1; dx <= 1; dx++) {
      for (let dy = -1; dy <= 1; dy++) {
        for (const i of grid.get(key(gx + dx, gy + dy)) ?? []) {
          if ((hit < 0 || i < hit) && Math.hypot(X[j]! - X[i]!, Y[j]! - Y[i]!) <= tol) hit = i;
        }
      }
    }
    if (hit >= 0) return [j, hit];
    const list = grid.get(key(gx, gy));
    if (list) list.push(j);
    else grid.set(key(gx, gy), [j]);
  }
  return [-1, -1];
}

/** Mean of a Float64Array. */
export function mean(a: Float64Array): number {
  let s = 0;
  for (let i = 0; i < a.length; i++) s += a[i]!;
  return s / a.length;
}

/**
 * Index of the segment [S[i], S[i+1]] holding s: 0 below the first node, n-2 above the last.
 */
export function segmentIndex(nodes: Float64Array, s: number): number {
  let lo = 0,
    hi = nodes.length - 2;
  while (lo < hi) {
    const mid = (lo + hi + 1) >> 1;
    if (nodes[mid]! <= s) lo = mid;
    else hi = mid - 1;
  }
  return lo;
}
