/**
 * The scene's ground along the track (scene.ts): the chord frame from take-off to landing, the
 * coastline (the track's own offset plus seeded wiggles) and the fast-ice edge as tables over it,
 * the surface before any feature, and the surface at a point with the features drawn over it
 * (classify, through a uniform grid of cells: asked per pixel, it and all it calls stay in this file).
 */
import type { Flight, Vec } from "./flight";
import { seededRng } from "./random";
import type { Outline, SceneSpec, Surface } from "./scene";

/** Spacing of the coastline table along the chord (km): its shortest wiggle (~3 km) gets 15 nodes. */
export const COAST_STEP = 0.2;
/** Samples of the flight's track for the coastline's base curve. */
const TRACK_SAMPLES = 1000;
/** Side of a cell of the feature index (km): a few features per cell. */
const CELL = 2.5;
const TAU = 2 * Math.PI;

/** The ray-crossing test: is (x, y) inside the closed polygon? */
export function inside(o: Outline, x: number, y: number): boolean {
  const { xs, ys } = o;
  let c = false;
  for (let i = 0, j = xs.length - 1; i < xs.length; j = i++) {
    const yi = ys[i]!,
      yj = ys[j]!;
    if (yi > y !== yj > y && x < xs[j]! + ((y - yj) * (xs[i]! - xs[j]!)) / (yi - yj)) c = !c;
  }
  return c;
}

/**
 * The chord frame: u along the straight line from take-off to landing (from `a`, unit (ex, ey),
 * `len` long), v to its left.
 */
export interface Chord {
  readonly a: Vec;
  readonly ex: number;
  readonly ey: number;
  readonly len: number;
}

/** The ground along the chord: coastline and fast-ice edge as v over a table in u from u0, COAST_STEP apart. */
export interface Ground extends Chord {
  readonly u0: number;
  readonly n: number;
  readonly coastTab: Float64Array;
  readonly iceTab: Float64Array;
}

/** A feature drawn over the ground, and its rank in the order features are checked (islands first). */
export interface Placed {
  readonly o: Outline;
  readonly surface: Surface;
  readonly rank: number;
}

/** A map point's u and v in the chord frame, and the map point at (u, v). */
export const toU = (c: Chord, X: number, Y: number) => (X - c.a.X) * c.ex + (Y - c.a.Y) * c.ey;
export const toV = (c: Chord, X: number, Y: number) => (Y - c.a.Y) * c.ex - (X - c.a.X) * c.ey;
export const fromUV = (c: Chord, u: number, v: number): Vec => ({
  X: c.a.X + u * c.ex - v * c.ey,
  Y: c.a.Y + u * c.ey + v * c.ex,
});

/** The chord frame of the flight: from its take-off to its landing. */
export function chordOf(flight: Flight): Chord {
  const a = flight.positionAt(0),
    b = flight.positionAt(flight.duration);
  const len = Math.hypot(b.X - a.X, b.Y - a.Y);
  return { a, ex: (b.X - a.X) / len, ey: (b.Y - a.Y) / len, len };
}

/** The track as v(u), sampled: a function while the heading stays within 90 deg of the chord. */
function trackSamples(flight: Flight, c: Chord): { tu: number[]; tv: number[] } {
  const tu: number[] = [],
    tv: number[] = [];
  for (let i = 0; i <= TRACK_SAMPLES; i++) {
    // The last sample at the landing itself: duration * n / n can round past it.
    const p = flight.positionAt(i === TRACK_SAMPLES ? flight.duration : (flight.duration * i) / TRACK_SAMPLES),
      u = toU(c, p.X, p.Y);
    if (i > 0 && !(u > tu[i - 1]!))
      throw new RangeError("the track turns back on its chord; a coastline along it needs v(u) to be a function");
    tu.push(u);
    tv.push(toV(c, p.X, p.Y));
  }
  return { tu, tv };
}

function trackV(track: { tu: number[]; tv: number[] }, u: number): number {
  const { tu, tv } = track;
  let i = 0;
  while (i < TRACK_SAMPLES - 1 && tu[i + 1]! < u) i++;
  return tv[i]! + ((u - tu[i]!) * (tv[i + 1]! - tv[i]!)) / (tu[i + 1]! - tu[i]!);
}

/** The coastline (the track's v, offset, plus three seeded wiggles) and the fast-ice edge seaward of it. */
export function groundAlong(flight: Flight, spec: SceneSpec, c: Chord): Ground {
  const track = trackSamples(flight, c);
  const rng = seededRng(spec.seed, 1);
  const wig = [27, 11, 4.3].map((period, i) => ({
    w: TAU / period,
    amp: spec.coastWiggle[i]!,
    p: rng.uniform(0, TAU),
  }));
  const ice = [31, 7.3, 1.9].map((period, i) => ({
    w: TAU / period,
    amp: [0.25, 0.12, 0.05][i]!,
    p: rng.uniform(0, TAU),
  }));
  const u0 = -spec.extent,
    n = Math.ceil((c.len + 2 * spec.extent) / COAST_STEP) + 1;
  const coastTab = new Float64Array(n),
    iceTab = new Float64Array(n);
  for (let i = 0; i < n; i++) {
    const u = u0 + i * COAST_STEP;
    coastTab[i] = trackV(track, u) + spec.coastOffset + wig.reduce((s, q) => s + q.amp * Math.sin(q.w * u + q.p), 0);
    iceTab[i] = coastTab[i]! + spec.fastIceWidth * (1 + ice.reduce((s, q) => s + q.amp * Math.sin(q.w * u + q.p), 0));
  }
  return { ...c, u0, n, coastTab, iceTab };
}

/** The table `tab` (coastTab or iceTab) at u, linear between its nodes, held at its ends. */
export function lookup(g: Ground, tab: Float64Array, u: number): number {
  const x = Math.min(Math.max((u - g.u0) / COAST_STEP, 0), g.n - 1.000001),
    i = Math.floor(x);
  return tab[i]! + (x - i) * (tab[i + 1]! - tab[i]!);
}

/** The coastline's v at u; a map point's distance seaward of it across the chord (Scene.seaward). */
export const coastV = (g: Ground, u: number) => lookup(g, g.coastTab, u);
export const seaward = (g: Ground, X: number, Y: number) => toV(g, X, Y) - coastV(g, toU(g, X, Y));

/** The surface before any feature: land, fast ice or water. */
export function base(g: Ground, X: number, Y: number): Surface {
  const u = toU(g, X, Y),
    v = toV(g, X, Y);
  return v < lookup(g, g.coastTab, u) ? "land" : v < lookup(g, g.iceTab, u) ? "fastIce" : "water";
}

/** Key of the feature index's cell (i, j). */
const cellKey = (i: number, j: number) => (i + 32768) * 65536 + (j + 32768);

/** A uniform grid of cells, each listing the features whose bounding circle meets it, in rank order. */
export function featureIndex(placed: readonly Placed[]): Map<number, Placed[]> {
  const cells = new Map<number, Placed[]>();
  for (const f of [...placed].sort((p, q) => p.rank - q.rank)) {
    const { cx, cy, radius: r } = f.o;
    for (let i = Math.floor((cx - r) / CELL); i <= Math.floor((cx + r) / CELL); i++) {
      for (let j = Math.floor((cy - r) / CELL); j <= Math.floor((cy + r) / CELL); j++) {
        const k = cellKey(i, j),
          list = cells.get(k);
        if (list) list.push(f);
        else cells.set(k, [f]);
      }
    }
  }
  return cells;
}

/** The surface at (X, Y): the first feature (by rank) that holds it, else the ground's. */
export function classify(g: Ground, cells: Map<number, Placed[]>, X: number, Y: number): Surface {
  const list = cells.get(cellKey(Math.floor(X / CELL), Math.floor(Y / CELL)));
  if (list) {
    for (const { o, surface } of list) {
      const dx = X - o.cx,
        dy = Y - o.cy;
      if (dx * dx + dy * dy <= o.radius * o.radius && inside(o, X, Y)) return surface;
    }
  }
  return base(g, X, Y);
}
