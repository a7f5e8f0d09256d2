/**
 * The scene's features (scene.ts) and their placing over the ground (scene-ground.ts): outlines
 * (a smooth blob for an island or lake, an angular floe, a hooked spit from the coast), each
 * landmark at the flight's ground image of its strip position, the thaw lakes on the land, and
 * the floes in open water, each clear of all placed before it.
 */
import type { Flight, Vec } from "./flight";
import { seededRng, type Rng } from "./random";
import type { Floe, Landmark, LandmarkSpec, Outline, SceneSpec } from "./scene";
import { COAST_STEP, base, coastV, fromUV, lookup, seaward, toU, toV, type Ground, type Placed } from "./scene-ground";

/** Clear gap between any two features (km), so none touch. */
const FEATURE_GAP = 0.4;
/** Tries per floe before placement gives up (the open water is too crowded). */
const MAX_TRIES = 400;
const TAU = 2 * Math.PI;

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

/** What placing features works on: the ground, the flight and spec they come from, and the features so far. */
export interface Placing {
  readonly ground: Ground;
  readonly flight: Flight;
  readonly spec: SceneSpec;
  readonly snap: (S: number, t: number) => readonly [number, number];
  readonly placed: Placed[];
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
export function placeLandmark(pl: Placing, s: LandmarkSpec): Landmark {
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
export function placeLakes(pl: Placing): Outline[] {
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
export function placeFloes(pl: Placing): Floe[] {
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
