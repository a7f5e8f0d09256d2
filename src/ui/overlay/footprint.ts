/**
 * The rectified strip's outlines, pure (no DOM): the swath's footprint (the strip's edge mapped
 * through the fit) and the parts beyond the first and last enabled controls, where the fit
 * extrapolates, as polygons in world pixels at zoom 0. S is affine in the strip's pixels, so a
 * part is the strip's rectangle cut by a straight line in pixels, then mapped. A strip without an
 * image has no rectangle: its part is the spans' box in S and t alone.
 */
import type { WorldOf } from "./mesh";

/** Each edge of an outline is mapped at this many points per strip length (the longer side). */
const POINTS_PER_LENGTH = 256;
/**
 * The strip is drawn this share of the controls' S span beyond the first and last enabled
 * controls, and of the controls' and targets' t span beyond theirs, no farther: a strip 300 times
 * the size of its controls' spread (pixels taken for strip units) would otherwise be drawn
 * along beams extrapolated far past meaning, over the whole map.
 */
export const EXTRAPOLATION_SHARE = 0.5;

type Pt = readonly [number, number];

/** A strip as its outlines need it: its image's size (none: a strip without an image), its fit, its spans. */
export interface Outlined {
  readonly pyramid?: { readonly width: number; readonly height: number };
  readonly world: WorldOf;
  readonly S: readonly [number, number, number];
  readonly t: readonly [number, number, number];
  readonly covered: readonly [number, number];
  readonly across: readonly [number, number];
}

/** A polygon of strip pixels, each edge cut into pieces of at most `step` pixels, mapped to world pixels. */
function mapped(world: WorldOf, corners: readonly Pt[], step: number): Pt[] {
  const cols: number[] = [],
    rows: number[] = [];
  corners.forEach(([c, r], i) => {
    const [c1, r1] = corners[(i + 1) % corners.length]!;
    const n = Math.max(1, Math.ceil(Math.hypot(c1 - c, r1 - r) / step));
    for (let k = 0; k < n; k++) {
      cols.push(c + ((c1 - c) * k) / n);
      rows.push(r + ((r1 - r) * k) / n);
    }
  });
  const x = new Float64Array(cols.length),
    y = new Float64Array(cols.length);
  world(Float64Array.from(cols), Float64Array.from(rows), x, y);
  const out: Pt[] = [];
  for (let i = 0; i < x.length; i++) if (Number.isFinite(x[i]) && Number.isFinite(y[i])) out.push([x[i]!, y[i]!]);
  return out;
}

/** The polygon's part where f >= 0 (f affine, so one cut: Sutherland-Hodgman against one line). */
export function cut(poly: readonly Pt[], f: (p: Pt) => number): Pt[] {
  const out: Pt[] = [];
  poly.forEach((p, i) => {
    const q = poly[(i + 1) % poly.length]!;
    const fp = f(p),
      fq = f(q);
    if (fp >= 0) out.push(p);
    if (fp >= 0 !== fq >= 0) {
      const s = fp / (fp - fq);
      out.push([p[0] + s * (q[0] - p[0]), p[1] + s * (q[1] - p[1])]);
    }
  });
  return out;
}

const rectangle = (w: number, h: number): Pt[] => [
  [0, 0],
  [w, 0],
  [w, h],
  [0, h],
];

/** The strip's rectangle, in strip pixels, where lo <= f <= hi for an affine f = a col + b row + c. */
const between = (poly: Pt[], [a, b, c]: readonly [number, number, number], lo: number, hi: number): Pt[] =>
  cut(
    cut(poly, (p) => a * p[0] + b * p[1] + c - lo),
    (p) => hi - (a * p[0] + b * p[1] + c),
  );

/** The strip pixel at (S, t), for S and t affine in the pixels (their steps along a column and a row). */
function pixelAt(o: Outlined, S: number, t: number): Pt {
  const [a, b, c] = o.S,
    [a2, b2, c2] = o.t;
  const det = a * b2 - b * a2;
  return [(b2 * (S - c) - b * (t - c2)) / det, (a * (t - c2) - a2 * (S - c)) / det];
}

/**
 * The part of the strip drawn, in strip pixels: its rectangle within EXTRAPOLATION_SHARE of the
 * spans beyond the controls (and targets); without an image, that box in S and t.
 */
export function drawnPart(o: Outlined): Pt[] {
  const [first, last] = o.covered,
    [low, high] = o.across;
  const alongReach = EXTRAPOLATION_SHARE * (last - first),
    acrossReach = EXTRAPOLATION_SHARE * (high - low);
  const [S0, S1, t0, t1] = [first - alongReach, last + alongReach, low - acrossReach, high + acrossReach];
  if (!o.pyramid) {
    if (!(S1 > S0 && t1 > t0)) return [];
    const box = [pixelAt(o, S0, t0), pixelAt(o, S1, t0), pixelAt(o, S1, t1), pixelAt(o, S0, t1)];
    return box.every(([c, r]) => Number.isFinite(c) && Number.isFinite(r)) ? box : [];
  }
  const along = between(rectangle(o.pyramid.width, o.pyramid.height), o.S, S0, S1);
  return between(along, o.t, t0, t1);
}

/** The drawn part's pixel bounds: [c0, r0, c1, r1], or undefined when nothing of the strip is drawn. */
export function drawnBounds(o: Outlined): [number, number, number, number] | undefined {
  const part = drawnPart(o);
  if (part.length < 3) return undefined;
  const cs = part.map((p) => p[0]),
    rs = part.map((p) => p[1]);
  const box: [number, number, number, number] = [Math.min(...cs), Math.min(...rs), Math.max(...cs), Math.max(...rs)];
  return box[2] > box[0] && box[3] > box[1] ? box : undefined;
}

/** Each edge's pieces, in strip pixels: the longer side of the image (or of the part, without one) over POINTS_PER_LENGTH. */
function stepOf(o: Outlined, part: readonly Pt[]): number {
  if (o.pyramid) return Math.max(o.pyramid.width, o.pyramid.height) / POINTS_PER_LENGTH;
  const cs = part.map((p) => p[0]),
    rs = part.map((p) => p[1]);
  return Math.max(Math.max(...cs) - Math.min(...cs), Math.max(...rs) - Math.min(...rs)) / POINTS_PER_LENGTH;
}

/** Each strip's footprint, kept by its input (the rectified image's clip and the footprint's line are one). */
const footprints = new WeakMap<Outlined, readonly Pt[]>();

/** The drawn part's edge through the fit, in world pixels at zoom 0. */
export function footprint(o: Outlined): readonly Pt[] {
  let out = footprints.get(o);
  if (!out) {
    const part = drawnPart(o);
    footprints.set(o, (out = part.length < 3 ? [] : mapped(o.world, part, stepOf(o, part))));
  }
  return out;
}

/** The drawn part's pieces where S is before the first enabled control's or after the last's, in world pixels at zoom 0. */
export function extrapolatedParts(o: Outlined): Pt[][] {
  const [a, b, c] = o.S,
    [first, last] = o.covered;
  const S = (p: Pt) => a * p[0] + b * p[1] + c,
    part = drawnPart(o);
  return [cut(part, (p) => first - S(p)), cut(part, (p) => S(p) - last)]
    .filter((piece) => piece.length >= 3)
    .map((piece) => mapped(o.world, piece, stepOf(o, part)));
}
