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
function inside(o: Outline, x: number, y: number): boolean {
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
 * Build the scene along `flight`. Deterministic in `spec.seed`. Throws when a landmark does not
 * sit where its kind needs (a lake or spit root on land, an island or spit tip at sea) or when
 * the floes do not fit in the open water.
 *
 * @example
 * const scene = buildScene(flight, spec);
 * scene.classify(scene.floes[0].X, scene.floes[0].Y); // "floe"
 */
export function buildScene(flight: Flight, spec: SceneSpec): Scene {
  const snap = spec.snap ?? ((S: number, t: number) => [S, t] as const);
  // The chord frame: u along the straight line from take-off to landing, v to its left.
  const a = flight.positionAt(0),
    b = flight.positionAt(flight.duration);
  const len = Math.hypot(b.X - a.X, b.Y - a.Y),
    ex = (b.X - a.X) / len,
    ey = (b.Y - a.Y) / len;
  const toU = (X: number, Y: number) => (X - a.X) * ex + (Y - a.Y) * ey;
  const toV = (X: number, Y: number) => (Y - a.Y) * ex - (X - a.X) * ey;
  const fromUV = (u: number, v: number): Vec => ({ X: a.X + u * ex - v * ey, Y: a.Y + u * ey + v * ex });

  // The track as v(u): a function while the heading stays within 90 deg of the chord.
  const tu: number[] = [],
    tv: number[] = [];
  for (let i = 0; i <= TRACK_SAMPLES; i++) {
    const p = flight.positionAt((flight.duration * i) / TRACK_SAMPLES),
      u = toU(p.X, p.Y);
    if (i > 0 && !(u > tu[i - 1]!))
      throw new RangeError("the track turns back on its chord; a coastline along it needs v(u) to be a function");
    tu.push(u);
    tv.push(toV(p.X, p.Y));
  }
  const trackV = (u: number) => {
    let i = 0;
    while (i < TRACK_SAMPLES - 1 && tu[i + 1]! < u) i++;
    return tv[i]! + ((u - tu[i]!) * (tv[i + 1]! - tv[i]!)) / (tu[i + 1]! - tu[i]!);
  };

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
    n = Math.ceil((len + 2 * spec.extent) / COAST_STEP) + 1;
  const coastTab = new Float64Array(n),
    iceTab = new Float64Array(n);
  for (let i = 0; i < n; i++) {
    const u = u0 + i * COAST_STEP;
    coastTab[i] = trackV(u) + spec.coastOffset + wig.reduce((s, q) => s + q.amp * Math.sin(q.w * u + q.p), 0);
    iceTab[i] = coastTab[i]! + spec.fastIceWidth * (1 + ice.reduce((s, q) => s + q.amp * Math.sin(q.w * u + q.p), 0));
  }
  const lookup = (tab: Float64Array, u: number) => {
    const x = Math.min(Math.max((u - u0) / COAST_STEP, 0), n - 1.000001),
      i = Math.floor(x);
    return tab[i]! + (x - i) * (tab[i + 1]! - tab[i]!);
  };
  const coastV = (u: number) => lookup(coastTab, u);
  const seaward = (X: number, Y: number) => toV(X, Y) - coastV(toU(X, Y));
  const base = (X: number, Y: number): Surface => {
    const u = toU(X, Y),
      v = toV(X, Y);
    return v < lookup(coastTab, u) ? "land" : v < lookup(iceTab, u) ? "fastIce" : "water";
  };

  // Features, checked in this order: islands, lakes, spits (over whatever is below), then floes.
  const placed: { o: Outline; surface: Surface; rank: number }[] = [];
  const clear = (o: Outline) =>
    placed.every((f) => Math.hypot(f.o.cx - o.cx, f.o.cy - o.cy) > f.o.radius + o.radius + FEATURE_GAP);
  const add = (o: Outline, surface: Surface, rank: number) => placed.push({ o, surface, rank });
  const bad = (s: LandmarkSpec, what: string) =>
    new RangeError(`landmark ${s.id} (${s.kind} at S ${s.S}, t ${s.t}): ${what}`);

  const landmarks = spec.landmarks.map((s): Landmark => {
    const [S, t] = snap(s.S, s.t),
      g = flight.toMap(S, t),
      lr = seededRng(spec.seed, 100 + placed.length);
    let o: Outline;
    if (s.kind === "spit") {
      // A hooked sand spit from the land out to its tip at g, pointing the way the track runs.
      const ut = toU(g.X, g.Y),
        vt = toV(g.X, g.Y),
        ub = ut - s.size,
        vb = coastV(ub) - 0.8;
      if (!(vt - coastV(ut) > 1)) throw bad(s, "its tip is not 1 km out to sea");
      const centre = Array.from({ length: 13 }, (_, i) => {
        const q = i / 12,
          bow = 0.25 * s.size * q * (1 - q);
        return fromUV(ub + q * s.size, vb + q * (vt - vb) + bow);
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
      const tip = centre[12]!,
        back = centre[11]!,
        d = Math.hypot(tip.X - back.X, tip.Y - back.Y),
        mid = centre[6]!;
      const cap = { X: tip.X + (0.2 * (tip.X - back.X)) / d, Y: tip.Y + (0.2 * (tip.Y - back.Y)) / d };
      o = outline(mid.X, mid.Y, [...side(1), cap, ...side(-1).reverse()]);
    } else {
      const sea = s.kind === "island";
      if ((base(g.X, g.Y) === "land") === sea)
        throw bad(s, sea ? "an island must stand in the sea or fast ice" : "a lake must lie on land");
      o = sea
        ? blob(g.X, g.Y, s.size, 1.3, lr.uniform(0, Math.PI), 0.35, lr)
        : blob(g.X, g.Y, s.size, 1.8, 100 * (Math.PI / 180), 0.2, lr);
      if (!sea && !(-seaward(g.X, g.Y) > s.size * 1.4 + 0.5)) throw bad(s, "the lake would reach the coast");
    }
    if (!clear(o)) throw bad(s, "it overlaps another landmark");
    add(o, s.kind === "lake" ? "water" : "land", s.kind === "island" ? 0 : s.kind === "lake" ? 1 : 2);
    return { ...s, S, t, X: g.X, Y: g.Y, outline: o };
  });

  // Thaw lakes on the land, oriented as on Alaska's Arctic coastal plain.
  const lakeRng = seededRng(spec.seed, 2),
    lakes: Outline[] = [];
  for (let tries = 0; lakes.length < spec.lakes && tries < MAX_TRIES * spec.lakes; tries++) {
    const u = lakeRng.uniform(u0, u0 + (n - 1) * COAST_STEP),
      v = coastV(u) - lakeRng.uniform(2, 45);
    const r = Math.exp(lakeRng.uniform(Math.log(0.3), Math.log(1.6))),
      p = fromUV(u, v);
    const o = blob(p.X, p.Y, r, 1.8, lakeRng.uniform(90, 110) * (Math.PI / 180), 0.25, lakeRng);
    // The coast is checked at the lake's own u and 2 r either side: it wiggles.
    if (![-2, 0, 2].every((k) => coastV(u + k * r) - v > o.radius + 0.6) || !clear(o)) continue;
    add(o, "water", 1);
    lakes.push(o);
  }

  // Floes in open water, clear of the fast ice and of each other; then numbered in S order.
  const floeRng = seededRng(spec.seed, 3),
    raw: Omit<Floe, "id">[] = [];
  const {
    count,
    radius: [r0, r1],
  } = spec.floes;
  for (let tries = 0; raw.length < count; tries++) {
    if (tries > MAX_TRIES * count) throw new RangeError(`only ${raw.length} of ${count} floes fit in the open water`);
    const [S, t] = snap(
      floeRng.uniform(spec.floes.S[0], spec.floes.S[1]),
      floeRng.uniform(spec.floes.t[0], spec.floes.t[1]),
    );
    const r = Math.exp(floeRng.uniform(Math.log(r0), Math.log(r1))),
      g = flight.toMap(S, t);
    const o = floeOutline(g.X, g.Y, r, floeRng);
    const u = toU(g.X, g.Y),
      offIce = toV(g.X, g.Y) - lookup(iceTab, u);
    if (!(offIce > o.radius + FEATURE_GAP) || !clear(o)) continue;
    add(o, "floe", 3);
    raw.push({ S, t, X: g.X, Y: g.Y, outline: o });
  }
  const floes = raw.sort((p, q) => p.S - q.S).map((f, i) => ({ id: `F${i + 1}`, ...f }));

  // A uniform grid of cells, each listing the features whose bounding circle meets it, in rank order.
  const cells = new Map<number, { o: Outline; surface: Surface }[]>();
  const key = (i: number, j: number) => (i + 32768) * 65536 + (j + 32768);
  for (const f of [...placed].sort((p, q) => p.rank - q.rank)) {
    const { cx, cy, radius: r } = f.o;
    for (let i = Math.floor((cx - r) / CELL); i <= Math.floor((cx + r) / CELL); i++) {
      for (let j = Math.floor((cy - r) / CELL); j <= Math.floor((cy + r) / CELL); j++) {
        const k = key(i, j),
          list = cells.get(k);
        if (list) list.push(f);
        else cells.set(k, [f]);
      }
    }
  }
  const classify = (X: number, Y: number): Surface => {
    const list = cells.get(key(Math.floor(X / CELL), Math.floor(Y / CELL)));
    if (list) {
      for (const { o, surface } of list) {
        const dx = X - o.cx,
          dy = Y - o.cy;
        if (dx * dx + dy * dy <= o.radius * o.radius && inside(o, X, Y)) return surface;
      }
    }
    return base(X, Y);
  };
  return { spec, landmarks, floes, lakes, classify, seaward };
}
