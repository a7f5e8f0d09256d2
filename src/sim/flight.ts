/**
 * A SLAR flight integrated from its manoeuvres (what moves it: motion.ts). Units: km on the map,
 * seconds of time, so airspeed and wind are in km/s (0.1 km/s = 360 km/h) and turn rates in rad/s.
 * Angles are map angles from +X counterclockwise (positive turns are to the left).
 */
import {
  buildPhases,
  crabAt,
  groundVelocityAt,
  headingAt,
  turnRateAt,
  wanderTerms,
  windAt,
  type Motion,
} from "./motion";
import { floorIndex, solve } from "./roots";

/** A map vector or point, km (or km/s for a velocity). */
export interface Vec {
  readonly X: number;
  readonly Y: number;
}

/**
 * One leg of the flight. A turn changes the heading by `angle` (rad, + left) at `rate` (rad/s,
 * > 0); with `rollTime` (s) the turn rate ramps linearly from 0 to `rate` and back at its ends.
 */
export type Manoeuvre =
  | { readonly kind: "straight"; readonly duration: number }
  | { readonly kind: "turn"; readonly angle: number; readonly rate: number; readonly rollTime?: number };

/**
 * A smooth random wander added to the heading: `terms` (default 3) seeded sinusoids with periods
 * (s) in `periods` and amplitudes summing to `amplitude` (rad), shifted to be 0 at take-off. The
 * heading swings by at most +-amplitude about its mean, so by at most 2 amplitude in all.
 */
export interface Wander {
  readonly amplitude: number;
  readonly periods: readonly [number, number];
  readonly terms?: number;
  readonly seed: number;
}

/** Everything that defines a flight. Optional fields say their default. */
export interface FlightSpec {
  /** Heading at take-off (rad). */
  readonly heading: number;
  /** True airspeed (km/s), > |wind|. */
  readonly airspeed: number;
  readonly manoeuvres: readonly Manoeuvre[];
  /** Map position at take-off (km), default (0, 0). */
  readonly start?: Vec;
  /** Steady wind: the air's velocity over the ground (km/s, the way it blows to), default 0. */
  readonly wind?: Vec;
  /** The wind at landing, where it changes: linear in time from `wind` at take-off. Default `wind`. */
  readonly windEnd?: Vec;
  readonly wander?: Wander;
  /** Film S units per km over the ground, default 1. */
  readonly filmScale?: number;
  /** Fractional change of the film scale from take-off to landing, linear in time, default 0. */
  readonly filmDrift?: number;
  /** k: map km per image t unit, default 1. */
  readonly crossScale?: number;
  /** Largest integration step (s), default DEFAULT_STEP. */
  readonly maxStep?: number;
}

/** An image point with the time `T` (s) at which it was imaged. */
export interface ImagePoint {
  readonly S: number;
  readonly t: number;
  readonly T: number;
}

/** An integrated flight: immutable, with exact forward (image -> map) and inverse truth. */
export interface Flight {
  readonly spec: FlightSpec;
  /** Flight time (s), film S at take-off and landing, and the number of integration steps. */
  readonly duration: number;
  readonly sRange: readonly [number, number];
  readonly steps: number;
  headingAt(T: number): number;
  /** d heading / dT (rad/s): manoeuvres plus wander. */
  turnRateAt(T: number): number;
  positionAt(T: number): Vec;
  groundVelocityAt(T: number): Vec;
  /** Track angle minus heading (rad): atan2(W . n, V + W . h) for heading h, left normal n. */
  crabAt(T: number): number;
  /** Distance flown over the ground since take-off (km), and the film S then. */
  distanceAt(T: number): number;
  sAt(T: number): number;
  /** The time at which the film reads S; RangeError outside sRange. */
  timeAt(S: number): number;
  /** Image (S, t) -> map: position(T) + k t (-sin psi, cos psi), T the time at which the film reads S. */
  toMap(S: number, t: number): Vec;
  /** Map -> image: the abeam time (P - position) . heading = 0 with the shortest range; undefined if never abeam. */
  toImage(X: number, Y: number): ImagePoint | undefined;
}

/** Default step (s). Gauss-Legendre panels of 1 s err ~h^7 psi'^6 V / 2e6: ~1e-15 km at 3 deg/s. */
export const DEFAULT_STEP = 1;
/** Newton stops on a step below this times the flight time (s): 1.5e-12 km at 0.1 km/s over 1500 s, above round-off in T. */
const ROOT_TOL = 1e-14;
/** g = (P - position) . heading at a node counts as 0 within this many ulps of |P| + |position|: its rounding. */
const ABEAM_ULPS = 8;
// Three-point Gauss-Legendre on [0, 1]: exact for polynomials of degree 5. The velocity depends on
// time only, so integrating the flight is a quadrature (RK4 would reduce to Simpson's rule).
const GL_X = [0.5 - Math.sqrt(0.15), 0.5, 0.5 + Math.sqrt(0.15)] as const;
const GL_W = [5 / 18, 8 / 18, 5 / 18] as const;

/**
 * An integrated flight: its motion and the node table the integration wrote. `acc` is scratch
 * (the state at the time stateAt was last asked for), so every reader of it reads it at once.
 */
interface FlightState extends Motion {
  /** Node times (s), N of them, aligned with every phase boundary. */
  readonly tT: Float64Array;
  /** Node states, 4 per node: X, Y, ground distance, S. */
  readonly tab: Float64Array;
  /** cos and sin of the node headings, for the abeam scan; |position| at each node, for its rounding. */
  readonly tCos: Float64Array;
  readonly tSin: Float64Array;
  readonly tNorm: Float64Array;
  readonly N: number;
  /** Film S at take-off and landing. */
  readonly s0: number;
  readonly s1: number;
  /** Root tolerance (s). */
  readonly tol: number;
  readonly acc: Float64Array;
}

/** The spec's numbers with their defaults, checked. */
function resolveSpec(spec: FlightSpec) {
  const { heading, airspeed: V } = spec;
  const start = spec.start ?? { X: 0, Y: 0 },
    W0 = spec.wind ?? { X: 0, Y: 0 },
    W1 = spec.windEnd ?? W0;
  const filmScale = spec.filmScale ?? 1,
    drift = spec.filmDrift ?? 0,
    k = spec.crossScale ?? 1,
    maxStep = spec.maxStep ?? DEFAULT_STEP;
  for (const W of [W0, W1]) {
    // Linear in time, so |wind| < V at both ends keeps it below V throughout.
    if (!(V > 0) || !(Math.hypot(W.X, W.Y) < V))
      throw new RangeError(`need airspeed > |wind|, got ${V} and (${W.X}, ${W.Y})`);
  }
  if (!(filmScale > 0) || !(drift > -1) || !(k > 0) || !(maxStep > 0)) {
    throw new RangeError(
      `need filmScale > 0, filmDrift > -1, crossScale > 0, maxStep > 0; got ${filmScale}, ${drift}, ${k}, ${maxStep}`,
    );
  }
  return { heading, V, start, W0, W1, filmScale, drift, k, maxStep };
}

const filmRate = (m: Motion, T: number, speed: number) => m.filmScale * (1 + (m.drift * T) / m.duration) * speed;

/** Integrate X, Y, distance and S over [a, b] (inside one step) and add them into acc. */
function panel(m: Motion, a: number, b: number, acc: Float64Array): void {
  const h = b - a,
    V = m.V;
  for (let j = 0; j < 3; j++) {
    const T = a + GL_X[j]! * h,
      psi = headingAt(m, T),
      w = GL_W[j]! * h,
      W = windAt(m, T);
    const vx = V * Math.cos(psi) + W.X,
      vy = V * Math.sin(psi) + W.Y,
      speed = Math.hypot(vx, vy);
    acc[0]! += w * vx;
    acc[1]! += w * vy;
    acc[2]! += w * speed;
    acc[3]! += w * filmRate(m, T, speed);
  }
}

/** Node times: each phase cut into equal steps of at most maxStep, so no panel spans a kink. */
function stepTimes(m: Motion, maxStep: number): Float64Array {
  const { phases, duration } = m;
  const times: number[] = [0];
  phases.forEach((p, i) => {
    const t1 = i + 1 < phases.length ? phases[i + 1]!.t0 : duration;
    const n = Math.max(1, Math.ceil((t1 - p.t0) / maxStep));
    for (let j = 1; j <= n; j++) times.push(j === n ? t1 : p.t0 + (j * (t1 - p.t0)) / n);
  });
  return Float64Array.from(times);
}

/** Integrate the motion from `start` over the node times: the flight's state and node table. */
function integrate(m: Motion, start: Vec, tT: Float64Array): FlightState {
  const N = tT.length;
  const tab = new Float64Array(4 * N),
    acc = new Float64Array(4);
  const tPsi = tT.map((T) => headingAt(m, T)),
    tCos = tPsi.map(Math.cos),
    tSin = tPsi.map(Math.sin);
  tab.set([start.X, start.Y]);
  for (let i = 0; i + 1 < N; i++) {
    acc.set(tab.subarray(4 * i, 4 * i + 4));
    panel(m, tT[i]!, tT[i + 1]!, acc);
    tab.set(acc, 4 * i + 4);
  }
  const tNorm = Float64Array.from({ length: N }, (_, i) => Math.hypot(tab[4 * i]!, tab[4 * i + 1]!));
  const tol = ROOT_TOL * Math.max(1, m.duration);
  return { ...m, tT, tab, tCos, tSin, tNorm, N, s0: tab[3]!, s1: tab[4 * N - 1]!, tol, acc };
}

/** State (X, Y, distance, S) at time T, into f.acc: from the step's start node, one panel (no kink inside). */
function stateAt(f: FlightState, T: number): Float64Array {
  const { duration, tT, tab, N, acc } = f;
  if (!(T >= 0 && T <= duration)) throw new RangeError(`T = ${T} s lies outside the flight [0, ${duration}]`);
  const i = floorIndex(tT, T, N - 1);
  acc.set(tab.subarray(4 * i, 4 * i + 4));
  if (T > tT[i]!) panel(f, tT[i]!, T, acc);
  return acc;
}

const sAt = (f: FlightState, T: number) => stateAt(f, T)[3]!;

function timeAt(f: FlightState, S: number): number {
  const { s0, s1, tab, tT, N } = f;
  if (!(S >= s0 && S <= s1)) throw new RangeError(`S = ${S} lies outside the film [${s0}, ${s1}]`);
  const i = floorIndex(tab, S, N - 1, 4, 3),
    lo = tT[i]!,
    hi = tT[i + 1]!;
  const guess = lo + ((S - tab[4 * i + 3]!) / (tab[4 * i + 7]! - tab[4 * i + 3]!)) * (hi - lo);
  const fd = (T: number) => {
    const v = groundVelocityAt(f, T);
    return [sAt(f, T) - S, filmRate(f, T, Math.hypot(v.X, v.Y))] as const;
  };
  return solve(fd, lo, hi, guess, true, f.tol);
}

function toMap(f: FlightState, S: number, t: number): Vec {
  const T = timeAt(f, S),
    psi = headingAt(f, T),
    a = stateAt(f, T);
  return { X: a[0]! - f.k * t * Math.sin(psi), Y: a[1]! + f.k * t * Math.cos(psi) };
}

/**
 * P's offsets from the aircraft at T, into out: along the heading g (zero when abeam), its slope
 * g' = -(ground velocity . heading) + psi' r, and to the left r. Leaves the state at T in f.acc.
 */
function abeamAt(f: FlightState, X: number, Y: number, T: number, out: Float64Array): void {
  const a = stateAt(f, T),
    psi = headingAt(f, T),
    c = Math.cos(psi),
    s = Math.sin(psi),
    dx = X - a[0]!,
    dy = Y - a[1]!,
    W = windAt(f, T);
  const r = dy * c - dx * s;
  out[0] = dx * c + dy * s;
  out[1] = -(f.V + W.X * c + W.Y * s) + turnRateAt(f, T) * r;
  out[2] = r;
}

function toImage(f: FlightState, X: number, Y: number): ImagePoint | undefined {
  if (!(Number.isFinite(X) && Number.isFinite(Y))) return undefined;
  const { tT, tab, tCos, tSin, tNorm, N, k, tol } = f;
  const g = new Float64Array(3);
  const fd = (T: number) => {
    abeamAt(f, X, Y, T, g);
    return [g[0]!, g[1]!] as const;
  };
  let best: ImagePoint | undefined;
  const consider = (T: number) => {
    abeamAt(f, X, Y, T, g);
    const r = g[2]!;
    if (best === undefined || Math.abs(r / k) < Math.abs(best.t)) best = { S: f.acc[3]!, t: r / k, T };
  };
  const gAt = (i: number) => (X - tab[4 * i]!) * tCos[i]! + (Y - tab[4 * i + 1]!) * tSin[i]!;
  // g at a node within rounding of 0 is a root there (at a film end it is ~1e-15, of either sign).
  const pNorm = Math.hypot(X, Y);
  const zeroAt = (i: number, g: number) => Math.abs(g) <= ABEAM_ULPS * Number.EPSILON * (pNorm + tNorm[i]!);
  let gPrev = gAt(0),
    zPrev = zeroAt(0, gPrev);
  for (let i = 0; i < N; i++) {
    if (zPrev) consider(tT[i]!);
    if (i + 1 === N) break;
    const gNext = gAt(i + 1),
      zNext = zeroAt(i + 1, gNext),
      lo = tT[i]!,
      hi = tT[i + 1]!;
    // A sign change between two nodes that are not roots themselves brackets a root inside.
    if (!zPrev && !zNext && gPrev * gNext < 0)
      consider(solve(fd, lo, hi, lo + (gPrev / (gPrev - gNext)) * (hi - lo), gPrev < 0, tol));
    gPrev = gNext;
    zPrev = zNext;
  }
  return best;
}

/**
 * Integrate a flight. Ground velocity = V (cos psi, sin psi) + W; the film runs at
 * filmScale (1 + filmDrift T / duration) |ground velocity|; the beam is perpendicular to the
 * heading (the fuselage), not to the track. The step grid is aligned with every manoeuvre's
 * phase boundaries, where the turn rate has a kink, so each panel integrates a smooth function.
 *
 * @example
 * const f = simulateFlight({ heading: 0, airspeed: 0.1, wind: { X: 0, Y: 0.006 },
 *   manoeuvres: [{ kind: "straight", duration: 1300 }] });
 * f.crabAt(0);       // atan2(0.006, 0.1) ~ 3.4 deg
 * f.toMap(50, 10);   // the map point imaged 10 km left of the flight at S = 50
 */
export function simulateFlight(spec: FlightSpec): Flight {
  const { start, maxStep, ...params } = resolveSpec(spec);
  const { phases, duration } = buildPhases(spec.manoeuvres);
  const motion: Motion = {
    ...params,
    duration,
    phases,
    starts: phases.map((p) => p.t0),
    wander: wanderTerms(spec.wander),
  };
  const f = integrate(motion, start, stepTimes(motion, maxStep));
  return {
    spec,
    duration,
    sRange: [f.s0, f.s1],
    steps: f.N - 1,
    headingAt: (T) => headingAt(f, T),
    turnRateAt: (T) => turnRateAt(f, T),
    positionAt: (T) => {
      const a = stateAt(f, T);
      return { X: a[0]!, Y: a[1]! };
    },
    groundVelocityAt: (T) => groundVelocityAt(f, T),
    sAt: (T) => sAt(f, T),
    timeAt: (S) => timeAt(f, S),
    toMap: (S, t) => toMap(f, S, t),
    toImage: (X, Y) => toImage(f, X, Y),
    crabAt: (T) => crabAt(f, T),
    distanceAt: (T) => stateAt(f, T)[2]!,
  };
}
