import type { Flight, Vec } from "./flight";
import { seededRng, type Rng } from "./random";

/**
 * A synthetic coastal sea-ice scene in a planar map frame (km, X east, Y north) laid along a
 * simulated flight: land on one side of a wiggling coastline, a band of fast ice along it, open
 * water with drifting floes, and small distinct landmarks (islands, lakes, a spit) to pick as
 * controls. Every landmark and floe is placed by its strip position (S, t) and drawn around the
 * flight's exact ground image of it, so its truth is exact without inverting the flight.
 */

/** What the ground is at a point. Lakes and sea are both water. */
export type Surface = "land" | "fastIce" | "floe" | "water";

/** A closed outline (km), with a bounding circle about (cx, cy). */
export interface Outline {
  readonly cx: number;
  readonly cy: number;
  readonly radius: number;
  readonly xs: Float64Array;
  readonly ys: Float64Array;
}

export type LandmarkKind = "island" | "lake" | "spit";

/** Where a landmark goes: its strip position and size (km: island or lake radius, spit length). */
export interface LandmarkSpec {
  readonly id: string;
  readonly kind: LandmarkKind;
  readonly S: number;
  readonly t: number;
  readonly size: number;
}

/** A placed landmark: its strip position and the flight's exact ground image of it (a lake's or island's centre, a spit's tip). */
export interface Landmark extends LandmarkSpec {
  readonly X: number;
  readonly Y: number;
  readonly outline: Outline;
}

/** A placed floe: strip position of its centre, the exact ground image of it, and its outline. */
export interface Floe {
  readonly id: string;
  readonly S: number;
  readonly t: number;
  readonly X: number;
  readonly Y: number;
  readonly outline: Outline;
}

export interface SceneSpec {
  readonly seed: number;
  /** Mean offset of the coastline from the track (km, + left of the flight). */
  readonly coastOffset: number;
  /** Amplitudes (km) of the coastline's three wiggles, long to short. */
  readonly coastWiggle: readonly [number, number, number];
  /** Mean width of the fast-ice band seaward of the coast (km). */
  readonly fastIceWidth: number;
  readonly landmarks: readonly LandmarkSpec[];
  /** Floes: how many, over which S and t, radius range (km). */
  readonly floes: {
    readonly count: number;
    readonly S: readonly [number, number];
    readonly t: readonly [number, number];
    readonly radius: readonly [number, number];
  };
  /** Unnamed thaw lakes scattered over the land. */
  readonly lakes: number;
  /** How far past the ends of the flight the coast and lakes go (km along the track's chord). */
  readonly extent: number;
  /** Moves a chosen strip position before it is used, e.g. onto a grid of image pixels. Default: none. */
  readonly snap?: (S: number, t: number) => readonly [number, number];
}

/**
 * The fast-ice edge as a table over the track's chord: the map point of node j is
 * `origin + u (ex, ey) + v (-ey, ex)` with u = u0 + j step, v = v[j], linear between nodes
 * (the scene's own edge: seaward of it is open water). The drift field runs along it.
 */
export interface EdgeTable {
  readonly origin: Vec;
  readonly ex: number;
  readonly ey: number;
  readonly u0: number;
  readonly step: number;
  readonly v: Float64Array;
}

/** An immutable scene: its landmarks and floes, and the surface at any map point. */
export interface Scene {
  readonly spec: SceneSpec;
  readonly landmarks: readonly Landmark[];
  /** In S order, ids F1, F2, ... */
  readonly floes: readonly Floe[];
  /** Decorative lakes (not landmarks). */
  readonly lakes: readonly Outline[];
  classify(X: number, Y: number): Surface;
  /** Seaward distance from the coastline across the track's chord (km, < 0 on land, islands and lakes aside). */
  seaward(X: number, Y: number): number;
  /** The fast-ice edge's table (a copy). */
  iceEdge(): EdgeTable;
}

/** Spacing of the coastline table along the chord (km): its shortest wiggle (~3 km) gets 15 nodes. */
const COAST_STEP = 0.2;
/** Samples of the flight's track for the coastline's base curve. */
const TRACK_SAMPLES = 1000;
/** Side of a cell of the feature index (km): a few features per cell. */
const CELL = 2.5;
/** Clear gap between any two features (km), so none touch. */
const FEATURE_GAP = 0.4;
/** Tries per floe before placement gives up (the open water is too crowded). */
const MAX_TRIES = 400;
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

function outline(cx: number, cy: number, pts: readonly Vec[]): Outline {
  const radius = Math.max(...pts.map((p) => Math.hypot(p.X - cx, p.Y - cy)));
  return { cx, cy, radius, xs: Float64Array.from(pts, (p) => p.X), ys: Float64Array.from(pts, (p) => p.Y) };
}

/** A smooth blob of mean radius r, stretched by `elong` along angle `axis` (rad), wobbling by up to `wobble` of r. */
function blob(
  cx: number,
  cy: number,
  r: number,
  elong: number,
  axis: number,
  wobble: number,
  rng: Rng,
  n = 20,
): Outline {
  const terms = [2, 3, 5].map((k) => ({ k, a: (wobble / 3) * rng.uniform(0.5, 1), p: rng.uniform(0, TAU) }));
  const ca = Math.cos(axis),
    sa = Math.sin(axis),
    sq = Math.sqrt(elong);
  const pts = Array.from({ length: n }, (_, i) => {
    const th = (TAU * i) / n,
      rr = r * (1 + terms.reduce((s, w) => s + w.a * Math.cos(w.k * th + w.p), 0));
    const u = rr * Math.cos(th) * sq,
      v = (rr * Math.sin(th)) / sq;
    return { X: cx + u * ca - v * sa, Y: cy + u * sa + v * ca };
  });
  return outline(cx, cy, pts);
}

/** An angular floe: 6-10 corners at radii 0.6-1 r about the centre. */
function floeOutline(cx: number, cy: number, r: number, rng: Rng): Outline {
  const n = 6 + Math.floor(rng.next() * 5),
    rot = rng.uniform(0, TAU);
  const pts = Array.from({ length: n }, (_, i) => {
    const th = rot + (TAU * (i + rng.uniform(-0.3, 0.3))) / n,
      rr = r * rng.uniform(0.6, 1);
    return { X: cx + rr * Math.cos(th), Y: cy + rr * Math.sin(th) };
  });
  return outline(cx, cy, pts);
}

/**
 * The chord frame: u along the straight line from take-off to landing (from `a`, unit (ex, ey),
 * `len` long), v to its left.
 */
interface Chord {
  readonly a: Vec;
  readonly ex: number;
  readonly ey: number;
  readonly len: number;
}

/** The ground along the chord: coastline and fast-ice edge as v over a table in u from u0, COAST_STEP apart. */
interface Ground extends Chord {
  readonly u0: number;
  readonly n: number;
  readonly coastTab: Float64Array;
  readonly iceTab: Float64Array;
}

/** A feature drawn over the ground, and its rank in the order features are checked (islands first). */
interface Placed {
  readonly o: Outline;
  readonly surface: Surface;
  readonly rank: number;
}

/** What placing features works on: the ground, the flight and spec they come from, and the features so far. */
interface Placing {
  readonly ground: Ground;
  readonly flight: Flight;
  readonly spec: SceneSpec;
  readonly snap: (S: number, t: number) => readonly [number, number];
  readonly placed: Placed[];
}

const toU = (c: Chord, X: number, Y: number) => (X - c.a.X) * c.ex + (Y - c.a.Y) * c.ey;
const toV = (c: Chord, X: number, Y: number) => (Y - c.a.Y) * c.ex - (X - c.a.X) * c.ey;
const fromUV = (c: Chord, u: number, v: number): Vec => ({
  X: c.a.X + u * c.ex - v * c.ey,
  Y: c.a.Y + u * c.ey + v * c.ex,
});

function chordOf(flight: Flight): Chord {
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
function groundAlong(flight: Flight, spec: SceneSpec, c: Chord): Ground {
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

function lookup(g: Ground, tab: Float64Array, u: number): number {
  const x = Math.min(Math.max((u - g.u0) / COAST_STEP, 0), g.n - 1.000001),
    i = Math.floor(x);
  return tab[i]! + (x - i) * (tab[i + 1]! - tab[i]!);
}

const coastV = (g: Ground, u: number) => lookup(g, g.coastTab, u);
const seaward = (g: Ground, X: number, Y: number) => toV(g, X, Y) - coastV(g, toU(g, X, Y));

/** The surface before any feature: land, fast ice or water. */
function base(g: Ground, X: number, Y: number): Surface {
  const u = toU(g, X, Y),
    v = toV(g, X, Y);
  return v < lookup(g, g.coastTab, u) ? "land" : v < lookup(g, g.iceTab, u) ? "fastIce" : "water";
}

/** Is o clear of every feature placed so far, by FEATURE_GAP? */
const clear = (pl: Placing, o: Outline) =>
  pl.placed.every((f) => Math.hypot(f.o.cx - o.cx, f.o.cy - o.cy) > f.o.radius + o.radius + FEATURE_GAP);

const landmarkError = (s: LandmarkSpec, what: string) =>
  new RangeError(`landmark ${s.id} (${s.kind} at S ${s.S}, t ${s.t}): ${what}`);

/** A hooked sand spit from the land out to its tip at tip, pointing the way the track runs. */
function spitOutline(g: Ground, s: LandmarkSpec, tip: Vec): Outline {
  const ut = toU(g, tip.X, tip.Y),
    vt = toV(g, tip.X, tip.Y),
    ub = ut - s.size,
    vb = coastV(g, ub) - 0.8;
  if (!(vt - coastV(g, ut) > 1)) throw landmarkError(s, "its tip is not 1 km out to sea");
  const centre = Array.from({ length: 13 }, (_, i) => {
    const q = i / 12,
      bow = 0.25 * s.size * q * (1 - q);
    return fromUV(g, ub + q * s.size, vb + q * (vt - vb) + bow);
  });
  const half = (i: number) => 0.35 - 0.15 * (i / 12);
  const side = (sign: number) =>
    centre.map((p, i) => {
      const q = centre[Math.min(i + 1, 12)]!,
        r = centre[Math.max(i - 1, 0)]!,
        dx = q.X - r.X,
        dy = q.Y - r.Y,
        d = Math.hypot(dx, dy);
      return { X: p.X - (sign * half(i) * dy) / d, Y: p.Y + (sign * half(i) * dx) / d };
    });
  // A rounded end just past the tip, so the tip itself lies inside, not on an edge.
  const end = centre[12]!,
    back = centre[11]!,
    d = Math.hypot(end.X - back.X, end.Y - back.Y),
    mid = centre[6]!;
  const cap = { X: end.X + (0.2 * (end.X - back.X)) / d, Y: end.Y + (0.2 * (end.Y - back.Y)) / d };
  return outline(mid.X, mid.Y, [...side(1), cap, ...side(-1).reverse()]);
}

/** An island (at sea or on the fast ice) or a lake (on land, clear of the coast) about its ground image. */
function blobLandmark(pl: Placing, s: LandmarkSpec, at: Vec, rng: Rng): Outline {
  const g = pl.ground;
  const sea = s.kind === "island";
  if ((base(g, at.X, at.Y) === "land") === sea)
    throw landmarkError(s, sea ? "an island must stand in the sea or fast ice" : "a lake must lie on land");
  const o = sea
    ? blob(at.X, at.Y, s.size, 1.3, rng.uniform(0, Math.PI), 0.35, rng)
    : blob(at.X, at.Y, s.size, 1.8, 100 * (Math.PI / 180), 0.2, rng);
  if (!sea && !(-seaward(g, at.X, at.Y) > s.size * 1.4 + 0.5)) throw landmarkError(s, "the lake would reach the coast");
  return o;
}

/** Place one landmark at the flight's ground image of its strip position. */
function placeLandmark(pl: Placing, s: LandmarkSpec): Landmark {
  const [S, t] = pl.snap(s.S, s.t),
    g = pl.flight.toMap(S, t),
    lr = seededRng(pl.spec.seed, 100 + pl.placed.length);
  const o = s.kind === "spit" ? spitOutline(pl.ground, s, g) : blobLandmark(pl, s, g, lr);
  if (!clear(pl, o)) throw landmarkError(s, "it overlaps another landmark");
  pl.placed.push({
    o,
    surface: s.kind === "lake" ? "water" : "land",
    rank: s.kind === "island" ? 0 : s.kind === "lake" ? 1 : 2,
  });
  return { ...s, S, t, X: g.X, Y: g.Y, outline: o };
}

/** Thaw lakes on the land, oriented as on Alaska's Arctic coastal plain. */
function placeLakes(pl: Placing): Outline[] {
  const { ground: g, spec } = pl;
  const lakeRng = seededRng(spec.seed, 2),
    lakes: Outline[] = [];
  for (let tries = 0; lakes.length < spec.lakes && tries < MAX_TRIES * spec.lakes; tries++) {
    const u = lakeRng.uniform(g.u0, g.u0 + (g.n - 1) * COAST_STEP),
      v = coastV(g, u) - lakeRng.uniform(2, 45);
    const r = Math.exp(lakeRng.uniform(Math.log(0.3), Math.log(1.6))),
      p = fromUV(g, u, v);
    const o = blob(p.X, p.Y, r, 1.8, lakeRng.uniform(90, 110) * (Math.PI / 180), 0.25, lakeRng);
    // The coast is checked at the lake's own u and 2 r either side: it wiggles.
    if (![-2, 0, 2].every((k) => coastV(g, u + k * r) - v > o.radius + 0.6) || !clear(pl, o)) continue;
    pl.placed.push({ o, surface: "water", rank: 1 });
    lakes.push(o);
  }
  return lakes;
}

/** Floes in open water, clear of the fast ice and of each other; then numbered in S order. */
function placeFloes(pl: Placing): Floe[] {
  const { ground: g, spec } = pl;
  const floeRng = seededRng(spec.seed, 3),
    raw: Omit<Floe, "id">[] = [];
  const {
    count,
    radius: [r0, r1],
  } = spec.floes;
  for (let tries = 0; raw.length < count; tries++) {
    if (tries > MAX_TRIES * count) throw new RangeError(`only ${raw.length} of ${count} floes fit in the open water`);
    const [S, t] = pl.snap(
      floeRng.uniform(spec.floes.S[0], spec.floes.S[1]),
      floeRng.uniform(spec.floes.t[0], spec.floes.t[1]),
    );
    const r = Math.exp(floeRng.uniform(Math.log(r0), Math.log(r1))),
      at = pl.flight.toMap(S, t);
    const o = floeOutline(at.X, at.Y, r, floeRng);
    const u = toU(g, at.X, at.Y),
      offIce = toV(g, at.X, at.Y) - lookup(g, g.iceTab, u);
    if (!(offIce > o.radius + FEATURE_GAP) || !clear(pl, o)) continue;
    pl.placed.push({ o, surface: "floe", rank: 3 });
    raw.push({ S, t, X: at.X, Y: at.Y, outline: o });
  }
  return raw.sort((p, q) => p.S - q.S).map((f, i) => ({ id: `F${i + 1}`, ...f }));
}

/** Key of the feature index's cell (i, j). */
const cellKey = (i: number, j: number) => (i + 32768) * 65536 + (j + 32768);

/** A uniform grid of cells, each listing the features whose bounding circle meets it, in rank order. */
function featureIndex(placed: readonly Placed[]): Map<number, Placed[]> {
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
function classify(g: Ground, cells: Map<number, Placed[]>, X: number, Y: number): Surface {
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

/**
 * Build the scene along `flight`. Deterministic in `spec.seed`. Throws when a landmark does not
 * sit where its kind needs (a lake or spit root on land, an island or spit tip at sea) or when
 * the floes do not fit in the open water.
 *
 * @example
 * const scene = buildScene(flight, spec);
 * scene.classify(scene.floes[0].X, scene.floes[0].Y); // "floe"
 */
export function buildScene(flight: Flight, spec: SceneSpec): Scene {
  const ground = groundAlong(flight, spec, chordOf(flight));
  // Features, checked in this order: islands, lakes, spits (over whatever is below), then floes.
  const pl: Placing = {
    ground,
    flight,
    spec,
    snap: spec.snap ?? ((S: number, t: number) => [S, t] as const),
    placed: [],
  };
  const landmarks = spec.landmarks.map((s) => placeLandmark(pl, s));
  const lakes = placeLakes(pl);
  const floes = placeFloes(pl);
  const cells = featureIndex(pl.placed);
  return {
    spec,
    landmarks,
    floes,
    lakes,
    classify: (X, Y) => classify(ground, cells, X, Y),
    seaward: (X, Y) => seaward(ground, X, Y),
    iceEdge: () => ({
      origin: ground.a,
      ex: ground.ex,
      ey: ground.ey,
      u0: ground.u0,
      step: COAST_STEP,
      v: ground.iceTab.slice(),
    }),
  };
}
