/**
 * The rectified strip's mesh, pure (no DOM): strip pixels mapped forward through the fit to the
 * map pane's world pixels at zoom 0, as a quadtree of quads refined where the mapping bends, each
 * quad drawn as two triangles, each triangle by one affine map. A quad's error is the largest
 * distance, over a lattice of its points, between the mapping and its two triangles; world pixels
 * scale by 2^zoom, and so does the error, so one tree serves every zoom (docs/overlay.md).
 */

/** Strip pixels (col, row) to world pixels at zoom 0 (x right, y down), in place; NaN where there is none. */
export type WorldOf = (col: Float64Array, row: Float64Array, x: Float64Array, y: Float64Array) => void;

/** Lattice points a side on which a quad's error is measured (corners, edges and inside). */
const LATTICE = 5;
/**
 * A quad is drawn once its measured error times this is within the tolerance: the lattice can miss
 * the worst point between its points. Without it the random points of
 * tests/ui/overlay/mesh.test.ts found at most 0.99 of the tolerance (a U-turn, a 90 degree turn in
 * wind, on web Mercator too); 1.25 leaves room, for 1.3 x the triangles.
 */
const LATTICE_SAFETY = 1.25;
/** Quads are never split below this many strip pixels a side (the image's own detail). */
const MIN_SIDE_PX = 1;
/** Depth at most (a 2^20 pixel strip reaches a pixel at 20). */
const MAX_DEPTH = 24;
/** A long strip starts as this many quads at most along its length, each about square. */
const MAX_ROOTS = 64;

/** A quad of strip pixels [c0, c1] x [r0, r1] and its corners in world pixels at zoom 0. */
export interface Quad {
  readonly c0: number;
  readonly r0: number;
  readonly c1: number;
  readonly r1: number;
  /** Corners (c0, r0), (c1, r0), (c0, r1), (c1, r1): x then y. */
  readonly x: readonly [number, number, number, number];
  readonly y: readonly [number, number, number, number];
  /** Largest lattice distance from the two triangles, world pixels at zoom 0 (Infinity: some points have no image; NaN: none has). */
  readonly error: number;
  /** The corners' and lattice's bounds in world pixels at zoom 0. */
  readonly box: readonly [x0: number, y0: number, x1: number, y1: number];
  readonly depth: number;
  children?: Quad[];
}

/** One triangle to draw: strip pixels (u, v) and world pixels at zoom 0 (x, y) of its three vertices. */
export interface Triangle {
  readonly u: readonly [number, number, number];
  readonly v: readonly [number, number, number];
  readonly x: readonly [number, number, number];
  readonly y: readonly [number, number, number];
}

/** A view: world pixels at `scale` (2^zoom) over [x0, x1] x [y0, y1]. */
export interface MeshView {
  readonly scale: number;
  readonly x0: number;
  readonly y0: number;
  readonly x1: number;
  readonly y1: number;
}

/**
 * Where the quad's two triangles put lattice point (fu, fv) of [0, 1]², given its corners:
 * the diagonal runs (0, 0) to (1, 1); above it the triangle 00, 10, 11, below it 00, 11, 01.
 */
export function onTriangles(p: readonly [number, number, number, number], fu: number, fv: number): number {
  return fu >= fv ? p[0] + fu * (p[1] - p[0]) + fv * (p[3] - p[1]) : p[0] + fv * (p[2] - p[0]) + fu * (p[3] - p[2]);
}

/** The quads over [c0, c1] x [r0, r1], each measured: the mapping asked once for all their lattices. */
function measure(world: WorldOf, rects: readonly (readonly [number, number, number, number])[], depth: number): Quad[] {
  const per = LATTICE * LATTICE,
    n = rects.length * per;
  const col = new Float64Array(n),
    row = new Float64Array(n),
    x = new Float64Array(n),
    y = new Float64Array(n);
  rects.forEach(([c0, r0, c1, r1], q) => {
    for (let j = 0; j < LATTICE; j++)
      for (let i = 0; i < LATTICE; i++) {
        col[q * per + j * LATTICE + i] = c0 + ((c1 - c0) * i) / (LATTICE - 1);
        row[q * per + j * LATTICE + i] = r0 + ((r1 - r0) * j) / (LATTICE - 1);
      }
  });
  world(col, row, x, y);
  const last = LATTICE - 1;
  return rects.map(([c0, r0, c1, r1], q) => {
    const at = (i: number, j: number) => q * per + j * LATTICE + i;
    const cx = [x[at(0, 0)]!, x[at(last, 0)]!, x[at(0, last)]!, x[at(last, last)]!] as const,
      cy = [y[at(0, 0)]!, y[at(last, 0)]!, y[at(0, last)]!, y[at(last, last)]!] as const;
    let error = 0,
      missing = 0,
      bx0 = Infinity,
      by0 = Infinity,
      bx1 = -Infinity,
      by1 = -Infinity;
    for (let j = 0; j < LATTICE; j++)
      for (let i = 0; i < LATTICE; i++) {
        const k = at(i, j),
          px = x[k]!,
          py = y[k]!;
        const dx = px - onTriangles(cx, i / last, j / last),
          dy = py - onTriangles(cy, i / last, j / last);
        // Squared, the root taken once a quad: Math.hypot at each point was the slower (docs/overlay.md).
        const d = dx * dx + dy * dy;
        // No image at a point: the quad is split (Infinity); at none of them, it is left out (NaN).
        if (d === d) {
          if (d > error) error = d;
        } else missing++;
        if (px < bx0) bx0 = px;
        if (px > bx1) bx1 = px;
        if (py < by0) by0 = py;
        if (py > by1) by1 = py;
      }
    error = Math.sqrt(error);
    if (missing) error = missing === per ? NaN : Infinity;
    return { c0, r0, c1, r1, x: cx, y: cy, error, box: [bx0, by0, bx1, by1] as const, depth };
  });
}

/** The roots over strip pixels [c0, c1] x [r0, r1]: about square quads along the longer side. */
export function meshRoots(world: WorldOf, c0: number, r0: number, c1: number, r1: number): Quad[] {
  const width = c1 - c0,
    height = r1 - r0;
  const long = Math.max(width, height),
    short = Math.min(width, height);
  const n = Math.max(1, Math.min(MAX_ROOTS, Math.round(long / Math.max(short, 1e-9))));
  const rects: [number, number, number, number][] = [];
  for (let k = 0; k < n; k++) {
    const a = (long * k) / n,
      b = (long * (k + 1)) / n;
    rects.push(width >= height ? [c0 + a, r0, c0 + b, r1] : [c0, r0 + a, c1, r0 + b]);
  }
  return measure(world, rects, 0);
}

/** The quad's four children, measured once and kept. */
function childrenOf(world: WorldOf, q: Quad): Quad[] {
  if (!q.children) {
    const cm = 0.5 * (q.c0 + q.c1),
      rm = 0.5 * (q.r0 + q.r1);
    q.children = measure(
      world,
      [
        [q.c0, q.r0, cm, rm],
        [cm, q.r0, q.c1, rm],
        [q.c0, rm, cm, q.r1],
        [cm, rm, q.c1, q.r1],
      ],
      q.depth + 1,
    );
  }
  return q.children;
}

/** Does the quad's box, at the view's scale and grown by its error there, meet the view? */
function meets(q: Quad, view: MeshView): boolean {
  const s = view.scale,
    grow = Number.isFinite(q.error) ? q.error * s : 0;
  return !(
    q.box[0] * s - grow > view.x1 ||
    q.box[2] * s + grow < view.x0 ||
    q.box[1] * s - grow > view.y1 ||
    q.box[3] * s + grow < view.y0
  );
}

/**
 * The triangles that draw the quads' part of the view with an error under `tolerance` screen
 * pixels (world pixels at the view's scale), splitting quads (once, kept in the tree) where it is
 * larger, down to a pixel; at most `most` triangles (then the coarser quads stand). Quads with no
 * image anywhere at a pixel are left out.
 */
export function meshTriangles(
  world: WorldOf,
  roots: readonly Quad[],
  view: MeshView,
  tolerance: number,
  most = 20_000,
): Triangle[] {
  const out: Triangle[] = [];
  const emit = (q: Quad) => {
    if (!Number.isFinite(q.error)) return;
    const { c0, r0, c1, r1, x, y } = q;
    out.push({ u: [c0, c1, c1], v: [r0, r0, r1], x: [x[0], x[1], x[3]], y: [y[0], y[1], y[3]] });
    out.push({ u: [c0, c1, c0], v: [r0, r1, r1], x: [x[0], x[3], x[2]], y: [y[0], y[3], y[2]] });
  };
  // Breadth first, so that a cap on the count leaves the whole view drawn coarser rather than part of it missing.
  let level = roots.filter((q) => q.error === q.error && meets(q, view));
  while (level.length) {
    const next: Quad[] = [];
    for (const q of level) {
      const fine = q.error * view.scale * LATTICE_SAFETY <= tolerance;
      const small = q.c1 - q.c0 <= MIN_SIDE_PX || q.r1 - q.r0 <= MIN_SIDE_PX || q.depth >= MAX_DEPTH;
      if (fine || small || out.length + 2 * (next.length + level.length) > most) emit(q);
      else for (const c of childrenOf(world, q)) if (c.error === c.error && meets(c, view)) next.push(c);
    }
    level = next;
  }
  return out;
}
