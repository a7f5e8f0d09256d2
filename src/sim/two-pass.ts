import type { Control } from "../geometry";
import { driftField, type Drift, type DriftSpec, type Pose } from "./drift";
import { simulateFlight, type Flight, type FlightSpec } from "./flight";
import { seededRng, type Rng } from "./random";
import { buildScene, inside, type Floe, type Scene, type SceneSpec, type Surface } from "./scene";

/**
 * One coast flown twice: the scene is laid along the first pass's track, and its pack ice
 * drifts (drift.ts) while the coast, the fast ice and the landmarks stay. Each floe sits where
 * the scene put it at the instant the first pass's beam crossed it, and moves from there; its
 * sighting on a pass is where the beam crossed its centre, at that instant (found by iterating
 * T -> the abeam time of the floe's position at T, which contracts by the floe's speed over the
 * aircraft's, ~1e-3). So the truth of every sighting, and of every leg, is exact.
 */

/** One pass: its id, its flight and when it flew. */
export interface PassSpec {
  readonly id: string;
  readonly flight: FlightSpec;
  /** Take-off (film S = 0 and the strip's start): whole ms since 1970-01-01T00:00Z. */
  readonly takeoffMs: number;
  /** The zone its times are written in (minutes east of UTC). */
  readonly zoneMinutes: number;
}

export interface TwoPassSpec {
  readonly seed: number;
  /** The first pass lays the scene out (the coast runs along its track); the second flies later. */
  readonly passes: readonly [PassSpec, PassSpec];
  readonly scene: SceneSpec;
  readonly drift: DriftSpec;
  /** Half the swath (km). */
  readonly swathKm: number;
  /** The film S each strip image shows: what lies outside is on neither strip. */
  readonly imageS: readonly [number, number];
  /** Picking noise on the controls' map positions (km, sigma per coordinate); strip picks are exact. */
  readonly mapNoiseKm: number;
  /** One map pick per landmark serves both strips (a coast point typed once), or each strip has its own. */
  readonly sharedMapPicks: boolean;
}

/** A control as picked (its map position with the picking noise) and the landmark's true map position. */
export interface PassControl extends Control {
  readonly trueX: number;
  readonly trueY: number;
}

/** A floe seen on a pass: where on the strip, when, and where it truly was then. */
export interface Sighting {
  readonly floe: string;
  /** The exact strip position of the floe's centre. */
  readonly S: number;
  readonly t: number;
  /** Seconds after the pass's take-off at which the beam crossed it. */
  readonly T: number;
  /** The floe's true position at T (km), and how far it has turned since its first pass (rad, + counterclockwise). */
  readonly X: number;
  readonly Y: number;
  readonly angle: number;
}

export interface Pass {
  readonly spec: PassSpec;
  readonly flight: Flight;
  /** The landmarks the strip shows, as controls. */
  readonly controls: readonly PassControl[];
  /** The floes seen inside the controls' S span, in floe order. */
  readonly sightings: readonly Sighting[];
  /** The film S span of the controls. */
  readonly controlSpan: readonly [number, number];
  /** Time marks along the film: T (s after take-off) at S, every TIME_MARK_KM over the image, both ends included. */
  readonly marks: readonly { readonly S: number; readonly T: number }[];
}

/** The true drift of a floe from its first sighting to its second. */
export interface LegTruth {
  readonly floe: string;
  readonly from: string;
  readonly to: string;
  readonly dtSeconds: number;
  /** km, map X and Y. */
  readonly dX: number;
  readonly dY: number;
}

/** A floe at an instant: the floe, its centre and the cosine and sine of its turn. */
export interface FloeAt {
  readonly floe: Floe;
  readonly X: number;
  readonly Y: number;
  readonly cos: number;
  readonly sin: number;
}

export interface TwoPass {
  readonly spec: TwoPassSpec;
  readonly passes: readonly [Pass, Pass];
  /** The scene without its floes: the ground, which does not move. */
  readonly ground: Scene;
  /** The floes kept, at their reference positions (the first pass's sightings). */
  readonly floes: readonly Floe[];
  /** Floes left out: on some pass their drift would put them on the fast ice, a landmark or another floe. */
  readonly dropped: readonly { readonly id: string; readonly why: string }[];
  readonly drift: Drift;
  /** The true legs, for each floe seen on both passes. */
  readonly legs: readonly LegTruth[];
  /** Every kept floe at time T (s) of pass p. */
  posesAt(p: 0 | 1, T: number): FloeAt[];
  /** What is at (X, Y) among `poses`: a floe (with the point in the floe's own frame, where its texture lives) or the ground's surface. */
  surfaceAt(poses: readonly FloeAt[], X: number, Y: number): { surface: Surface; X: number; Y: number };
}

/** The abeam iteration stops when T moves less than this (s): the floe moves ~1e-13 km in it. */
const TIME_TOL = 1e-9;
/** Iterations of it: each gains ~3 digits, so 20 is far more than needed. */
const MAX_ITER = 20;
/** A floe or landmark is picked only this far from the nadir line (km): the dark band is 0.35 km. */
const NADIR_CLEAR_KM = 0.5;
/** A landmark is a control only this far inside the swath's edge (km). */
const EDGE_MARGIN_KM = 1;
/**
 * Clear gap (km) kept between a drifted floe and the ground's features, as the scene's placement
 * keeps; half of it between floes (placed that far apart, they close by seconds of drift).
 */
const FLOE_GAP = 0.4;
/** Points on the ring round a drifted floe checked against the ground. */
const RING_POINTS = 24;
/** A time mark every this many km of film (100 s of flight), as SLAR films carry them. */
export const TIME_MARK_KM = 10;

/** What the passes share while they are built. */
interface Build {
  readonly spec: TwoPassSpec;
  readonly flights: readonly [Flight, Flight];
  readonly drift: Drift;
  /** Each floe's reference time: the first pass's T at its S. */
  readonly refT: Map<string, number>;
}

/** Seconds from floe f's reference time to time T of pass p. */
function since(b: Build, f: Floe, p: 0 | 1, T: number): number {
  const [a, q] = [b.spec.passes[0], b.spec.passes[p]];
  return (q.takeoffMs - a.takeoffMs) / 1000 + (T - b.refT.get(f.id)!);
}

const poseOf = (b: Build, f: Floe, p: 0 | 1, T: number): Pose => b.drift.move(f.X, f.Y, since(b, f, p, T));

/** Where pass p's beam crosses floe f's centre: the fixed point of T -> abeam time of the floe at T. */
function crossing(b: Build, f: Floe, p: 0 | 1): Sighting | undefined {
  const flight = b.flights[p];
  if (p === 0) return { floe: f.id, S: f.S, t: f.t, T: b.refT.get(f.id)!, X: f.X, Y: f.Y, angle: 0 };
  let T = flight.toImage(f.X, f.Y)?.T;
  for (let it = 0; T !== undefined && it < MAX_ITER; it++) {
    const pose = poseOf(b, f, p, T),
      img = flight.toImage(pose.X, pose.Y);
    if (!img) return undefined;
    if (Math.abs(img.T - T) <= TIME_TOL) return { floe: f.id, S: img.S, t: img.t, T: img.T, ...pose };
    T = img.T;
  }
  if (T === undefined) return undefined;
  throw new RangeError(`floe ${f.id}: its abeam time on pass ${p} did not settle in ${MAX_ITER} steps`);
}

/** Why floe f, drifted to pass p's crossing, touches the ground or a kept floe; undefined when clear. */
function conflict(b: Build, ground: Scene, kept: readonly Floe[], f: Floe, p: 0 | 1): string | undefined {
  const at = crossing(b, f, p);
  if (!at) return undefined;
  const r = f.outline.radius;
  for (const l of ground.landmarks) {
    if (Math.hypot(l.outline.cx - at.X, l.outline.cy - at.Y) <= r + l.outline.radius + FLOE_GAP)
      return `on pass ${p + 1} it would touch landmark ${l.id}`;
  }
  for (let i = 0; i < RING_POINTS; i++) {
    const a = (2 * Math.PI * i) / RING_POINTS,
      X = at.X + (r + FLOE_GAP / 2) * Math.cos(a),
      Y = at.Y + (r + FLOE_GAP / 2) * Math.sin(a);
    const s = ground.classify(X, Y);
    if (s !== "water")
      return `on pass ${p + 1} it would touch ${s === "fastIce" ? "the fast ice" : s === "land" ? "land (the coast or an island)" : s}`;
  }
  for (const g of kept) {
    const q = poseOf(b, g, p, at.T);
    if (Math.hypot(q.X - at.X, q.Y - at.Y) <= r + g.outline.radius + FLOE_GAP / 2)
      return `on pass ${p + 1} it would touch floe ${g.id}`;
  }
  return undefined;
}

/** The landmarks a pass shows, as controls: exact strip positions, map positions with picking noise. */
function controlsOf(b: Build, ground: Scene, p: 0 | 1, noise: Rng): PassControl[] {
  const { swathKm, imageS, mapNoiseKm } = b.spec,
    flight = b.flights[p];
  const out: PassControl[] = [];
  for (const l of ground.landmarks) {
    // Drawn for every landmark, seen or not, so that what one strip shows does not shift the other's noise.
    const X = l.X + noise.gaussian(mapNoiseKm),
      Y = l.Y + noise.gaussian(mapNoiseKm);
    const img = p === 0 ? { S: l.S, t: l.t } : flight.toImage(l.X, l.Y);
    if (!img || !(img.S >= imageS[0] && img.S <= imageS[1])) continue;
    if (!(Math.abs(img.t) >= NADIR_CLEAR_KM && Math.abs(img.t) <= swathKm - EDGE_MARGIN_KM)) continue;
    out.push({ id: l.id, S: img.S, t: img.t, X, Y, trueX: l.X, trueY: l.Y });
  }
  return out;
}

/** A pass: its controls, and the floes it sees within their span. */
function passOf(b: Build, ground: Scene, floes: readonly Floe[], p: 0 | 1, noise: Rng): Pass {
  const controls = controlsOf(b, ground, p, noise);
  if (controls.length < 2) throw new RangeError(`pass ${b.spec.passes[p].id} shows ${controls.length} landmarks`);
  const S = controls.map((c) => c.S);
  const span = [Math.min(...S), Math.max(...S)] as const;
  const sightings = floes
    .map((f) => crossing(b, f, p))
    .filter(
      (s): s is Sighting =>
        s !== undefined &&
        s.S > span[0] &&
        s.S < span[1] &&
        Math.abs(s.t) >= NADIR_CLEAR_KM &&
        Math.abs(s.t) <= b.spec.swathKm,
    );
  const [s0, s1] = b.spec.imageS,
    n = Math.ceil((s1 - s0) / TIME_MARK_KM);
  const marks = Array.from({ length: n + 1 }, (_, i) => {
    const S = i === n ? s1 : s0 + i * TIME_MARK_KM;
    return { S, T: b.flights[p].timeAt(S) };
  });
  return { spec: b.spec.passes[p], flight: b.flights[p], controls, sightings, controlSpan: span, marks };
}

function legsOf(b: Build, floes: readonly Floe[], passes: readonly [Pass, Pass]): LegTruth[] {
  const second = new Map(passes[1].sightings.map((s) => [s.floe, s]));
  return passes[0].sightings.flatMap((a) => {
    const z = second.get(a.floe);
    if (!z) return [];
    const f = floes.find((g) => g.id === a.floe)!;
    return [
      {
        floe: a.floe,
        from: passes[0].spec.id,
        to: passes[1].spec.id,
        dtSeconds: since(b, f, 1, z.T) - since(b, f, 0, a.T),
        dX: z.X - a.X,
        dY: z.Y - a.Y,
      },
    ];
  });
}

function surfaceAt(ground: Scene, poses: readonly FloeAt[], X: number, Y: number) {
  for (const q of poses) {
    const dx = X - q.X,
      dy = Y - q.Y,
      o = q.floe.outline;
    if (dx * dx + dy * dy > o.radius * o.radius) continue;
    // Back to the floe's own frame: turned by -angle about its centre, at its reference place.
    const x = q.floe.X + dx * q.cos + dy * q.sin,
      y = q.floe.Y - dx * q.sin + dy * q.cos;
    if (inside(o, x, y)) return { surface: "floe" as const, X: x, Y: y };
  }
  return { surface: ground.classify(X, Y), X, Y };
}

/**
 * Fly the scene twice. Deterministic in the spec. Throws where the scene cannot be laid out
 * (scene.ts), or a pass shows fewer than two landmarks.
 *
 * @example
 * const tp = twoPass(chukchiTwoPassSpec());
 * tp.legs[0]; // { floe: "F1", from: "A", to: "B", dtSeconds: 89_000.2, dX: ..., dY: ... }
 */
export function twoPass(spec: TwoPassSpec): TwoPass {
  const flights = [simulateFlight(spec.passes[0].flight), simulateFlight(spec.passes[1].flight)] as const;
  const scene = buildScene(flights[0], spec.scene);
  // The same layout without floes: lakes and landmarks are placed before them, so nothing else moves.
  const ground = buildScene(flights[0], { ...spec.scene, floes: { ...spec.scene.floes, count: 0 } });
  const drift = driftField(ground.iceEdge(), spec.drift);
  const b: Build = { spec, flights, drift, refT: new Map(scene.floes.map((f) => [f.id, flights[0].timeAt(f.S)])) };
  const floes: Floe[] = [],
    dropped: { id: string; why: string }[] = [];
  for (const f of scene.floes) {
    const why = conflict(b, ground, floes, f, 0) ?? conflict(b, ground, floes, f, 1);
    if (why) dropped.push({ id: f.id, why });
    else floes.push(f);
  }
  const first = seededRng(spec.seed, 7);
  const second = spec.sharedMapPicks ? seededRng(spec.seed, 7) : seededRng(spec.seed, 8);
  const passes = [passOf(b, ground, floes, 0, first), passOf(b, ground, floes, 1, second)] as const;
  return {
    spec,
    passes,
    ground,
    floes,
    dropped,
    drift,
    legs: legsOf(b, floes, passes),
    posesAt: (p, T) =>
      floes.map((f) => {
        const q = poseOf(b, f, p, T);
        return { floe: f, X: q.X, Y: q.Y, cos: Math.cos(q.angle), sin: Math.sin(q.angle) };
      }),
    surfaceAt: (poses, X, Y) => surfaceAt(ground, poses, X, Y),
  };
}
